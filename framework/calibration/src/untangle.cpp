#include "untangle.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fae/mesh/mesh_topology.hpp"

namespace fae::calibration {
namespace {

constexpr int kRounds = 12;         // rounds of nearest positions, then mean displacement
constexpr int kPasses = 10;         // passes of nearest positions a round
constexpr int kSweeps = 10;         // sweeps of mean displacement a round
constexpr int kFlatRounds = 6;      // rounds after kRounds that also flatten
constexpr double kFlatten = 0.7;    // of the Laplacian coordinate kept, a flattening round
constexpr int kProjections = 100;   // Dykstra iterations per vertex
constexpr double kLeastArea = 0.1;  // of a face's area before, scaled
constexpr double kLongest = 2;      // of an edge's length before, scaled

double extent(const MatrixX3d& v) {
  return v.rows() ? (v.colwise().maxCoeff() - v.colwise().minCoeff()).norm() : 0.0;
}

// a . x >= b
struct HalfSpace {
  Eigen::Vector3d a;
  double b;
};

// |x - centre| <= radius
struct Ball {
  Eigen::Vector3d centre;
  double radius;
};

class Untangler {
 public:
  Untangler(const MatrixX3i& faces, const MatrixX3d& before, MatrixX3d& after, std::span<const char> held,
            std::span<const char> considered)
      : faces_(faces), before_(before), after_(after), held_(held) {
    const auto nv = static_cast<std::size_t>(before.rows());
    const Eigen::Index nf = faces.rows();
    const double e0 = extent(before), e1 = extent(after);
    const double scale2 = e0 > 0 ? (e1 / e0) * (e1 / e0) : 1.0;
    normal_.resize(static_cast<std::size_t>(nf));
    least_.resize(static_cast<std::size_t>(nf));
    offsets_.assign(nv + 1, 0);
    for (Eigen::Index f = 0; f < nf; ++f) {
      const Eigen::Vector3d a = before.row(faces(f, 0)), b = before.row(faces(f, 1)),
                            c = before.row(faces(f, 2));
      const Eigen::Vector3d n = (b - a).cross(c - a);
      const double area2 = n.norm();
      const bool counted = considered.empty() || considered[static_cast<std::size_t>(f)];
      normal_[static_cast<std::size_t>(f)] =
          counted && area2 > 0 ? Eigen::Vector3d(n / area2) : Eigen::Vector3d::Zero();
      least_[static_cast<std::size_t>(f)] = kLeastArea * area2 * scale2;
      for (int k = 0; k < 3; ++k) ++offsets_[static_cast<std::size_t>(faces(f, k)) + 1];
    }
    for (std::size_t v = 0; v < nv; ++v) offsets_[v + 1] += offsets_[v];
    scale_ = std::sqrt(scale2);
    incident_.resize(static_cast<std::size_t>(offsets_[nv]));
    std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
    for (Eigen::Index f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
        incident_[static_cast<std::size_t>(fill[static_cast<std::size_t>(faces(f, k))]++)] =
            static_cast<int>(f);
  }

  bool considered(Eigen::Index f) const { return !normal_[static_cast<std::size_t>(f)].isZero(); }

  // The doubled area of face f now, measured along its normal before.
  double area(Eigen::Index f) const {
    const Eigen::Vector3d a = after_.row(faces_(f, 0)), b = after_.row(faces_(f, 1)),
                          c = after_.row(faces_(f, 2));
    return normal_[static_cast<std::size_t>(f)].dot((b - a).cross(c - a));
  }
  bool turned(Eigen::Index f) const { return considered(f) && area(f) <= 0; }

  int turned_count() const {
    int n = 0;
    for (Eigen::Index f = 0; f < faces_.rows(); ++f) n += turned(f);
    return n;
  }

  // Passes of nearest positions over the free vertices of turned faces; the faces left turned.
  int nearest_positions(std::span<char> moved) {
    for (int pass = 0; pass < kPasses; ++pass) {
      bool any = false;
      for (Eigen::Index f = 0; f < faces_.rows(); ++f) {
        if (!turned(f)) continue;
        any = true;
        for (int k = 0; k < 3; ++k)
          if (const int v = faces_(f, k); !held_[static_cast<std::size_t>(v)] && place(v))
            moved[static_cast<std::size_t>(v)] = 1;
      }
      if (!any) return 0;
    }
    return turned_count();
  }

 private:
  std::span<const int> around(int v) const {
    return {incident_.data() + offsets_[static_cast<std::size_t>(v)],
            incident_.data() + offsets_[static_cast<std::size_t>(v) + 1]};
  }

  // Vertex v to the nearest position of the intersection of its faces' half-spaces. With
  // x = v's position and p, q the face's other corners in order, the doubled area along n is
  // n . ((p - x) x (q - x)) = n . (p x q) + x . ((p - q) x n), affine in x. Kept only when it
  // turns no more faces around v over than were. True when v moved.
  bool place(int v) {
    halves_.clear();
    balls_.clear();
    const Eigen::Vector3d x0 = after_.row(v);
    for (int g : around(v)) {
      if (!considered(g)) continue;
      int j = 0;
      while (faces_(g, j) != v) ++j;
      const Eigen::Vector3d p = after_.row(faces_(g, (j + 1) % 3)), q = after_.row(faces_(g, (j + 2) % 3));
      const Eigen::Vector3d& n = normal_[static_cast<std::size_t>(g)];
      const Eigen::Vector3d a = (p - q).cross(n);
      const double c = n.dot(p.cross(q)), now = c + a.dot(x0), least = least_[static_cast<std::size_t>(g)];
      halves_.push_back({a, (now <= 0 ? least : std::min(least, now)) - c});
      // Nor may the edge to p grow longer than it is or than twice as long as it was (scaled).
      const int w = faces_(g, (j + 1) % 3);
      balls_.push_back(
          {p, std::max((p - x0).norm(), kLongest * scale_ * (before_.row(w) - before_.row(v)).norm())});
    }
    // Dykstra's alternating projections: the nearest point of the intersection.
    const std::size_t nh = halves_.size(), nb = balls_.size();
    increments_.assign(nh + nb, Eigen::Vector3d::Zero());
    Eigen::Vector3d x = x0;
    for (int it = 0; it < kProjections; ++it) {
      for (std::size_t h = 0; h < nh; ++h) {
        const Eigen::Vector3d y = x + increments_[h];
        const double aa = halves_[h].a.squaredNorm(), gap = halves_[h].b - halves_[h].a.dot(y);
        x = gap > 0 && aa > 0 ? Eigen::Vector3d(y + gap / aa * halves_[h].a) : y;
        increments_[h] = y - x;
      }
      for (std::size_t b = 0; b < nb; ++b) {
        const Eigen::Vector3d y = x + increments_[nh + b], r = y - balls_[b].centre;
        const double l = r.norm();
        x = l > balls_[b].radius ? Eigen::Vector3d(balls_[b].centre + r * (balls_[b].radius / l)) : y;
        increments_[nh + b] = y - x;
      }
    }
    if (!x.allFinite() || x == x0) return false;
    int before = 0, after = 0;
    for (int g : around(v)) before += turned(g);
    after_.row(v) = x.transpose();
    for (int g : around(v)) after += turned(g);
    if (after > before) {
      after_.row(v) = x0.transpose();
      return false;
    }
    return true;
  }

  const MatrixX3i& faces_;
  const MatrixX3d& before_;
  MatrixX3d& after_;
  std::span<const char> held_;
  std::vector<Eigen::Vector3d> normal_;  // unit, before; zero for a face not considered
  std::vector<double> least_;            // doubled area asked of each face
  double scale_ = 1;                     // how the warp scaled the mesh
  std::vector<int> offsets_, incident_;  // faces around each vertex, compressed rows
  std::vector<HalfSpace> halves_;
  std::vector<Ball> balls_;
  std::vector<Eigen::Vector3d> increments_;
};

}  // namespace

int untangle_faces(const Mesh& mesh, MatrixX3d& after, std::span<const char> held,
                   std::span<const char> considered, std::span<char> moved) {
  const MatrixX3i& faces = mesh.F;
  const MatrixX3d& before = mesh.V;
  // Most warps turn nothing over: look before building anything.
  bool any = false;
  for (Eigen::Index f = 0; f < faces.rows() && !any; ++f) {
    if (!considered.empty() && !considered[static_cast<std::size_t>(f)]) continue;
    auto cross = [&](const MatrixX3d& v) {
      const Eigen::Vector3d a = v.row(faces(f, 0)), b = v.row(faces(f, 1)), c = v.row(faces(f, 2));
      return Eigen::Vector3d((b - a).cross(c - a));
    };
    any = cross(before).dot(cross(after)) <= 0 && cross(before).squaredNorm() > 0;
  }
  if (!any) return 0;
  Untangler untangler(faces, before, after, held, considered);
  const auto nv = static_cast<std::size_t>(before.rows());
  VertexAdjacency adjacency;  // built when first needed: most calibrations turn nothing over
  std::vector<char> in_set(nv, 0);
  std::vector<int> set;
  // The nearest positions never turn more faces over (each move is kept only if it turns no more
  // around its vertex); the mean displacement may, so the best state after them is kept.
  MatrixX3d d, best;
  int fewest = std::numeric_limits<int>::max();
  for (int round = 0; round < kRounds + kFlatRounds; ++round) {
    const int left = untangler.nearest_positions(moved);
    if (left == 0) return 0;
    if (left < fewest) fewest = left, best = after;
    if (adjacency.offsets.empty()) adjacency = vertex_adjacency(mesh);
    // Faces still turned over: their free vertices, and a ring wider each round, take their
    // neighbours' mean displacement.
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
      if (!untangler.turned(f)) continue;
      for (int k = 0; k < 3; ++k)
        if (const int v = faces(f, k);
            !in_set[static_cast<std::size_t>(v)] && !held[static_cast<std::size_t>(v)]) {
          in_set[static_cast<std::size_t>(v)] = 1;
          set.push_back(v);
        }
    }
    const std::size_t inner = set.size();
    for (std::size_t i = 0; i < inner && round > 0; ++i)
      for (int w : adjacency.of(set[i]))
        if (!in_set[static_cast<std::size_t>(w)] && !held[static_cast<std::size_t>(w)]) {
          in_set[static_cast<std::size_t>(w)] = 1;
          set.push_back(w);
        }
    // The mean displacement keeps each vertex's offset from its neighbours' centroid as it was
    // (its Laplacian coordinate); rounds past kRounds keep only a part of it, flattening what
    // stays turned over (the offset shrinks by kFlatten a round).
    const double keep = round < kRounds ? 1.0 : std::pow(kFlatten, round - kRounds + 1);
    d = after - before;
    for (int sweep = 0; sweep < kSweeps; ++sweep)
      for (int v : set) {
        Eigen::RowVector3d sum = Eigen::RowVector3d::Zero(), centre = Eigen::RowVector3d::Zero();
        int count = 0;
        for (int w : adjacency.of(v)) sum += d.row(w), centre += before.row(w), ++count;
        if (count) d.row(v) = sum / count + (1 - keep) * (centre / count - before.row(v));
      }
    for (int v : set) {
      after.row(v) = before.row(v) + d.row(v);
      moved[static_cast<std::size_t>(v)] = 1;
    }
  }
  if (const int left = untangler.nearest_positions(moved); left <= fewest) return left;
  after = best;  // the rounds made it worse: the best state seen
  return fewest;
}

}  // namespace fae::calibration
