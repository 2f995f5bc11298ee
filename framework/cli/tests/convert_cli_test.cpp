// `fae convert` and the FBA bitstream through the command: every corpus file to .fba and back,
// its errors, `fae inspect` of a .fba, and `fae decode` of a .fba giving the frames of its .fap.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "fae/core/builtin_plugins.hpp"
#include "fae/stream/fap_stream.hpp"
#include "testing.hpp"

namespace fae {
namespace {

using testing::has;

testing::CommandRun fae(const std::string& args) {
  return testing::run_command(std::string(FAE_EXE) + " " + args);
}

std::vector<FapFrame> read_frames(const std::filesystem::path& file) {
  Diagnostics diag;
  auto stream = open_fap_stream(build_plugins(), file, {}, diag);
  EXPECT_TRUE(stream) << stream.error().message;
  std::vector<FapFrame> frames;
  if (!stream) return frames;
  FapFrame f;
  for (;;) {
    auto more = stream->reader->next(f);
    EXPECT_TRUE(more) << more.error().message;
    if (!more || !*more) break;
    frames.push_back(f);
  }
  return frames;
}

TEST(CliConvert, EveryCorpusFileThroughFbaAndBack) {
  FAE_REQUIRE_CORPUS();
  testing::TempDir tmp;
  for (const auto& file : testing::corpus_fap_files()) {
    SCOPED_TRACE(file.filename().string());
    const auto fba = tmp.path() / (file.stem().string() + ".fba");
    const auto back = tmp.path() / (file.stem().string() + ".fap");
    auto to = fae("convert " + file.string() + " -o " + fba.string());
    ASSERT_EQ(to.code, 0) << to.out;
    EXPECT_TRUE(has(to.out, "(fap_text to fba)")) << to.out;
    auto from = fae("-q convert " + fba.string() + " -o " + back.string());
    ASSERT_EQ(from.code, 0) << from.out;
    const auto original = read_frames(file), decoded = read_frames(back);
    ASSERT_EQ(decoded.size(), original.size());
    for (std::size_t i = 0; i < original.size(); ++i) {
      ASSERT_EQ(decoded[i].mask, original[i].mask) << i;
      EXPECT_NEAR(decoded[i].time_s, original[i].time_s, 1e-9) << i;
      for (int n = 3; n <= 68; ++n) {
        if (!original[i].has(n)) continue;
        const double step = fap_info(n).quant_step;  // fap_quant 1, the default
        if (std::fmod(original[i].value[n], step) == 0)
          EXPECT_EQ(decoded[i].value[n], original[i].value[n]) << i << " FAP " << n;
        else
          EXPECT_LE(std::abs(decoded[i].value[n] - original[i].value[n]), step / 2) << i << " FAP " << n;
      }
    }
  }
}

TEST(CliConvert, SettingsAndErrors) {
  FAE_REQUIRE_CORPUS();
  testing::TempDir tmp;
  const std::string in = (testing::corpus_dir() / "fap" / "vreng-jag.fap").string();
  const std::string out = (tmp.path() / "jag.fba").string();
  auto ok = fae("convert " + in + " -o " + out +
                " --fap-quant 4 --intra-period 10 --groups 2,7 --plane-start-codes");
  ASSERT_EQ(ok.code, 0) << ok.out;
  auto ins = fae("inspect " + out);
  EXPECT_EQ(ins.code, 0) << ins.out;
  EXPECT_TRUE(has(ins.out, "format    fba\n")) << ins.out;
  EXPECT_TRUE(has(ins.out, "frames    169 (numbers 0..168)")) << ins.out;
  EXPECT_TRUE(has(ins.out, "FAPs used 19 of 68")) << ins.out;  // group 2 (16) and 7 (3)
  EXPECT_TRUE(has(ins.out, "fap_quant          4")) << ins.out;
  EXPECT_TRUE(has(ins.out, "I frames           17 (bits per frame: mean")) << ins.out;
  EXPECT_TRUE(has(ins.out, "plane start codes  17")) << ins.out;
  EXPECT_TRUE(has(ins.out, "bit rate")) << ins.out;

  auto usage = fae("convert " + in + " -o " + (tmp.path() / "x.fap").string() + " --fap-quant 2");
  EXPECT_EQ(usage.code, 2) << usage.out;
  EXPECT_TRUE(has(usage.out, "the .fap writer takes no settings, got 'fap_quant'")) << usage.out;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "x.fap"));
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "x.fap.part"));
  auto unknown = fae("convert " + in + " -o " + (tmp.path() / "x.bvh").string());
  EXPECT_EQ(unknown.code, 2) << unknown.out;
  EXPECT_TRUE(has(unknown.out, "no plugin writes a stream of that name (writable: fap_text, fba"))
      << unknown.out;
  EXPECT_EQ(fae("convert " + in + " -o " + out + " --fap-quant 32").code, 2);
  EXPECT_EQ(fae("convert " + in).code, 2);
  auto refused = fae("convert " + in + " -o " + (tmp.path() / "q0.fba").string() + " --fap-quant 0");
  EXPECT_EQ(refused.code, 1) << refused.out;
  EXPECT_TRUE(has(refused.out, "is beyond what an FBA stream carries at fap_quant 0")) << refused.out;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "q0.fba"));  // no half-written output
  auto missing = fae("convert " + (tmp.path() / "none.fba").string() + " -o " + out);
  EXPECT_EQ(missing.code, 1) << missing.out;
  auto broken = tmp.write("broken.fba", std::string("\x00\x00\x01\xBA\xFF", 5));
  auto bad = fae("convert " + broken.string() + " -o " + (tmp.path() / "b.fap").string());
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_TRUE(has(bad.out, "broken.fba: frame 0")) << bad.out;
  EXPECT_TRUE(has(fae("--help").out, "convert")) << "the command lists convert";
}

