// The conformance suites as tests: one test per (profile, case, weighting plugin), running the
// case on the profile's models with the built-in plugins — the same runner as `fae conformance`.
#include <gtest/gtest.h>

#include <cstdio>

#include "fae/builtin_plugins.hpp"
#include "fae/conformance.hpp"
#include "fae/registry.hpp"
#include "testing.hpp"

namespace fae {
namespace {

struct Param {
  std::string profile, case_id, weighting;
  std::string kernels;  // calibration: "" the default pair, "all" every rbf_kernel plugin
};

std::vector<Param> params() {
  std::vector<Param> out;
  for (const std::string& name : conformance_profiles()) {
    auto profile = load_conformance_profile(name);
    if (!profile) continue;
    if (name == "calibration") {
      // One test for the whole suite: every case builds the seven target heads first (about 8 s),
      // so one process runs them all. The weighting matters only to its Simple cases. Once with
      // the calibrator's default kernels, once with every kernel (each alone on every level).
      out.push_back({name, "", profile->weighting, ""});
      out.push_back({name, "", profile->weighting, "all"});
      continue;
    }
    for (const auto& c : profile->cases)
      for (const char* w : {"fae_bounds", "raised_cosine", "geodesic"}) out.push_back({name, c.id, w, ""});
  }
  return out;
}

class Conformance : public ::testing::TestWithParam<Param> {};

TEST_P(Conformance, CasePasses) {
  const Param& p = GetParam();
  // The corpus case, and the calibration suite (its Simple case runs the corpus on calibrated models).
  if (p.case_id.rfind("corpus", 0) == 0 || p.profile == "calibration") FAE_REQUIRE_CORPUS();
  Registry registry;
  ASSERT_TRUE(add_builtin_plugins(registry));
#ifdef FAE_DEFAULT_PLUGIN_DIR
  registry.load_directory(FAE_DEFAULT_PLUGIN_DIR);
#endif
  auto profile = load_conformance_profile(p.profile);
  ASSERT_TRUE(profile) << profile.error().message;
  for (const auto& c : profile->cases)
    if (c.id == p.case_id && !c.known_open.empty()) GTEST_SKIP() << "known open: " << c.known_open;
  ConformanceOptions options;
  if (!p.case_id.empty()) options.cases = {p.case_id};
  options.weightings = {p.weighting};
  if (!p.kernels.empty()) options.kernels = {p.kernels};
  options.corpus_dir = testing::corpus_dir();
  auto report = run_conformance(registry, *profile, options, [](const ConformanceLine& l) {
    std::printf("%s  %s  %s: %s\n", l.pass ? "PASS" : "FAIL", l.case_id.c_str(), l.subject.c_str(),
                l.figure.c_str());
  });
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_FALSE(report->lines.empty());
  EXPECT_EQ(report->failures(), 0);
}

INSTANTIATE_TEST_SUITE_P(Suites, Conformance, ::testing::ValuesIn(params()), [](const auto& info) {
  return info.param.profile + "_" + (info.param.case_id.empty() ? "all_cases" : info.param.case_id) + "_" +
         (info.param.kernels == "all" ? "every_kernel_" : "") + info.param.weighting;
});

TEST(ConformanceProfiles, LoadAndNameTheirKinds) {
  auto simple = load_conformance_profile("simple");
  ASSERT_TRUE(simple) << simple.error().message;
  EXPECT_EQ(simple->models.size(), 3u);
  EXPECT_GE(simple->cases.size(), 8u);
  EXPECT_FALSE(load_conformance_profile("predictable"));
}

TEST(ConformanceProfiles, AMissingKindIsAnError) {
  Registry empty;
  auto simple = load_conformance_profile("simple");
  ASSERT_TRUE(simple);
  auto r = run_conformance(empty, *simple, {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("needs a fap_source plugin"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace fae
