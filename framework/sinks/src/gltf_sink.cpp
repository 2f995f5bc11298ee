// glTF 2.0 sink, the baked form (docs/formats/outputs.md, "glTF"). The document is built with
// gltf::Builder (nlohmann::json). Binary layout of the buffer, in order: the
// neutral mesh (POSITION, NORMAL, TEXCOORD_0, one index array per part), then per kept frame its
// morph target (sparse: vertex indices then deltas; dense: deltas of every vertex), then the
// animation (times, then one weight vector per time). Frames are written to the binary file as
// they come (for .glb to a spool file beside it, copied into the .glb at the end, after the JSON
// chunk); only a small record per frame stays in memory.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "fae/sinks/frame_sink.hpp"
#include "fae/sinks/gltf_builder.hpp"
#include "fae/sinks/human_bytes.hpp"
#include "sink_common.hpp"

namespace fae {
namespace {

using gltf::Json;

std::string ordinal(std::int64_t n) {
  const std::int64_t t = n % 100;
  const char* suffix = (t >= 11 && t <= 13) ? "th"
                       : n % 10 == 1        ? "st"
                       : n % 10 == 2        ? "nd"
                       : n % 10 == 3        ? "rd"
                                            : "th";
  return fmt::format("{}{}", n, suffix);
}

// ---------------------------------------------------------------- the sink

// What stays in memory of a written frame.
struct FrameRecord {
  std::int64_t index = 0;
  float time = 0;
  std::uint64_t offset = 0;  // of its data in the spool
  std::uint32_t sparse = 0;  // number of sparse entries; 0: dense
  float min[3] = {0, 0, 0}, max[3] = {0, 0, 0};
};

class GltfSink final : public FrameSink {
 public:
  GltfSink(GltfOptions options, Diagnostics& diagnostics)
      : options_(std::move(options)), diagnostics_(diagnostics), check_("glTF " + options_.file.string()) {}

  ~GltfSink() override {
    if (spool_.is_open()) spool_.discard();  // ended early or never: the unfinished binary data
    if (glb_ && !spool_path_.empty()) {
      std::error_code ec;
      std::filesystem::remove(spool_path_, ec);
    }
  }

  Expected<void> begin(const Mesh& neutral, const SequenceInfo& info) override {
    return check_.track(detail::guarded(check_.name(), [&]() -> Expected<void> {
      if (auto ok = check_.begin(neutral, info); !ok) return ok;
      return start(neutral, info);
    }));
  }

  Expected<void> frame(std::int64_t index, double time_s, std::span<const float> positions) override {
    if (auto ok = check_.frame(index, time_s, positions); !ok) return ok;
    return check_.track(detail::guarded(check_.name(), [&]() -> Expected<void> {
      const std::int64_t arrival = check_.frames_seen() - 1;
      if (arrival % stride_ != 0) return {};
      return write_frame(index, time_s, positions);
    }));
  }

  Expected<void> end() override {
    if (auto ok = check_.end(); !ok) {
      if (spool_.is_open()) spool_.discard();
      return ok;
    }
    return check_.track(detail::guarded(check_.name(), [&]() -> Expected<void> { return finish(); }));
  }

  std::vector<std::string> report() const override { return report_; }

 private:
  Expected<void> start(const Mesh& neutral, const SequenceInfo& info) {
    if (options_.max_frames < 1)
      return check_.error(ErrorCode::invalid_argument,
                          fmt::format("max_frames {}: expected at least 1", options_.max_frames));
    if (options_.file.filename().empty())
      return check_.error(ErrorCode::invalid_argument, "expected a file name");
    glb_ = gltf::is_glb(options_.file);
    name_ = info.name.empty() ? options_.file.stem().string() : info.name;
    if (info.frames > options_.max_frames)
      stride_ = (info.frames + options_.max_frames - 1) / options_.max_frames;
    const auto dir = options_.file.parent_path();
    if (!dir.empty())
      if (auto ok = detail::make_directory(dir, check_.name()); !ok) return ok;
    if (glb_) {
      spool_path_ = options_.file;
      spool_path_ += ".spool";
    } else {
      bin_name_ = options_.file.stem().string() + ".bin";
      spool_path_ = options_.file.parent_path() / bin_name_;
    }
    if (auto ok = spool_.open(spool_path_); !ok) return check_.error(ok.error().code, ok.error().message);

    // The neutral mesh, written to the spool as it is listed.
    mesh_ = gltf::make_neutral_mesh(neutral, options_.part_colours);
    nv_ = mesh_.vertex_count();
    builder_ = std::make_unique<gltf::Builder>(
        [this](const void* data, std::size_t bytes) { spool_.write(data, bytes); }, "FAE fae_sinks (baked)");
    primitives_ = builder_->add_neutral(mesh_);
    std::vector<float>().swap(mesh_.normals);
    std::vector<float>().swap(mesh_.uv);
    for (auto& p : mesh_.primitives) std::vector<std::uint32_t>().swap(p.indices);
    neutral_bytes_ = builder_->offset();
    delta_index_.reserve(nv_);
    delta_value_.reserve(3 * nv_);
    return {};
  }

