// The animator against the plain reference, rules held beyond their sound range, lip and lid
// contact, the lids an eyeball thrust carries, weight families, the midline and joint limits.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "fae/animation/animator.hpp"
#include "fae/core/builtin_plugins.hpp"
#include "fae/core/registry.hpp"
#include "fae/core/working_range.hpp"
#include "fae/model/model_source.hpp"
#include "fae/model/semantics.hpp"
#include "fae/rules/fold_certificate.hpp"
#include "fae/rules/rule.hpp"
#include "fae/rules/rule_generation.hpp"
#include "fae/rules/sound_mesh.hpp"
#include "grid.hpp"

namespace fae {
namespace {

struct Built {
  FaceModel model;
  RuleSet rules;
};

const Built& head(bool lip_contact = true) {
  static const auto make = [](bool contact) {
    const Registry& registry = build_plugins();
    Diagnostics diag;
    auto model = load_model_source("builtin:2000", diag);
    EXPECT_TRUE(model) << model.error().message;
    RuleOptions options;
    options.lip_contact = contact;
    auto rules = generate_rules(*model, registry, options, diag);
    EXPECT_TRUE(rules) << rules.error().message;
    return Built{std::move(*model), std::move(*rules)};
  };
  if (lip_contact) {
    static const Built with = make(true);
    return with;
  }
  static const Built without = make(false);
  return without;
}

// The quad head with every option at its default.
const Built& quad_head() {
  static const Built built = [] {
    Diagnostics diag;
    auto model = load_model_source("quad", diag);
    EXPECT_TRUE(model) << model.error().message;
    auto rules = generate_rules(*model, build_plugins(), RuleOptions{}, diag);
    EXPECT_TRUE(rules) << rules.error().message;
    return Built{std::move(*model), std::move(*rules)};
  }();
  return built;
}

Eigen::Vector3d at(const std::vector<float>& p, int v) {
  return {p[std::size_t(v) * 3], p[std::size_t(v) * 3 + 1], p[std::size_t(v) * 3 + 2]};
}

TEST(Animator, MatchesTheReferenceOnRandomFrames) {
  const Built& b = head();
  const Animator animator(b.model.mesh, b.rules);
  std::vector<float> out(animator.vertex_count() * 3);
  std::mt19937 rng(7);
  const double scale = b.rules.fapu.es0;
  for (int frame = 0; frame < 20; ++frame) {
    FapValues values{};
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      if (n >= 48 && n <= 50) continue;  // one head turn a frame (fused turns compose, see below)
      std::uniform_real_distribution<double> u(-0.3, 0.3);
      values[std::size_t(n)] = std::round(u(rng) * fap_info(n).default_range_fapu());
      if (fap_info(n).direction == Direction::unidirectional)
        values[std::size_t(n)] = std::abs(values[std::size_t(n)]);
    }
    values[std::size_t(48 + frame % 3)] = (frame % 2 ? 1 : -1) * 0.2 * fap_info(48).default_range_fapu();
    FapValues adjusted{};
    animator.animate(values, out, &adjusted);  // the fold guard may draw these frames back
    const MatrixX3d want = animate_reference(b.model.mesh, b.rules, adjusted);
    double worst = 0;
    for (Eigen::Index v = 0; v < want.rows(); ++v)
      worst = std::max(worst, (at(out, int(v)) - want.row(v).transpose()).norm());
    EXPECT_LT(worst / scale, 1e-4) << "frame " << frame;
  }
}

// A flat n x n grid in z = 0, unit spacing, vertex j * n + i at (i, j), two faces a square
// facing +z (fae/testing's grid).
Mesh flat_grid(int n) { return testing::grid(n - 1, n - 1); }

// A flat 3 x 3 grid, unit spacing; a rule moves the centre vertex along +x at one unit per
// FAP unit. Held outside [-0.95, 0.95], it does there what it did at the limit; within, what it
// did before.
TEST(HoldOutside, KeepsTheEffectAtTheLimit) {
  const Mesh grid = flat_grid(3);
  Rule r;
  r.fap = 3;
  r.borders = {-10, 0, 10};
  r.vertices = {4};
  r.table = {1, 0, 0, 1, 0, 0};
  const std::array<double, 2> range{-0.95, 0.95};
  Rule held = r;
  hold_outside(held, float(range[0]), float(range[1]));
  EXPECT_FLOAT_EQ(held.high, float(range[1]));
  for (double F : {-5.0, -0.5, 0.25, 0.8, 3.0, 50.0}) {
    MatrixX3d a = grid.V, want = grid.V;
    apply_rule_reference(held, F, a);
    apply_rule_reference(r, std::clamp(F, range[0], range[1]), want);
    EXPECT_NEAR(a(4, 0), want(4, 0), 1e-6) << "F = " << F;
  }
  // A limit beyond the outer borders (whose intervals extend to infinity) holds too.
  Rule far = r;
  hold_outside(far, -25.0f, 20.0f);
  for (double F : {-60.0, -25.0, -12.0, 15.0, 20.0, 50.0}) {
    MatrixX3d a = grid.V, want = grid.V;
    apply_rule_reference(far, F, a);
    apply_rule_reference(r, std::clamp(F, -25.0, 20.0), want);
    EXPECT_NEAR(a(4, 0), want(4, 0), 1e-6) << "F = " << F;
  }
}

// Two rules of one FAP joined at 0: below it the first's effect, above it the second's, each
// with its own borders, vertices and entries; a vertex only one of them moves stays still on
// the other side; rotations alike.
TEST(JoinSides, EachSideIsItsRulesEffect) {
  const Mesh grid = flat_grid(3);
  Rule below;
  below.fap = 31;
  below.borders = {-20, -5, 0, 8};
  below.vertices = {4, 1};
  below.table = {1, 0, 0, 2, 0, 0, 9, 9, 9,   // vertex 4
                 0, 1, 0, 0, 3, 0, 9, 9, 9};  // vertex 1
  below.low = -12;
  below.high = 8;
  Rule above;
  above.fap = 31;
  above.borders = {-1, 0, 3, 30};
  above.vertices = {7, 4};
  above.table = {7, 7, 7, 0, 0, 1, 0, 0, 4,   // vertex 7
                 7, 7, 7, 1, 1, 0, 2, 0, 0};  // vertex 4
  above.low = -1;
  above.high = 25;
  const Rule joined = join_sides(below, above);
  EXPECT_EQ(joined.borders, (std::vector<float>{-20, -5, 0, 3, 30}));
  EXPECT_FLOAT_EQ(joined.low, -12);
  EXPECT_FLOAT_EQ(joined.high, 25);
  for (double F : {-40.0, -20.0, -7.0, -2.0, 0.0, 1.5, 3.0, 10.0, 45.0}) {
    MatrixX3d got = grid.V, want = grid.V;
    apply_rule_reference(joined, F, got);
    apply_rule_reference(F < 0 ? below : above, F, want);
    EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-9) << "F = " << F;
  }
  Rule turn_below = below, turn_above = above;
  for (Rule* r : {&turn_below, &turn_above}) {
    r->kind = RuleKind::rotation;
    r->axis = Eigen::Vector3f(0, 0, 1);
    r->pivot = Eigen::Vector3f(1, 1, 0);
    r->table.resize(r->vertices.size() * static_cast<std::size_t>(r->intervals()));
    for (std::size_t i = 0; i < r->table.size(); ++i) r->table[i] = 0.01f * static_cast<float>(i + 1);
  }
  const Rule turn = join_sides(turn_below, turn_above);
  for (double F : {-30.0, -6.0, 2.0, 12.0}) {
    MatrixX3d got = grid.V, want = grid.V;
    apply_rule_reference(turn, F, got);
    apply_rule_reference(F < 0 ? turn_below : turn_above, F, want);
    EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-6) << "turn, F = " << F;
  }
}

