// biharmonic: on a flat grid, 1 at the feature point, 0 at the border, the grid's symmetries
// kept, a flat top at the feature point (where a harmonic field has a cusp) and a fall-off that
// only decreases; bounding vertices inside the domain and a domain with no border; parts joined
// to nothing held; the promises on every FAP of the built-in head; the input errors.
#include <gtest/gtest.h>

#include <cmath>

#include "../weighting_support.hpp"
#include "../weighting_test_support.hpp"
#include "fae/mesh/mesh_topology.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_biharmonic();

namespace {

using weighting_test::Call;

constexpr int kSide = 31, kCentre = 15;
constexpr double kRadius = 12;

class BiharmonicDisc : public ::testing::Test {
 protected:
  Mesh mesh = weighting_test::grid(kSide, kSide);
  VertexAdjacency adjacency = vertex_adjacency(mesh);
  std::unique_ptr<Weighting> plugin = weighting_test::create(builtin_descriptor_biharmonic());
  static int at(int i, int j) { return j * kSide + i; }
  // The disc of radius 12 about the grid's centre.
  Call call(Params params = {}) const {
    return Call{&mesh,
                &adjacency,
                at(kCentre, kCentre),
                weighting_test::vertices_where(mesh,
                                               [](const Eigen::Vector3d& p) {
                                                 return (p - Eigen::Vector3d(kCentre, kCentre, 0)).norm() <=
                                                        kRadius;
                                               }),
                {},
                std::move(params)};
  }
};

TEST_F(BiharmonicDisc, OneAtTheFeatureZeroAtTheBorderAndFallingInBetween) {
  const Call c = call();
  const auto w = weighting_test::weights_of(*plugin, c);
  EXPECT_EQ(c.weight(w, at(kCentre, kCentre)), 1.0);
  for (int v : weighting_test::border_of(c)) EXPECT_EQ(c.weight(w, v), 0.0) << "border vertex " << v;
  // Along each axis from the centre the weight falls while it is above 0, to 0 at the border
  // (12 steps out), and never rises again.
  for (auto [di, dj] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{-1, 0}, std::pair{0, -1}}) {
    double last = 1;
    for (int k = 1; k <= 12; ++k) {
      const double x = c.weight(w, at(kCentre + k * di, kCentre + k * dj));
      if (last > 0)
        EXPECT_LT(x, last) << "step " << k << " along (" << di << ", " << dj << ")";
      else
        EXPECT_EQ(x, 0.0) << "step " << k << " along (" << di << ", " << dj << ")";
      last = x;
    }
    EXPECT_EQ(last, 0.0);
    EXPECT_GT(c.weight(w, at(kCentre + 8 * di, kCentre + 8 * dj)), 0.05);  // not a spike
  }
}

TEST_F(BiharmonicDisc, FlatAtTheFeaturePoint) {
  // The bending energy's minimiser is smooth at the held point: the first step out falls by
  // less than the mean fall per step over the radius (1/12; 0.053 here). A harmonic field with
  // the same ends falls like log r: by about 0.38 at the first step on this grid.
  const Call c = call();
  const auto w = weighting_test::weights_of(*plugin, c);
  for (int v : {at(kCentre + 1, kCentre), at(kCentre, kCentre + 1), at(kCentre - 1, kCentre)})
    EXPECT_GT(c.weight(w, v), 1.0 - 1.0 / kRadius) << "vertex " << v;
}

TEST_F(BiharmonicDisc, BendsLeastWhereNothingHoldsIt) {
  // The minimiser's Euler-Lagrange equation: on this grid (the five-point Laplacian, each vertex
  // a unit area) Δ(Δw) = 0 at every vertex that nothing holds, read where its two rings are all
  // inside the disc (the border taper narrowed to nothing, weights written as floats).
  const Call c = call({{"taper", 1e-6}});
  const auto w = weighting_test::weights_of(*plugin, c);
  auto value = [&](int i, int j) { return c.weight(w, at(i, j)); };
  auto laplacian = [&](int i, int j) {
    return value(i + 1, j) + value(i - 1, j) + value(i, j + 1) + value(i, j - 1) - 4 * value(i, j);
  };
  int checked = 0;
  for (int a = -9; a <= 9; ++a)
    for (int b = -9; b <= 9; ++b) {
      if (a * a + b * b > 8 * 8 || (a == 0 && b == 0)) continue;
      const int i = kCentre + a, j = kCentre + b;
      const double bilaplacian = laplacian(i + 1, j) + laplacian(i - 1, j) + laplacian(i, j + 1) +
                                 laplacian(i, j - 1) - 4 * laplacian(i, j);
      EXPECT_NEAR(bilaplacian, 0.0, 1e-4) << a << ", " << b;
      ++checked;
    }
  EXPECT_GT(checked, 150);
}

