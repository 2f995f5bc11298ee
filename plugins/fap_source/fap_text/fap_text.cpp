// fap_text: the MPEG-4 ASCII .fap stream (docs/formats/fap.md).
//
//   [# comment lines]
//   [version name fps count]          header; the name may contain spaces
//   mask line                          68 flags 0/1, FAP 1..68 (a 69th flag is tolerated)
//   data line                          frame number, then the values of the masked FAPs
//   ...                                (FAP 1 takes 4 integers, FAP 2 takes 6)
#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <istream>
#include <new>
#include <ostream>
#include <string>
#include <vector>

#include "fae/core/line_reader.hpp"
#include "fae/stream/fap_source.hpp"

namespace fae {
namespace {

constexpr double kDefaultFps = 25.0;
// |value| beyond this many times the FAP's default range is an error (corrupt data);
// beyond 1x it is accepted with a warning, once per FAP and stream.
constexpr double kFarOutsideFactor = 4.0;
constexpr int kMaxTokens = 128;

using Tokens = std::vector<std::string_view>;

void split(std::string_view line, Tokens& out) {
  out.clear();
  std::size_t i = 0;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !blank(line[j])) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
}

bool is_comment_or_blank(std::string_view line) {
  auto p = line.find_first_not_of(" \t\f\v\r");
  return p == std::string_view::npos || line[p] == '#';
}

// The first byte that cannot be in a text .fap line, or npos.
std::size_t first_control_byte(std::string_view line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if ((c < 0x20 && c != '\t' && c != '\r' && c != '\f' && c != '\v') || c == 0x7f) return i;
  }
  return std::string_view::npos;
}

bool parse_double(std::string_view t, double& v) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc{} && r.ptr == t.data() + t.size();
}

bool parse_int(std::string_view t, long long& v) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc{} && r.ptr == t.data() + t.size();
}

bool is_mask_line(const Tokens& t) {
  if (t.size() != 68 && t.size() != 69) return false;
  return std::all_of(t.begin(), t.end(), [](std::string_view s) { return s == "0" || s == "1"; });
}

// A header is "version [name...] fps count": a numeric version and numeric last two tokens.
bool looks_like_header(const Tokens& t) {
  double d;
  long long n;
  return t.size() >= 3 && parse_double(t[0], d) && parse_double(t[t.size() - 2], d) && parse_int(t.back(), n);
}

class TextReader final : public FapReader {
 public:
  TextReader(std::unique_ptr<std::istream> in, std::string name, const FapReadOptions& options,
             Diagnostics& diagnostics)
      : lines_(std::move(in)), file_(std::move(name)), options_(options), diag_(diagnostics) {
    info_.format = "fap_text";
  }

  Expected<void> start() {
    auto st = next_content_line();
    if (!st) return st.error();
    if (!*st)
      return make_error(ErrorCode::parse,
                        file_ + ": file is empty: expected a header 'version name fps count' or a mask line");
    split(lines_.line(), tokens_);
    const long line = lines_.number();
    if (is_mask_line(tokens_)) {
      pending_mask_ = true;  // no header: the first record starts here
      diag_.warn(where(line), fmt::format("no header line: the frame rate is not given; using {} fps{}",
                                          options_.fps.value_or(kDefaultFps),
                                          options_.fps ? " (as asked)" : " (set it with --fps)"));
    } else if (looks_like_header(tokens_)) {
      if (auto h = parse_header(line); !h) return h;
    } else {
      return error(line, fmt::format("expected a header 'version name fps count' or a mask line of 68 "
                                     "flags, got {} token{} starting '{}'",
                                     tokens_.size(), tokens_.size() == 1 ? "" : "s", clip(tokens_[0])));
    }
    if (options_.fps) {
      info_.fps = *options_.fps;
      info_.fps_known = true;
    }
    return {};
  }

  const FapStreamInfo& info() const override { return info_; }