// A FAP's exact range is where every one of its rules is exact: the intersection.
TEST(ExactRange, IsTheIntersectionOverTheFapsRules) {
  std::vector<Rule> rules(3);
  rules[0].fap = 19, rules[0].low = -100, rules[0].high = 80;
  rules[1].fap = 19, rules[1].low = -60, rules[1].high = 120;
  rules[2].fap = 21, rules[2].low = -5, rules[2].high = 5;
  EXPECT_EQ(exact_range(rules, 19), (std::array<double, 2>{-60, 80}));
  EXPECT_EQ(exact_range(rules, 21), (std::array<double, 2>{-5, 5}));
  const auto none = exact_range(rules, 20);
  EXPECT_TRUE(std::isinf(none[0]) && none[0] < 0 && std::isinf(none[1]) && none[1] > 0);
}

// Every rule does exactly what its movement does over the FAP's working range (the translations:
// their exact range holds it) and holds beyond, at most twice the working range out.
TEST(GeneratedRules, ExactOverTheWorkingRangeHeldBeyond) {
  const Built& b = head();
  for (const Rule& r : b.rules.rules) {
    ASSERT_LE(r.low, 0.0f);
    ASSERT_GE(r.high, 0.0f);
    const WorkingRange& range = working_range(r.fap);
    const FapRule* fr = fap_rule(r.fap);
    if (fr && std::string(fr->movement) == "translate_axis" &&
        b.model.fap[std::size_t(r.fap)].movement.empty()) {
      EXPECT_LE(r.low, range.low) << "FAP " << r.fap;
      EXPECT_GE(r.high, range.high) << "FAP " << r.fap;
    }
    EXPECT_LE(r.high, std::max(2 * range.high, 0.0) + 1e-3) << "FAP " << r.fap;
    EXPECT_GE(r.low, std::min(2 * range.low, 0.0) - 1e-3) << "FAP " << r.fap;
    const double R = fap_info(r.fap).default_range_fapu();
    for (double limit : {double(r.low), double(r.high)}) {
      MatrixX3d edge = b.model.mesh.V, beyond = b.model.mesh.V;
      apply_rule_reference(r, limit, edge);
      apply_rule_reference(r, limit < 0 ? std::min(-5 * R, 2 * limit) : std::max(5 * R, 2 * limit), beyond);
      EXPECT_LT((edge - beyond).cwiseAbs().maxCoeff(), 1e-9) << "FAP " << r.fap << " beyond " << limit;
    }
  }
}

