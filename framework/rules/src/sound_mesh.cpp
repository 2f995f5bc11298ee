#include "fae/rules/sound_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace fae {
namespace {

const double kCreaseMargin = std::sin(15.0 * 3.14159265358979323846 / 180);

// Unit normal of face f in positions P (zero for a degenerate face).
Eigen::Vector3d face_normal(const MatrixX3d& P, const Mesh& m, int f) {
  const Eigen::Vector3d a = P.row(m.F(f, 0)), b = P.row(m.F(f, 1)), c = P.row(m.F(f, 2));
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double l = n.norm();
  return l > 0 ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero();
}

// Compressed rows from (key, value) pairs.
void rows(std::vector<std::array<int, 2>> pairs, std::size_t keys, std::vector<int>& offsets,
          std::vector<int>& values) {
  std::sort(pairs.begin(), pairs.end());
  offsets.assign(keys + 1, 0);
  values.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    ++offsets[static_cast<std::size_t>(pairs[k][0]) + 1];
    values[k] = pairs[k][1];
  }
  for (std::size_t k = 1; k <= keys; ++k) offsets[k] += offsets[k - 1];
}

}  // namespace

SoundMesh::SoundMesh(const Mesh& neutral) : mesh_(neutral) {
  const std::size_t nf = static_cast<std::size_t>(neutral.F.rows());
  // Edges with their faces, sorted.
  struct HalfEdge {
    int a, b, face;
    bool operator<(const HalfEdge& o) const {
      return a != o.a ? a < o.a : b != o.b ? b < o.b : face < o.face;
    }
  };
  std::vector<HalfEdge> half;
  half.reserve(nf * 3);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = neutral.F(Eigen::Index(f), k), b = neutral.F(Eigen::Index(f), (k + 1) % 3);
      half.push_back({std::min(a, b), std::max(a, b), int(f)});
    }
  std::sort(half.begin(), half.end());
  std::vector<std::array<int, 2>> face_pairs;
  for (std::size_t s = 0; s < half.size();) {
    std::size_t t = s;
    while (t < half.size() && half[t].a == half[s].a && half[t].b == half[s].b) ++t;
    edges_.push_back({half[s].a, half[s].b});
    edge_length_.push_back((neutral.V.row(half[s].a) - neutral.V.row(half[s].b)).norm());
    for (std::size_t x = s; x < t; ++x)
      for (std::size_t y = s; y < t; ++y)
        if (half[x].face != half[y].face) face_pairs.push_back({half[x].face, half[y].face});
    s = t;
  }
  rows(std::move(face_pairs), nf, face_offsets_, face_neighbours_);
  neutral_fold_.assign(nf, 0);
  std::vector<int> all(nf);
  for (std::size_t f = 0; f < nf; ++f) all[f] = int(f);
  for (std::size_t f = 0; f < nf; ++f) {
    // Folded at neutral, or a fin: a neighbour lies back to back with it (normals within 30
    // degrees of opposite), where the sum of the neighbours' normals says nothing of a fold.
    const Eigen::Vector3d n = face_normal(neutral.V, neutral, int(f));
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    bool fin = false;
    for (int q = face_offsets_[f]; q < face_offsets_[f + 1]; ++q) {
      const Eigen::Vector3d g =
          face_normal(neutral.V, neutral, face_neighbours_[static_cast<std::size_t>(q)]);
      m += g;
      fin = fin || n.dot(g) < -0.866;
    }
    // Or a crease: its normal within 15 degrees of opposing its neighbours' sum already (the
    // test's margin there is a rounding of the mesh, not a fold; the turned test still holds).
    neutral_fold_[f] = fin || !(n.dot(m) > kCreaseMargin * m.norm());
  }
}

int SoundMesh::folds(const MatrixX3d& P, const std::vector<int>& faces) const {
  return count_folds<false>(P, faces);
}

bool SoundMesh::any_fold(const MatrixX3d& P, const std::vector<int>& faces) const {
  return count_folds<true>(P, faces) > 0;
}