  Expected<void> write_frame(std::int64_t index, double time_s, std::span<const float> positions) {
    const float time = static_cast<float>(time_s);
    if (time < 0)
      return check_.error(
          ErrorCode::invalid_argument,
          fmt::format("frame {}: time {} s, expected a time >= 0 (glTF animation times)", index, time_s));
    if (!records_.empty() && !(time > records_.back().time))
      return check_.error(
          ErrorCode::invalid_argument,
          fmt::format("frame {}: time {} s is not after frame {}'s ({} s) in single precision: glTF "
                      "animation times must increase",
                      index, time_s, records_.back().index, records_.back().time));
    FrameRecord rec;
    rec.index = index;
    rec.time = time;
    rec.offset = spool_.offset();
    delta_index_.clear();
    delta_value_.clear();
    const float* neutral = mesh_.positions.data();
    for (std::size_t v = 0; v < nv_; ++v) {
      const std::size_t s = mesh_.source(v);
      const float d[3] = {positions[3 * s] - neutral[3 * v], positions[3 * s + 1] - neutral[3 * v + 1],
                          positions[3 * s + 2] - neutral[3 * v + 2]};
      if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
      delta_index_.push_back(static_cast<std::uint32_t>(v));
      delta_value_.insert(delta_value_.end(), d, d + 3);
    }
    // min/max over every element of the accessor: the zeros of unmoved vertices count too.
    const bool all_moved = delta_index_.size() == nv_;
    for (int c = 0; c < 3; ++c)
      rec.min[c] = rec.max[c] = all_moved ? delta_value_[static_cast<std::size_t>(c)] : 0.0f;
    for (std::size_t i = 0; i < delta_value_.size(); ++i) {
      rec.min[i % 3] = std::min(rec.min[i % 3], delta_value_[i]);
      rec.max[i % 3] = std::max(rec.max[i % 3], delta_value_[i]);
    }
    // Sparse costs 16 bytes per moved vertex, dense 12 per vertex. A sparse accessor needs at
    // least one entry: a frame equal to the neutral stores vertex 0's zero delta.
    if (delta_index_.size() * 16 < nv_ * 12) {
      if (delta_index_.empty()) {
        delta_index_.push_back(0);
        delta_value_.assign(3, 0.0f);
      }
      rec.sparse = static_cast<std::uint32_t>(delta_index_.size());
      spool_.write(delta_index_.data(), delta_index_.size() * sizeof(std::uint32_t));
      spool_.write(delta_value_.data(), delta_value_.size() * sizeof(float));
    } else {
      rec.sparse = 0;
      delta_value_.resize(3 * nv_);
      for (std::size_t v = 0; v < nv_; ++v) {
        const std::size_t s = mesh_.source(v);
        for (int c = 0; c < 3; ++c) delta_value_[3 * v + c] = positions[3 * s + c] - neutral[3 * v + c];
      }
      spool_.write(delta_value_.data(), delta_value_.size() * sizeof(float));
    }
    records_.push_back(rec);
    return {};
  }

  std::uint64_t frame_bytes(const FrameRecord& r) const {
    return r.sparse ? std::uint64_t(r.sparse) * 16 : std::uint64_t(nv_) * 12;
  }

