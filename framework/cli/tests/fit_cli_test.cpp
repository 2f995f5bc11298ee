// `--fit ID[:ARG]` and `fae fit` as a user runs them: the values a FIT fills in, its errors and
// exit codes, the shipped tables by name, and the shipped tables made again from their specs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "fae/core/builtin_plugins.hpp"
#include "fae/stream/fap_stream.hpp"
#include "fae/stream/fit_tables.hpp"
#include "testing.hpp"

namespace fae {
namespace {

using Run = testing::CommandRun;
using testing::has;

Run fae(const std::string& args) { return testing::run_command(std::string(FAE_EXE) + " " + args); }

const char* kDecodeQuietly = " --model builtin:2000 --no-obj --no-gltf --no-png --no-sheet --no-mp4";

// A .fap line of 68 mask flags, 1 where FAPs are sent.
std::string mask(std::initializer_list<int> faps) {
  std::string s;
  for (int n = 1; n <= kFapCount; ++n)
    s += std::string(n > 1 ? " " : "") + (std::count(faps.begin(), faps.end(), n) ? "1" : "0");
  return s + "\n";
}

// Three frames sending 3 (jaw) and 51; frame 1 has the jaw at -100, frame 2 also sends 4.
std::string stream() {
  return "2.1 fit_test 25 3\n" + mask({3, 51}) + "0 60 40\n" + mask({3, 51}) + "1 -100 10\n" +
         mask({3, 4, 51}) + "2 0 7 10\n";
}

// FAP 4 = 2 F51 / (F3 + 100); FAP 52 = 3 F51 (a second link from the same parent node).
const char* kTable = R"(
FAPs: [3, 51, -1, 4, -1, 52]
Graph: [0, 1, 0, 2]
numeratorTerms: [1, 1]
denominatorTerms: [2, 0]
numeratorExp: [0, 1,  0, 1]
denominatorExp: [1, 0,  0, 0]
numeratorCoefs: [2, 3]
denominatorCoefs: [1, 100]
)";

// The frames of a .fap file.
std::vector<FapFrame> read_frames(const std::filesystem::path& file) {
  Registry registry;
  EXPECT_TRUE(add_builtin_plugins(registry));
  Diagnostics diag;
  auto s = open_fap_stream(registry, file, {}, diag);
  EXPECT_TRUE(s) << s.error().message;
  std::vector<FapFrame> frames;
  if (!s) return frames;
  FapFrame f;
  for (auto more = s->reader->next(f); more && *more; more = s->reader->next(f)) frames.push_back(f);
  return frames;
}

TEST(FitCli, ApplyFillsExactlyWhatTheTableComputes) {
  testing::TempDir dir;
  const auto fap = dir.write("s.fap", stream());
  const auto table = dir.write("t.yaml", kTable);
  const auto out = dir.path() / "out.fap";
  auto r =
      fae("fit apply --fap " + fap.string() + " --fit fit_table:" + table.string() + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(
      has(r.out, "FAP 4 (lower_t_midlip): not computed in 1 frame (first: frame 1): its denominator was 0"))
      << r.out;
  const auto frames = read_frames(out);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].value[4], 0.5);  // 2 * 40 / (60 + 100)
  EXPECT_EQ(frames[0].value[52], 120);
  EXPECT_FALSE(frames[1].has(4)) << "a zero denominator: not computed";
  EXPECT_EQ(frames[1].value[52], 30);
  EXPECT_EQ(frames[2].value[4], 7) << "sent: left alone";
  EXPECT_EQ(frames[2].value[52], 30);
  for (const FapFrame& f : frames) {
    auto expected = std::bitset<kFapCount + 1>().set(3).set(51).set(52);
    if (f.number != 1) expected.set(4);
    EXPECT_EQ(f.mask, expected) << "frame " << f.number << ": only the FAPs the table computes are added";
  }
}

TEST(FitCli, ApplyChainsTheNextPlugin) {
  testing::TempDir dir;
  const auto fap = dir.write("s.fap", stream());
  const auto table = dir.write("t.yaml", kTable);
  const auto out = dir.path() / "out.fap";
  auto r = fae("fit apply --fap " + fap.string() + " --fit fit_table:" + table.string() + ",symmetry -o " +
               out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto frames = read_frames(out);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].value[4], 0.5) << "the table first";
  EXPECT_EQ(frames[1].value[4], 10) << "symmetry's inner/outer copy of 51 where the table could not";
  EXPECT_EQ(frames[0].value[5], 120) << "symmetry copies 52 (computed by the table) to the inner lip";
}

