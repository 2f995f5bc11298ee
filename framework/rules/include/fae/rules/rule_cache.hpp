#pragma once
// Generated rules kept on disk and reused (docs/formats/rule-cache.md). A cache file holds one
// RuleSet, with the warnings its generation gave, under a key that hashes everything the rules
// depend on: the model as its files would hold it (semantics and mesh, written by save_model)
// and its vertex positions bit for bit, the rule options, every movement and weighting plugin
// (id, version, where it came from, and that file's size and time), and the running program and
// rules library (their size and time, so that any rebuild of FAE makes new rules). A file that is
// missing, of another key or damaged is a miss: the rules are made anew and the file rewritten.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "fae/rules/rule_generation.hpp"

namespace fae {

// Every FAE cache file starts with this and its format number.
inline constexpr std::string_view kRuleCacheMagic = "FAERULES";
inline constexpr std::uint32_t kRuleCacheFormat = 2;  // 2: triples along four directions an octant
// Files a cache folder keeps: the ones used last.
inline constexpr std::size_t kRuleCacheFiles = 16;

// The key: 32 hex digits. Errors: the model cannot be written (for hashing).
Expected<std::string> rule_cache_key(const FaceModel& model, const Registry& registry,
                                     const RuleOptions& options);

// RuleSet <-> bytes. read_rule_cache errors name `where` and the byte offset.
std::string write_rule_cache(const RuleSet& rules, const std::string& key, const Diagnostics& warnings);
Expected<RuleSet> read_rule_cache(std::string_view bytes, const std::string& where, const std::string& key,
                                  Diagnostics& warnings);

struct RuleCacheOptions {
  bool enabled = true;
  std::filesystem::path directory;  // where cache files go; see default_rule_cache_directory
};

// Beside a model file: <its folder>/.fae-cache; for a built-in or calibrated model (no file):
// $XDG_CACHE_HOME/fae, else $HOME/.cache/fae, else the system's temporary folder /fae-cache.
std::filesystem::path default_rule_cache_directory(const std::string& model_source);

struct CachedRules {
  RuleSet rules;
  bool hit = false;               // read from the cache
  std::filesystem::path file;     // the cache file read or written; empty when off
  std::optional<Error> not_kept;  // the file could not be written (the rules are still good)
};

// The rules of the model: from the cache when it has them under this key, else generated (and
// written to the cache). Generation's warnings go to `diagnostics` in both cases; a damaged
// cache file is a warning naming it, then a miss.
Expected<CachedRules> cached_rules(const FaceModel& model, const Registry& registry,
                                   const RuleOptions& options, Diagnostics& diagnostics,
                                   const RuleCacheOptions& cache);

}  // namespace fae
