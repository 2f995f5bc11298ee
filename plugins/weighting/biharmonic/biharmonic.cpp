// biharmonic: the weights that bend least. Over the FAP's domain, w minimises the discrete
// bending energy  Σ_i (L w)_i² / m_i  with w = 1 at the feature vertex and w = 0 where the domain
// ends (its border: vertices with a neighbour outside it) and at bounding vertices inside it; a
// domain with neither (a whole part) is held at 0 at its vertex farthest from the feature point.
// L is the cotangent Laplacian of the triangles with two or more corners in the domain (each
// edge's weight ½ (cot α + cot β), negative ones taken as 0 so that a sliver cannot reverse it),
// m_i a third of the area of the triangles round vertex i. The minimiser is smooth at the feature
// point (a harmonic field would have a cusp there, as steep as the mesh is fine) and falls to the
// border as a plate does: the long, even fall-off a FAP's motion needs (docs/weighting.md). The
// system (L M⁻¹ L restricted to the free vertices, symmetric positive definite) is solved with
// Eigen's sparse Cholesky factorisation (SimplicialLDLT). Vertices joined to no held vertex get 0.
// Then the common falloff exponent and border taper (weighting_support.hpp).
//
// Parameters: falloff (1), taper (0.5).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <new>
#include <vector>

#include "../weighting_support.hpp"

namespace fae {
namespace {

class Biharmonic final : public Weighting {
 public:
  Expected<void> compute(const WeightingInput& in, std::span<float> weights) const override {
    auto domain = weighting::prepare(in, weights.size(), "biharmonic");
    if (!domain) return domain.error();
    const weighting::LocalDomain& d = *domain;
    auto shape = weighting::shape_params(d, in.params);
    if (!shape) return shape.error();
    auto w = solve(in, d);
    if (!w) return w.error();
    for (std::size_t i = 0; i < weights.size(); ++i) weights[i] = static_cast<float>((*w)[i]);
    weighting::finish(in, d, *shape, weights);
    return {};
  }

 private:
  using Sparse = Eigen::SparseMatrix<double>;

  static Expected<std::vector<double>> solve(const WeightingInput& in, const weighting::LocalDomain& d) {
    const Mesh& mesh = in.neutral;
    const MatrixX3d& V = mesh.V;
    const int n = d.size();
    const int* local_of = d.local_of.data();
    const auto vertex_count = static_cast<unsigned>(V.rows());

    // The Laplacian's edge weights and the lumped areas, from the triangles with two or more
    // corners in the domain (a corner outside only lends its angle to the edge facing it).
    std::vector<Eigen::Triplet<double>> edges;
    edges.reserve(static_cast<std::size_t>(n) * 6);
    std::vector<double> area(static_cast<std::size_t>(n), 0.0);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      int v[3], l[3];
      for (int k = 0; k < 3; ++k) {
        v[k] = mesh.F(f, k);
        if (static_cast<unsigned>(v[k]) >= vertex_count)
          return make_error(ErrorCode::invalid_model, fmt::format("{}: face {} has vertex {}, expected 0..{}",
                                                                  d.where, f, v[k], V.rows() - 1));
        l[k] = local_of[v[k]];
      }
      if ((l[0] >= 0) + (l[1] >= 0) + (l[2] >= 0) < 2) continue;
      const double a = (V.row(v[1]) - V.row(v[0])).cross(V.row(v[2]) - V.row(v[0])).norm() / 2;
      if (!(a > 0)) continue;  // a degenerate triangle has no angles to give
      for (int k = 0; k < 3; ++k) {
        if (l[k] >= 0) area[static_cast<std::size_t>(l[k])] += a / 3;
        const int i = l[(k + 1) % 3], j = l[(k + 2) % 3];  // the edge facing corner k
        if (i < 0 || j < 0) continue;
        const Eigen::RowVector3d p = V.row(v[(k + 1) % 3]) - V.row(v[k]),
                                 q = V.row(v[(k + 2) % 3]) - V.row(v[k]);
        const double cot = p.dot(q) / (2 * a);  // |p x q| = 2a
        edges.emplace_back(i, j, cot / 2);
        edges.emplace_back(j, i, cot / 2);
      }
    }
    Sparse W(n, n);
    W.setFromTriplets(edges.begin(), edges.end());
    W.prune([](Eigen::Index, Eigen::Index, double x) { return x > 0; });  // negative weights as 0

