// The `fae` command as a user runs it: output, and exit codes 0 success, 1 bad input,
// 2 bad usage.
#include <gtest/gtest.h>

#include <map>

#include "fae/core/builtin_plugins.hpp"
#include "testing.hpp"

namespace fae {
namespace {

using Run = testing::CommandRun;
using testing::has;

Run fae(const std::string& args) { return testing::run_command(std::string(FAE_EXE) + " " + args); }

TEST(Cli, HelpForTheCommandAndEverySubcommand) {
  auto r = fae("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* sub : {"plugins", "inspect", "decode", "model", "semantics", "render", "rig", "view"}) {
    EXPECT_TRUE(has(r.out, sub)) << r.out;
    auto s = fae(std::string(sub) + " --help");
    EXPECT_EQ(s.code, 0) << sub;
    EXPECT_TRUE(has(s.out, "Usage")) << s.out;
  }
}

TEST(Cli, BadUsageExitsWith2) {
  EXPECT_EQ(fae("").code, 2);
  EXPECT_EQ(fae("inspect").code, 2);
  EXPECT_EQ(fae("inspect --fps -3 x.fap").code, 2);
  EXPECT_EQ(fae("frobnicate").code, 2);
  EXPECT_EQ(fae("plugins --bogus").code, 2);
}

TEST(Cli, PluginsShowsFapText) {
  auto r = fae("plugins");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "KIND")) << r.out;
  EXPECT_TRUE(has(r.out, "fap_source  fap_text")) << r.out;
  if (builtin_plugins().empty()) {
    // Plugins are modules in this build: the host finds them in the build's plugin directory.
    EXPECT_TRUE(has(r.out, "plugins/libfae_fap_text.so")) << r.out;
  } else {
    EXPECT_TRUE(has(r.out, "built-in")) << r.out;
  }
}

TEST(Cli, PluginsShowsAModuleLoadedFromADirectory) {
  auto r = fae(std::string("--no-builtins --plugin-dir ") + FAE_TEST_PLUGIN_DIR + "/fap_text plugins");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "fap_text")) << r.out;
  EXPECT_TRUE(has(r.out, "libfae_fap_text_copy.so")) << r.out;
  EXPECT_FALSE(has(r.out, "built-in")) << r.out;
}

TEST(Cli, PluginsReportsAWrongAbiModule) {
  auto r = fae(std::string("--plugin-dir ") + FAE_TEST_PLUGIN_DIR + "/wrong_abi plugins");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(has(r.out, "does not match the host's ABI")) << r.out;
}

TEST(Cli, InspectEveryCorpusFile) {
  FAE_REQUIRE_CORPUS();
  const std::map<std::string, std::string> frames = {{"semaine-example2.fap", "frames    50 (numbers 0..49)"},
                                                     {"vreng-eyes.fap", "frames    52 (numbers 1..52)"},
                                                     {"vreng-jag.fap", "frames    169 (numbers 0..168)"},
                                                     {"xface-anger.fap", "frames    108 (numbers 0..107)"}};
  auto files = testing::corpus_fap_files();
  ASSERT_FALSE(files.empty()) << "no corpus at " << testing::corpus_dir();
  for (const auto& f : files) {
    auto r = fae("inspect " + f.string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(has(r.out, "format    fap_text")) << r.out;
    EXPECT_TRUE(has(r.out, "FAPs used")) << r.out;
    auto it = frames.find(f.filename().string());
    if (it != frames.end()) {
      EXPECT_TRUE(has(r.out, it->second)) << r.out;
    }
  }
  auto jag = fae("inspect " + (testing::corpus_dir() / "fap" / "vreng-jag.fap").string());
  EXPECT_TRUE(has(jag.out, "FAPs used 66 of 68")) << jag.out;
  EXPECT_TRUE(has(jag.out, "duration  33.800 s")) << jag.out;
  EXPECT_TRUE(has(jag.out, "head_yaw")) << jag.out;
  auto semaine = fae("inspect " + (testing::corpus_dir() / "fap" / "semaine-example2.fap").string());
  EXPECT_TRUE(has(semaine.out, "no header")) << semaine.out;
  EXPECT_TRUE(has(semaine.out, "warning")) << semaine.out;
}

TEST(Cli, InspectBadInputExitsWith1AndSaysWhere) {
  testing::TempDir tmp;
  auto missing = fae((tmp.path() / "missing.fap").string() + " inspect");
  EXPECT_EQ(missing.code, 2) << "arguments before the subcommand are usage errors";
  auto r = fae("inspect " + (tmp.path() / "missing.fap").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.out, "cannot open")) << r.out;
  auto bad = tmp.write("bad.fap", "2.1 x 25 1\n0 0 1\n0 5\n");
  r = fae("inspect " + bad.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.out, "bad.fap:2: mask line has 3 tokens")) << r.out;
  auto other = tmp.write("notes.txt", "hello\n");
  r = fae("inspect " + other.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.out, "not a FAP stream any plugin reads")) << r.out;
}