// The certificate reported per FAP is the certifier's on the FAP's rule as the movement made it,
// searched over twice its working range (fae/rules/fold_certificate.hpp), and the rule holds at
// its ends: exact up to there, its effect kept beyond; where it ends inside the search, a face
// or the neighbour test ends it.
TEST(GeneratedRules, HoldWhereTheirCertificateEnds) {
  const Built& b = head();
  std::array<int, kFapCount + 1> checked{};
  for (const Rule& r : b.rules.rules) {
    const WorkingRange& range = working_range(r.fap);
    const CertifiedRange& c = b.rules.certified[static_cast<std::size_t>(r.fap)];
    EXPECT_LE(c.low, 0) << "FAP " << r.fap;
    EXPECT_GE(c.high, 0) << "FAP " << r.fap;
    EXPECT_GE(c.low, 2 * range.low - 1e-9) << "FAP " << r.fap;
    EXPECT_LE(c.high, 2 * range.high + 1e-9) << "FAP " << r.fap;
    // The rule is exact no further than its certificate (less only where its movement's own law
    // ends first: the jaw at the bottom of its circle).
    EXPECT_GE(r.low, static_cast<float>(c.low) - 1e-3f) << "FAP " << r.fap;
    EXPECT_LE(r.high, static_cast<float>(c.high) + 1e-3f) << "FAP " << r.fap;
    if (c.high < 2 * range.high) {
      EXPECT_TRUE(c.face_high >= 0 || c.neighbour_high) << "FAP " << r.fap;
    }
    if (c.low > 2 * range.low) {
      EXPECT_TRUE(c.face_low >= 0 || c.neighbour_low) << "FAP " << r.fap;
    }
    EXPECT_LT(c.face_high, b.model.mesh.F.rows());
    ++checked[static_cast<std::size_t>(r.fap)];
  }
  EXPECT_GT(checked[31], 0);
}

// No FAP alone stretches an edge past 1 + 4 of its length at its working range's ends (the
// sweeps' bound), with the weighting whose inner brows did so at the midline before the reach took
// the bar into account (raised_cosine on builtin:10000: raise_l_i_eyebrow 4.03 at 556, raise_r_i
// 4.05 at -450; rule_generation.cpp, kAloneStrainBar), its exact ranges where they were.
TEST(GeneratedRules, NoFapAloneStretchesAnEdgePastTheSweepsBound) {
  const Registry& registry = build_plugins();
  Diagnostics diag;
  auto model = load_model_source("builtin:10000", diag);
  ASSERT_TRUE(model) << model.error().message;
  RuleOptions options;
  options.weighting = "raised_cosine";
  auto rules = generate_rules(*model, registry, options, diag);
  ASSERT_TRUE(rules) << rules.error().message;
  const Mesh& mesh = model->mesh;
  for (const Rule& r : rules->rules) {
    if (r.stage == RuleStage::head) continue;
    const WorkingRange& range = working_range(r.fap);
    for (double end : {std::max<double>(range.low, r.low), std::min<double>(range.high, r.high)}) {
      if (end == 0) continue;
      MatrixX3d P = mesh.V;
      apply_rule_reference(r, end, P);
      double worst = 0;
      for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
        for (int k = 0; k < 3; ++k) {
          const int a = mesh.F(f, k), c = mesh.F(f, (k + 1) % 3);
          const double l0 = (mesh.V.row(a) - mesh.V.row(c)).norm();
          if (l0 > 0) worst = std::max(worst, (P.row(a) - P.row(c)).norm() / l0 - 1);
        }
      EXPECT_LE(worst, 4.0) << "FAP " << r.fap << " at " << end;
    }
  }
  for (int fap : {31, 32}) {  // the inner brows: exact over their working range still
    EXPECT_LE(exact_range(rules->rules, fap)[0], working_range(fap).low + 1e-3) << "FAP " << fap;
    EXPECT_GE(exact_range(rules->rules, fap)[1], working_range(fap).high - 1e-3) << "FAP " << fap;
  }
}

// A brow raised stretches the skin above the eye; lowered it presses it toward the eye's corners.
// Each side carries its own weights (docs/weighting.md, "Each side its own weights"), so the raise
// does not take the corners up with it as the weights the lowering needed would: the brows' raise
// is exact over 99% of its working range at least, and the outer corner 3.7 stays within a tenth of what
// raise_l_o_eyebrow asks of 4.5 there (with one set of weights for both ends, the raise was held
// at 0.45 of its range on this head).
TEST(GeneratedRules, ABrowRaisedLeavesTheEyesCornerWhereItIs) {
  const Built& b = head();
  for (int fap : {33, 34, 35, 36}) {
    const WorkingRange& range = working_range(fap);
    EXPECT_GE(exact_range(b.rules.rules, fap)[1], 0.99 * range.high) << "FAP " << fap;
  }
  const int corner = b.model.vertex_of({3, 7}), brow = b.model.vertex_of({4, 5});
  ASSERT_GE(corner, 0);
  MatrixX3d P = b.model.mesh.V;
  for (const Rule& r : b.rules.rules)
    if (r.fap == 35) apply_rule_reference(r, working_range(35).high, P);
  const double asked = (P.row(brow) - b.model.mesh.V.row(brow)).norm();
  EXPECT_GT(asked, 0);
  EXPECT_LT((P.row(corner) - b.model.mesh.V.row(corner)).norm(), 0.1 * asked);
}

