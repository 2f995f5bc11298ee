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

struct ModelBuildOptions {
  int vertices = 10000;
  std::string shape;  // a preset name or key=value,...
  std::string output_dir;
};
int run_model_build(const HostOptions& host, const ModelBuildOptions& options);

struct ModelCheckOptions {
  std::string model;
};
int run_model_check(const HostOptions& host, const ModelCheckOptions& options);

struct SemanticsOptions {
  std::string mesh;            // a mesh annotated only with feature points ...
  std::string feature_points;  // ... given in this file
  std::string model;           // or a semantics file to complete
  std::string output;
};
int run_semantics(const HostOptions& host, const SemanticsOptions& options);

struct RenderCommandOptions {
  std::string model = "builtin";
  std::string output;
  std::string view = "front";
  double yaw = 0, pitch = 0;
  int width = 800, height = 800;
  bool feature_points = false;
  bool labels = true;
  std::optional<int> fap;  // overlay this FAP's domain weights
  std::string weighting;
  std::string texture;
};
int run_render(const HostOptions& host, const RenderCommandOptions& options);

}  // namespace fae::cli
