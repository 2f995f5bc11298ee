// The conformance suites as tests: one test per (profile, case, weighting plugin), running the
// case on the profile's models with the built-in plugins — the same runner as `fae conformance`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "fae/conformance/conformance.hpp"
#include "fae/core/builtin_plugins.hpp"
#include "fae/core/registry.hpp"
#include "testing.hpp"

namespace fae {
namespace {

// One test per (profile, case, weighting plugin, model), named so: Conformance.
// simple_corpus_files/fae_bounds/builtin_10000. The calibration suite is one test per kernel set:
// every case builds the seven target heads first (about 8 s), so one process runs them all; the
// weighting matters only to its Simple cases.
struct Param {
  std::string profile, case_id, weighting, model;
  std::string kernels;  // calibration: "" the default pair, "all" every rbf_kernel plugin
};

std::string name_of(const Param& p) {
  std::string model = p.model.empty() ? (p.kernels == "all" ? "every_kernel" : "default_kernels") : p.model;
  std::replace(model.begin(), model.end(), ':', '_');  // ':' separates gtest filters
  return p.profile + "_" + (p.case_id.empty() ? "all_cases" : p.case_id) + "/" + p.weighting + "/" + model;
}

void run_case(const Param& p) {
  // The corpus case, and the calibration suite (its Simple case runs the corpus on calibrated models).
  if (p.case_id.rfind("corpus", 0) == 0 || p.profile == "calibration") FAE_REQUIRE_CORPUS();
  const Registry& registry = build_plugins();
  auto profile = load_conformance_profile(p.profile);
  ASSERT_TRUE(profile) << profile.error().message;
  for (const auto& c : profile->cases)
    if (c.id == p.case_id && !c.known_open.empty()) GTEST_SKIP() << "known open: " << c.known_open;
  ConformanceOptions options;
  if (!p.case_id.empty()) options.cases = {p.case_id};
  if (!p.model.empty()) options.models = {p.model};
  options.weightings = {p.weighting};
  if (!p.kernels.empty()) options.kernels = {p.kernels};
  options.corpus_dir = testing::corpus_dir();
  auto report = run_conformance(registry, *profile, options, [](const ConformanceLine& l) {
    std::printf("%s  %s  %s: %s\n", l.pass ? "PASS" : "FAIL", l.case_id.c_str(), l.subject.c_str(),
                l.figure.c_str());
  });
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_FALSE(report->lines.empty());
  // A run of every case (the calibration suite) holds its known-open cases' failures apart, as
  // `fae conformance` does: they are tracked, not passed.
  int failures = 0;
  for (const ConformanceLine& l : report->lines) {
    if (l.pass) continue;
    const bool open =
        std::any_of(profile->cases.begin(), profile->cases.end(),
                    [&](const ConformanceCase& c) { return c.id == l.case_id && !c.known_open.empty(); });
    if (open)
      std::printf("known open: %s  %s\n", l.case_id.c_str(), l.subject.c_str());
    else
      ++failures;
  }
  EXPECT_EQ(failures, 0);
}

class ConformanceCaseTest : public ::testing::Test {
 public:
  explicit ConformanceCaseTest(Param p) : p_(std::move(p)) {}
  void TestBody() override { run_case(p_); }

 private:
  Param p_;
};

const bool registered = [] {
  std::vector<Param> params;
  for (const std::string& name : conformance_profiles()) {
    auto profile = load_conformance_profile(name);
    if (!profile) continue;
    if (name == "calibration") {
      params.push_back({name, "", profile->weighting, "", ""});
      params.push_back({name, "", profile->weighting, "", "all"});
      continue;
    }
    for (const auto& c : profile->cases)
      for (const auto* w : build_plugins().of_kind(PluginKind::weighting))  // every weighting plugin
        for (const std::string& m : profile->models) params.push_back({name, c.id, w->descriptor->id, m, ""});
  }
  for (const Param& p : params)
    ::testing::RegisterTest("Conformance", name_of(p).c_str(), nullptr, nullptr, __FILE__, __LINE__,
                            [p]() -> ::testing::Test* { return new ConformanceCaseTest(p); });
  return true;
}();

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
