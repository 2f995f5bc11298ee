// The rule cache (fae/rules/rule_cache.hpp): a RuleSet read back is the one written, field by
// field and frame by frame; the key follows the model, the options and the plugins; damaged
// files are errors naming the byte, never a crash; cached_rules misses, keeps, hits, and makes
// the rules anew when its file is damaged.
#include "fae/rules/rule_cache.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "fae/animation/animator.hpp"
#include "fae/core/builtin_plugins.hpp"
#include "fae/model/model_source.hpp"
#include "testing.hpp"

namespace fae {
namespace {

const FaceModel& small_head() {
  static const FaceModel m = [] {
    Diagnostics d;
    return *load_model_source("builtin:2000", d);
  }();
  return m;
}

const RuleSet& small_rules() {
  static const RuleSet r = [] {
    Diagnostics d;
    return *generate_rules(small_head(), build_plugins(), RuleOptions{}, d);
  }();
  return r;
}

TEST(RuleCache, ReadBackIsTheRuleSetWritten) {
  const RuleSet& r = small_rules();
  Diagnostics said;
  said.warn("here", "a warning of generation");
  const std::string bytes = write_rule_cache(r, "key", said);
  Diagnostics replayed;
  auto back = read_rule_cache(bytes, "cache.bin", "key", replayed);
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->rules.size(), r.rules.size());
  for (std::size_t i = 0; i < r.rules.size(); ++i) {
    const Rule &a = r.rules[i], &b = back->rules[i];
    EXPECT_EQ(a.fap, b.fap);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.stage, b.stage);
    EXPECT_EQ(a.borders, b.borders);
    EXPECT_EQ(a.vertices, b.vertices);
    EXPECT_EQ(a.table, b.table);
    EXPECT_EQ(a.profile, b.profile);
    EXPECT_EQ(a.axis, b.axis);
    EXPECT_EQ(a.pivot, b.pivot);
    EXPECT_EQ(a.low, b.low);
    EXPECT_EQ(a.high, b.high);
  }
  EXPECT_EQ(back->count, r.count);
  EXPECT_EQ(back->vertex_count, r.vertex_count);
  EXPECT_EQ(back->fapu.mw0, r.fapu.mw0);
  EXPECT_EQ(back->lip_contact.knots.size(), r.lip_contact.knots.size());
  EXPECT_EQ(back->lip_contact.followers.size(), r.lip_contact.followers.size());
  EXPECT_EQ(back->lid_contact.eyes.size(), r.lid_contact.eyes.size());
  EXPECT_EQ(back->joints.joints.size(), r.joints.joints.size());
  EXPECT_EQ(back->joints.triples.size(), r.joints.triples.size());
  for (int n = 1; n <= kFapCount; ++n) {
    EXPECT_EQ(back->certified[n].low, r.certified[n].low);
    EXPECT_EQ(back->certified[n].neighbour_high, r.certified[n].neighbour_high);
    EXPECT_EQ(back->reach[n].added, r.reach[n].added);
  }
  ASSERT_EQ(replayed.items().size(), 1u);
  EXPECT_EQ(replayed.items()[0].message, "a warning of generation");
  // And what the animator makes of them, bit for bit, with every FAP at a working value.
  FapValues v{};
  for (int n = 3; n <= kFapCount; ++n) v[n] = (n % 3 - 1) * 120.0;
  const Animator a(small_head().mesh, r), b(small_head().mesh, *back);
  std::vector<float> pa(3 * a.vertex_count()), pb(pa.size());
  a.animate(v, pa);
  b.animate(v, pb);
  EXPECT_EQ(pa, pb);
}