template <bool kFirst>
int SoundMesh::count_folds(const MatrixX3d& P, const std::vector<int>& faces) const {
  // Each face's normal once per call (a face is read as itself and as its neighbours' neighbour).
  if (normal_.empty()) {
    normal_.resize(static_cast<std::size_t>(mesh_.F.rows()));
    normal_call_.assign(normal_.size(), 0);
  }
  if (++call_ == 0) {  // the counter wrapped: forget every stamp
    std::fill(normal_call_.begin(), normal_call_.end(), 0);
    call_ = 1;
  }
  auto normal = [&](int f) -> const Eigen::Vector3d& {
    const std::size_t i = static_cast<std::size_t>(f);
    if (normal_call_[i] != call_) {
      normal_[i] = face_normal(P, mesh_, f);
      normal_call_[i] = call_;
    }
    return normal_[i];
  };
  int n = 0;
  for (int f : faces) {
    if (neutral_fold_[static_cast<std::size_t>(f)]) continue;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int q = face_offsets_[static_cast<std::size_t>(f)];
         q < face_offsets_[static_cast<std::size_t>(f) + 1]; ++q)
      m += normal(face_neighbours_[static_cast<std::size_t>(q)]);
    if (normal(f).dot(m) < 0) {
      ++n;
      if constexpr (kFirst) return n;
    }
  }
  return n;
}

double SoundMesh::strain(const MatrixX3d& P, const std::vector<int>& edges) const {
  double worst = 0;
  for (int e : edges) {
    const double l0 = edge_length_[static_cast<std::size_t>(e)];
    if (l0 <= 0) continue;
    const auto& ab = edges_[static_cast<std::size_t>(e)];
    worst = std::max(worst, std::abs((P.row(ab[0]) - P.row(ab[1])).norm() / l0 - 1));
  }
  return worst;
}

int SoundMesh::turned(const MatrixX3d& P, const std::vector<int>& faces) const {
  int n = 0;
  for (int f : faces) {
    const Eigen::Vector3d n0 = face_normal(mesh_.V, mesh_, f), n1 = face_normal(P, mesh_, f);
    if (n0.squaredNorm() > 0 && n1.squaredNorm() > 0 && n0.dot(n1) < 0) ++n;
  }
  return n;
}

std::vector<int> SoundMesh::with_neighbours(const std::vector<int>& faces) const {
  // The given faces stamped, the neighbours not among them collected once each and sorted on their
  // own (a patch's rim, far fewer than the patch), then the two sorted lists merged.
  if (listed_.size() != face_offsets_.size() - 1) listed_.assign(face_offsets_.size() - 1, 0);
  if (++listing_ == 0) {  // the counter wrapped: forget every stamp
    std::fill(listed_.begin(), listed_.end(), 0);
    listing_ = 1;
  }
  // The callers' lists are sorted and distinct; another is made so first.
  std::vector<int> sorted;
  const bool as_given = std::is_sorted(faces.begin(), faces.end()) &&
                        std::adjacent_find(faces.begin(), faces.end()) == faces.end();
  if (!as_given) {
    sorted = faces;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  }
  const std::vector<int>& given = as_given ? faces : sorted;
  for (int f : given) listed_[static_cast<std::size_t>(f)] = listing_;
  std::vector<int> rim;
  for (int f : given)
    for (int q = face_offsets_[static_cast<std::size_t>(f)];
         q < face_offsets_[static_cast<std::size_t>(f) + 1]; ++q) {
      const int g = face_neighbours_[static_cast<std::size_t>(q)];
      if (listed_[static_cast<std::size_t>(g)] == listing_) continue;
      listed_[static_cast<std::size_t>(g)] = listing_;
      rim.push_back(g);
    }
  std::sort(rim.begin(), rim.end());
  std::vector<int> out(given.size() + rim.size());
  std::merge(given.begin(), given.end(), rim.begin(), rim.end(), out.begin());
  return out;
}

}  // namespace fae