TEST(FitCli, DecodeTakesATableFileOrAShippedName) {
  testing::TempDir dir;
  const auto fap = dir.write("s.fap", stream());
  const auto table = dir.write("t.yaml", kTable);
  auto r = fae("decode --fap " + fap.string() + " --fit fit_table:" + table.string() + ",symmetry -o " +
               (dir.path() / "out").string() + kDecodeQuietly);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "warning: " + table.string() + ": link 0 (node 0 -> node 1), FAP 4")) << r.out;
  r = fae("decode --fap " + fap.string() + " --fit fit_table:low_bitrate -o " +
          (dir.path() / "out").string() + kDecodeQuietly);
  EXPECT_EQ(r.code, 0) << r.out;
}

// `fae decode --fit fit_table:F` animates with the values worked out by hand for kTable and
// stream(): the same meshes as decoding, with no fill-in, the stream that sends those values.
// Frame 1's FAP 4 (zero denominator) is not computed: neutral, as never sent.
TEST(FitCli, DecodeAnimatesWithTheValuesTheTableComputes) {
  testing::TempDir dir;
  const auto fap = dir.write("s.fap", stream());
  const auto table = dir.write("t.yaml", kTable);
  const auto by_hand = dir.write("hand.fap", "2.1 fit_test 25 3\n" + mask({3, 4, 51, 52}) +
                                                 "0 60 0.5 40 120\n" + mask({3, 4, 51, 52}) +
                                                 "1 -100 0 10 30\n" + mask({3, 4, 51, 52}) + "2 0 7 10 30\n");
  auto decode = [&](const std::filesystem::path& in, const std::string& fit, const std::string& out) {
    const std::string quiet = " --model builtin:2000 --obj --no-gltf --no-png --no-sheet --no-mp4 --quiet";
    auto r =
        fae("decode --fap " + in.string() + " --fit " + fit + " -o " + (dir.path() / out).string() + quiet);
    EXPECT_EQ(r.code, 0) << r.out;
  };
  decode(fap, "fit_table:" + table.string(), "table");
  decode(by_hand, "none", "hand");
  decode(fap, "none", "none");
  for (int k = 0; k < 3; ++k) {
    const std::string frame = "obj/frame_00000" + std::to_string(k) + ".obj";
    const std::string with_table = testing::read_file(dir.path() / "table" / frame);
    ASSERT_FALSE(with_table.empty()) << frame;
    EXPECT_EQ(with_table, testing::read_file(dir.path() / "hand" / frame)) << frame;
    EXPECT_NE(with_table, testing::read_file(dir.path() / "none" / frame))
        << frame << ": the table moved nothing";
  }
}

TEST(FitCli, BadFitOptionsSayWhatIsWrong) {
  testing::TempDir dir;
  auto r = fae("decode --fit bogus");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "--fit bogus: no fit plugin 'bogus' (fit plugins: ")) << r.out;
  r = fae("decode --fit fit_table");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "fit_table needs a table")) << r.out;
  r = fae("decode --fit fit_table:");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "nothing after ':'")) << r.out;
  r = fae("decode --fit none,symmetry");
  EXPECT_EQ(r.code, 2);
  r = fae("decode --fit symmetry,,fit_table:x.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "an empty entry")) << r.out;
  r = fae("decode --fit symmetry:left");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.out, "symmetry takes no argument")) << r.out;
  r = fae("decode --fit fit_table:nosuch");
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.out, "no shipped table 'nosuch'")) << r.out;
  const auto bad = dir.write("cycle.yaml",
                             "FAPs: [51, -1, 4]\nGraph: [0, 1, 1, 0]\nnumeratorTerms: [1, 1]\n"
                             "denominatorTerms: [0, 0]\nnumeratorExp: [1, 1]\nnumeratorCoefs: [1, 1]\n");
  r = fae("decode --fit fit_table:" + bad.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.out, bad.string() + ":2: Graph[0]: nodes 0, 1 form a cycle with no transmitted entry"))
      << r.out;
}

