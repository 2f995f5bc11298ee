// Picture sink: PNG per frame, a contact sheet, an mp4 through ffmpeg (docs/formats/outputs.md).
//
// One camera for the whole sequence: render() frames the bounding sphere of each mesh it is
// given, which would zoom and pan as the mouth opens. So every frame is drawn with six extra
// vertices, each in a degenerate face (which draws no pixel), at the neutral's bounding-sphere
// centre +- 1.1 times its radius along x, y and z: while the animated face stays inside that
// sphere, every frame's box and sphere — and so the camera — are the same.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fae/sinks/frame_sink.hpp"
#include "fae/sinks/human_bytes.hpp"
#include "sink_common.hpp"
#include "video_encoder.hpp"

namespace fae {
namespace {

constexpr int kAnchors = 6;
constexpr double kAnchorScale = 1.1;

struct SheetFrame {
  std::int64_t arrival = 0;  // 0-based position in the sequence
  std::int64_t index = 0;
  double time = 0;
  Image image;
};

class PictureSink final : public FrameSink {
 public:
  PictureSink(PictureOptions options, Diagnostics& diagnostics)
      : options_(std::move(options)),
        diagnostics_(diagnostics),
        check_("pictures " + options_.directory.string()) {}

  Expected<void> begin(const Mesh& neutral, const SequenceInfo& info) override {
    return check_.track(detail::guarded(check_.name(), [&]() -> Expected<void> {
      if (auto ok = check_.begin(neutral, info); !ok) return ok;
      return start(neutral, info);
    }));
  }

  Expected<void> frame(std::int64_t index, double time_s, std::span<const float> positions) override {
    if (auto ok = check_.frame(index, time_s, positions); !ok) return ok;
    return check_.track(detail::guarded(check_.name(), [&]() -> Expected<void> {
      return draw(check_.frames_seen() - 1, index, time_s, positions);
    }));
  }

  Expected<void> end() override {
    if (auto ok = check_.end(); !ok) {
      video_.reset();
      return ok;
    }
    return check_.track(detail::guarded(check_.name(), [&]() -> Expected<void> { return finish(); }));
  }

  std::vector<std::string> report() const override { return report_; }

 private:
  Error fail(const Error& e) const { return check_.error(e.code, e.message); }