  Expected<bool> next(FapFrame& frame) override {
    if (failed_) return make_error(ErrorCode::parse, file_ + ": the stream already failed");
    auto r = read_record(frame);
    if (!r) failed_ = true;
    return r;
  }

 private:
  Error error(long line, const std::string& what) const {
    return make_error(ErrorCode::parse, fmt::format("{}:{}: {}", file_, line, what));
  }
  std::string where(long line) const { return fmt::format("{}:{}", file_, line); }
  static std::string clip(std::string_view s) {
    std::string out(s.substr(0, 24));
    for (char& c : out)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return s.size() > 24 ? out + "..." : out;
  }

  // Advances to the next line that is not a comment or blank. false at the end.
  Expected<bool> next_content_line() {
    for (;;) {
      switch (lines_.next()) {
        case LineReader::Status::end: return false;
        case LineReader::Status::io_error: return make_error(ErrorCode::io, file_ + ": read error");
        case LineReader::Status::too_long:
          return error(lines_.number(), "line is longer than 1 MiB: this is not a text .fap stream");
        case LineReader::Status::line: break;
      }
      const std::string_view line = lines_.line();
      if (auto c = first_control_byte(line); c != std::string_view::npos)
        return error(lines_.number(),
                     fmt::format("column {}: byte 0x{:02x} is not text: expected a text .fap stream", c + 1,
                                 static_cast<unsigned char>(line[c])));
      if (!is_comment_or_blank(line)) return true;
    }
  }

  Expected<void> parse_header(long line) {
    const std::size_t n = tokens_.size();
    info_.version = std::string(tokens_[0]);
    for (std::size_t i = 1; i + 2 < n; ++i) {
      if (i > 1) info_.name += ' ';
      info_.name += tokens_[i];
    }
    double fps = 0;
    parse_double(tokens_[n - 2], fps);
    if (!std::isfinite(fps) || fps <= 0 || fps > 1000)
      return error(line, fmt::format("token {}: frame rate '{}' must be a number in (0, 1000]", n - 1,
                                     clip(tokens_[n - 2])));
    long long count = 0;
    parse_int(tokens_.back(), count);
    if (count < 0) return error(line, fmt::format("token {}: frame count {} must not be negative", n, count));
    info_.fps = fps;
    info_.fps_known = true;
    info_.frame_count = count;
    if (info_.version != "2.0" && info_.version != "2.1" && info_.version != "2.2")
      diag_.warn(where(line), fmt::format("version '{}' is not one FAE knows (2.0, 2.1, 2.2); reading it "
                                          "as 2.1",
                                          clip(info_.version)));
    return {};
  }

  Expected<bool> read_record(FapFrame& frame) {
    // Mask line.
    long mask_line = 0;
    if (pending_mask_) {
      pending_mask_ = false;
    } else {
      auto st = next_content_line();
      if (!st) return st.error();
      if (!*st) return finish();
      split(lines_.line(), tokens_);
    }
    mask_line = lines_.number();
    std::bitset<kFapCount + 1> mask;
    bool extra_flag = false;
    if (auto m = parse_mask(mask_line, mask, extra_flag); !m) return m.error();

    // Data line.
    auto st = next_content_line();
    if (!st) return st.error();
    if (!*st)
      return error(mask_line, fmt::format("the file ends after this mask line (record {}): expected its "
                                          "data line",
                                          records_ + 1));
    const long line = lines_.number();
    split(lines_.line(), tokens_);
    int expected = 1 + (mask[1] ? 4 : 0) + (mask[2] ? 6 : 0) + (extra_flag ? 1 : 0);
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) expected += mask[n] ? 1 : 0;
    if (static_cast<int>(tokens_.size()) != expected) {
      if (is_mask_line(tokens_) && expected != 68 && expected != 69)
        return error(line, fmt::format("expected the data line of the mask on line {} (frame number and "
                                       "{} value{}), got another mask line",
                                       mask_line, expected - 1, expected == 2 ? "" : "s"));
      return error(line, fmt::format("data line has {} token{}, expected {}: the frame number, then {} "
                                     "value{} for the FAPs set on line {}{}",
                                     tokens_.size(), tokens_.size() == 1 ? "" : "s", expected, expected - 1,
                                     expected == 2 ? "" : "s", mask_line,
                                     (mask[1] || mask[2]) ? " (FAP 1 takes 4 integers, FAP 2 takes 6)" : ""));
    }

