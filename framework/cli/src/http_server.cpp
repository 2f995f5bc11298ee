#include "http_server.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace fae::cli {
namespace {

std::string content_type(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".glb") return "model/gltf-binary";
  if (ext == ".gltf") return "model/gltf+json";
  if (ext == ".png") return "image/png";
  if (ext == ".css") return "text/css";
  return "application/octet-stream";
}

void send_all(int fd, const std::string& bytes) {
  for (std::size_t at = 0; at < bytes.size();) {
    const ssize_t n = ::send(fd, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
    if (n <= 0) return;
    at += static_cast<std::size_t>(n);
  }
}

void answer(int fd, const std::filesystem::path& root) {
  std::string request;
  char buf[4096];
  while (request.find("\r\n\r\n") == std::string::npos && request.size() < 65536) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return;
    request.append(buf, static_cast<std::size_t>(n));
  }
  std::istringstream line(request.substr(0, request.find("\r\n")));
  std::string method, target;
  line >> method >> target;
  auto reply = [&](int code, const char* reason, const std::string& type, const std::string& body,
                   bool head) {
    send_all(fd, fmt::format("HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: "
                             "no-store\r\nConnection: close\r\n\r\n",
                             code, reason, type, body.size()));
    if (!head) send_all(fd, body);
  };
  if (method != "GET" && method != "HEAD")
    return reply(405, "Method Not Allowed", "text/plain", "GET only\n", false);
  std::string path = target.substr(0, target.find_first_of("?#"));
  if (path.empty() || path.back() == '/') path += "index.html";
  // No way out of the folder: every part must be a plain name.
  const std::filesystem::path rel = std::filesystem::path(path).relative_path();
  for (const auto& part : rel)
    if (part == ".." || part == ".")
      return reply(403, "Forbidden", "text/plain", "outside the folder\n", method == "HEAD");
  const std::filesystem::path file = root / rel;
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    return reply(404, "Not Found", "text/plain", fmt::format("{} not found\n", path), method == "HEAD");
  std::ostringstream body;
  body << in.rdbuf();
  reply(200, "OK", content_type(file), body.str(), method == "HEAD");
}

}  // namespace

Expected<int> open_listener(int port, int& bound_port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return make_error(ErrorCode::io, fmt::format("cannot open a socket: {}", std::strerror(errno)));
  const int yes = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 16) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    return make_error(ErrorCode::io, fmt::format("cannot listen on 127.0.0.1:{}: {}", port, why));
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  bound_port = ntohs(addr.sin_port);
  return fd;
}

void serve_connections(int listener, const std::filesystem::path& root) {
  for (;;) {
    const int c = ::accept(listener, nullptr, nullptr);
    if (c < 0) {
      if (errno == EINTR) continue;
      return;
    }
    answer(c, root);
    ::close(c);
  }
}

}  // namespace fae::cli
