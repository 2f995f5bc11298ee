// The `fae` command as a user runs it: output, and exit codes 0 success, 1 bad input,
// 2 bad usage.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <map>

#include "fae/builtin_plugins.hpp"
#include "testing.hpp"

namespace fae {
namespace {

struct Run {
  int code;
  std::string out;
};

Run fae(const std::string& args) {
  const std::string cmd = std::string(FAE_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Cli, HelpForTheCommandAndEverySubcommand) {
  auto r = fae("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* sub : {"plugins", "inspect", "decode"}) {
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

}  // namespace
}  // namespace fae