  Expected<void> finish() {
    if (auto ok = spool_.close(); !ok) return check_.error(ok.error().code, ok.error().message);

    // Which written frames stay: every m-th, when more came than max_frames (the count was
    // unknown or wrong).
    const auto written = static_cast<std::int64_t>(records_.size());
    const std::int64_t m =
        written > options_.max_frames ? (written + options_.max_frames - 1) / options_.max_frames : 1;
    std::vector<std::size_t> kept;
    for (std::int64_t i = 0; i < written; i += m) kept.push_back(static_cast<std::size_t>(i));
    const std::int64_t k = stride_ * m, frames = check_.frames_seen();
    if (k > 1)
      diagnostics_.warn(
          options_.file.string(),
          fmt::format("{} frames, more than max_frames ({}): kept every {} frame, {} morph targets", frames,
                      options_.max_frames, ordinal(k), kept.size()));

    // The final buffer: the neutral mesh, the kept frames, the animation.
    std::vector<std::uint64_t> final_offset(records_.size(), 0);
    std::uint64_t at = neutral_bytes_;
    for (std::size_t i : kept) {
      final_offset[i] = at;
      at += frame_bytes(records_[i]);
    }
    const std::size_t K = kept.size();
    const std::uint64_t times_offset = at, weights_offset = at + 4 * K;
    const std::uint64_t buffer_bytes = weights_offset + 4 * std::uint64_t(K) * K;

    const std::string json = make_json(kept, final_offset, times_offset, weights_offset, buffer_bytes);
    if (builder_->offset() != buffer_bytes)
      return check_.error(ErrorCode::internal, fmt::format("the document lists {} bytes, expected {}",
                                                           builder_->offset(), buffer_bytes));

    auto write_animation = [&](detail::OutputFile& out) {
      for (std::size_t t = 0; t < K; ++t) out.write(&records_[kept[t]].time, sizeof(float));
      std::vector<float> weights(K, 0.0f);
      for (std::size_t t = 0; t < K; ++t) {
        weights[t] = 1.0f;
        out.write(weights.data(), K * sizeof(float));
        weights[t] = 0.0f;
      }
    };
    auto copy_frames = [&](detail::OutputFile& out) -> Expected<void> {
      if (auto ok = detail::copy_file_range_to(spool_path_, 0, neutral_bytes_, out); !ok) return ok;
      for (std::size_t i : kept)
        if (auto ok =
                detail::copy_file_range_to(spool_path_, records_[i].offset, frame_bytes(records_[i]), out);
            !ok)
          return ok;
      return {};
    };
    auto fail = [&](const Error& e) { return check_.error(e.code, e.message); };

    detail::OutputFile out;
    if (!glb_) {
      if (m == 1) {
        // The spool is the .bin: the animation goes after its frames.
        if (auto ok = out.open(spool_path_, true); !ok) return fail(ok.error());
        write_animation(out);
        if (auto ok = out.close(); !ok) return fail(ok.error());
      } else {
        auto compact = spool_path_;
        compact += ".part";
        if (auto ok = out.open(compact); !ok) return fail(ok.error());
        if (auto ok = copy_frames(out); !ok) {
          out.discard();
          return fail(ok.error());
        }
        write_animation(out);
        if (auto ok = out.close(); !ok) return fail(ok.error());
        std::error_code ec;
        std::filesystem::rename(compact, spool_path_, ec);
        if (ec)
          return check_.error(ErrorCode::io, fmt::format("cannot rename {} to {}: {}", compact.string(),
                                                         spool_path_.string(), ec.message()));
      }
      if (detail::file_size_or_zero(spool_path_) != buffer_bytes)
        return check_.error(ErrorCode::internal,
                            fmt::format("{} has {} bytes, expected {}", spool_path_.string(),
                                        detail::file_size_or_zero(spool_path_), buffer_bytes));
      if (auto ok = out.open(options_.file); !ok) return fail(ok.error());
      out.write(json);
      if (auto ok = out.close(); !ok) return fail(ok.error());
    } else {
      auto head = gltf::glb_head(json, buffer_bytes);
      if (!head) return check_.error(head.error().code, head.error().message);
      const std::uint64_t total = head->size() + buffer_bytes;
      if (auto ok = out.open(options_.file); !ok) return fail(ok.error());
      out.write(*head);
      if (auto ok = copy_frames(out); !ok) {
        out.discard();
        return fail(ok.error());
      }
      write_animation(out);
      if (out.offset() != total) {
        out.discard();
        return check_.error(ErrorCode::internal,
                            fmt::format("wrote {} bytes, expected {}", out.offset(), total));
      }
      if (auto ok = out.close(); !ok) return fail(ok.error());
      std::error_code ec;
      std::filesystem::remove(spool_path_, ec);
    }

    const std::string what =
        K == 0  ? std::string("no frames, the neutral mesh only")
        : k > 1 ? fmt::format("{} morph targets, every {} of {} frames", K, ordinal(k), frames)
                : fmt::format("{} morph targets, one per frame", K);
    const std::uintmax_t bytes =
        detail::file_size_or_zero(options_.file) + (glb_ ? 0 : detail::file_size_or_zero(spool_path_));
    const std::string copies =
        mesh_.seam_source.empty()
            ? std::string()
            : fmt::format(" ({} repeated at u + 1 across the texture's seam)", mesh_.seam_source.size());
    report_.push_back(fmt::format("{}: glTF 2.0{}, {} vertices{}, {} primitives, {}, {}",
                                  options_.file.string(),
                                  glb_ ? " binary" : fmt::format(" with {}", bin_name_), nv_, copies,
                                  primitives_.size(), what, human_bytes(bytes)));
    std::vector<FrameRecord>().swap(records_);
    return {};
  }

