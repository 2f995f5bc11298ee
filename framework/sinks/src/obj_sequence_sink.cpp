// OBJ sequence: one OBJ per frame. The text after the vertex lines (UVs, part groups, faces) is
// the same in every frame: it is formatted once, by fae::format_obj, in begin().
#include <fmt/format.h>

#include <string>
#include <string_view>

#include "fae/mesh/mesh_io.hpp"
#include "fae/sinks/frame_sink.hpp"
#include "fae/sinks/human_bytes.hpp"
#include "sink_common.hpp"

namespace fae {
namespace {

class ObjSequenceSink final : public FrameSink {
 public:
  explicit ObjSequenceSink(ObjSequenceOptions options)
      : options_(std::move(options)), check_("OBJ sequence " + options_.directory.string()) {}

  Expected<void> begin(const Mesh& neutral, const SequenceInfo& info) override {
    return check_.track(detail::guarded(check_.name(), [&]() -> Expected<void> {
      if (auto ok = check_.begin(neutral, info); !ok) return ok;
      if (options_.min_digits < 1 || options_.min_digits > 18)
        return check_.error(ErrorCode::invalid_argument,
                            fmt::format("min_digits {}: expected 1..18", options_.min_digits));
      if (auto ok = detail::make_directory(options_.directory, "OBJ sequence"); !ok) return ok;
      // Everything but the vertex lines, from the writer of single meshes: format_obj writes a
      // comment line, one `v` line per vertex, then vt, (vn), g and f lines.
      Mesh without_normals = neutral;
      without_normals.N.resize(0, 3);
      auto text = format_obj(without_normals);
      if (!text) return check_.error(text.error().code, text.error().message);
      std::size_t pos = 0;
      for (Eigen::Index line = 0; line <= neutral.vertex_count() && pos != std::string::npos; ++line) {
        pos = text->find('\n', pos);
        if (pos != std::string::npos) ++pos;
      }
      const std::string_view rest =
          pos == std::string::npos ? std::string_view() : std::string_view(*text).substr(pos);
      if (!(rest.starts_with("vt ") || rest.starts_with("g ") || rest.starts_with("f ")))
        return check_.error(ErrorCode::internal, "format_obj's text does not have the expected layout");
      tail_ = rest;
      faces_ = neutral.face_count();
      digits_ = detail::frame_digits(info.frames, options_.min_digits);
      return {};
    }));
  }

  Expected<void> frame(std::int64_t index, double time_s, std::span<const float> positions) override {
    if (auto ok = check_.frame(index, time_s, positions); !ok) return ok;
    return check_.track(detail::guarded(check_.name(), [&]() -> Expected<void> {
      const std::size_t nv = positions.size() / 3;
      buffer_.clear();
      auto out = std::back_inserter(buffer_);
      fmt::format_to(out, "# FAE frame {}, {} s: {} vertices, {} faces\n", index, time_s, nv, faces_);
      for (std::size_t v = 0; v < nv; ++v)
        fmt::format_to(out, "v {} {} {}\n", positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
      const std::string name = detail::frame_file_name(options_.prefix, index, digits_, ".obj");
      detail::OutputFile file;
      if (auto ok = file.open(options_.directory / name); !ok)
        return check_.error(ok.error().code, ok.error().message);
      file.write(buffer_.data(), buffer_.size());
      file.write(tail_);
      if (auto ok = file.close(); !ok) return check_.error(ok.error().code, ok.error().message);
      if (written_ == 0) first_ = name;
      last_ = name;
      ++written_;
      bytes_ += file.offset();
      return {};
    }));
  }

  Expected<void> end() override {
    if (auto ok = check_.end(); !ok) return ok;
    tail_.clear();
    tail_.shrink_to_fit();
    return {};
  }

  std::vector<std::string> report() const override {
    const std::string files = (options_.directory / (options_.prefix + "*.obj")).string();
    if (written_ == 0) return {fmt::format("{}: no frames, no OBJ file", files)};
    return {
        fmt::format("{}: {} OBJ files, {} .. {}, {}", files, written_, first_, last_, human_bytes(bytes_))};
  }

 private:
  ObjSequenceOptions options_;
  detail::FrameChecker check_;
  std::string tail_;
  Eigen::Index faces_ = 0;
  int digits_ = 6;
  fmt::memory_buffer buffer_;
  std::int64_t written_ = 0;
  std::uintmax_t bytes_ = 0;
  std::string first_, last_;
};

}  // namespace

std::unique_ptr<FrameSink> make_obj_sequence_sink(ObjSequenceOptions options) {
  return std::make_unique<ObjSequenceSink>(std::move(options));
}

}  // namespace fae