TEST_F(BiharmonicDisc, KeepsTheGridsSymmetries) {
  // The grid's triangles (cut along one diagonal) are the same under the reflection across that
  // diagonal and the half turn about the centre, and so are the disc's border and weights (with
  // the border taper narrowed to nothing: only its zeros on the border are left).
  const Call c = call({{"taper", 1e-6}});
  const auto w = weighting_test::weights_of(*plugin, c);
  for (int a = -12; a <= 12; ++a)
    for (int b = -12; b <= 12; ++b) {
      if (a * a + b * b > kRadius * kRadius) continue;
      const double x = c.weight(w, at(kCentre + a, kCentre + b));
      EXPECT_NEAR(c.weight(w, at(kCentre + b, kCentre + a)), x, 1e-6) << a << ", " << b;
      EXPECT_NEAR(c.weight(w, at(kCentre - a, kCentre - b)), x, 1e-6) << a << ", " << b;
    }
}

TEST_F(BiharmonicDisc, ABoundingVertexInsideTheDomainIsHeldAtZero) {
  Call c = call();
  c.bounds = {at(kCentre, kCentre + 5)};
  const auto w = weighting_test::weights_of(*plugin, c);
  EXPECT_EQ(c.weight(w, at(kCentre, kCentre + 5)), 0.0);
  // Nearer it the weight is less than at the mirror place on the other side.
  EXPECT_LT(c.weight(w, at(kCentre, kCentre + 3)), c.weight(w, at(kCentre, kCentre - 3)) - 0.1);
}

TEST(Biharmonic, ADomainWithNoBorderFallsToZeroAtItsFarthestVertex) {
  // The whole of a lattice (no border, no bounds): held at 0 at the vertex farthest from the
  // feature point; a second lattice the domain also holds, joined to nothing, gets 0.
  const Mesh one = weighting_test::lattice(9, 9);
  Mesh two;
  two.V.resize(2 * one.V.rows(), 3);
  two.V << one.V, one.V.rowwise() + Eigen::RowVector3d(20, 0, 0);
  two.F.resize(2 * one.F.rows(), 3);
  two.F << one.F, one.F.array() + static_cast<int>(one.V.rows());
  const VertexAdjacency adjacency = vertex_adjacency(two);
  auto plugin = weighting_test::create(builtin_descriptor_biharmonic());
  const Call c{&two, &adjacency, 0, weighting_test::all_vertices(two), {}, {}};
  const auto w = weighting_test::weights_of(*plugin, c);
  EXPECT_EQ(c.weight(w, 0), 1.0);
  int farthest = 0;
  for (int v = 0; v < one.V.rows(); ++v)
    if ((one.V.row(v) - one.V.row(0)).norm() > (one.V.row(farthest) - one.V.row(0)).norm()) farthest = v;
  EXPECT_EQ(c.weight(w, farthest), 0.0);
  EXPECT_GT(c.weight(w, 1), c.weight(w, 4));
  for (int v = 0; v < one.V.rows(); ++v) EXPECT_EQ(c.weight(w, v + static_cast<int>(one.V.rows())), 0.0);
}

TEST(Biharmonic, KeepsItsPromisesOnEveryFapOfTheHead) {
  auto plugin = weighting_test::create(builtin_descriptor_biharmonic());
  weighting_test::expect_head_properties(*plugin);
}

TEST(Biharmonic, ReportsBadInput) {
  auto plugin = weighting_test::create(builtin_descriptor_biharmonic());
  weighting_test::expect_input_errors(*plugin, "biharmonic");
}

}  // namespace
}  // namespace fae
