// The rig (fae/rig/rig.hpp): a target's weight is the FAP value's part in its interval; targets
// follow their rules within the tolerance; and the file, evaluated here as glTF defines it (morph
// weights, then skinning) by code that shares nothing with the animator, gives the animator's
// frames on every frame of two corpus files.
#include "fae/rig/rig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fae/animation/animator.hpp"
#include "fae/core/builtin_plugins.hpp"
#include "fae/model/model_source.hpp"
#include "fae/rules/rule.hpp"
#include "fae/rules/rule_generation.hpp"
#include "fae/stream/fap_decoder.hpp"
#include "fae/stream/fap_stream.hpp"
#include "gltf_validator.hpp"
#include "testing.hpp"

namespace fae {
namespace {

struct Head {
  FaceModel model;
  RuleSet rules;
  Rig rig;
  double height = 0;
};

const Head& head(const std::string& source) {
  static std::map<std::string, Head> heads;
  auto it = heads.find(source);
  if (it != heads.end()) return it->second;
  Diagnostics d;
  Head h;
  h.model = *load_model_source(source, d);
  h.rules = *generate_rules(h.model, build_plugins(), RuleOptions{}, d);
  auto rig = make_rig(h.model.mesh, h.rules);
  EXPECT_TRUE(rig) << rig.error().message;
  h.rig = std::move(*rig);
  h.height = h.model.mesh.V.col(1).maxCoeff() - h.model.mesh.V.col(1).minCoeff();
  return heads.emplace(source, std::move(h)).first->second;
}

TEST(RigTarget, WeightIsTheValuesPartInTheInterval) {
  RigTarget t;
  t.from = 100;
  t.to = 300;
  EXPECT_DOUBLE_EQ(rig_target_weight(t, 50), 0);
  EXPECT_DOUBLE_EQ(rig_target_weight(t, 250), 150);
  EXPECT_DOUBLE_EQ(rig_target_weight(t, 900), 200);
  EXPECT_DOUBLE_EQ(rig_target_weight(t, -900), 0);
  t.open_above = true;
  EXPECT_DOUBLE_EQ(rig_target_weight(t, 900), 800);
  RigTarget n;
  n.from = -200;
  n.to = 0;
  n.open_below = true;
  EXPECT_DOUBLE_EQ(rig_target_weight(n, -50), -50);
  EXPECT_DOUBLE_EQ(rig_target_weight(n, -500), -500);
  EXPECT_DOUBLE_EQ(rig_target_weight(n, 500), 0);
  // The same as a rule's interval coverage.
  Rule r;
  r.borders = {-200, 0, 100, 300};
  std::vector<double> c(3);
  for (double F : {-700.0, -20.0, 0.0, 60.0, 250.0, 1000.0}) {
    interval_coverage(r, F, c);
    auto target = [](float from, float to, bool below, bool above) {
      RigTarget x;
      x.from = from, x.to = to, x.open_below = below, x.open_above = above;
      return x;
    };
    const RigTarget a = target(-200, 0, true, false), b = target(0, 100, false, false),
                    d = target(100, 300, false, true);
    EXPECT_DOUBLE_EQ(rig_target_weight(a, F), c[0]) << F;
    EXPECT_DOUBLE_EQ(rig_target_weight(b, F), c[1]) << F;
    EXPECT_DOUBLE_EQ(rig_target_weight(d, F), c[2]) << F;
  }
}

// Morph targets alone (no joint) against the animator, one FAP at a time over its rules' borders.
TEST(Rig, TargetsFollowTheirRulesWithinTheTolerance) {
  const Head& h = head("builtin:2000");
  const Rig& rig = h.rig;
  ASSERT_GT(rig.targets.size(), 60u);
  RuleSet local = h.rules;  // the local rules alone, no contact
  std::erase_if(local.rules, [](const Rule& r) { return r.stage != RuleStage::local; });
  local.lip_contact = {};
  local.lid_contact = {};
  local.joints = {};
  const Animator animator(h.model.mesh, local);
  const std::size_t nv = animator.vertex_count();
  std::vector<float> out(3 * nv), w(rig.targets.size());
  std::vector<Eigen::Quaternionf> q(rig.joints.size());
  double worst = 0;
  int checked = 0;
  for (int fap = 3; fap <= kFapCount; ++fap) {
    const auto range = exact_range(local.rules, fap);
    if (!std::isfinite(range[0]) && !std::isfinite(range[1])) continue;
    for (double f : {-1.0, -0.5, 0.5, 1.0, 1.5}) {
      FapValues v{};
      v[std::size_t(fap)] = f * (f < 0 ? -range[0] : range[1]);
      if (v[std::size_t(fap)] == 0) continue;
      animator.animate(v, out);
      rig.pose(v, w, q);
      MatrixX3d V = h.model.mesh.V;
      for (std::size_t t = 0; t < rig.targets.size(); ++t)
        for (std::size_t i = 0; i < rig.targets[t].vertices.size(); ++i)
          for (int c = 0; c < 3; ++c)
            V(rig.targets[t].vertices[i], c) += double(w[t]) * rig.targets[t].delta[3 * i + std::size_t(c)];
      for (std::size_t i = 0; i < nv; ++i)
        worst = std::max(worst, (V.row(Eigen::Index(i)).transpose() -
                                 Eigen::Vector3d(out[3 * i], out[3 * i + 1], out[3 * i + 2]))
                                    .norm());
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_LT(worst, 2 * rig.tolerance + 1e-6 * h.height) << "head heights: " << worst / h.height;
}

// The contacts on a stream: targets only where the lips meet (or a lid meets a ball), over the
// vertices the contacts move, weights in [-1, 1], every frame's correction held within the tolerance.
TEST(Rig, ContactTargetsHoldTheStreamsCorrections) {
  const Head& h = head("builtin:2000");
  ASSERT_FALSE(h.rules.lip_contact.empty());
  std::vector<FapValues> apart(20), pressed(40);
  for (std::size_t f = 0; f < apart.size(); ++f) {
    apart[f][3] = 15.0 * double(f);   // the jaw opens
    apart[f][4] = -10.0 * double(f);  // the upper lip rises
  }
  EXPECT_TRUE(contact_targets(h.rig, h.model.mesh, h.rules, apart).targets.empty());
  for (std::size_t f = 0; f < pressed.size(); ++f) {
    const double s = double(f % 10) / 9;
    pressed[f][4] = 250 * s;                      // the upper lip down onto the lower one
    pressed[f][5] = 200 * s * (f < 20 ? 1 : -1);  // the lower lip up onto it, then away
    pressed[f][3] = f >= 30 ? 120.0 : 0.0;        // with the jaw open a little
    pressed[f][12] = pressed[f][13] = -100 * s;   // the corners down
    pressed[f][48] = 20000.0 * s;                 // the head nodding
  }
  const RigStreamTargets t = contact_targets(h.rig, h.model.mesh, h.rules, pressed);
  ASSERT_FALSE(t.targets.empty());
  EXPECT_LE(t.targets.size(), pressed.size());
  ASSERT_EQ(t.weights.size(), t.targets.size() * pressed.size());
  EXPECT_GT(t.largest_correction, 10 * h.rig.tolerance);
  EXPECT_LE(t.largest_error, h.rig.tolerance);
  for (float w : t.weights) EXPECT_LE(std::abs(w), 1.0f + 1e-6f);
  std::set<std::uint32_t> lips;
  for (const auto& f : h.rules.lip_contact.followers) lips.insert(std::uint32_t(f.vertex));
  for (const auto& lid : make_eyeball_contact(h.model.mesh, h.rules.rules).lids)
    lips.insert(std::uint32_t(lid.vertex));
  for (const RigTarget& target : t.targets) {
    EXPECT_EQ(target.fap, 0);
    EXPECT_EQ(target.delta.size(), 3 * target.vertices.size());
    for (std::uint32_t v : target.vertices)
      EXPECT_TRUE(lips.count(v)) << target.name << " moves vertex " << v;
  }
  // Frames where no lip is pressed weigh nothing.
  for (std::size_t f = 0; f < pressed.size(); f += 10)
    for (std::size_t k = 0; k < t.targets.size(); ++k)
      EXPECT_EQ(t.weights[f * t.targets.size() + k], 0.0f) << f;
}

// ---- the file, evaluated as glTF defines it ----------------------------------------------

struct Evaluator {
  testing::GltfAsset asset;
  std::vector<float> neutral;                  // glTF vertices x 3
  std::vector<std::vector<float>> targets;     // dense deltas
  std::vector<float> times, weights;           // animation: weights per frame
  std::map<int, std::vector<float>> rotation;  // node -> quaternions per frame
  std::vector<std::uint32_t> skin_joints;
  std::vector<float> skin_weights, inverse_bind;
  std::vector<int> joints;  // skin joint -> node

  explicit Evaluator(const std::filesystem::path& file) : asset(testing::load_gltf(file)) {
    const auto& doc = asset.doc;
    const auto& prim = doc["meshes"][0]["primitives"][0];
    neutral = testing::accessor_floats(asset, prim["attributes"]["POSITION"]);
    for (const auto& t : prim["targets"]) targets.push_back(testing::accessor_floats(asset, t["POSITION"]));
    if (prim["attributes"].contains("JOINTS_0")) {
      skin_joints = testing::accessor_uints(asset, prim["attributes"]["JOINTS_0"]);
      skin_weights = testing::accessor_floats(asset, prim["attributes"]["WEIGHTS_0"]);
      inverse_bind = testing::accessor_floats(asset, doc["skins"][0]["inverseBindMatrices"]);
      for (const auto& j : doc["skins"][0]["joints"]) joints.push_back(j);
    }
    const auto& anim = doc["animations"][0];
    for (const auto& ch : anim["channels"]) {
      const auto& s = anim["samplers"][int(ch["sampler"])];
      times = testing::accessor_floats(asset, s["input"]);
      auto out = testing::accessor_floats(asset, s["output"]);
      if (ch["target"]["path"] == "weights")
        weights = std::move(out);
      else
        rotation[ch["target"]["node"]] = std::move(out);
    }
  }

  // Node n's global matrix at frame f: parents' first.
  Eigen::Matrix4d global(int node, std::size_t f) const {
    const auto& nodes = asset.doc["nodes"];
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    const auto& n = nodes[node];
    if (n.contains("translation"))
      for (int c = 0; c < 3; ++c) local(c, 3) = n["translation"][c];
    const auto r = rotation.find(node);
    if (r != rotation.end()) {
      const float* q = &r->second[4 * f];
      local.topLeftCorner<3, 3>() =
          Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
    }
    for (int p = 0; p < int(nodes.size()); ++p)
      if (nodes[p].contains("children"))
        for (const auto& c : nodes[p]["children"])
          if (int(c) == node) return global(p, f) * local;
    return local;
  }

  // Vertex positions at frame f: morph, then skin.
  std::vector<Eigen::Vector3d> frame(std::size_t f) const {
    const std::size_t nv = neutral.size() / 3, T = targets.size();
    std::vector<Eigen::Vector3d> p(nv);
    for (std::size_t v = 0; v < nv; ++v) {
      Eigen::Vector3d x(neutral[3 * v], neutral[3 * v + 1], neutral[3 * v + 2]);
      for (std::size_t t = 0; t < T; ++t) {
        const double w = weights[f * T + t];
        if (w != 0) x += w * Eigen::Vector3d(targets[t][3 * v], targets[t][3 * v + 1], targets[t][3 * v + 2]);
      }
      p[v] = x;
    }
    if (joints.empty()) return p;
    std::vector<Eigen::Matrix4d> M(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j)
      M[j] = global(joints[j], f) * Eigen::Map<const Eigen::Matrix4f>(&inverse_bind[16 * j]).cast<double>();
    for (std::size_t v = 0; v < nv; ++v) {
      Eigen::Matrix4d S = Eigen::Matrix4d::Zero();
      for (int k = 0; k < 4; ++k) S += double(skin_weights[4 * v + k]) * M[skin_joints[4 * v + k]];
      p[v] = (S * p[v].homogeneous()).head<3>();
    }
    return p;
  }
};

std::vector<FapValues> decode(const std::filesystem::path& file, std::vector<float>& times) {
  Diagnostics d;
  auto stream = open_fap_stream(build_plugins(), file, FapReadOptions{}, d);
  EXPECT_TRUE(stream) << stream.error().message;
  FapDecoder decoder(builtin_high_level_tables(), {});
  std::vector<FapValues> out;
  FapFrame frame;
  FapValues values{};
  while (*stream->reader->next(frame)) {
    decoder.push(frame, values);
    out.push_back(values);
    times.push_back(static_cast<float>(frame.time_s));
  }
  return out;
}

// Compared per kind of vertex: moved by morph targets alone or rigidly with the head (exact up to
// the targets' tolerance); turned by a rigid part with weight 1 (the jaw and the eyeballs: glTF
// turns the morphed position, the animator adds local displacements after the turn); blended
// between joints (the neck, the jaw's fall-off: w R + (1 - w) I against a turn by w times the
// angle). The animator runs with lip and eyeball contact, which the file carries as targets of
// the stream's own; how far the contacts move the skin is measured too, so that the comparison is
// known to include them. The figures are those of docs/rig.md.
TEST(Rig, TheFileEvaluatedAsGltfGivesTheAnimatorsFrames) {
  FAE_REQUIRE_CORPUS();
  const Head& h = head("builtin:10000");
  RuleSet no_contact = h.rules;
  no_contact.lip_contact = {};
  AnimatorOptions no_eyeballs;
  no_eyeballs.eyeball_contact = false;
  const Animator animator(h.model.mesh, h.rules), without(h.model.mesh, no_contact, no_eyeballs);
  const std::size_t nv = animator.vertex_count();
  std::vector<int> kind(nv);
  int counted[3] = {0, 0, 0};
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& w = h.rig.skin_weights[v];
    const auto& j = h.rig.skin_joints[v];
    kind[v] = w[0] < 1 ? 2 : (j[0] == 0 || h.rig.joints[j[0]].name == "head") ? 0 : 1;
    ++counted[kind[v]];
  }
  EXPECT_GT(counted[0], 5000);
  EXPECT_GT(counted[1], 300);  // the eyeballs and what the jaw carries whole
  EXPECT_GT(counted[2], 100);  // the neck, the jaw's fall-off

  testing::TempDir dir;
  double worst[3] = {0, 0, 0}, contact = 0;
  int guarded = 0;
  std::size_t frames = 0;
  for (const char* name : {"xface-test.fap", "vreng-jag.fap"}) {
    RigAnimation a;
    a.name = name;
    a.values = decode(testing::corpus_dir() / "fap" / name, a.times);
    ASSERT_GT(a.values.size(), 10u);
    const std::vector<FapValues> sent = a.values;
    std::vector<float> scratch(3 * nv);
    for (FapValues& v : a.values) guarded += animator.animate(FapValues(v), scratch, &v);  // as decode
    RigFileOptions o;
    o.file = dir.path() / (std::string(name) + ".glb");
    a.stream_targets = contact_targets(h.rig, h.model.mesh, h.rules, a.values);
    EXPECT_FALSE(a.stream_targets.targets.empty()) << name;
    EXPECT_LE(a.stream_targets.largest_error, h.rig.tolerance) << name;
    auto report = write_rig(h.rig, h.model.mesh, o, &a);
    ASSERT_TRUE(report) << report.error().message;
    const Evaluator e(o.file);
    ASSERT_TRUE(e.asset.problems.empty()) << e.asset.problems.front();
    ASSERT_EQ(e.times.size(), a.values.size());
    std::vector<float> out(3 * nv), no_lip_contact(3 * nv);
    for (std::size_t f = 0; f < a.values.size(); ++f, ++frames) {
      animator.animate(sent[f], out);
      without.pose(a.values[f], no_lip_contact);
      const auto p = e.frame(f);
      for (std::size_t v = 0; v < nv; ++v) {
        const Eigen::Vector3d fae(out[3 * v], out[3 * v + 1], out[3 * v + 2]);
        worst[kind[v]] = std::max(worst[kind[v]], (p[v] - fae).norm() / h.height);
        contact = std::max(contact, (Eigen::Vector3d(no_lip_contact[3 * v], no_lip_contact[3 * v + 1],
                                                     no_lip_contact[3 * v + 2]) -
                                     fae)
                                            .norm() /
                                        h.height);
      }
    }
  }
  std::printf(
      "%zu frames (the fold guard drew back %d), in head heights: morph targets and rigid head %.3g, "
      "rigid parts %.3g, blended %.3g; the contacts move %.3g\n",
      frames, guarded, worst[0], worst[1], worst[2], contact);
  EXPECT_GT(contact, 1e-3);  // the contacts move the skin on these streams: the comparison holds them
  EXPECT_LT(worst[0], 1e-4);
  EXPECT_LT(worst[1], 1e-2);
  EXPECT_LT(worst[2], 1.2e-2);
}

}  // namespace
}  // namespace fae
