#include "sink_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <system_error>
#include <vector>

#include "fae/mesh/mesh_check.hpp"

namespace fae::detail {

Error FrameChecker::error(ErrorCode code, std::string_view message) const {
  return make_error(code, fmt::format("{}: {}", name_, message));
}

Expected<void> FrameChecker::begin(const Mesh& neutral, const SequenceInfo& info) {
  if (begun_) return error(ErrorCode::invalid_argument, "begin() called twice");
  if (!(std::isfinite(info.fps) && info.fps > 0))
    return error(ErrorCode::invalid_argument,
                 fmt::format("frame rate {}: expected a positive number of frames per second", info.fps));
  if (info.frames < -1)
    return error(ErrorCode::invalid_argument,
                 fmt::format("frame count {}: expected -1 (unknown) or a count", info.frames));
  if (auto ok = validate_mesh(neutral, "neutral mesh"); !ok)
    return error(ok.error().code, ok.error().message);
  if (neutral.face_count() == 0)
    return error(ErrorCode::invalid_model, "neutral mesh: no faces, expected at least one");
  begun_ = true;
  vertices_ = static_cast<std::size_t>(neutral.vertex_count());
  return {};
}

Expected<void> FrameChecker::frame(std::int64_t index, double time_s, std::span<const float> positions) {
  if (!begun_)
    return error(ErrorCode::invalid_argument, fmt::format("frame {}: frame() before begin()", index));
  if (ended_) return error(ErrorCode::invalid_argument, fmt::format("frame {}: frame() after end()", index));
  if (failed_)
    return error(ErrorCode::invalid_argument,
                 fmt::format("frame {}: the sink failed at an earlier error", index));
  if (positions.size() != 3 * vertices_)
    return error(
        ErrorCode::invalid_argument,
        fmt::format(
            "frame {}: {} position values, expected 3 per vertex of the neutral mesh ({} vertices: {})",
            index, positions.size(), vertices_, 3 * vertices_));
  if (index < 0 || index <= last_index_)
    return error(ErrorCode::invalid_argument,
                 last_index_ < 0
                     ? fmt::format("frame {}: expected a frame number >= 0", index)
                     : fmt::format("frame {}: expected a frame number after the previous one ({})", index,
                                   last_index_));
  if (!std::isfinite(time_s) || (frames_ > 0 && time_s < last_time_))
    return error(ErrorCode::invalid_argument,
                 frames_ > 0
                     ? fmt::format("frame {}: time {} s, expected a finite time not before the previous "
                                   "frame's ({} s)",
                                   index, time_s, last_time_)
                     : fmt::format("frame {}: time {} s, expected a finite time", index, time_s));
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!std::isfinite(positions[i]))
      return error(ErrorCode::numerical,
                   fmt::format("frame {}: vertex {} coordinate {} is {}, expected a finite number", index,
                               i / 3, "xyz"[i % 3], positions[i]));
  last_index_ = index;
  last_time_ = time_s;
  ++frames_;
  return {};
}

Expected<void> FrameChecker::end() {
  if (!begun_) return error(ErrorCode::invalid_argument, "end() before begin()");
  if (ended_) return error(ErrorCode::invalid_argument, "end() called twice");
  ended_ = true;
  if (failed_) return error(ErrorCode::invalid_argument, "end(): the sink failed at an earlier error");
  return {};
}

int frame_digits(std::int64_t frames, int min_digits) {
  int digits = 1;
  for (std::int64_t f = frames; f >= 10; f /= 10) ++digits;
  return std::max(digits, min_digits);
}

std::string frame_file_name(std::string_view prefix, std::int64_t index, int digits,
                            std::string_view extension) {
  return fmt::format("{}{:0{}}{}", prefix, index, digits, extension);
}

Expected<void> make_directory(const std::filesystem::path& dir, const std::string& context) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return {};
  std::filesystem::create_directories(dir, ec);
  if (ec)
    return make_error(ErrorCode::io,
                      fmt::format("{}: cannot create directory {}: {}", context, dir.string(), ec.message()));
  return {};
}

std::uintmax_t file_size_or_zero(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  return ec ? 0 : size;
}

// ---------------------------------------------------------------- OutputFile

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
}

Expected<void> OutputFile::open(const std::filesystem::path& file, bool append) {
  if (file_) std::fclose(file_);
  path_ = file;
  offset_ = append ? file_size_or_zero(file) : 0;
  errno_ = 0;
  file_ = std::fopen(file.c_str(), append ? "abe" : "wbe");  // e: close-on-exec (ffmpeg children)
  if (!file_)
    return make_error(ErrorCode::io,
                      fmt::format("{}: cannot write: {}", file.string(), std::strerror(errno)));
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  return {};
}

void OutputFile::write(const void* data, std::size_t bytes) {
  if (!file_ || bytes == 0) return;
  if (errno_ == 0 && std::fwrite(data, 1, bytes, file_) != bytes) errno_ = errno ? errno : EIO;
  offset_ += bytes;
}

Expected<void> OutputFile::close() {
  if (!file_) return make_error(ErrorCode::internal, fmt::format("{}: closed twice", path_.string()));
  if (std::fflush(file_) != 0 && errno_ == 0) errno_ = errno ? errno : EIO;
  if (std::fclose(file_) != 0 && errno_ == 0) errno_ = errno ? errno : EIO;
  file_ = nullptr;
  if (errno_)
    return make_error(ErrorCode::io,
                      fmt::format("{}: cannot write: {}", path_.string(), std::strerror(errno_)));
  return {};
}

void OutputFile::discard() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  if (!path_.empty()) std::filesystem::remove(path_, ec);
}

Expected<void> copy_file_range_to(const std::filesystem::path& from, std::uint64_t offset,
                                  std::uint64_t length, OutputFile& to) {
  std::FILE* in = std::fopen(from.c_str(), "rb");
  if (!in)
    return make_error(ErrorCode::io, fmt::format("{}: cannot read: {}", from.string(), std::strerror(errno)));
  std::vector<char> chunk(std::size_t(1) << 20);
  bool ok = fseeko(in, static_cast<off_t>(offset), SEEK_SET) == 0;
  while (ok && length > 0) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(length, chunk.size()));
    const std::size_t got = std::fread(chunk.data(), 1, want, in);
    to.write(chunk.data(), got);
    length -= got;
    ok = got == want;
  }
  const int reason = errno;
  std::fclose(in);
  if (!ok)
    return make_error(ErrorCode::io,
                      fmt::format("{}: cannot read {} bytes at byte {}: {}", from.string(), length, offset,
                                  reason ? std::strerror(reason) : "the file is shorter"));
  return {};
}

}  // namespace fae::detail

namespace fae {

std::string human_bytes(std::uintmax_t bytes) {
  if (bytes >= 1000 * 1000) return fmt::format("{:.1f} MB", double(bytes) / 1e6);
  if (bytes >= 1000) return fmt::format("{:.0f} KB", double(bytes) / 1e3);
  return fmt::format("{} B", bytes);
}

}  // namespace fae
