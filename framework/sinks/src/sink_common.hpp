#pragma once
// Internal to fae_sinks: what every sink checks (call order, the size and finiteness of a
// frame's positions, frame order), frame file names, directories, and a guard that turns
// exceptions into errors.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <span>
#include <string>
#include <string_view>

#include "fae/core/error.hpp"
#include "fae/mesh/mesh.hpp"
#include "fae/sinks/frame_sink.hpp"

namespace fae::detail {

class OutputFile;

// The call-order and input checks of one sink. Messages start with the sink's name
// ("glTF out/walk.glb: frame 12: ...").
class FrameChecker {
 public:
  explicit FrameChecker(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }

  // Not begun before, fps positive and finite, a valid mesh with at least one face.
  Expected<void> begin(const Mesh& neutral, const SequenceInfo& info);
  // Begun and not ended, not failed, positions.size() == 3 * vertices, all finite, index
  // strictly increasing and non-negative, time finite and not decreasing.
  Expected<void> frame(std::int64_t index, double time_s, std::span<const float> positions);
  // Begun, not ended, not failed.
  Expected<void> end();
  // After any error of the sink's own: later calls fail with "an earlier error".
  void fail() { failed_ = true; }
  // Passes r through, marking the sink failed when it is an error.
  Expected<void> track(Expected<void> r) {
    if (!r) failed_ = true;
    return r;
  }

  Error error(ErrorCode code, std::string_view message) const;
  std::int64_t frames_seen() const { return frames_; }
  std::size_t vertex_count() const { return vertices_; }

 private:
  std::string name_;
  bool begun_ = false, ended_ = false, failed_ = false;
  std::size_t vertices_ = 0;
  std::int64_t frames_ = 0;
  std::int64_t last_index_ = -1;
  double last_time_ = 0;
};

// Digits of a frame number in file names: those of `frames` (when known, > 0), at least min.
int frame_digits(std::int64_t frames, int min_digits);
// prefix + index zero-padded to digits + extension ("frame_000012.obj").
std::string frame_file_name(std::string_view prefix, std::int64_t index, int digits,
                            std::string_view extension);

// Creates dir and its parents when missing; an io error names it and the system's reason.
Expected<void> make_directory(const std::filesystem::path& dir, const std::string& context);

// Appends bytes [offset, offset + length) of the file `from` to `to`; an io error names `from`.
Expected<void> copy_file_range_to(const std::filesystem::path& from, std::uint64_t offset,
                                  std::uint64_t length, OutputFile& to);

// Size of a file, 0 when it cannot be read.
std::uintmax_t file_size_or_zero(const std::filesystem::path& file);

// body() with any exception turned into an internal error naming context.
template <class Body>
auto guarded(const std::string& context, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return make_error(ErrorCode::internal, context + ": out of memory");
  } catch (const std::exception& e) {
    return make_error(ErrorCode::internal, context + ": " + e.what());
  } catch (...) {
    return make_error(ErrorCode::internal, context + ": unknown exception");
  }
}

// A file written with stdio and a large buffer; the first failure is kept with errno's reason.
class OutputFile {
 public:
  OutputFile() = default;
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Creates or replaces the file (or, with append, writes after its end); an io error names it
  // and the reason.
  Expected<void> open(const std::filesystem::path& file, bool append = false);
  bool is_open() const { return file_ != nullptr; }
  void write(const void* data, std::size_t bytes);
  void write(std::string_view text) { write(text.data(), text.size()); }
  std::uint64_t offset() const { return offset_; }
  // Flushes and closes; an io error names the file and the reason of the first failure.
  Expected<void> close();
  // Closes without reporting (after another error) and removes the file.
  void discard();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
  std::uint64_t offset_ = 0;
  int errno_ = 0;
};

}  // namespace fae::detail