TEST(RuleCache, TheKeyFollowsModelOptionsAndNothingElse) {
  const Registry& plugins = build_plugins();
  const auto k = rule_cache_key(small_head(), plugins, RuleOptions{});
  ASSERT_TRUE(k);
  EXPECT_EQ(k->size(), 32u);
  EXPECT_EQ(*k, *rule_cache_key(small_head(), plugins, RuleOptions{}));
  FaceModel moved = small_head();
  moved.mesh.V(100, 1) += 1e-12;  // below what the files would write
  EXPECT_NE(*k, *rule_cache_key(moved, plugins, RuleOptions{}));
  FaceModel other = small_head();
  other.fap[31].weighting = "geodesic";
  EXPECT_NE(*k, *rule_cache_key(other, plugins, RuleOptions{}));
  RuleOptions o;
  o.weighting = "raised_cosine";
  EXPECT_NE(*k, *rule_cache_key(small_head(), plugins, o));
  o = {};
  o.reach_margin = 0.25;
  EXPECT_NE(*k, *rule_cache_key(small_head(), plugins, o));
  o = {};
  o.movement[19] = "translate_axis";
  EXPECT_NE(*k, *rule_cache_key(small_head(), plugins, o));
}

TEST(RuleCache, DamagedFilesAreErrorsThatNameTheByte) {
  const std::string bytes = write_rule_cache(small_rules(), "key", Diagnostics{});
  Diagnostics d;
  // Cut anywhere: an error, never a crash or a RuleSet.
  for (std::size_t cut = 0; cut < bytes.size(); cut += 1 + cut / 3) {
    auto r = read_rule_cache(std::string_view(bytes).substr(0, cut), "c.bin", "key", d);
    ASSERT_FALSE(r) << cut;
    EXPECT_TRUE(testing::has(r.error().message, "c.bin: byte ")) << r.error().message;
  }
  auto wrong_key = read_rule_cache(bytes, "c.bin", "another", d);
  ASSERT_FALSE(wrong_key);
  EXPECT_TRUE(testing::has(wrong_key.error().message, "another key"));
  std::string bad = bytes;
  bad[0] = 'X';
  EXPECT_FALSE(read_rule_cache(bad, "c.bin", "key", d));
  bad = bytes + "x";
  EXPECT_FALSE(read_rule_cache(bad, "c.bin", "key", d));
  // A flipped byte in the body is either caught or gives rules whose every vertex is in range.
  for (std::size_t at = 40; at < bytes.size(); at += bytes.size() / 97) {
    bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    auto r = read_rule_cache(bad, "c.bin", "key", d);
    if (!r) continue;
    for (const Rule& rule : r->rules)
      for (int v : rule.vertices) ASSERT_LT(static_cast<std::size_t>(v), r->vertex_count);
  }
}

TEST(RuleCache, MissKeepHitAndADamagedFileMadeAnew) {
  testing::TempDir dir;
  RuleCacheOptions cache;
  cache.directory = dir.path() / "cache";
  Diagnostics d;
  auto first = cached_rules(small_head(), build_plugins(), RuleOptions{}, d, cache);
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_FALSE(first->hit);
  EXPECT_FALSE(first->not_kept);
  ASSERT_TRUE(std::filesystem::exists(first->file));
  auto second = cached_rules(small_head(), build_plugins(), RuleOptions{}, d, cache);
  ASSERT_TRUE(second);
  EXPECT_TRUE(second->hit);
  EXPECT_EQ(second->rules.rules.size(), first->rules.rules.size());
  {
    std::ofstream f(first->file, std::ios::binary | std::ios::trunc);
    f << "FAERULES garbage";
  }
  Diagnostics warned;
  auto third = cached_rules(small_head(), build_plugins(), RuleOptions{}, warned, cache);
  ASSERT_TRUE(third);
  EXPECT_FALSE(third->hit);
  ASSERT_FALSE(warned.empty());
  EXPECT_TRUE(testing::has(warned.items().back().message, "rule cache not used"))
      << warned.items().back().message;
  EXPECT_TRUE(cached_rules(small_head(), build_plugins(), RuleOptions{}, d, cache)->hit);  // rewritten
  RuleCacheOptions off = cache;
  off.enabled = false;
  auto fresh = cached_rules(small_head(), build_plugins(), RuleOptions{}, d, off);
  ASSERT_TRUE(fresh);
  EXPECT_FALSE(fresh->hit);
  EXPECT_TRUE(fresh->file.empty());
}

}  // namespace
}  // namespace fae
