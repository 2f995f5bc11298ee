#pragma once
// Plugin kind fap_source: reads (and optionally writes) a FAP stream frame by frame.
// A reader never holds the whole stream: next() decodes one frame.
#include <fmt/format.h>

#include <cmath>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "fae/core/diagnostics.hpp"
#include "fae/core/error.hpp"
#include "fae/core/plugin.hpp"
#include "fae/stream/fap_frame.hpp"

namespace fae {

struct FapStreamInfo {
  std::string format;   // plugin id that read it: "fap_text"
  std::string version;  // as the stream gives it ("2.1"), empty if none
  std::string name;     // sequence name, empty if none
  double fps = 25.0;
  bool fps_known = false;                   // false: the stream gave no rate, fps is a default
  std::optional<std::int64_t> frame_count;  // as declared by the stream, if it declares one
};

enum class ProbeResult {
  not_mine,         // another format: try the next plugin
  mine,             // this plugin reads it
  mine_but_broken,  // this format, but damaged; reason says how
};

struct Probe {
  ProbeResult result = ProbeResult::not_mine;
  std::string reason;
};

struct FapReadOptions {
  std::optional<double> fps;  // overrides (or supplies) the frame rate
};

// A writer's format-specific settings as name/value pairs ({"fap_quant", "2"} for fba). A
// writer refuses a name it does not know, naming those it takes.
struct FapWriteOptions {
  std::vector<std::pair<std::string, std::string>> settings;
};

class FapReader {
 public:
  virtual ~FapReader() = default;
  virtual const FapStreamInfo& info() const = 0;
  // Decodes the next frame into frame. Returns false at the end of the stream. FAPs not in
  // the frame's mask keep whatever value frame held before the call.
  virtual Expected<bool> next(FapFrame& frame) = 0;
  // Format-specific facts of the stream read so far, as label/value lines for people (`fae
  // inspect`): a bitstream's coding settings and bits per frame. Empty for a format with none.
  virtual std::vector<std::pair<std::string, std::string>> coding_summary() const { return {}; }
};

class FapWriter {
 public:
  virtual ~FapWriter() = default;
  virtual Expected<void> write(const FapFrame& frame) = 0;
  // Flushes; checks that as many frames were written as the header declared.
  virtual Expected<void> close() = 0;
};

// capabilities bits
inline constexpr std::uint64_t kFapSourceCanWrite = 1u << 0;

class FapSource : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::fap_source;

  // head: the first bytes of the stream (up to 4 KiB); display_name: for messages.
  virtual Probe probe(std::span<const char> head, const std::string& display_name) const = 0;
  // Reads from in. Warnings go to diagnostics, which must outlive the reader.
  virtual Expected<std::unique_ptr<FapReader>> open(std::unique_ptr<std::istream> in,
                                                    const std::string& display_name,
                                                    const FapReadOptions& options,
                                                    Diagnostics& diagnostics) const = 0;
  // Writes to out (kFapSourceCanWrite). Formats that declare a frame count need
  // info.frame_count.
  virtual Expected<std::unique_ptr<FapWriter>> create_writer(std::unique_ptr<std::ostream> out,
                                                             const std::string& display_name,
                                                             const FapStreamInfo& info,
                                                             const FapWriteOptions& options) const;
  // The same with no options.
  Expected<std::unique_ptr<FapWriter>> create_writer(std::unique_ptr<std::ostream> out,
                                                     const std::string& display_name,
                                                     const FapStreamInfo& info) const {
    return create_writer(std::move(out), display_name, info, FapWriteOptions{});
  }
};

// A plugin's open(): checks the options every reader shares (a frame rate given must be positive
// and finite), then makes a `Reader` (constructed from the stream, its name, the options and the
// diagnostics) and runs its start() (the header, the first bits), which may fail.
template <class Reader>
Expected<std::unique_ptr<FapReader>> open_reader(std::unique_ptr<std::istream> in, const std::string& name,
                                                 const FapReadOptions& options, Diagnostics& diagnostics) {
  if (options.fps && !(std::isfinite(*options.fps) && *options.fps > 0))
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("frame rate {} must be positive", *options.fps));
  auto reader = std::make_unique<Reader>(std::move(in), name, options, diagnostics);
  if (auto r = reader->start(); !r) return r.error();
  return std::unique_ptr<FapReader>(std::move(reader));
}

}  // namespace fae