TEST(FitCli, CheckAndTables) {
  auto r = fae("fit tables");
  EXPECT_EQ(r.code, 0);
  for (const ShippedFitTable& t : shipped_fit_tables()) EXPECT_TRUE(has(r.out, std::string(t.name))) << r.out;
  r = fae("fit check left_from_right");
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(has(r.out, "left_from_right: ok; computes 23 FAPs: 6 8 10 12 19 21")) << r.out;
  testing::TempDir dir;
  const auto bad = dir.write("bad.yaml", "FAPs: [51, -1, 70]\nGraph: [0, 1]\n");
  r = fae("fit check " + bad.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.out, bad.string() + ":1: FAPs[2]: FAP 70 is outside 1..68")) << r.out;
}

TEST(FitCli, MeasureReportsTheErrorAgainstWhatWasSent) {
  testing::TempDir dir;
  // 51 sent with 4: 4 = F51 / 2 is computed instead; frame 0 exactly, frame 1 off by 3.
  const auto fap =
      dir.write("s.fap", "2.1 m 25 2\n" + mask({4, 51}) + "0 10 20\n" + mask({4, 51}) + "1 13 20\n");
  const auto table = dir.write("half.yaml",
                               "FAPs: [51, -1, 4]\nGraph: [0, 1]\nnumeratorTerms: [1]\n"
                               "denominatorTerms: [0]\nnumeratorExp: [1]\nnumeratorCoefs: [0.5]\n");
  auto r = fae("fit measure --fap " + fap.string() + " --fit fit_table:" + table.string() + " --per-fap");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "| s.fap | 2 | 4 | 2 | 50.0% | 1.50 | 3.0 (FAP 4, frame 1) |")) << r.out;
  EXPECT_TRUE(has(r.out, "| 4 | lower_t_midlip | 2 | 1.50 | 3.0 | 11.50 |")) << r.out;
}

// The same text but for numbers, which may differ in their last digit from one machine's
// least squares to another's.
::testing::AssertionResult same_table(const std::string& a, const std::string& b) {
  auto tokens = [](const std::string& text) {
    std::vector<std::string> out;
    std::string t;
    for (char c : text + " ") {
      if (c == ' ' || c == '\n' || c == ',' || c == '[' || c == ']' || c == '(' || c == ')' || c == ':') {
        if (!t.empty()) out.push_back(t);
        t.clear();
        if (c != ' ' && c != '\n') out.push_back(std::string(1, c));
      } else {
        t += c;
      }
    }
    return out;
  };
  const auto x = tokens(a), y = tokens(b);
  if (x.size() != y.size())
    return ::testing::AssertionFailure() << x.size() << " tokens against " << y.size();
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k] == y[k]) continue;
    char* end_x = nullptr;
    char* end_y = nullptr;
    const double u = std::strtod(x[k].c_str(), &end_x), v = std::strtod(y[k].c_str(), &end_y);
    if (*end_x || *end_y || std::abs(u - v) > 1e-4 * std::max(1.0, std::abs(v)))
      return ::testing::AssertionFailure() << "token " << k << ": '" << x[k] << "' against '" << y[k] << "'";
  }
  return ::testing::AssertionSuccess();
}

TEST(FitCli, TheShippedTablesAreWhatTheirSpecsDerive) {
  FAE_REQUIRE_CORPUS();
  const std::filesystem::path data = std::filesystem::path(FAE_SOURCE_DIR) / "framework" / "data" / "fit";
  testing::TempDir dir;
  int specs = 0;
  for (const auto& e : std::filesystem::directory_iterator(data / "derive")) {
    const auto out = dir.path() / e.path().filename();
    auto r = fae("fit derive " + e.path().string() + " -o " + out.string() + " --corpus " +
                 testing::corpus_dir().string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(same_table(testing::read_file(out), testing::read_file(data / e.path().filename())))
        << e.path().filename();
    ++specs;
  }
  EXPECT_EQ(specs, static_cast<int>(shipped_fit_tables().size())) << "one spec per shipped table";
}

}  // namespace
}  // namespace fae
