#pragma once
// The `fae` subcommands, each in its own file; main.cpp parses the command line into these.
#include <optional>
#include <string>

#include "host.hpp"

namespace fae::cli {

int run_plugins(const HostOptions& host);

struct InspectOptions {
  std::string file;
  std::string format;  // force a fap_source plugin
  std::optional<double> fps;
};
int run_inspect(const HostOptions& host, const InspectOptions& options);

struct DecodeOptions {
  std::string fap;
  std::string format;
  std::optional<double> fps;
  std::string output_dir;
};
int run_decode(const HostOptions& host, const DecodeOptions& options);

}  // namespace fae::cli