// How far, in MNS, open_jaw at F (the rules alone) leaves the chin (2.1) from dropping F MNS.
double chin_drop_error(const FaceModel& model, const RuleSet& rules, double F) {
  MatrixX3d P = model.mesh.V;
  for (const Rule& r : rules.rules)
    if (r.fap == 3) apply_rule_reference(r, F, P);
  const int chin = model.vertex_of({2, 1});
  const double mns = rules.fapu.unit(FapuKind::mns);
  return std::abs((P(chin, 1) - model.mesh.V(chin, 1)) / mns + F);
}

// The jaw carries the lower lip, not the neck: where the head's mesh ends below the chin, nothing
// moves with open_jaw, and the jaw opens exactly over 85% of its working range at least (1.29
// times the corpus's furthest value; the band that carries the lower lip, carried in full down to
// the neck, moved the neck's cut with the chin, sheared the neck's front past 75 degrees and held
// the jaw at 0.65 of its range on this head; now the lip's faces beside the corners end it, at 0.91).
TEST(GeneratedRules, TheJawCarriesTheLowerLipNotTheNeck) {
  const Built& b = head();
  const int fap = 3;
  const WorkingRange& range = working_range(fap);
  EXPECT_GE(exact_range(b.rules.rules, fap)[1], 0.85 * range.high);
  EXPECT_LT(chin_drop_error(b.model, b.rules, 0.85 * range.high), 1e-3);
  const auto chin = b.model.feature_point({2, 1});
  ASSERT_TRUE(chin);
  const double lowest = b.model.mesh.V.col(1).minCoeff();
  ASSERT_LT(lowest, chin->y());
  MatrixX3d P = b.model.mesh.V;
  for (const Rule& r : b.rules.rules)
    if (r.fap == fap) apply_rule_reference(r, range.high, P);
  const int chin_vertex = b.model.vertex_of({2, 1});
  const double asked = (P.row(chin_vertex) - b.model.mesh.V.row(chin_vertex)).norm();
  EXPECT_GT(asked, 0);
  int cut = 0;
  for (Eigen::Index v = 0; v < P.rows(); ++v) {
    if (b.model.mesh.V(v, 1) > lowest + 0.02 * (chin->y() - lowest)) continue;
    ++cut;
    EXPECT_LT((P.row(v) - b.model.mesh.V.row(v)).norm(), 0.01 * asked) << "vertex " << v;
  }
  EXPECT_GT(cut, 0);
}

// Where a mesh joins the lips short of the corners (builtin:40000 from about 19 mm out, by edges
// 1.5 to 2.5 mm long), the band that carries the lower lip fades before the joined upper lip:
// carried up to it, the joined faces folded with the jaw at 570 of the corpus's 713; now the jaw
// delivers the corpus's furthest value exactly.
TEST(GeneratedRules, TheJawOpensAsFarAsTheCorpusWhereTheLipsAreJoined) {
  Diagnostics diag;
  auto model = load_model_source("builtin:40000", diag);
  ASSERT_TRUE(model) << model.error().message;
  auto rules = generate_rules(*model, build_plugins(), RuleOptions{}, diag);
  ASSERT_TRUE(rules) << rules.error().message;
  EXPECT_GE(exact_range(rules->rules, 3)[1], working_range(3).corpus_high);
  EXPECT_LT(chin_drop_error(*model, *rules, working_range(3).corpus_high), 1e-3);
}

// The neck carries the head's turn: its weights are 1 from the chin up and 0 at the neck's cut,
// never fall going up, and rise no steeper than 1/(1 - kNeckRounding) of the mean slope (a
// smoothstep's 1.5 of it compressed the neck's back and front past the certificate's margin and
// held the head's pitch and roll at 0.83 to 0.93 of their working range on this head). Now roll
// and the head raised are exact over the whole working range and the head lowered over 0.9 of it.
TEST(GeneratedRules, TheNeckCarriesTheHeadsTurnOverItsWorkingRange) {
  const Built& b = head();
  const auto chin = b.model.feature_point({2, 1});
  ASSERT_TRUE(chin);
  const std::vector<int>& domain = b.model.fap[48].domain;
  ASSERT_FALSE(domain.empty());
  const std::vector<float> w = neck_falloff(b.model, domain);
  std::vector<std::pair<double, double>> by_height;
  for (std::size_t i = 0; i < domain.size(); ++i) by_height.emplace_back(b.model.mesh.V(domain[i], 1), w[i]);
  std::sort(by_height.begin(), by_height.end());
  const double low = by_height.front().first, length = chin->y() - low;
  ASSERT_GT(length, 0);
  EXPECT_EQ(by_height.front().second, 0.0);
  const double steepest = 1 / (1 - kNeckRounding) / length;
  for (std::size_t i = 1; i < by_height.size(); ++i) {
    const auto& [y0, w0] = by_height[i - 1];
    const auto& [y1, w1] = by_height[i];
    if (y1 >= chin->y()) {
      EXPECT_EQ(w1, 1.0f) << "at y " << y1;
    }
    EXPECT_GE(w1, w0 - 1e-6) << "at y " << y1;
    if (y1 - y0 > 1e-3 * length) {
      EXPECT_LE((w1 - w0) / (y1 - y0), steepest * (1 + 1e-4)) << "at y " << y1;
    }
  }
  // The head above the chin turns by exactly F * 1e-5 rad about the FAP's axis through the pivot
  // at those ends (the nose tip measured: far from the pivot, on the part that turns whole).
  const int nose = b.model.vertex_of({9, 3});
  ASSERT_GE(nose, 0);
  for (int fap : {48, 50}) {
    const WorkingRange& range = working_range(fap);
    const Rule* rule = nullptr;
    for (const Rule& r : b.rules.rules)
      if (r.fap == fap) rule = &r;
    ASSERT_NE(rule, nullptr);
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    axis[fap_info(fap).axis()] = 1;
    const Eigen::Vector3d pivot = rule->pivot.cast<double>(), p = b.model.mesh.V.row(nose).transpose();
    for (double F : {range.low, (fap == 48 ? 0.9 : 1.0) * range.high}) {
      MatrixX3d P = b.model.mesh.V;
      apply_rule_reference(*rule, F, P);
      const Eigen::Vector3d want = pivot + Eigen::AngleAxisd(F * kAngleUnitRad, axis) * (p - pivot);
      EXPECT_LT((P.row(nose).transpose() - want).norm(), 1e-4 * (p - pivot).norm())
          << "FAP " << fap << " at " << F;
    }
  }
}

