#pragma once
// Conformance suites (docs/conformance.md): a profile (profiles/<name>.yaml) names the plugin
// kinds a decoder of that profile must have, its default components, and a manifest
// (conformance/<name>/manifest.yaml) that is the one list of cases. The same runner serves the
// parameterised GoogleTest and `fae conformance --profile P`, on any set of plugins.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "fae/core/error.hpp"
#include "fae/core/registry.hpp"

namespace fae {

struct ConformanceCase {
  std::string id;                                      // "translation_moves_feature_point"
  std::string check;                                   // which check runs it
  std::string what;                                    // one line for people
  std::map<std::string, std::vector<double>> numbers;  // the case's figures (values, tolerance, ...)
  // Non-empty: a known, open failure of the engine (why, and where it is tracked). `fae
  // conformance` still runs and reports the case; the ctest suite skips it, saying why.
  std::string known_open;
  // Non-empty (a Simple case): known open on calibrated models only. The Simple suite runs it as
  // any case; the Calibration suite runs it on its calibrated models under a case of its own
  // (check calibration_simple_known_open) whose known_open says why.
  std::string known_open_calibrated;
  double number(const std::string& key, double fallback) const;
};

struct ConformanceProfile {
  std::string name, description;
  std::vector<std::string> requires_kinds;
  std::string weighting, fit, kernel;
  std::vector<std::string> models;
  std::vector<ConformanceCase> cases;
};

// The profiles FAE ships (built into the library from profiles/ and conformance/).
std::vector<std::string> conformance_profiles();
Expected<ConformanceProfile> load_conformance_profile(const std::string& name);

struct ConformanceOptions {
  std::vector<std::string> models;      // model specs; empty: the profile's
  std::vector<std::string> weightings;  // empty: the profile's; {"all"}: every weighting plugin
  std::vector<std::string> kernels;     // calibration: empty: the profile's; {"all"}: every kernel
  std::vector<std::string> cases;       // case ids; empty: all
  std::filesystem::path corpus_dir;     // the .fap corpus for the corpus check
};

// One line of the report: a case on one subject (model, plugin, FAP, file) with its figure.
struct ConformanceLine {
  std::string case_id;
  std::string subject;
  bool pass = false;
  std::string figure;
};

struct ConformanceReport {
  std::vector<ConformanceLine> lines;
  int failures() const;
};

using ConformanceSink = std::function<void(const ConformanceLine&)>;

// Runs the profile's cases with the registry's plugins; each line goes to `sink` as it is
// measured. Errors: an unknown profile or case, a missing plugin kind the profile requires, a
// model that does not load.
Expected<ConformanceReport> run_conformance(const Registry& registry, const ConformanceProfile& profile,
                                            const ConformanceOptions& options,
                                            const ConformanceSink& sink = {});

}  // namespace fae
