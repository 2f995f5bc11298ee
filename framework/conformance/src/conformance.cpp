// Profiles, manifests and the runner (fae/conformance/conformance.hpp); the checks are in *_checks.cpp.
#include "fae/conformance/conformance.hpp"

#include <yaml-cpp/yaml.h>

#include <fmt/format.h>
#include <algorithm>

#include "conformance_checks.hpp"

namespace fae {

extern const char* const kConformanceSimpleProfile;
extern const char* const kConformanceSimpleManifest;
extern const char* const kConformanceCalibrationProfile;
extern const char* const kConformanceCalibrationManifest;

namespace {

struct Shipped {
  const char* name;
  const char* profile;
  const char* manifest;
};

std::vector<Shipped> shipped() {
  return {{"simple", kConformanceSimpleProfile, kConformanceSimpleManifest},
          {"calibration", kConformanceCalibrationProfile, kConformanceCalibrationManifest}};
}

std::vector<std::string> strings(const YAML::Node& n) {
  std::vector<std::string> out;
  if (n && n.IsSequence())
    for (const auto& s : n) out.push_back(s.Scalar());
  return out;
}

}  // namespace

double ConformanceCase::number(const std::string& key, double fallback) const {
  auto it = numbers.find(key);
  return it == numbers.end() || it->second.empty() ? fallback : it->second.front();
}

int ConformanceReport::failures() const {
  return static_cast<int>(
      std::count_if(lines.begin(), lines.end(), [](const ConformanceLine& l) { return !l.pass; }));
}

std::vector<std::string> conformance_profiles() {
  std::vector<std::string> out;
  for (const Shipped& s : shipped())
    if (s.profile && *s.profile) out.push_back(s.name);
  return out;
}

Expected<ConformanceProfile> load_conformance_profile(const std::string& name) {
  for (const Shipped& s : shipped()) {
    if (name != s.name || !s.profile || !*s.profile) continue;
    ConformanceProfile p;
    try {
      const YAML::Node prof = YAML::Load(s.profile);
      const YAML::Node man = YAML::Load(s.manifest);
      p.name = prof["profile"].Scalar();
      p.description = prof["description"] ? prof["description"].Scalar() : "";
      p.requires_kinds = strings(prof["requires"]);
      const YAML::Node d = prof["defaults"];
      if (d) {
        if (d["weighting"]) p.weighting = d["weighting"].Scalar();
        if (d["fit"]) p.fit = d["fit"].Scalar();
        if (d["kernel"]) p.kernel = d["kernel"].Scalar();
        p.models = strings(d["models"]);
      }
      for (const auto& c : man["cases"]) {
        ConformanceCase cc;
        cc.id = c["id"].Scalar();
        cc.check = c["check"].Scalar();
        cc.what = c["what"] ? c["what"].Scalar() : "";
        cc.known_open = c["known_open"] ? c["known_open"].Scalar() : "";
        cc.known_open_calibrated = c["known_open_calibrated"] ? c["known_open_calibrated"].Scalar() : "";
        for (const auto& kv : c) {
          const std::string key = kv.first.Scalar();
          if (key == "id" || key == "check" || key == "what" || key == "known_open" ||
              key == "known_open_calibrated")
            continue;
          std::vector<double> values;
          if (kv.second.IsSequence())
            for (const auto& v : kv.second) values.push_back(v.as<double>());
          else
            values.push_back(kv.second.as<double>());
          cc.numbers[key] = std::move(values);
        }
        p.cases.push_back(std::move(cc));
      }
    } catch (const YAML::Exception& e) {
      return make_error(ErrorCode::parse, fmt::format("conformance profile {}: {}", name, e.what()));
    }
    return p;
  }
  return make_error(ErrorCode::not_found, fmt::format("no conformance profile '{}' (profiles: {})", name,
                                                      fmt::join(conformance_profiles(), ", ")));
}

Expected<ConformanceReport> run_conformance(const Registry& registry, const ConformanceProfile& profile,
                                            const ConformanceOptions& options, const ConformanceSink& sink) {
  // The profile's plugin kinds must be there.
  for (const std::string& kind : profile.requires_kinds) {
    bool found = false;
    for (PluginKind k : kAllPluginKinds)
      if (kind == to_string(k)) found = !registry.of_kind(k).empty();
    if (!found)
      return make_error(ErrorCode::not_found,
                        fmt::format("profile {} needs a {} plugin and there is none", profile.name, kind));
  }
  for (const std::string& id : options.cases)
    if (std::none_of(profile.cases.begin(), profile.cases.end(),
                     [&](const ConformanceCase& c) { return c.id == id; }))
      return make_error(ErrorCode::not_found, fmt::format("profile {} has no case '{}'", profile.name, id));

  ConformanceReport report;
  auto emit = [&](ConformanceLine line) {
    if (sink) sink(line);
    report.lines.push_back(std::move(line));
  };
  conformance::Runner runner(registry, profile, options, emit);
  for (const ConformanceCase& c : profile.cases) {
    if (!options.cases.empty() &&
        std::find(options.cases.begin(), options.cases.end(), c.id) == options.cases.end())
      continue;
    if (auto r = runner.run(c); !r) return r.error();
  }
  return report;
}

}  // namespace fae