// An upper lid opening turns each vertex of its skin by its weight's share of the margin's turn.
// Moving each one's y by its share, as closing does, took the skin near the top of the ball to the
// top of its circle early, where it crowded and its faces turned over: the opening was held at
// 0.39 of the working range on this head and 0.68 on quad. Now 3.1 and 3.2 rise by exactly F IRISD
// out to 0.75 of the working range's opening end, and no face folds.
TEST(GeneratedRules, TheUpperLidsOpenOverTheBall) {
  for (const Built* b : {&head(), &quad_head()}) {
    const double irisd = b->rules.fapu.unit(FapuKind::irisd);
    const SoundMesh sound(b->model.mesh);
    std::vector<int> faces(static_cast<std::size_t>(b->model.mesh.F.rows()));
    std::iota(faces.begin(), faces.end(), 0);
    for (int fap : {19, 20}) {
      const double F = 0.75 * working_range(fap).low;
      EXPECT_LE(exact_range(b->rules.rules, fap)[0], F) << "FAP " << fap;
      MatrixX3d P = b->model.mesh.V;
      for (const Rule& r : b->rules.rules)
        if (r.fap == fap) apply_rule_reference(r, F, P);
      const int v = b->model.vertex_of(fap_info(fap).feature_point);
      ASSERT_GE(v, 0);
      EXPECT_NEAR(P(v, 1) - b->model.mesh.V(v, 1), F * irisd * fap_info(fap).sign(), 1e-3 * irisd)
          << "FAP " << fap;
      EXPECT_EQ(sound.folds(P, faces), 0) << "FAP " << fap;
      EXPECT_EQ(sound.turned(P, faces), 0) << "FAP " << fap;
    }
  }
}

double lip_gap(const FaceModel& m, const std::vector<float>& p) {
  return at(p, m.vertex_of({2, 2})).y() - at(p, m.vertex_of({2, 3})).y();
}

TEST(LipContact, UpperLipStopsOnTheLowerOne) {
  const Built& b = head();
  const Animator animator(b.model.mesh, b.rules);
  std::vector<float> out(animator.vertex_count() * 3);
  const double g0 = std::min(
      0.0, b.model.mesh.V(b.model.vertex_of({2, 2}), 1) - b.model.mesh.V(b.model.vertex_of({2, 3}), 1));
  for (int fap : {4, 5, 8, 51}) {
    FapValues values{};
    values[std::size_t(fap)] = fap_info(fap).default_range_fapu();
    animator.animate(values, out);
    EXPECT_GE(lip_gap(b.model, out), g0 - 1e-4 * b.rules.fapu.mns0) << "FAP " << fap;
  }
  // Jaw open, lower lip raised by less than the opening: no contact, the rules act alone.
  const Built& free = head(false);
  const Animator alone(free.model.mesh, free.rules);
  std::vector<float> ref(out.size());
  FapValues open{};
  open[3] = 800;
  animator.animate(open, out);
  const double opening = lip_gap(b.model, out);
  EXPECT_GT(opening, 0.3 * b.rules.fapu.mns0);
  open[5] = 0.5 * opening / b.rules.fapu.mns0 * 1024;
  animator.animate(open, out);
  alone.animate(open, ref);
  EXPECT_EQ(out, ref);
  EXPECT_GT(lip_gap(b.model, out), 0.4 * opening);
}

TEST(EyeballThrust, CarriesTheLids) {
  const Built& b = head();
  const Animator animator(b.model.mesh, b.rules);
  std::vector<float> out(animator.vertex_count() * 3);
  FapValues values{};
  values[27] = 150;
  animator.animate(values, out);
  const int lid = b.model.vertex_of({3, 1});  // upper eyelid, left
  ASSERT_GE(lid, 0);
  EXPECT_GT(at(out, lid).z() - b.model.mesh.V(lid, 2), 0.25 * 150 * b.rules.fapu.es0 / 1024);
}

