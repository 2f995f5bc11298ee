// fae rig and fae view as a user runs them: what they write, their errors, and --serve answering
// on 127.0.0.1. (The page itself is tested in a browser: viewer_browser_test.sh.)
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "testing.hpp"

namespace fae {
namespace {

testing::CommandRun fae(const std::string& args) {
  return testing::run_command(std::string(FAE_EXE) + " " + args);
}

TEST(RigCli, WritesARigAndSaysWhatIsInIt) {
  testing::TempDir dir;
  const auto run = fae("rig --model builtin:2000 -o " + (dir.path() / "r" / "head.glb").string());
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_TRUE(testing::has(run.out, "morph targets for 58 FAPs")) << run.out;
  EXPECT_TRUE(testing::has(run.out, "lip and eyeball contact"))
      << run.out;  // what the rig leaves out is said
  EXPECT_GT(std::filesystem::file_size(dir.path() / "r" / "head.glb"), 100000u);
}

TEST(RigCli, BadInputNamesWhatIsWrong) {
  testing::TempDir dir;
  auto run = fae("rig --model builtin:2000 --weighting no_such_plugin -o " + (dir.path() / "x.glb").string());
  EXPECT_EQ(run.code, 1) << run.out;
  EXPECT_TRUE(testing::has(run.out, "no_such_plugin")) << run.out;
  run =
      fae("rig --model " + (dir.path() / "missing.yaml").string() + " -o " + (dir.path() / "x.glb").string());
  EXPECT_EQ(run.code, 1) << run.out;
  EXPECT_TRUE(testing::has(run.out, "missing.yaml")) << run.out;
  run = fae("rig --tolerance 0.5");
  EXPECT_EQ(run.code, 2) << run.out;
}

TEST(ViewCli, WritesAFolderThatOpensOnItsOwn) {
  testing::TempDir dir;
  const auto out = dir.path() / "view";
  const auto run =
      fae("view --model builtin:2000 --weighting fae_bounds,geodesic --frames 30 -o " + out.string());
  ASSERT_EQ(run.code, 0) << run.out;
  for (const char* f : {"index.html", "viewer.js", "data.js", "rig_fae_bounds.glb", "rig_geodesic.glb"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const std::string page = testing::read_file(out / "index.html"), data = testing::read_file(out / "data.js");
  // Offline: classic scripts beside the page, no address of anywhere else.
  EXPECT_TRUE(testing::has(page, "<script src=\"data.js\"></script>"));
  EXPECT_TRUE(testing::has(page, "<script src=\"viewer.js\"></script>"));
  EXPECT_FALSE(testing::has(page, "http://") || testing::has(page, "https://"));
  EXPECT_FALSE(testing::has(testing::read_file(out / "viewer.js"), "cdn."));
  EXPECT_TRUE(testing::has(data, "\"label\":\"fae_bounds\""));
  EXPECT_TRUE(testing::has(data, "\"label\":\"geodesic\""));
  EXPECT_TRUE(testing::has(data, "\"glb\":\"Z2xURg"));  // base64 of "glTF"
}

TEST(ViewCli, BadWeightingIsNamed) {
  testing::TempDir dir;
  const auto run =
      fae("view --model builtin:2000 --weighting fae_bounds,nope --frames 5 -o " + dir.path().string());
  EXPECT_EQ(run.code, 1) << run.out;
  EXPECT_TRUE(testing::has(run.out, "nope")) << run.out;
}

// GET on 127.0.0.1: 200 with the file, 404 for a missing one, nothing outside the folder.
std::string get(int port, const std::string& path) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return {};
  }
  const std::string request = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  ::send(fd, request.data(), request.size(), 0);
  std::string reply;
  char buf[65536];
  for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) reply.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  return reply;
}

TEST(ViewCli, ServeAnswersOnLoopback) {
  testing::TempDir dir;
  const auto out = dir.path() / "view", log = dir.path() / "serve.log";
  // A free port: bind one, release it, hand it to fae.
  int port = 0;
  {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    socklen_t len = sizeof addr;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
    port = ntohs(addr.sin_port);
    ::close(fd);
  }
  const std::string cmd = std::string(FAE_EXE) + " view --model builtin:2000 --frames 5 -o " + out.string() +
                          " --serve " + std::to_string(port) + " > " + log.string() + " 2>&1 & echo $!";
  const auto started = testing::run_command(cmd);
  const int pid = std::stoi(started.out);
  std::string index;
  for (int i = 0; i < 300 && index.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (testing::has(testing::read_file(log), "serving")) index = get(port, "/");
  }
  const std::string missing = get(port, "/nothing.js"), outside = get(port, "/../serve.log"),
                    data = get(port, "/data.js");
  testing::run_command("kill " + std::to_string(pid));
  EXPECT_TRUE(testing::has(testing::read_file(log), "http://127.0.0.1:" + std::to_string(port)));
  EXPECT_TRUE(testing::has(index, "HTTP/1.1 200 OK")) << index.substr(0, 200);
  EXPECT_TRUE(testing::has(index, "text/html"));
  EXPECT_TRUE(testing::has(index, "<script src=\"viewer.js\"></script>"));
  EXPECT_TRUE(testing::has(data, "window.FAE_DATA"));
  EXPECT_TRUE(testing::has(missing, "404"));
  EXPECT_TRUE(testing::has(outside, "403"));
}

}  // namespace
}  // namespace fae
