// Rules made anew on calibrated heads (the calibration block followed by rule generation and
// the animator): the pipeline of docs/architecture.md across three stages.
#include <gtest/gtest.h>

#include "fae/animation/animator.hpp"
#include "fae/calibration/calibration.hpp"
#include "fae/calibration/calibration_targets.hpp"
#include "fae/core/builtin_plugins.hpp"
#include "fae/core/registry.hpp"
#include "fae/model/quad_head.hpp"
#include "fae/rules/rule_generation.hpp"
#include "fae/rules/sound_mesh.hpp"

namespace fae {
namespace {

const Registry& registry() { return build_plugins(); }

CalibrationOptions options() {
  CalibrationOptions o;
  auto r = use_kernels(o, registry(), std::vector<std::string>{"wu_c4", "wu_c2"});
  EXPECT_TRUE(r) << (r ? "" : r.error().message);
  return o;
}

Fdp target(const std::string& name) {
  auto t = builtin_calibration_target(name);
  EXPECT_TRUE(t) << (t ? "" : t.error().message);
  return t ? t->fdp : Fdp{};
}

// Faces of `model` folded (fae/rules/sound_mesh.hpp: a face whose normal opposes its neighbours',
// as the Simple suite counts them) by FAP `values` under `rules`.
int folds_under(const FaceModel& model, const RuleSet& rules, const FapValues& values) {
  const Animator animator(model.mesh, rules);
  std::vector<float> out(animator.vertex_count() * 3);
  animator.animate(values, out);
  MatrixX3d P(static_cast<Eigen::Index>(animator.vertex_count()), 3);
  for (Eigen::Index v = 0; v < P.rows(); ++v)
    for (int k = 0; k < 3; ++k) P(v, k) = out[static_cast<std::size_t>(3 * v + k)];
  std::vector<int> faces(static_cast<std::size_t>(model.mesh.F.rows()));
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = static_cast<int>(f);
  return SoundMesh(model.mesh).folds(P, faces);
}

// Rules made anew on a reshaped head carry the jaw together with the lower lip: the quad head
// calibrated to `extreme`, its jaw wide open (314) and its lower lip's middle sent down (58 at
// -367, a frame of the xface corpus files) once turned a face at the chin over (held back then by
// joint limits, now by weights whose reach carries each FAP: docs/weighting.md).
TEST(Calibration, RulesMadeAnewCarryTheJawWithTheLowerLip) {
  auto quad = quad_head_model();
  ASSERT_TRUE(quad) << quad.error().message;
  auto r = calibrate(*quad, target("extreme"), options());
  ASSERT_TRUE(r) << r.error().message;
  Diagnostics diag;
  auto rules = generate_rules(r->model, registry(), RuleOptions{}, diag);
  ASSERT_TRUE(rules) << rules.error().message;
  FapValues values{};
  values[3] = 314;
  values[58] = -367;
  EXPECT_EQ(folds_under(r->model, *rules, values), 0);
}

// Three FAPs of different feature-point groups that move one face together (the right lower lid's
// close, the right inner brow's raise and the brow's squeeze, at the inner corner of the eye): on
// the quad head reshaped to the broad one they once folded that face together and not in pairs
// (values of vreng-jag.fap, frame 45).
TEST(Calibration, RulesMadeAnewCarryThreeFapsThatMoveOneFace) {
  auto quad = quad_head_model();
  ASSERT_TRUE(quad) << quad.error().message;
  auto r = calibrate(*quad, target("broad"), options());
  ASSERT_TRUE(r) << r.error().message;
  Diagnostics diag;
  auto rules = generate_rules(r->model, registry(), RuleOptions{}, diag);
  ASSERT_TRUE(rules) << rules.error().message;
  FapValues values{};
  values[20] = 531;
  values[32] = -254;
  values[38] = 213;
  EXPECT_EQ(folds_under(r->model, *rules, values), 0);
}

}  // namespace
}  // namespace fae