// A brow's raises sent together with one value move no vertex further than their feature
// points move (their weights share the strongest one instead of adding up); each alone leaves
// its siblings' feature points where they are.
TEST(WeightFamilies, ShareInsteadOfAddingUp) {
  const Built& b = head();
  RuleSet rules = b.rules;
  rules.joints = {};
  const Animator animator(b.model.mesh, rules);
  std::vector<float> out(animator.vertex_count() * 3);
  const double v = 20, move = v * b.rules.fapu.ens0 / 1024;
  FapValues together{};
  for (int fap : {31, 33, 35}) together[std::size_t(fap)] = v;
  animator.animate(together, out);
  double furthest = 0;
  for (std::size_t i = 0; i < animator.vertex_count(); ++i)
    furthest = std::max(furthest, double(out[i * 3 + 1]) - b.model.mesh.V(Eigen::Index(i), 1));
  EXPECT_LE(furthest, move * (1 + 1e-4));
  EXPECT_GT(furthest, move * (1 - 1e-4));
  for (int fap : {31, 33, 35}) {
    FapValues alone{};
    alone[std::size_t(fap)] = v;
    animator.animate(alone, out);
    for (int other : {31, 33, 35}) {
      if (other == fap) continue;
      const int p = b.model.vertex_of(fap_info(other).feature_point);
      EXPECT_NEAR(at(out, p).y(), b.model.mesh.V(p, 1), 1e-6) << "FAP " << fap << " at " << other;
    }
  }
}

// Two squeezes sent together push the skin between the brows from both sides: at their ends (and
// beyond, where the rules hold) no face between them folds or turns over (each alone takes that skin
// in by its reach, fae/rules/reach.hpp; together the joint limit of the pair draws them back where
// they would fold it, fae/rules/joint_limit.hpp).
TEST(Midline, SqueezesTogetherFoldNothing) {
  const Built& b = head();
  const Animator animator(b.model.mesh, b.rules);
  const SoundMesh sound(b.model.mesh);
  std::vector<int> faces(static_cast<std::size_t>(b.model.mesh.F.rows()));
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = static_cast<int>(f);
  std::vector<float> out(animator.vertex_count() * 3);
  for (double scale : {1.0, 2.0}) {
    FapValues both{};
    both[37] = both[38] = scale * working_range(37).high;
    animator.animate(both, out);
    MatrixX3d P(b.model.mesh.V.rows(), 3);
    for (Eigen::Index v = 0; v < P.rows(); ++v) P.row(v) = at(out, int(v)).transpose();
    EXPECT_EQ(sound.folds(P, faces), 0) << "at " << both[37];
    EXPECT_EQ(sound.turned(P, faces), 0) << "at " << both[37];
  }
}

double lid_gap(const FaceModel& m, const std::vector<float>& p) {
  return at(p, m.vertex_of({3, 1})).y() - at(p, m.vertex_of({3, 3})).y();
}

// The lids meet but do not cross; short of meeting, the contact does nothing.
TEST(LidContact, LidsMeetButDoNotCross) {
  const Built& b = head();
  ASSERT_EQ(b.rules.lid_contact.eyes.size(), 2u);
  const Animator animator(b.model.mesh, b.rules);
  RuleSet free = b.rules;
  free.lid_contact = {};
  const Animator alone(b.model.mesh, free);
  std::vector<float> out(animator.vertex_count() * 3), ref(out.size());
  FapValues shut{};
  shut[19] = 1080;
  shut[21] = 600;
  alone.animate(shut, ref);
  EXPECT_LT(lid_gap(b.model, ref), -0.1 * b.rules.fapu.irisd0);  // without it they cross
  animator.animate(shut, out);
  EXPECT_NEAR(lid_gap(b.model, out), 0.0, 1e-3 * b.rules.fapu.irisd0);
  FapValues half{};
  half[19] = 400;
  half[21] = 300;
  animator.animate(half, out);
  alone.animate(half, ref);
  EXPECT_EQ(out, ref);
}

// A pair beyond its ray's reach is drawn back along the ray; values on an axis are left alone.
TEST(JointLimits, DrawPairsBackAlongTheirRay) {
  JointLimits::Joint j;
  j.a = 31;
  j.b = 37;
  j.a_low = -100, j.a_high = 200, j.b_low = -50, j.b_high = 50;
  j.reach.fill(1.0f);
  j.reach[3 * JointLimits::kAngles + JointLimits::kAngles / 2] = 0.5f;  // quadrant ++, 45 degrees
  double a = 200, b = 50;
  JointLimits::apply(j, a, b);
  EXPECT_NEAR(a, 100, 1e-9);
  EXPECT_NEAR(b, 25, 1e-9);
  a = 80, b = 20;  // inside: (0.4, 0.4) of the ranges
  JointLimits::apply(j, a, b);
  EXPECT_EQ(a, 80);
  EXPECT_EQ(b, 20);
  a = 200, b = 0;
  JointLimits::apply(j, a, b);
  EXPECT_EQ(a, 200);
  a = -100, b = -50;  // quadrant --: reach 1
  JointLimits::apply(j, a, b);
  EXPECT_EQ(a, -100);
  EXPECT_EQ(b, -50);
}