  std::string make_json(const std::vector<std::size_t>& kept, const std::vector<std::uint64_t>& final_offset,
                        std::uint64_t times_offset, std::uint64_t weights_offset,
                        std::uint64_t buffer_bytes) {
    gltf::Builder& b = *builder_;
    const std::size_t K = kept.size();
    b.advance(buffer_bytes - neutral_bytes_);
    Json targets = Json::array();
    for (std::size_t i : kept) {
      const FrameRecord& r = records_[i];
      Json a = {{"componentType", gltf::kFloat}, {"count", nv_}, {"type", "VEC3"}};
      if (r.sparse) {
        const int iv = b.view_at(final_offset[i], std::uint64_t(r.sparse) * 4);
        const int vv = b.view_at(final_offset[i] + std::uint64_t(r.sparse) * 4, std::uint64_t(r.sparse) * 12);
        a["sparse"] = {{"count", r.sparse},
                       {"indices", {{"bufferView", iv}, {"componentType", gltf::kUnsignedInt}}},
                       {"values", {{"bufferView", vv}}}};
      } else {
        a["bufferView"] = b.view_at(final_offset[i], std::uint64_t(nv_) * 12, gltf::kArrayBuffer);
      }
      a["min"] = {r.min[0], r.min[1], r.min[2]};
      a["max"] = {r.max[0], r.max[1], r.max[2]};
      a["name"] = fmt::format("frame {}", r.index);
      targets.push_back({{"POSITION", b.accessor(std::move(a))}});
    }
    Json mesh = {{"name", name_}, {"primitives", primitives_}};
    if (K > 0) {
      for (auto& p : mesh["primitives"]) p["targets"] = targets;
      mesh["weights"] = std::vector<float>(K, 0.0f);
      Json names = Json::array();
      for (std::size_t t = 0; t < K; ++t)
        names.push_back(detail::frame_file_name("frame_", records_[kept[t]].index, 6, ""));
      mesh["extras"] = {{"targetNames", names}};
    }
    b.doc["scene"] = 0;
    b.doc["scenes"] = Json::array({{{"name", name_}, {"nodes", {0}}}});
    b.doc["nodes"] = Json::array({{{"name", name_}, {"mesh", 0}}});
    b.doc["meshes"] = Json::array({mesh});
    if (K > 0) {
      const int times = b.accessor({{"bufferView", b.view_at(times_offset, 4 * K)},
                                    {"componentType", gltf::kFloat},
                                    {"count", K},
                                    {"type", "SCALAR"},
                                    {"min", {records_[kept.front()].time}},
                                    {"max", {records_[kept.back()].time}}});
      const int weights = b.accessor({{"bufferView", b.view_at(weights_offset, 4 * std::uint64_t(K) * K)},
                                      {"componentType", gltf::kFloat},
                                      {"count", std::uint64_t(K) * K},
                                      {"type", "SCALAR"}});
      b.doc["animations"] = Json::array(
          {{{"name", name_},
            {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})},
            {"samplers",
             Json::array({{{"input", times}, {"output", weights}, {"interpolation", "STEP"}}})}}});
    }
    return b.text(glb_ ? std::string() : gltf::bin_uri(options_.file));
  }

  GltfOptions options_;
  Diagnostics& diagnostics_;
  detail::FrameChecker check_;
  bool glb_ = false;
  std::string name_, bin_name_;
  std::filesystem::path spool_path_;
  detail::OutputFile spool_;
  std::int64_t stride_ = 1;  // frames written: every stride_-th that arrives

  std::size_t nv_ = 0;      // glTF vertices: the mesh's, then the seam's copies
  gltf::NeutralMesh mesh_;  // its positions (the rest is dropped once written)
  std::unique_ptr<gltf::Builder> builder_;
  Json primitives_;
  std::uint64_t neutral_bytes_ = 0;

  std::vector<std::uint32_t> delta_index_;
  std::vector<float> delta_value_;
  std::vector<FrameRecord> records_;
  std::vector<std::string> report_;
};

}  // namespace

std::unique_ptr<FrameSink> make_gltf_sink(GltfOptions options, Diagnostics& diagnostics) {
  return std::make_unique<GltfSink>(std::move(options), diagnostics);
}

}  // namespace fae