    long long number = 0;
    if (!parse_int(tokens_[0], number) || number < 0)
      return error(line, fmt::format("token 1: expected a frame number (a non-negative integer), got '{}'",
                                     clip(tokens_[0])));
    if (records_ > 0 && number <= last_number_)
      return error(line, fmt::format("token 1: frame number {} does not follow frame {}: frame numbers "
                                     "must increase",
                                     number, last_number_));
    if (records_ == 0) first_number_ = number;

    std::size_t k = 1;
    if (mask[1]) {
      std::array<long long, 4> v{};
      static constexpr std::array<long long, 4> hi{14, 14, 63, 1};
      static constexpr const char* names[] = {"viseme_select1", "viseme_select2", "viseme_blend",
                                              "viseme_def"};
      for (int i = 0; i < 4; ++i, ++k)
        if (auto r = parse_field(line, k, names[i], hi[i], v[i]); !r) return r.error();
      frame.viseme = {int(v[0]), int(v[1]), int(v[2]), v[3] != 0};
    }
    if (mask[2]) {
      std::array<long long, 6> v{};
      static constexpr std::array<long long, 6> hi{6, 63, 6, 63, 1, 1};
      static constexpr const char* names[] = {"expression_select1", "expression_intensity1",
                                              "expression_select2", "expression_intensity2",
                                              "init_face",          "expression_def"};
      for (int i = 0; i < 6; ++i, ++k)
        if (auto r = parse_field(line, k, names[i], hi[i], v[i]); !r) return r.error();
      frame.expression = {int(v[0]), int(v[1]), int(v[2]), int(v[3]), v[4] != 0, v[5] != 0};
    }
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      if (!mask[n]) continue;
      const FapInfo& fap = fap_info(n);
      double v = 0;
      if (!parse_double(tokens_[k], v))
        return error(line, fmt::format("token {} (FAP {} {}): expected a number, got '{}'", k + 1, n,
                                       fap.name, clip(tokens_[k])));
      if (!std::isfinite(v))
        return error(line, fmt::format("token {} (FAP {} {}): expected a finite number, got '{}'", k + 1, n,
                                       fap.name, clip(tokens_[k])));
      const double range = fap.default_range_fapu();
      if (std::abs(v) > kFarOutsideFactor * range)
        return error(line, fmt::format("token {} (FAP {} {}): value {} is far outside the FAP's range "
                                       "(default range +-{} {}, accepted up to +-{})",
                                       k + 1, n, fap.name, clip(tokens_[k]), range, to_string(fap.unit),
                                       kFarOutsideFactor * range));
      if (std::abs(v) > range && !warned_range_[n]) {
        warned_range_[n] = true;
        diag_.warn(where(line), fmt::format("FAP {} {} = {} is beyond its default range +-{} {} (accepted; "
                                            "warned once per FAP)",
                                            n, fap.name, clip(tokens_[k]), range, to_string(fap.unit)));
      }
      frame.value[n] = v;
      ++k;
    }
    frame.mask = mask;
    frame.number = number;
    frame.time_s = double(number - first_number_) / info_.fps;
    last_number_ = number;
    ++records_;
    if (info_.frame_count && records_ == *info_.frame_count + 1)
      diag_.warn(where(line), fmt::format("the header declares {} frames but there are more; reading them "
                                          "all",
                                          *info_.frame_count));
    return true;
  }

  Expected<void> parse_field(long line, std::size_t k, const char* name, long long hi, long long& out) const {
    if (!parse_int(tokens_[k], out) || out < 0 || out > hi)
      return error(line, fmt::format("token {} ({}): expected an integer 0..{}, got '{}'", k + 1, name, hi,
                                     clip(tokens_[k])));
    return {};
  }

  Expected<void> parse_mask(long line, std::bitset<kFapCount + 1>& mask, bool& extra_flag) {
    if (tokens_.size() > kMaxTokens || (tokens_.size() != 68 && tokens_.size() != 69)) {
      std::string hint;
      if (records_ == 0 && tokens_.size() >= 3 && looks_like_header(tokens_)) hint = " (a second header?)";
      return error(line,
                   fmt::format("mask line has {} token{}, expected 68 flags (0 or 1, one per FAP 1..68){}",
                               tokens_.size(), tokens_.size() == 1 ? "" : "s", hint));
    }
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (tokens_[i] != "0" && tokens_[i] != "1")
        return error(line,
                     fmt::format("token {}: expected mask flag 0 or 1{}, got '{}'", i + 1,
                                 i < 68 ? fmt::format(" for FAP {} {}", i + 1, fap_info(int(i) + 1).name)
                                        : std::string(" (the extra 69th flag)"),
                                 clip(tokens_[i])));
      if (i < 68) mask[i + 1] = tokens_[i] == "1";
    }
    extra_flag = tokens_.size() == 69 && tokens_[68] == "1";
    if (tokens_.size() == 69 && !warned_69_) {
      warned_69_ = true;
      diag_.warn(where(line),
                 fmt::format("mask lines have 69 flags: the first 68 are FAP 1..68, the 69th is "
                             "ignored{}",
                             extra_flag ? " with the extra trailing value it adds to the data line" : ""));
    }
    return {};
  }

  Expected<bool> finish() {
    if (info_.frame_count && records_ < *info_.frame_count && !warned_count_) {
      warned_count_ = true;
      diag_.warn(where(lines_.number()),
                 fmt::format("the header declares {} frames but the file has {}; the stream ends at frame {}",
                             *info_.frame_count, records_, records_));
    }
    return false;
  }

  LineReader lines_;
  std::string file_;
  FapReadOptions options_;
  Diagnostics& diag_;
  FapStreamInfo info_;
  Tokens tokens_;
  bool pending_mask_ = false;
  bool failed_ = false;
  bool warned_69_ = false;
  bool warned_count_ = false;
  std::array<bool, kFapCount + 1> warned_range_{};
  std::int64_t records_ = 0;
  long long first_number_ = 0;
  long long last_number_ = 0;
};