// A triple beyond its reach along one of its octant's rays is drawn back onto it, whichever ray
// (not only the diagonal); inside every ray it is left alone; with one of the three at 0 the pairs
// decide.
TEST(JointLimits, DrawTriplesBackAlongEachOfTheirRays) {
  JointLimits::Triple t;
  t.fap = {32, 37, 38};
  t.low = {-100, -100, -100};
  t.high = {100, 100, 100};
  t.reach.fill(1.0f);
  const int octant = 3;  // 32 negative, 37 and 38 positive
  for (int k = 0; k < JointLimits::kDirections; ++k)
    t.reach[std::size_t(octant * JointLimits::kDirections + k)] = 0.3f;
  for (const auto& e : kTripleDirections) {
    double a = -80 * e[0], b = 80 * e[1], c = 80 * e[2];  // 0.8 of the way out along the ray
    JointLimits::apply(t, {&a, &b, &c});
    EXPECT_NEAR(a, -30 * e[0], 1e-5);  // (the reach is a float)
    EXPECT_NEAR(b, 30 * e[1], 1e-5);
    EXPECT_NEAR(c, 30 * e[2], 1e-5);
  }
  double a = -25, b = 20, c = 28;  // inside every ray's 0.3
  JointLimits::apply(t, {&a, &b, &c});
  EXPECT_EQ(a, -25);
  EXPECT_EQ(c, 28);
  a = -90, b = 90, c = 0;
  JointLimits::apply(t, {&a, &b, &c});
  EXPECT_EQ(a, -90);
  EXPECT_EQ(b, 90);
  a = 90, b = 90, c = 90;  // octant +++: reach 1
  JointLimits::apply(t, {&a, &b, &c});
  EXPECT_EQ(a, 90);
}

// How far the lid vertices (the lid FAPs' domains) are inside an eyeball, as the Simple suite
// measures it: below min(radius, neutral distance) from the ball's pivot, in radii.
double lid_depth(const FaceModel& model, const std::vector<float>& p) {
  double worst = 0;
  for (const char* name : {"eye_l", "eye_r"}) {
    const RigidPart* ball = model.rigid_part(name);
    if (!ball) continue;
    const double r = body_radius(model.mesh, *ball);
    for (int lid : {19, 20, 21, 22})
      for (int v : model.fap[std::size_t(lid)].domain) {
        const double allowed = std::min(r, (model.mesh.V.row(v).transpose() - ball->pivot).norm());
        worst = std::max(worst, (allowed - (at(p, v) - ball->pivot).norm()) / r);
      }
  }
  return worst;
}

// A frame of vreng-anger.fap (frame 20: the brows lowered and squeezed, the lips pressed) takes
// the upper lids into the eyeballs on the quad head with the rules alone (1.2% of a radius deep);
// eyeball contact puts them back on the balls, the skin elsewhere untouched. (On builtin:10000 no
// corpus frame does since its lowered brows move straight, docs/movements.md.)
TEST(EyeballContact, PutsLidsTakenIntoTheBallBackOnIt) {
  const Built& b = quad_head();
  FapValues values{};
  for (auto [n, v] : std::initializer_list<std::pair<int, double>>{{31, -136},
                                                                   {32, -162},
                                                                   {33, -221},
                                                                   {34, -269},
                                                                   {35, -72},
                                                                   {36, -108},
                                                                   {37, 76},
                                                                   {38, 45},
                                                                   {51, 35},
                                                                   {52, 88},
                                                                   {53, -57},
                                                                   {54, -34},
                                                                   {55, 35},
                                                                   {56, 35},
                                                                   {57, 71},
                                                                   {58, 124},
                                                                   {59, 88},
                                                                   {60, 53}})
    values[std::size_t(n)] = v;
  b.rules.joints.apply(values);
  b.rules.lid_contact.apply(values);
  const Animator with(b.model.mesh, b.rules, AnimatorOptions{true, false}),
      without(b.model.mesh, b.rules, AnimatorOptions{false, false});
  std::vector<float> p(with.vertex_count() * 3), q(p.size());
  with.pose(values, p);
  without.pose(values, q);
  EXPECT_GT(lid_depth(b.model, q), 0.01);
  EXPECT_LT(lid_depth(b.model, p), 1e-5);
  const EyeballContact contact = make_eyeball_contact(b.model.mesh, b.rules.rules);
  ASSERT_EQ(contact.balls.size(), 2u);
  std::vector<char> lid(with.vertex_count(), 0);
  for (const auto& l : contact.lids) lid[std::size_t(l.vertex)] = 1;
  int moved = 0;
  for (std::size_t v = 0; v < lid.size(); ++v) {
    const bool same = p[3 * v] == q[3 * v] && p[3 * v + 1] == q[3 * v + 1] && p[3 * v + 2] == q[3 * v + 2];
    if (!lid[v]) {
      EXPECT_TRUE(same) << "vertex " << v << " is no lid vertex";
    }
    moved += !same;
  }
  EXPECT_GT(moved, 0);
}