TEST(Cli, ModelBuildCheckAndSemantics) {
  testing::TempDir tmp;
  const std::string dir = (tmp.path() / "head").string();
  auto build = fae("model build --vertices 2000 --shape narrow -o " + dir);
  ASSERT_EQ(build.code, 0) << build.out;
  auto check = fae("model check " + dir + "/model.yaml");
  EXPECT_EQ(check.code, 0) << check.out;
  EXPECT_TRUE(has(check.out, "model check passed")) << check.out;
  EXPECT_TRUE(has(check.out, "ES0/MW0")) << check.out;
  // Semantics from the feature points alone: take them from the built model.
  const std::string text = testing::read_file(dir + "/model.yaml");
  const auto a = text.find("feature_points:"), b = text.find("bodies:");
  ASSERT_NE(a, std::string::npos);
  tmp.write("fp.yaml", text.substr(a, b - a));
  const std::string out = (tmp.path() / "derived.yaml").string();
  auto sem = fae("semantics " + dir + "/head.obj --feature-points " + (tmp.path() / "fp.yaml").string() +
                 " -o " + out);
  EXPECT_EQ(sem.code, 0) << sem.out;
  EXPECT_TRUE(has(sem.out, "derived  rigid part eye_l")) << sem.out;
  auto check2 = fae("model check " + out);
  EXPECT_EQ(check2.code, 0) << check2.out;
  // A broken model: the feature point of FAP 3 leaves its domain.
  std::string broken = text;
  const auto fap3 = broken.find("\n  3:\n");
  ASSERT_NE(fap3, std::string::npos);
  const auto dom = broken.find("domain: ", fap3);
  const auto eol = broken.find('\n', dom);
  broken.replace(dom, eol - dom, "domain: \"0-1\"");
  tmp.write("head/broken.yaml", broken);
  auto bad = fae("model check " + dir + "/broken.yaml");
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_TRUE(has(bad.out, "FAIL  FAP 3 open_jaw")) << bad.out;
  EXPECT_TRUE(has(bad.out, "does not hold its feature point")) << bad.out;
}

TEST(Cli, ModelUsageErrors) {
  EXPECT_EQ(fae("model build --vertices 10 -o /tmp/x").code, 2);
  EXPECT_EQ(fae("model build --shape nose=9 -o /tmp/x").code, 2);
  EXPECT_EQ(fae("model").code, 2);
  EXPECT_EQ(fae("semantics -o x.yaml").code, 2);
  auto missing = fae("model check /nonexistent/model.yaml");
  EXPECT_EQ(missing.code, 1);
  EXPECT_TRUE(has(missing.out, "/nonexistent/model.yaml")) << missing.out;
}

TEST(Cli, RenderWritesAPicture) {
  testing::TempDir tmp;
  const std::string png = (tmp.path() / "side.png").string();
  auto r = fae("render builtin:2000 -o " + png + " --view side --feature-points --width 200 --height 200");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string bytes = testing::read_file(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(fae("render -o " + png + " --view sideways").code, 2);
  EXPECT_EQ(fae("render -o " + png + " --fap 99").code, 2);
}

}  // namespace
}  // namespace fae