class TextWriter final : public FapWriter {
 public:
  TextWriter(std::unique_ptr<std::ostream> out, std::string name, const FapStreamInfo& info)
      : out_(std::move(out)), file_(std::move(name)), declared_(info.frame_count.value_or(0)) {
    const std::string version = info.version.empty() ? "2.1" : info.version;
    const std::string seq = info.name.empty() ? "fae" : info.name;
    *out_ << fmt::format("{} {} {} {}\n", version, seq, info.fps, declared_);
  }

  Expected<void> write(const FapFrame& f) override {
    std::string line;
    line.reserve(160);
    for (int n = 1; n <= kFapCount; ++n) {
      line += f.mask[n] ? '1' : '0';
      line += n < kFapCount ? ' ' : '\n';
    }
    line += fmt::format("{}", f.number);
    if (f.mask[1]) {
      const Viseme& v = f.viseme;
      line += fmt::format(" {} {} {} {}", v.select1, v.select2, v.blend, v.def ? 1 : 0);
    }
    if (f.mask[2]) {
      const Expression& e = f.expression;
      line += fmt::format(" {} {} {} {} {} {}", e.select1, e.intensity1, e.select2, e.intensity2,
                          e.init_face ? 1 : 0, e.def ? 1 : 0);
    }
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      if (!f.mask[n]) continue;
      if (!std::isfinite(f.value[n]))
        return make_error(ErrorCode::invalid_argument,
                          fmt::format("{}: frame {}: FAP {} is not finite", file_, f.number, n));
      line += fmt::format(" {}", f.value[n]);
    }
    line += '\n';
    *out_ << line;
    ++written_;
    if (!*out_) return make_error(ErrorCode::io, file_ + ": write failed");
    return {};
  }

  Expected<void> close() override {
    out_->flush();
    if (!*out_) return make_error(ErrorCode::io, file_ + ": write failed");
    if (written_ != declared_)
      return make_error(
          ErrorCode::invalid_argument,
          fmt::format("{}: the header declares {} frames but {} were written", file_, declared_, written_));
    return {};
  }

 private:
  std::unique_ptr<std::ostream> out_;
  std::string file_;
  std::int64_t declared_;
  std::int64_t written_ = 0;
};

