// fba: the binary MPEG-4 FBA face animation stream (ISO/IEC 14496-2; docs/formats/fba.md),
// read and written. The syntax lives beside this file: bit_io (bits, stuffing), arith (the
// adaptive arithmetic coder), coding (what decoder and encoder share), decoder, encoder, body
// (BAP data, skipped).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <istream>
#include <new>
#include <ostream>

#include "decoder.hpp"
#include "encoder.hpp"
#include "fae/stream/fap_source.hpp"

namespace fae {
namespace {

using fba::StreamDecoder;
using fba::StreamEncoder;

std::string per_frame(const fba::BitCount& c) {
  if (!c.frames) return "0";
  return fmt::format("{} (bits per frame: mean {:.1f}, min {}, max {})", c.frames,
                     double(c.bits) / double(c.frames), c.min, c.max);
}

class FbaReader final : public FapReader {
 public:
  FbaReader(std::unique_ptr<std::istream> in, const std::string& name, const FapReadOptions& options,
            Diagnostics& diagnostics)
      : in_(std::move(in)), decoder_(*in_, name, diagnostics, options.fps) {
    info_.format = "fba";
  }

  // Reads the start code and the first frame, which gives the frame rate.
  Expected<void> start() {
    if (auto r = decoder_.start(); !r) return r;
    auto more = decoder_.next();
    if (!more) return more.error();
    pending_ = *more;
    info_.fps = decoder_.fps();
    info_.fps_known = decoder_.fps_known();
    return {};
  }

  const FapStreamInfo& info() const override { return info_; }

  Expected<bool> next(FapFrame& frame) override {
    if (failed_) return make_error(ErrorCode::parse, "the stream already failed");
    if (!pending_) {
      auto more = decoder_.next();
      if (!more) {
        failed_ = true;
        return more.error();
      }
      if (!*more) return false;
    }
    pending_ = false;
    decoder_.emit(frame);
    return true;
  }

  std::vector<std::pair<std::string, std::string>> coding_summary() const override {
    const fba::StreamFacts& f = decoder_.facts();
    std::vector<std::pair<std::string, std::string>> out;
    out.emplace_back("start codes", f.old_start_codes ? "pre-standard (0x00000101, 0x00000103)"
                                                      : "ISO/IEC 14496-2 (0x000001BA)");
    if (f.rate)
      out.emplace_back("frame rate",
                       fmt::format("{} fps (frame_rate {}, seconds {}, frequency_offset {})", f.rate->value(),
                                   f.rate->frame_rate, f.rate->sixteenths, int(f.rate->frequency_offset)));
    else
      out.emplace_back("frame rate", fmt::format("not sent ({} fps)", decoder_.fps()));
    out.emplace_back("coding", "predictive, arithmetic-coded (coding_type 0)");
    if (f.fap_quant_min >= 0)
      out.emplace_back("fap_quant", f.fap_quant_min == f.fap_quant_max
                                        ? std::to_string(f.fap_quant_min)
                                        : fmt::format("{}..{}", f.fap_quant_min, f.fap_quant_max));
    out.emplace_back("I frames", per_frame(f.intra));
    out.emplace_back("P frames", per_frame(f.inter));
    const double seconds = double(f.periods) / decoder_.fps();
    if (seconds > 0)
      out.emplace_back("bit rate",
                       fmt::format("{:.3f} kbit/s ({} bits in {:.3f} s)",
                                   double(f.stream_bits) / seconds / 1000.0, f.stream_bits, seconds));
    out.emplace_back("mask types",
                     fmt::format("groups with none {}, a mask {}, an interpolating mask {}, all {}",
                                 f.mask_types[0], f.mask_types[1], f.mask_types[2], f.mask_types[3]));
    out.emplace_back("new min/max", fmt::format("in {} I frame{}", f.new_minmax_frames,
                                                f.new_minmax_frames == 1 ? "" : "s"));
    out.emplace_back("plane start codes", std::to_string(f.plane_start_codes));
    if (f.suggested_gender >= 0)
      out.emplace_back("suggested_gender", fmt::format("{} (not interpreted)", f.suggested_gender));
    if (f.time_codes) out.emplace_back("time codes", std::to_string(f.time_codes));
    if (f.body_frames)
      out.emplace_back("body (BAP) data", fmt::format("in {} frames, skipped", f.body_frames));
    if (f.user_data) out.emplace_back("user data", fmt::format("{}, skipped", f.user_data));
    return out;
  }

 private:
  std::unique_ptr<std::istream> in_;
  StreamDecoder decoder_;
  FapStreamInfo info_;
  bool pending_ = false;
  bool failed_ = false;
};

class FbaWriter final : public FapWriter {
 public:
  FbaWriter(std::unique_ptr<std::ostream> out, std::string name, const fba::EncoderSettings& settings,
            std::optional<std::int64_t> declared)
      : out_(std::move(out)), file_(std::move(name)), encoder_(settings, file_), declared_(declared) {
    encoder_.start(bits_);
  }

  Expected<void> write(const FapFrame& frame) override {
    if (failed_) return make_error(ErrorCode::invalid_argument, file_ + ": the stream already failed");
    auto r = encoder_.add(frame, bits_);
    if (!r) {
      failed_ = true;
      return r;
    }
    return drain(bits_.take_bytes());
  }

  Expected<void> close() override {
    if (failed_) return make_error(ErrorCode::invalid_argument, file_ + ": the stream already failed");
    failed_ = true;  // nothing may follow the end code
    if (auto r = encoder_.finish(bits_); !r) return r;
    if (auto r = drain(bits_.finish()); !r) return r;
    out_->flush();
    if (!*out_) return make_error(ErrorCode::io, file_ + ": write failed");
    if (declared_ && *declared_ != encoder_.facts().frames)
      return make_error(ErrorCode::invalid_argument, fmt::format("{}: {} frames were declared but {} written",
                                                                 file_, *declared_, encoder_.facts().frames));
    return {};
  }

