// translate_axis: the feature point moves by exactly F * FAPU along the FAP's axis in the
// direction of its positive motion, weighted vertices by w * F * FAPU, vertices outside the
// domain not at all; errors name what is wrong.
#include <gtest/gtest.h>

#include "movement_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_translate_axis();

namespace {

using namespace movement_testing;

std::unique_ptr<Movement> plugin() { return make(builtin_descriptor_translate_axis()); }

TEST(TranslateAxis, Descriptor) {
  const PluginDescriptor& d = builtin_descriptor_translate_axis();
  EXPECT_EQ(d.kind, PluginKind::movement);
  EXPECT_STREQ(d.id, "translate_axis");
  ASSERT_NE(plugin(), nullptr);
}

// Lips, jaw thrust and shift, eyeball thrust, cheek puff, tongue, nose and ears.
TEST(TranslateAxis, FeaturePointMovesByExactlyTheValueAlongTheAxis) {
  for (int fap : {4, 5, 6, 7, 12, 14, 15, 16, 27, 28, 39, 40, 43, 44, 45, 46, 51, 53, 61, 63, 64, 65, 68}) {
    SCOPED_TRACE("FAP " + std::to_string(fap));
    const Case c = head_case(fap);
    const FapInfo& info = fap_info(fap);
    auto rule = plugin()->generate(c.input());
    ASSERT_TRUE(rule) << rule.error().message;
    EXPECT_EQ(rule->kind, RuleKind::displacement);
    EXPECT_EQ(rule->stage, RuleStage::local);
    EXPECT_EQ(rule->intervals(), 2);
    const int fv = c.model->vertex_of(info.feature_point);
    const double unit = c.fapu.unit(info.unit);
    const Eigen::Vector3d dir = info.sign() * Eigen::Vector3d::Unit(info.axis());
    for (double F : {-700.0, -37.5, 1.0, 250.0, 1.5 * info.default_range_fapu()}) {
      const MatrixX3d V = applied(*rule, F, c.model->mesh.V);
      const Eigen::Vector3d moved = (V.row(fv) - c.model->mesh.V.row(fv)).transpose();
      EXPECT_LE((moved - F * unit * dir).norm(), 1e-3 * unit) << "F = " << F;
    }
  }
}

TEST(TranslateAxis, PositiveMotionFollowsTheTable) {
  // 6 stretch_l_cornerlip: left = +x; 7: right = -x; 4 lower_t_midlip: down = -y; 16: forward = +z.
  const std::pair<int, Eigen::Vector3d> expected[] = {
      {6, {1, 0, 0}}, {7, {-1, 0, 0}}, {4, {0, -1, 0}}, {5, {0, 1, 0}}, {16, {0, 0, 1}}};
  for (const auto& [fap, dir] : expected) {
    const Case c = head_case(fap);
    auto rule = plugin()->generate(c.input());
    ASSERT_TRUE(rule) << rule.error().message;
    const int fv = c.model->vertex_of(fap_info(fap).feature_point);
    const MatrixX3d V = applied(*rule, 100, c.model->mesh.V);
    const Eigen::Vector3d moved = (V.row(fv) - c.model->mesh.V.row(fv)).transpose();
    EXPECT_GT(moved.dot(dir), 0.99 * moved.norm()) << "FAP " << fap;
  }
}

TEST(TranslateAxis, WeightsScaleAndOtherVerticesStay) {
  Case c = head_case(53);
  for (std::size_t i = 0; i < c.weights.size(); ++i) c.weights[i] = static_cast<float>((i % 5) / 4.0);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const double F = 321, unit = c.fapu.unit(FapuKind::mw);
  const MatrixX3d& V0 = c.model->mesh.V;
  const MatrixX3d V = applied(*rule, F, V0);
  std::vector<char> in(static_cast<std::size_t>(V0.rows()), 0);
  for (std::size_t i = 0; i < c.domain.size(); ++i) {
    const int v = c.domain[i];
    in[static_cast<std::size_t>(v)] = 1;
    const Eigen::Vector3d d = (V.row(v) - V0.row(v)).transpose();
    EXPECT_NEAR(d.x(), c.weights[i] * F * unit, 1e-3 * unit) << "vertex " << v;  // 53: left = +x
    EXPECT_EQ(d.y(), 0);
    EXPECT_EQ(d.z(), 0);
  }
  for (Eigen::Index v = 0; v < V0.rows(); ++v) {
    if (!in[static_cast<std::size_t>(v)]) {
      ASSERT_EQ(V.row(v), V0.row(v)) << "vertex " << v;
    }
  }
}

TEST(TranslateAxis, HandMadeMeshMovesLinearly) {
  // A small grid with 2.1 at a corner: FAP 14 thrust_jaw (MNS, forward = +z).
  Mesh grid = height_field([](double, double) { return 0.0; }, 0, 1, 0, 1, 3, 3);
  FaceModel model = model_of(grid, {{{2, 1}, 0}});
  Fapu fapu;
  fapu.mns0 = 20.48;  // MNS = 0.02
  const Case c = model_case(model, 14, {0, 1, 4}, Eigen::Vector3d::Zero(), &fapu);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  for (double F : {-50.0, 10.0, 1000.0}) {
    const MatrixX3d V = applied(*rule, F, model.mesh.V);
    for (int v : {0, 1, 4}) EXPECT_NEAR(V(v, 2), F * 0.02, 1e-6) << v;
    EXPECT_EQ(V.row(2), model.mesh.V.row(2));
  }
}

TEST(TranslateAxis, Errors) {
  {  // a rotation FAP has no translation axis
    const Case c = head_case(23);
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAP 23 yaw_l_eyeball")) << rule.error().message;
    EXPECT_TRUE(has(rule.error().message, "no translation axis")) << rule.error().message;
  }
  {  // dilation: positive motion "growing"
    const Case c = head_case(29);
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "growing")) << rule.error().message;
  }
  {
    Case c = head_case(4);
    c.weights.pop_back();
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "weights")) << rule.error().message;
  }
  {
    Case c = head_case(4);
    c.weights[3] = 1.5f;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "domain entry 3")) << rule.error().message;
    EXPECT_TRUE(has(rule.error().message, "not in [0, 1]")) << rule.error().message;
  }
  {
    Case c = head_case(4);
    c.weights[0] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(plugin()->generate(c.input()));
  }
  {
    Case c = head_case(4);
    c.domain[1] = -2;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "vertex -2 is not in the mesh")) << rule.error().message;
  }
  {
    Case c = head_case(4);
    c.domain[1] = c.domain[0];
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "listed twice")) << rule.error().message;
  }
  {
    Case c = head_case(4);
    c.fapu.mns0 = 0;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAPU MNS")) << rule.error().message;
    c.fapu.mns0 = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(plugin()->generate(c.input()));
  }
}

}  // namespace
}  // namespace fae