// The ball's centre moves with its thrust as the thrust's rule moves the ball.
TEST(EyeballContact, TheCentreFollowsTheThrust) {
  const Built& b = head();
  const EyeballContact contact = make_eyeball_contact(b.model.mesh, b.rules.rules);
  const RuleSet& rules = b.rules;
  const Animator alone(b.model.mesh, rules, AnimatorOptions{false, false});
  std::vector<float> p(alone.vertex_count() * 3);
  for (const auto& ball : contact.balls) {
    ASSERT_NE(ball.thrust, 0);
    const Rule* turn = nullptr;
    for (const Rule& r : rules.rules)
      if (r.fap == (ball.thrust == 27 ? 23 : 24)) turn = &r;
    ASSERT_NE(turn, nullptr);
    const int v = turn->vertices.front();  // a vertex of the ball
    for (double F : {-120.0, 60.0, 150.0}) {
      FapValues values{};
      values[std::size_t(ball.thrust)] = F;
      alone.pose(values, p);
      const Eigen::Vector3f moved = at(p, v).cast<float>() - b.model.mesh.V.row(v).transpose().cast<float>();
      EXPECT_LT((contact.centre(ball, values) - ball.centre - moved).norm(), 1e-4f * ball.radius) << F;
    }
  }
}

// Two FAPs each of which alone moves the centre of a flat 5 x 5 grid (unit spacing) along +x by
// one unit per FAP unit, each harmless up to 0.9 alone; together at 0.9 each the centre passes its
// neighbour at x + 1 and faces turn over. The guard draws both back by the largest common factor
// that leaves no face turned (1 / 1.8, to 2^-kGuardHalvings); a frame that turns nothing it leaves
// as it is.
TEST(FoldGuard, DrawsFapsSentTogetherBackUntilNoFaceIsTurned) {
  const Mesh grid = flat_grid(5);
  RuleSet rules;
  rules.vertex_count = 25;
  for (int fap : {31, 37}) {
    Rule r;
    r.fap = fap;
    r.stage = RuleStage::local;
    r.borders = {-10, 0, 10};
    r.vertices = {12};
    r.table = {1, 0, 0, 1, 0, 0};
    rules.rules.push_back(r);
  }
  const Animator animator(grid, rules);
  ASSERT_FALSE(animator.fold_guard().empty());
  std::vector<float> out(75);
  auto turned = [&] {
    int n = 0;
    for (Eigen::Index k = 0; k < grid.F.rows(); ++k) {
      const Eigen::Vector3f a = Eigen::Map<const Eigen::Vector3f>(&out[3 * std::size_t(grid.F(k, 0))]),
                            b = Eigen::Map<const Eigen::Vector3f>(&out[3 * std::size_t(grid.F(k, 1))]),
                            c = Eigen::Map<const Eigen::Vector3f>(&out[3 * std::size_t(grid.F(k, 2))]);
      n += (b - a).cross(c - a).z() < 0;
    }
    return n;
  };
  FapValues v{}, adjusted{};
  v[31] = v[37] = 0.4;
  EXPECT_FALSE(animator.animate(v, out, &adjusted));
  EXPECT_EQ(adjusted, v);
  EXPECT_FLOAT_EQ(out[3 * 12], 2.8f);
  v[31] = v[37] = 0.9;
  animator.pose(v, out);
  EXPECT_GT(turned(), 0);  // the rules as sent
  EXPECT_TRUE(animator.animate(v, out, &adjusted));
  EXPECT_EQ(turned(), 0);
  const double t = adjusted[31] / 0.9, step = std::ldexp(1.0, -Animator::kGuardHalvings);
  EXPECT_DOUBLE_EQ(adjusted[37], adjusted[31]);  // drawn back together
  EXPECT_LE(t, 1 / 1.8);
  EXPECT_GT(t, 1 / 1.8 - step);
  EXPECT_FLOAT_EQ(out[3 * 12], float(2 + 1.8 * t));
}

// The frame the guard gives back is the pose of the values it gives back (its last trial's pose,
// when that trial was the one kept), bit for bit, on frames it draws back (every FAP at up to 40%
// of its default range, the head turned every fourth frame).
TEST(FoldGuard, ItsFrameIsThePoseOfTheValuesItReturns) {
  for (const Built* b : {&head(), &quad_head()}) {
    const Animator animator(b->model.mesh, b->rules);
    std::vector<float> out(animator.vertex_count() * 3), again(out.size());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.4, 0.4);
    int drawn = 0;
    for (int frame = 0; frame < 40; ++frame) {
      FapValues values{};
      for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
        if (n >= 48 && n <= 50 && frame % 4 != 0) continue;
        values[std::size_t(n)] = std::round(u(rng) * fap_info(n).default_range_fapu());
        if (fap_info(n).direction == Direction::unidirectional)
          values[std::size_t(n)] = std::abs(values[std::size_t(n)]);
      }
      FapValues adjusted{};
      if (!animator.animate(values, out, &adjusted)) continue;
      ++drawn;
      animator.pose(adjusted, again);
      EXPECT_TRUE(out == again) << "frame " << frame;
    }
    EXPECT_GT(drawn, 10);  // the guard acted
  }
}

}  // namespace
}  // namespace fae
