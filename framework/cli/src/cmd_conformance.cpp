#include <fmt/format.h>

#include "commands.hpp"
#include "fae/conformance/conformance.hpp"

namespace fae::cli {

int run_conformance_command(const HostOptions& host, const ConformanceCommandOptions& o) {
  Registry registry;
  for (const auto& e : setup_registry(registry, host))
    if (!host.quiet) fmt::print(stderr, "fae: warning: {}\n", e.message);
  auto profile = load_conformance_profile(o.profile);
  if (!profile) {
    print_error(profile.error());
    return kBadUsage;
  }
  ConformanceOptions options;
  options.models = o.models;
  options.weightings = o.weightings;
  options.kernels = o.kernels;
  options.cases = o.cases;
  options.corpus_dir = o.corpus_dir;
  if (!host.quiet) fmt::print("profile {}: {}\n", profile->name, profile->description);
  int shown = 0;
  auto report = run_conformance(registry, *profile, options, [&](const ConformanceLine& l) {
    if (!l.pass || !o.failures_only) {
      fmt::print("{}  {:<32} {}: {}\n", l.pass ? "PASS" : "FAIL", l.case_id, l.subject, l.figure);
      ++shown;
    }
  });
  if (!report) {
    print_error(report.error());
    return exit_code(report.error());
  }
  // Failures of a case the profile marks known open (a known, tracked failure of the engine) are
  // reported apart and do not fail the run; every other failure does.
  const int failed = report->failures();
  int open = 0;
  std::string open_lines;
  for (const ConformanceCase& c : profile->cases) {
    if (c.known_open.empty()) continue;
    int n = 0;
    for (const ConformanceLine& l : report->lines) n += !l.pass && l.case_id == c.id;
    if (n)
      open_lines += fmt::format("{} of the failures are case {}, known open: {}\n", n, c.id, c.known_open);
    open += n;
  }
  fmt::print("{}: {} checks, {} passed, {} failed ({} in known-open cases, {} elsewhere)\n", profile->name,
             report->lines.size(), report->lines.size() - static_cast<std::size_t>(failed), failed, open,
             failed - open);
  fmt::print("{}", open_lines);
  return failed > open ? kBadInput : kOk;
}

}  // namespace fae::cli
