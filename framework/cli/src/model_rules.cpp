// The rules of a model for the commands that animate it (decode, rig, view): through the rule
// cache unless --no-cache (fae/rules/rule_cache.hpp, docs/formats/rule-cache.md).
#include <fmt/format.h>

#include <chrono>

#include "commands.hpp"
#include "fae/rules/rule_cache.hpp"

namespace fae::cli {

Expected<RuleSet> model_rules(const FaceModel& model, const std::string& model_source,
                              const Registry& registry, const RuleOptions& options, bool cache,
                              Diagnostics& diagnostics, const HostOptions& host) {
  RuleCacheOptions c;
  c.enabled = cache;
  c.directory = default_rule_cache_directory(model_source);
  const auto t0 = std::chrono::steady_clock::now();
  auto got = cached_rules(model, registry, options, diagnostics, c);
  if (!got) return got.error();
  if (got->not_kept)
    diagnostics.warn(got->file.string(), got->not_kept->message + " (the rules are not kept)");
  if (!host.quiet && cache)
    fmt::print("rules {} {} ({:.2f} s)\n", got->hit ? "read from" : "made and kept in", got->file.string(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return std::move(got->rules);
}

}  // namespace fae::cli