class FapText final : public FapSource {
 public:
  Probe probe(std::span<const char> head, const std::string& name) const override {
    const bool fap_ext = name.size() >= 4 && name.compare(name.size() - 4, 4, ".fap") == 0;
    std::string_view text(head.data(), head.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
      const auto c = static_cast<unsigned char>(text[i]);
      if ((c < 0x20 && c != '\t' && c != '\r' && c != '\n' && c != '\f' && c != '\v') || c == 0x7f) {
        if (!fap_ext) return {ProbeResult::not_mine, ""};
        return {ProbeResult::mine_but_broken,
                fmt::format("byte 0x{:02x} at offset {} is not text: expected a text .fap stream", c, i)};
      }
    }
    Tokens t;
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t nl = text.find('\n', pos);
      const bool complete = nl != std::string_view::npos;
      std::string_view line = text.substr(pos, complete ? nl - pos : std::string_view::npos);
      pos = complete ? nl + 1 : text.size();
      if (is_comment_or_blank(line)) continue;
      split(line, t);
      if (looks_like_header(t) || is_mask_line(t)) return {ProbeResult::mine, ""};
      if (!complete && !fap_ext) return {ProbeResult::not_mine, ""};  // cut by the 4 KiB window
      if (fap_ext)
        return {ProbeResult::mine_but_broken,
                "the first line is neither a header 'version name fps count' nor a mask line"};
      return {ProbeResult::not_mine, ""};
    }
    if (fap_ext) return {ProbeResult::mine_but_broken, "no header and no frame records"};
    return {ProbeResult::not_mine, ""};
  }

  Expected<std::unique_ptr<FapReader>> open(std::unique_ptr<std::istream> in, const std::string& name,
                                            const FapReadOptions& options,
                                            Diagnostics& diagnostics) const override {
    return open_reader<TextReader>(std::move(in), name, options, diagnostics);
  }

  Expected<std::unique_ptr<FapWriter>> create_writer(std::unique_ptr<std::ostream> out,
                                                     const std::string& name, const FapStreamInfo& info,
                                                     const FapWriteOptions& options) const override {
    if (!options.settings.empty())
      return make_error(ErrorCode::invalid_argument,
                        fmt::format("{}: the .fap writer takes no settings, got '{}'", name,
                                    options.settings.front().first));
    if (!info.frame_count)
      return make_error(ErrorCode::invalid_argument, name + ": a .fap header needs the frame count");
    if (!(std::isfinite(info.fps) && info.fps > 0))
      return make_error(ErrorCode::invalid_argument,
                        fmt::format("{}: frame rate {} must be positive", name, info.fps));
    return std::unique_ptr<FapWriter>(std::make_unique<TextWriter>(std::move(out), name, info));
  }
};

Plugin* create() noexcept { return new (std::nothrow) FapText(); }

constexpr PluginDescriptor kDescriptor{
    kPluginAbi, PluginKind::fap_source, "fap_text", "MPEG-4 ASCII .fap streams (read and write)",
    "1.0.0",    kFapSourceCanWrite,     &create};

}  // namespace
}  // namespace fae

FAE_PLUGIN(fae::kDescriptor)