TEST(CliConvert, DecodeOfAnFbaGivesTheFramesOfItsFap) {
  FAE_REQUIRE_CORPUS();
  // At fap_quant 0 vreng-anger's values come back exactly: the animated meshes are the same.
  testing::TempDir tmp;
  const std::string fap = (testing::corpus_dir() / "fap" / "vreng-anger.fap").string();
  const std::string fba = (tmp.path() / "anger.fba").string();
  ASSERT_EQ(fae("-q convert " + fap + " -o " + fba + " --fap-quant 0").code, 0);
  const std::string common =
      " --model builtin:2000 --frames 4 --obj --no-png --no-mp4 --no-sheet --no-gltf -q -o ";
  auto a = fae("decode --fap " + fap + common + (tmp.path() / "a").string());
  ASSERT_EQ(a.code, 0) << a.out;
  auto b = fae("decode --fap " + fba + common + (tmp.path() / "b").string());
  ASSERT_EQ(b.code, 0) << b.out;
  for (int i = 0; i < 4; ++i) {
    const std::string name = "obj/frame_00000" + std::to_string(i) + ".obj";
    const std::string ma = testing::read_file(tmp.path() / "a" / name),
                      mb = testing::read_file(tmp.path() / "b" / name);
    ASSERT_FALSE(ma.empty()) << name;
    EXPECT_TRUE(ma == mb) << name << " differs";
  }
}

TEST(CliConvert, DecodeOfAnFbaAnimatesTheValuesItCarries) {
  FAE_REQUIRE_CORPUS();
  // At the default fap_quant 1 xface-anger's values come back within half a step
  // (EveryCorpusFileThroughFbaAndBack); decoding the .fba animates exactly those values: the
  // meshes of the .fap they convert back to, and not the original's.
  testing::TempDir tmp;
  const std::string fap = (testing::corpus_dir() / "fap" / "xface-anger.fap").string();
  const std::string fba = (tmp.path() / "anger.fba").string(), back = (tmp.path() / "back.fap").string();
  ASSERT_EQ(fae("-q convert " + fap + " -o " + fba).code, 0);
  ASSERT_EQ(fae("-q convert " + fba + " -o " + back).code, 0);
  const std::string common =
      " --model builtin:2000 --frames 6 --obj --no-png --no-mp4 --no-sheet --no-gltf -q -o ";
  for (const auto& [in, dir] : {std::pair{fap, "a"}, std::pair{fba, "b"}, std::pair{back, "c"}}) {
    auto run = fae("decode --fap " + in + common + (tmp.path() / dir).string());
    ASSERT_EQ(run.code, 0) << run.out;
  }
  int differ_from_original = 0;
  for (int i = 0; i < 6; ++i) {
    const std::string name = "obj/frame_00000" + std::to_string(i) + ".obj";
    const std::string a = testing::read_file(tmp.path() / "a" / name),
                      b = testing::read_file(tmp.path() / "b" / name),
                      c = testing::read_file(tmp.path() / "c" / name);
    ASSERT_FALSE(b.empty()) << name;
    EXPECT_TRUE(b == c) << name << ": the .fba's frame differs from that of the .fap it converts to";
    differ_from_original += a != b;
  }
  EXPECT_GT(differ_from_original, 0) << "the test needs values that fap_quant 1 rounds";
}

}  // namespace
}  // namespace fae