  Expected<void> start(const Mesh& neutral, const SequenceInfo& info) {
    const auto& o = options_;
    if (o.sheet_frames < 1 || o.sheet_columns < 1)
      return check_.error(ErrorCode::invalid_argument,
                          fmt::format("sheet_frames {} and sheet_columns {}: expected at least 1 each",
                                      o.sheet_frames, o.sheet_columns));
    if (o.sheet_cell_width < 0 || o.sheet_cell_height < 0)
      return check_.error(ErrorCode::invalid_argument,
                          fmt::format("sheet cell {}x{}: expected sizes >= 0 (0: the frames' size)",
                                      o.sheet_cell_width, o.sheet_cell_height));
    if (o.min_digits < 1 || o.min_digits > 18)
      return check_.error(ErrorCode::invalid_argument,
                          fmt::format("min_digits {}: expected 1..18", o.min_digits));
    const auto nv = static_cast<std::size_t>(neutral.vertex_count());
    if (!o.render.vertex_scalar.empty() && o.render.vertex_scalar.size() != nv)
      return check_.error(ErrorCode::invalid_argument,
                          fmt::format("render.vertex_scalar has {} values, expected one per vertex ({})",
                                      o.render.vertex_scalar.size(), nv));
    digits_ = detail::frame_digits(info.frames, o.min_digits);
    fps_ = info.fps;

    // The mesh drawn: the neutral's faces and parts, its positions replaced per frame, and the
    // anchors (see the top of this file).
    mesh_ = neutral;
    mesh_.N.resize(0, 3);
    const auto camera = frame_camera(neutral, o.render);
    if (!camera) return fail(camera.error());
    const Eigen::Vector3d centre = camera->target;
    const double r = kAnchorScale * camera->radius;
    const Eigen::Index n = neutral.vertex_count(), nf = neutral.face_count();
    mesh_.V.conservativeResize(n + kAnchors, 3);
    for (int a = 0; a < kAnchors; ++a) {
      Eigen::Vector3d p = centre;
      p[a / 2] += (a % 2 ? -r : r);
      mesh_.V.row(n + a) = p.transpose();
    }
    if (neutral.has_uv()) {
      mesh_.UV.conservativeResize(n + kAnchors, 2);
      mesh_.UV.bottomRows(kAnchors).setZero();
    }
    mesh_.F.conservativeResize(nf + kAnchors, 3);
    for (int a = 0; a < kAnchors; ++a) mesh_.F.row(nf + a).setConstant(static_cast<int>(n + a));
    if (mesh_.face_part.size()) {
      mesh_.face_part.conservativeResize(nf + kAnchors);
      mesh_.face_part.tail(kAnchors).setZero();
    }
    frame_options_ = o.render;
    if (!frame_options_.vertex_scalar.empty()) frame_options_.vertex_scalar.resize(nv + kAnchors, -1.0f);
    sheet_options_ = frame_options_;
    if (o.sheet_cell_width > 0) sheet_options_.width = o.sheet_cell_width;
    if (o.sheet_cell_height > 0) sheet_options_.height = o.sheet_cell_height;
    sheet_reuses_frame_ =
        sheet_options_.width == frame_options_.width && sheet_options_.height == frame_options_.height;
    if (auto ok = frame_camera(mesh_, frame_options_); !ok) return fail(ok.error());
    if (auto ok = frame_camera(mesh_, sheet_options_); !ok) return fail(ok.error());

    if (auto ok = detail::make_directory(o.directory, check_.name()); !ok) return ok;
    if (o.frames)
      if (auto ok = detail::make_directory(o.directory / "frames", check_.name()); !ok) return ok;
    if (o.frames || o.video || o.contact_sheet) {
      auto renderer = Renderer::create();
      if (!renderer) return fail(renderer.error());
      renderer_.emplace(std::move(*renderer));
    }
    if (o.video) {
      const auto ffmpeg = detail::find_program(o.ffmpeg);
      if (!ffmpeg) {
        diagnostics_.warn(
            o.directory.string(),
            fmt::format("'{}' not found on PATH: no animation.mp4 (install ffmpeg to get one)", o.ffmpeg));
      } else {
        auto video = detail::VideoEncoder::start(*ffmpeg, o.directory / "animation.mp4", frame_options_.width,
                                                 frame_options_.height, info.fps);
        if (!video) return fail(video.error());
        video_ = std::move(*video);
      }
    }
    // The sheet's frames: known count, the evenly spaced ones; unknown, every stride_-th
    // (stride doubling to keep at most 2 x sheet_frames), chosen from at the end.
    if (o.contact_sheet && info.frames > 0) {
      const std::int64_t want = o.sheet_frames, total = info.frames;
      for (std::int64_t i = 0; i < want; ++i) {
        const std::int64_t a = want == 1 ? 0 : std::llround(double(i) * double(total - 1) / double(want - 1));
        if (chosen_.empty() || chosen_.back() != a) chosen_.push_back(std::min(a, total - 1));
      }
      known_count_ = true;
    }
    return {};
  }

  bool wanted_for_sheet(std::int64_t arrival) const {
    if (!options_.contact_sheet) return false;
    if (known_count_) return std::binary_search(chosen_.begin(), chosen_.end(), arrival);
    return arrival % stride_ == 0;
  }

  Expected<void> draw(std::int64_t arrival, std::int64_t index, double time_s,
                      std::span<const float> positions) {
    const std::size_t nv = positions.size() / 3;
    for (std::size_t v = 0; v < nv; ++v)
      for (int c = 0; c < 3; ++c) mesh_.V(Eigen::Index(v), c) = positions[3 * v + c];
    const bool sheet = wanted_for_sheet(arrival);
    Image image;
    if (options_.frames || video_ || (sheet && sheet_reuses_frame_)) {
      auto drawn = renderer_->render(mesh_, frame_options_);
      if (!drawn)
        return check_.error(drawn.error().code, fmt::format("frame {}: {}", index, drawn.error().message));
      image = std::move(*drawn);
    }
    if (options_.frames) {
      const auto file =
          options_.directory / "frames" / detail::frame_file_name(options_.prefix, index, digits_, ".png");
      if (auto ok = write_png(image, file); !ok) return fail(ok.error());
      if (frames_written_ == 0) first_png_ = file.filename().string();
      last_png_ = file.filename().string();
      ++frames_written_;
    }
    if (video_) {
      if (auto ok = video_->write(image); !ok) {
        video_.reset();
        return fail(ok.error());
      }
      ++video_frames_;
    }
    if (sheet) {
      SheetFrame s{arrival, index, time_s, {}};
      if (sheet_reuses_frame_) {
        s.image = std::move(image);
      } else {
        auto drawn = renderer_->render(mesh_, sheet_options_);
        if (!drawn)
          return check_.error(drawn.error().code, fmt::format("frame {}: {}", index, drawn.error().message));
        s.image = std::move(*drawn);
      }
      sheet_.push_back(std::move(s));
      if (!known_count_ && sheet_.size() > 2 * static_cast<std::size_t>(options_.sheet_frames)) {
        std::erase_if(sheet_, [&](const SheetFrame& f) { return f.arrival % (2 * stride_) != 0; });
        stride_ *= 2;
      }
    }
    return {};
  }