    // Held vertices: the feature point at 1, the border and bounding vertices inside at 0 (or,
    // with neither, the farthest vertex from the feature point).
    std::vector<char> held(static_cast<std::size_t>(n), 0);
    bool any_zero = false;
    for (int i = 0; i < n; ++i)
      if (d.border[static_cast<std::size_t>(i)]) held[static_cast<std::size_t>(i)] = 1, any_zero = true;
    for (int b : in.bounds) {
      const int i = local_of[b];
      if (i >= 0 && i != d.feature) held[static_cast<std::size_t>(i)] = 1, any_zero = true;
    }
    held[static_cast<std::size_t>(d.feature)] = 2;
    // The vertices joined (through edges of positive weight) to the held ones given.
    std::vector<char> reached;
    auto reach_from = [&](const std::vector<char>& from) {
      reached = from;
      std::vector<int> queue;
      for (int i = 0; i < n; ++i)
        if (from[static_cast<std::size_t>(i)]) queue.push_back(i);
      for (std::size_t q = 0; q < queue.size(); ++q)
        for (Sparse::InnerIterator it(W, queue[q]); it; ++it) {
          const auto j = static_cast<std::size_t>(it.row());
          if (!reached[j]) reached[j] = 1, queue.push_back(static_cast<int>(j));
        }
    };
    if (!any_zero) {  // held at 0 at the farthest vertex the feature point's part holds
      std::vector<char> feature_only(static_cast<std::size_t>(n), 0);
      feature_only[static_cast<std::size_t>(d.feature)] = 1;
      reach_from(feature_only);
      int far = -1;
      double best = -1;
      for (int i = 0; i < n; ++i) {
        if (!reached[static_cast<std::size_t>(i)] || i == d.feature) continue;
        const double t =
            (V.row(in.domain[static_cast<std::size_t>(i)]) - V.row(in.feature_vertex)).squaredNorm();
        if (t > best) best = t, far = i;
      }
      if (far >= 0) held[static_cast<std::size_t>(far)] = 1;
    }
    // Free vertices joined to a held one are solved for; the others get 0.
    reach_from(held);
    std::vector<int> free_index(static_cast<std::size_t>(n), -1);
    int free_count = 0;
    for (int i = 0; i < n; ++i)
      if (!held[static_cast<std::size_t>(i)] && reached[static_cast<std::size_t>(i)])
        free_index[static_cast<std::size_t>(i)] = free_count++;

    std::vector<double> w(static_cast<std::size_t>(n), 0.0);
    w[static_cast<std::size_t>(d.feature)] = 1.0;
    if (free_count == 0) return w;

    // L = diag(row sums of W) - W, over the domain; Q = L M^-1 L.
    std::vector<Eigen::Triplet<double>> l;
    l.reserve(static_cast<std::size_t>(W.nonZeros() + n));
    for (int k = 0; k < n; ++k) {
      double sum = 0;
      for (Sparse::InnerIterator it(W, k); it; ++it)
        l.emplace_back(it.row(), k, -it.value()), sum += it.value();
      l.emplace_back(k, k, sum);
    }
    Sparse L(n, n);
    L.setFromTriplets(l.begin(), l.end());
    double mean_area = 0;
    for (double a : area) mean_area += a;
    mean_area /= n;
    Eigen::VectorXd inverse_mass(n);
    for (int i = 0; i < n; ++i)
      inverse_mass[i] = 1.0 / std::max(area[static_cast<std::size_t>(i)], 1e-9 * mean_area + 1e-300);
    const Sparse Q = Sparse(L.transpose() * inverse_mass.asDiagonal()) * L;

    // Q_uu w_u = -Q_uf * 1 (the held zeros add nothing).
    std::vector<Eigen::Triplet<double>> qu;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(free_count);
    for (int k = 0; k < Q.outerSize(); ++k)
      for (Sparse::InnerIterator it(Q, k); it; ++it) {
        const int r = free_index[static_cast<std::size_t>(it.row())];
        if (r < 0) continue;
        const int c = free_index[static_cast<std::size_t>(it.col())];
        if (c >= 0)
          qu.emplace_back(r, c, it.value());
        else if (it.col() == d.feature)
          rhs[r] -= it.value();
      }
    Sparse Quu(free_count, free_count);
    Quu.setFromTriplets(qu.begin(), qu.end());
    Eigen::SimplicialLDLT<Sparse> cholesky(Quu);
    if (cholesky.info() != Eigen::Success)
      return make_error(ErrorCode::invalid_model,
                        fmt::format("{}: the bending system of {} free vertices cannot be factorised "
                                    "(a degenerate domain: its triangles have no area)",
                                    d.where, free_count));
    const Eigen::VectorXd x = cholesky.solve(rhs);
    for (int i = 0; i < n; ++i) {
      const int r = free_index[static_cast<std::size_t>(i)];
      if (r >= 0) w[static_cast<std::size_t>(i)] = std::isfinite(x[r]) ? x[r] : 0.0;
    }
    return w;
  }
};

Plugin* create() noexcept { return new (std::nothrow) Biharmonic(); }

constexpr PluginDescriptor kDescriptor{
    kPluginAbi,   PluginKind::weighting,
    "biharmonic", "least bending energy: 1 at the feature point, 0 where the domain ends",
    "1.0.0",      0,
    &create};

}  // namespace
}  // namespace fae

FAE_PLUGIN(fae::kDescriptor)
