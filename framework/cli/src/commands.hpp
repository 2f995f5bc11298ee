#pragma once
// The `fae` subcommands, each in its own file; main.cpp parses the command line into these.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fae/calibration/calibration.hpp"
#include "fae/calibration/fdp.hpp"
#include "fae/rules/rule_generation.hpp"
#include "host.hpp"

namespace fae::cli {

int run_plugins(const HostOptions& host);

struct InspectOptions {
  std::string file;
  std::string format;  // force a fap_source plugin
  std::optional<double> fps;
};
int run_inspect(const HostOptions& host, const InspectOptions& options);

struct ConvertOptions {
  std::string input, output;
  std::string format;  // read with this fap_source plugin instead of probing
  std::string to;      // write with this one instead of choosing by the output's name
  std::optional<double> fps;
  std::optional<int> fap_quant, intra_period;  // writer settings (fba)
  std::string groups;
  bool plane_start_codes = false;
};
int run_convert(const HostOptions& host, const ConvertOptions& options);

struct DecodeOptions {
  std::string model = "builtin";
  std::string fdp;              // calibrate the model to this FDP first (a file or target:NAME)
  std::string fap = "builtin";  // a FAP stream, or the built-in sequence
  std::string format;
  std::optional<double> fps;
  std::string output_dir = "fae-out";
  std::string weighting;  // for every FAP; empty: the model's, else fae_bounds
  std::vector<std::string> fits{"symmetry"};
  std::string gltf =
      "rig";  // rig (the rig and the stream as its animation), baked (a target per frame), none
  bool obj = false, glb = true, png = true, sheet = true, mp4 = true;
  std::string view = "front";
  int width = 480, height = 480;
  std::int64_t max_frames = 0;  // 0: all
  bool cache = true;            // keep and reuse generated rules (fae/rules/rule_cache.hpp)
};
int run_decode(const HostOptions& host, const DecodeOptions& options);

// The rules of a model through the rule cache (beside the model file, or the user's cache
// folder; off with --no-cache); says on stdout where they came from unless quiet.
Expected<RuleSet> model_rules(const FaceModel& model, const std::string& model_source,
                              const Registry& registry, const RuleOptions& options, bool cache,
                              Diagnostics& diagnostics, const HostOptions& host);

// fae rig: the model's rules as a glTF 2.0 rig (docs/rig.md).
struct RigCommandOptions {
  std::string model = "builtin";
  std::string fdp;
  std::string weighting;
  std::string output = "rig.glb";
  double tolerance = 5e-5;  // of the head's height
  bool cache = true;
};
int run_rig(const HostOptions& host, const RigCommandOptions& options);

// fae view: the viewer folder, one rig per weighting playing the stream (docs/viewer.md).
struct ViewOptions {
  std::string model = "builtin";
  std::string fdp;
  std::string fap = "builtin";
  std::optional<double> fps;
  std::vector<std::string> fits{"symmetry"};
  std::vector<std::string> weightings;  // empty: the model's
  std::string output_dir = "fae-view";
  std::int64_t max_frames = 0;
  bool serve = false;
  int port = 8080;
  std::string viewer_dir;  // where index.html and viewer.js are; empty: the build's
  bool cache = true;
};
int run_view(const HostOptions& host, const ViewOptions& options);

// fae fit tables|check|apply|measure|derive (docs/fit.md).
struct FitCommandOptions {
  std::vector<std::string> tables;  // check: files or shipped names
  std::string plugin = "fit_table";
  std::vector<std::string>
      fits;  // apply: the chain; measure: chains to measure (default: each shipped table)
  std::string fap, format, output;  // apply, measure (one stream instead of the corpus)
  std::optional<double> fps;
  std::string corpus_dir;
  bool per_fap = false;
  std::string spec;  // derive
};
int run_fit_tables(const HostOptions& host);
int run_fit_check(const HostOptions& host, const FitCommandOptions& options);
int run_fit_apply(const HostOptions& host, const FitCommandOptions& options);
int run_fit_measure(const HostOptions& host, const FitCommandOptions& options);
int run_fit_derive(const HostOptions& host, const FitCommandOptions& options);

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
  bool strict = false;   // placeholders and far points are errors, not set aside
  bool estimate = true;  // estimate the missing feature points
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

struct ConformanceCommandOptions {
  std::string profile = "simple";
  std::vector<std::string> models, weightings, kernels, cases;
  std::string corpus_dir;
  bool failures_only = false;
};
int run_conformance_command(const HostOptions& host, const ConformanceCommandOptions& options);

struct FdpExtractOptions {
  std::string model = "builtin";
  std::string target;      // a built-in calibration target instead of a model
  int vertices = 2000;     // resolution of the target's head
  int texture_size = 512;  // pixels of the target's texture picture written beside the FDP; 0: none
  std::string output;
};
int run_fdp_extract(const HostOptions& host, const FdpExtractOptions& options);
int run_fdp_targets(const HostOptions& host);

// How `fae calibrate` and `fae decode --fdp` calibrate.
struct CalibrateSettings {
  std::vector<std::string> kernels;  // rbf_kernel ids coarse to fine; empty: kDefaultCalibrationKernels
  int levels = 0;                    // > 0: at most this many levels
  bool single_level = false;
  bool texture = true;
  double support_factor = 4;   // rho_0 in fill distances of level 0
  double global_scale = 0.25;  // a global kernel's shape scale, in supports
  int coarsest_size = 8;
  std::string fdp_mesh;  // an Xface .fdp's head mesh, when not the one the file names
};
struct CalibrateOptions {
  std::string model = "builtin";
  std::string fdp;
  std::string output_dir;
  CalibrateSettings settings;
};
int run_calibrate(const HostOptions& host, const CalibrateOptions& options);

// The model of a MODEL argument (a semantics file, or builtin[:VERTICES[:SHAPE]]), its warnings
// printed.
Expected<FaceModel> load_model_spec(const std::string& spec, const HostOptions& host);
// An FDP file, or "target:NAME" (a built-in calibration target, fae/calibration/calibration_targets.hpp).
// An Xface .fdp file (with the head mesh it names, or `xface_mesh`) gives the positions of its
// points' vertices; placeholders are left out with a warning.
Expected<Fdp> load_fdp_source(const std::string& spec, const std::string& xface_mesh = {},
                              const HostOptions* host = nullptr);
Expected<Calibration> calibrate_model(const FaceModel& model, const std::string& fdp_spec,
                                      const HostOptions& host, const CalibrateSettings& settings = {});
Expected<Calibration> calibrate_model(const FaceModel& model, const Fdp& fdp, const HostOptions& host,
                                      const CalibrateSettings& settings = {});
std::string describe(const CalibrationReport& report);
// The calibration options of the settings, kernels created from `registry` (which must outlive them).
Expected<CalibrationOptions> calibration_options(const Registry& registry, const CalibrateSettings& settings);

}  // namespace fae::cli
