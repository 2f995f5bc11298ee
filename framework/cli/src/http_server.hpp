#pragma once
// A static file server for `fae view --serve`: GET and HEAD of the files under one folder, on
// 127.0.0.1 only, one connection at a time, until the process is stopped.
#include <filesystem>

#include "fae/core/error.hpp"

namespace fae::cli {

// Binds 127.0.0.1:port (0: any free port), calls on_listening(port) once, then serves forever;
// returns only on an error (the port taken, ...).
template <class F>
Expected<void> serve_folder(const std::filesystem::path& root, int port, F on_listening);

Expected<int> open_listener(int port, int& bound_port);
void serve_connections(int listener, const std::filesystem::path& root);

template <class F>
Expected<void> serve_folder(const std::filesystem::path& root, int port, F on_listening) {
  int bound = 0;
  auto fd = open_listener(port, bound);
  if (!fd) return fd.error();
  on_listening(bound);
  serve_connections(*fd, root);
  return {};
}

}  // namespace fae::cli
