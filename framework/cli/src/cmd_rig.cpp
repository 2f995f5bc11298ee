// fae rig: a model's rules as a glTF 2.0 rig (docs/rig.md): one morph target per FAP interval, a
// skeleton for the jaw, the eyeballs and the head.
#include <fmt/format.h>

#include <chrono>

#include "commands.hpp"
#include "fae/model/model_source.hpp"
#include "fae/rig/rig.hpp"
#include "fae/rules/rule_generation.hpp"

namespace fae::cli {

int run_rig(const HostOptions& host, const RigCommandOptions& o) {
  Registry registry;
  for (const auto& e : setup_registry(registry, host))
    if (!host.quiet) fmt::print(stderr, "fae: warning: {}\n", e.message);
  Diagnostics diag;
  auto fail = [&](const Error& e) {
    print_warnings(diag, host);
    print_error(e);
    return exit_code(e);
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto model = load_model_source(o.model, diag);
  if (!model) return fail(model.error());
  if (!o.fdp.empty()) {
    auto calibrated = calibrate_model(*model, o.fdp, host);
    if (!calibrated) return fail(calibrated.error());
    *model = std::move(calibrated->model);
  }
  RuleOptions rule_options;
  rule_options.weighting = o.weighting;
  auto rules = model_rules(*model, o.model, registry, rule_options, o.cache, diag, host);
  if (!rules) return fail(rules.error());
  const auto t1 = std::chrono::steady_clock::now();
  RigOptions rig_options;
  rig_options.tolerance = o.tolerance;
  auto rig = make_rig(model->mesh, *rules, rig_options);
  if (!rig) return fail(rig.error());
  RigFileOptions file;
  file.file = o.output;
  file.name = std::filesystem::path(o.output).stem().string();
  auto report = write_rig(*rig, model->mesh, file);
  if (!report) return fail(report.error());
  print_warnings(diag, host);
  if (!host.quiet) {
    const auto t2 = std::chrono::steady_clock::now();
    fmt::print("wrote {}\n", *report);
    fmt::print("rules {:.2f} s, rig {:.2f} s; morph targets within {:.2g} head heights of their rules\n",
               std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(),
               o.tolerance);
    for (const std::string& note : rig->notes) fmt::print("  rig: {}\n", note);
  }
  return kOk;
}

}  // namespace fae::cli