 private:
  Expected<void> drain(const std::vector<std::uint8_t>& bytes) {
    out_->write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!*out_) return make_error(ErrorCode::io, file_ + ": write failed");
    return {};
  }

  std::unique_ptr<std::ostream> out_;
  std::string file_;
  fba::BitWriter bits_;
  StreamEncoder encoder_;
  std::optional<std::int64_t> declared_;
  bool failed_ = false;
};

bool has_fba_extension(const std::string& name) {
  if (name.size() < 4) return false;
  std::string ext = name.substr(name.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".fba";
}

std::optional<int> parse_int(const std::string& s) {
  int v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc{} || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

Expected<fba::EncoderSettings> parse_settings(const std::string& name, const FapWriteOptions& options) {
  fba::EncoderSettings s;
  auto bad = [&](const std::string& key, const std::string& value, const char* expected) {
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("{}: fba setting {} = '{}': expected {}", name, key, value, expected));
  };
  for (const auto& [key, value] : options.settings) {
    if (key == "fap_quant") {
      auto v = parse_int(value);
      if (!v || *v < 0 || *v > 31) return bad(key, value, "an integer 0..31 (0: integer values exactly)");
      s.fap_quant = *v;
    } else if (key == "intra_period") {
      auto v = parse_int(value);
      if (!v || *v < 1 || *v > fba::kMaxIntraPeriod)
        return bad(key, value, "an integer 1..4096 (frames from one intra frame to the next, at most)");
      s.intra_period = *v;
    } else if (key == "groups") {
      s.groups.reset();
      std::size_t i = 0;
      while (i <= value.size()) {
        const std::size_t j = std::min(value.find(',', i), value.size());
        auto g = parse_int(value.substr(i, j - i));
        if (!g || *g < 1 || *g > fba::kGroupCount)
          return bad(key, value,
                     "FAP groups 1..10 separated by commas (1 visemes and expressions, 2 jaw and "
                     "inner lips, 3 eyes, 4 brows, 5 cheeks, 6 tongue, 7 head, 8 outer lips, "
                     "9 nose, 10 ears)");
        s.groups.set(static_cast<std::size_t>(*g));
        i = j + 1;
      }
    } else if (key == "plane_start_codes") {
      if (value == "1" || value == "true" || value == "yes")
        s.plane_start_codes = true;
      else if (value == "0" || value == "false" || value == "no")
        s.plane_start_codes = false;
      else
        return bad(key, value, "true or false");
    } else {
      return make_error(
          ErrorCode::invalid_argument,
          fmt::format("{}: the fba writer has no setting '{}' (it takes fap_quant, intra_period, "
                      "groups, plane_start_codes)",
                      name, key));
    }
  }
  return s;
}

class Fba final : public FapSource {
 public:
  Probe probe(std::span<const char> head, const std::string& name) const override {
    auto byte = [&](std::size_t i) {
      return static_cast<std::uint32_t>(static_cast<unsigned char>(head[i]));
    };
    auto word = [&](std::size_t i) {
      return byte(i) << 24 | byte(i + 1) << 16 | byte(i + 2) << 8 | byte(i + 3);
    };
    if (head.size() >= 4) {
      const std::uint32_t first = word(0);
      if (first == fba::kObjectStartCode || first == fba::kObjectStartCodeOld) return {ProbeResult::mine, ""};
      if (first == fba::kVisualObjectSequenceStartCode)
        for (std::size_t i = 4; i + 4 <= head.size(); ++i)
          if (word(i) == fba::kObjectStartCode) return {ProbeResult::mine, ""};
    }
    if (!has_fba_extension(name)) return {ProbeResult::not_mine, ""};
    if (head.size() < 4)
      return {ProbeResult::mine_but_broken,
              fmt::format("the stream has {} bytes, fewer than a start code", head.size())};
    return {ProbeResult::mine_but_broken,
            fmt::format("it begins 0x{:08X}, not with fba_object_start_code 0x000001BA", word(0))};
  }

  Expected<std::unique_ptr<FapReader>> open(std::unique_ptr<std::istream> in, const std::string& name,
                                            const FapReadOptions& options,
                                            Diagnostics& diagnostics) const override {
    return open_reader<FbaReader>(std::move(in), name, options, diagnostics);
  }

  Expected<std::unique_ptr<FapWriter>> create_writer(std::unique_ptr<std::ostream> out,
                                                     const std::string& name, const FapStreamInfo& info,
                                                     const FapWriteOptions& options) const override {
    auto settings = parse_settings(name, options);
    if (!settings) return settings.error();
    auto rate = fba::frame_rate_for(info.fps);
    if (!rate)
      return make_error(ErrorCode::invalid_argument,
                        fmt::format("{}: an FBA stream cannot carry {} fps: its rate is frame_rate (0..255) "
                                    "plus sixteenths, optionally times 1000/1001",
                                    name, info.fps));
    settings->rate = *rate;
    return std::unique_ptr<FapWriter>(
        std::make_unique<FbaWriter>(std::move(out), name, *settings, info.frame_count));
  }
};

Plugin* create() noexcept { return new (std::nothrow) Fba(); }

constexpr PluginDescriptor kDescriptor{
    kPluginAbi, PluginKind::fap_source, "fba",  "MPEG-4 binary FBA face animation streams (read and write)",
    "1.0.0",    kFapSourceCanWrite,     &create};

}  // namespace
}  // namespace fae

FAE_PLUGIN(fae::kDescriptor)