  Expected<void> finish() {
    const auto& o = options_;
    std::optional<Error> video_error;
    if (video_ && video_frames_ == 0) {
      video_.reset();  // stops ffmpeg and removes its empty output
      report_.push_back(fmt::format("{}: no frames, no video", (o.directory / "animation.mp4").string()));
    }
    if (video_) {
      auto ok = video_->finish();
      video_.reset();
      if (!ok)
        video_error = fail(ok.error());
      else
        report_.push_back(fmt::format("{}: H.264 mp4, {} frames at {} frames/s, {}x{}, {}",
                                      (o.directory / "animation.mp4").string(), video_frames_, fps_,
                                      frame_options_.width + frame_options_.width % 2,
                                      frame_options_.height + frame_options_.height % 2,
                                      human_bytes(detail::file_size_or_zero(o.directory / "animation.mp4"))));
    }
    if (o.frames)
      report_.push_back(frames_written_ == 0
                            ? fmt::format("{}: no frames", (o.directory / "frames").string())
                            : fmt::format("{}: {} PNG files, {} .. {}, {}x{}",
                                          (o.directory / "frames").string(), frames_written_, first_png_,
                                          last_png_, frame_options_.width, frame_options_.height));
    if (o.contact_sheet && !sheet_.empty()) {
      // Evenly spaced among what was kept (all of it when the count was known).
      std::vector<std::size_t> pick;
      const std::size_t have = sheet_.size(), want = static_cast<std::size_t>(o.sheet_frames);
      if (have <= want) {
        for (std::size_t i = 0; i < have; ++i) pick.push_back(i);
      } else {
        for (std::size_t i = 0; i < want; ++i) {
          const auto at =
              want == 1
                  ? 0
                  : static_cast<std::size_t>(std::llround(double(i) * double(have - 1) / double(want - 1)));
          if (pick.empty() || pick.back() != at) pick.push_back(at);
        }
      }
      std::vector<Image> images;
      std::vector<std::string> captions;
      for (std::size_t i : pick) {
        images.push_back(std::move(sheet_[i].image));
        captions.push_back(fmt::format("frame {}  {:.2f} s", sheet_[i].index, sheet_[i].time));
      }
      sheet_.clear();
      auto image =
          contact_sheet(images, std::min<int>(o.sheet_columns, static_cast<int>(images.size())), captions);
      if (!image) return fail(image.error());
      const auto file = o.directory / "contact_sheet.png";
      if (auto ok = write_png(*image, file); !ok) return fail(ok.error());
      report_.push_back(fmt::format("{}: contact sheet of {} frames, {}x{}", file.string(), images.size(),
                                    image->width, image->height));
    }
    if (video_error) return *video_error;
    return {};
  }

  PictureOptions options_;
  Diagnostics& diagnostics_;
  detail::FrameChecker check_;
  Mesh mesh_;
  RenderOptions frame_options_, sheet_options_;
  bool sheet_reuses_frame_ = true;
  std::optional<Renderer> renderer_;
  std::unique_ptr<detail::VideoEncoder> video_;
  int digits_ = 6;
  double fps_ = 25;

  bool known_count_ = false;
  std::vector<std::int64_t> chosen_;  // known count: the sheet's frames, by arrival, sorted
  std::int64_t stride_ = 1;           // unknown count
  std::vector<SheetFrame> sheet_;

  std::int64_t frames_written_ = 0, video_frames_ = 0;
  std::string first_png_, last_png_;
  std::vector<std::string> report_;
};

}  // namespace

std::unique_ptr<FrameSink> make_picture_sink(PictureOptions options, Diagnostics& diagnostics) {
  return std::make_unique<PictureSink>(std::move(options), diagnostics);
}

}  // namespace fae
