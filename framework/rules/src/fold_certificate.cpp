#include "fae/rules/fold_certificate.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace fae {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kTurnCosine = std::cos(75.0 * std::numbers::pi / 180);

// Where the values of a side lie: the intervals outward from 0, each as its start and end value.
struct Span {
  int interval;
  double from, to;  // |to| > |from|; the direction of travel is sign(to - from)
};

std::vector<Span> side_spans(const Rule& rule, int side, double end) {
  std::vector<Span> spans;
  const int K = rule.intervals();
  const auto& b = rule.borders;
  if (side > 0) {
    for (int k = 0; k < K; ++k) {
      const double lo = b[static_cast<std::size_t>(k)],
                   hi = k == K - 1 ? kInf : b[static_cast<std::size_t>(k) + 1];
      if (lo < 0 || lo >= end) continue;
      spans.push_back({k, lo, std::min(hi, end)});
    }
  } else {
    for (int k = K - 1; k >= 0; --k) {
      const double hi = b[static_cast<std::size_t>(k) + 1],
                   lo = k == 0 ? -kInf : b[static_cast<std::size_t>(k)];
      if (hi > 0 || hi <= end) continue;
      spans.push_back({k, hi, std::max(lo, end)});
    }
  }
  return spans;
}

Eigen::Vector3d entry3(const Rule& rule, int slot, int k) {
  if (slot < 0) return Eigen::Vector3d::Zero();
  const std::size_t i = static_cast<std::size_t>(slot);
  return {rule.entry(i, k, 0), rule.entry(i, k, 1), rule.entry(i, k, 2)};
}

}  // namespace

double first_crossing(double alpha, double beta, double gamma, double threshold, double length) {
  const double c = alpha - threshold;
  if (!(c > 0)) return 0;
  const double scale = std::abs(beta) * length + std::abs(gamma) * length * length;
  if (std::abs(gamma) * length * length <= 1e-12 * (scale + c)) {  // linear
    if (beta >= 0) return -1;
    const double t = -c / beta;
    return t <= length ? t : -1;
  }
  const double disc = beta * beta - 4 * gamma * c;
  if (disc < 0) return -1;  // f(0) > 0 and no real root: positive throughout
  const double q = -0.5 * (beta + std::copysign(std::sqrt(disc), beta));
  double best = kInf;
  for (double r : {q / gamma, q != 0 ? c / q : kInf})
    if (r > 0 && r < best) best = r;
  return best <= length ? best : -1;
}

FoldCertifier::FoldCertifier(const Mesh& neutral) : mesh_(neutral), sound_(neutral), posed_(neutral.V) {
  const Eigen::Index nv = neutral.V.rows(), nf = neutral.F.rows();
  vertex_face_offsets_.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++vertex_face_offsets_[static_cast<std::size_t>(neutral.F(f, k)) + 1];
  for (std::size_t v = 1; v < vertex_face_offsets_.size(); ++v)
    vertex_face_offsets_[v] += vertex_face_offsets_[v - 1];
  vertex_faces_.resize(static_cast<std::size_t>(vertex_face_offsets_.back()));
  std::vector<int> fill(vertex_face_offsets_.begin(), vertex_face_offsets_.end() - 1);
  cross0_.resize(static_cast<std::size_t>(nf));
  area0_.resize(static_cast<std::size_t>(nf));
  normal0_.resize(static_cast<std::size_t>(nf));
  for (Eigen::Index f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k)
      vertex_faces_[static_cast<std::size_t>(fill[static_cast<std::size_t>(neutral.F(f, k))]++)] =
          static_cast<int>(f);
    const Eigen::Vector3d a = neutral.V.row(neutral.F(f, 0)), b = neutral.V.row(neutral.F(f, 1)),
                          c = neutral.V.row(neutral.F(f, 2));
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    cross0_[static_cast<std::size_t>(f)] = cross;
    area0_[static_cast<std::size_t>(f)] = cross.norm();
    normal0_[static_cast<std::size_t>(f)] = area0_[static_cast<std::size_t>(f)] > 0
                                                ? Eigen::Vector3d(cross / area0_[static_cast<std::size_t>(f)])
                                                : Eigen::Vector3d::Zero();
  }
  slot_.assign(static_cast<std::size_t>(nv), -1);
}

void FoldCertifier::touched(const Rule& rule, std::vector<int>& faces) const {
  faces.clear();
  for (std::size_t i = 0; i < rule.vertices.size(); ++i) {
    const int v = rule.vertices[i];
    slot_[static_cast<std::size_t>(v)] = static_cast<int>(i);
    for (int j = vertex_face_offsets_[static_cast<std::size_t>(v)];
         j < vertex_face_offsets_[static_cast<std::size_t>(v) + 1]; ++j)
      faces.push_back(vertex_faces_[static_cast<std::size_t>(j)]);
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
}

CertifiedRange FoldCertifier::certify(const Rule& rule, double search_low, double search_high,
                                      const FoldOptions& options) const {
  std::vector<int> faces;
  touched(rule, faces);
  CertifiedRange r = rule.kind == RuleKind::displacement
                         ? certify_displacement(rule, faces, search_low, search_high, options.margin)
                         : certify_rotation(rule, faces, search_low, search_high, options);
  neighbour_test(rule, faces, options, r);
  for (int v : rule.vertices) slot_[static_cast<std::size_t>(v)] = -1;
  return r;
}

void FoldCertifier::neighbour_test(const Rule& rule, const std::vector<int>& faces,
                                   const FoldOptions& options, CertifiedRange& range) const {
  if (faces.empty() || options.neighbour_samples <= 0) return;
  // Each vertex's effect at each border, once (e = entries a vertex: 3 for a displacement, 1 for
  // an angle): at value F in interval k (the outer ones extended) it is at[k] + (F - b_k) slope_k,
  // one step a vertex for each of the many poses below.
  const int K = rule.intervals(), e = rule.kind == RuleKind::displacement ? 3 : 1;
  const std::size_t n = rule.vertices.size(), row = n * static_cast<std::size_t>(e);
  const auto& b = rule.borders;
  const int zero = static_cast<int>(std::find(b.begin(), b.end(), 0.0f) - b.begin());
  std::vector<double> at(static_cast<std::size_t>(K + 1) * row, 0.0);
  auto effect_row = [&](int j) { return at.data() + static_cast<std::size_t>(j) * row; };
  for (int j = zero + 1; j <= K; ++j)
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < e; ++c)
        effect_row(j)[i * e + c] =
            effect_row(j - 1)[i * e + c] + (double(b[j]) - b[j - 1]) * rule.entry(i, j - 1, c);
  for (int j = zero - 1; j >= 0; --j)
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < e; ++c)
        effect_row(j)[i * e + c] =
            effect_row(j + 1)[i * e + c] - (double(b[j + 1]) - b[j]) * rule.entry(i, j, c);
  // Each vertex's place at value F: the rule's effect added to (or turning) its neutral place.
  const Eigen::Vector3d axis = rule.axis.cast<double>().normalized(), pivot = rule.pivot.cast<double>();
  auto pose = [&](double F) {
    const int k =
        std::clamp(static_cast<int>(std::upper_bound(b.begin(), b.end(), F) - b.begin()) - 1, 0, K - 1);
    const double offset = F - b[static_cast<std::size_t>(k)];
    const double* base = effect_row(k);
    for (std::size_t i = 0; i < n; ++i) {
      const int v = rule.vertices[i];
      const Eigen::Vector3d p = mesh_.V.row(v).transpose();
      if (e == 3) {
        const Eigen::Vector3d d(base[3 * i] + offset * rule.entry(i, k, 0),
                                base[3 * i + 1] + offset * rule.entry(i, k, 1),
                                base[3 * i + 2] + offset * rule.entry(i, k, 2));
        posed_.row(v) = (p + d).transpose();
      } else {
        const double a = base[i] + offset * rule.entry(i, k, 0);
        posed_.row(v) = (pivot + Eigen::AngleAxisd(a, axis) * (p - pivot)).transpose();
      }
    }
  };
  const std::vector<int> tested = sound_.with_neighbours(faces);
  auto folds_at = [&](double F) {
    pose(F);
    return sound_.folds(posed_, tested) > 0;
  };
  const int N = options.neighbour_samples;
  for (int side : {-1, 1}) {
    double& end = side > 0 ? range.high : range.low;
    if (end == 0) continue;
    double good = 0;
    for (int k = 1; k <= N; ++k) {
      const double F = end * k / N;
      if (!folds_at(F)) {
        good = F;
        continue;
      }
      double bad = F;
      for (int i = 0; i < 10; ++i) {
        const double mid = 0.5 * (good + bad);
        (folds_at(mid) ? bad : good) = mid;
      }
      // Short of the boundary by more than the bisection's last step and a thousandth of the
      // value: a rule held there is posed by the animator in float, whose rounding must not land
      // on the side that folds.
      end = good - side * std::max(std::abs(bad - good), 1e-3 * std::abs(good));
      if (end * side < 0) end = 0;
      (side > 0 ? range.face_high : range.face_low) = -1;
      (side > 0 ? range.neighbour_high : range.neighbour_low) = true;
      break;
    }
  }
  for (int v : rule.vertices) posed_.row(v) = mesh_.V.row(v);
}

CertifiedRange FoldCertifier::certify(const Rule& rule, const std::vector<int>& faces, double search_low,
                                      double search_high, const FoldOptions& options) const {
  for (std::size_t i = 0; i < rule.vertices.size(); ++i)
    slot_[static_cast<std::size_t>(rule.vertices[i])] = static_cast<int>(i);
  CertifiedRange r = rule.kind == RuleKind::displacement
                         ? certify_displacement(rule, faces, search_low, search_high, options.margin)
                         : certify_rotation(rule, faces, search_low, search_high, options);
  neighbour_test(rule, faces, options, r);
  for (int v : rule.vertices) slot_[static_cast<std::size_t>(v)] = -1;
  return r;
}

CertifiedRange FoldCertifier::certify_displacement(const Rule& rule, const std::vector<int>& faces,
                                                   double search_low, double search_high,
                                                   double margin) const {
  CertifiedRange out{search_low, search_high, -1, -1};
  for (int side : {-1, 1}) {
    const std::vector<Span> spans = side_spans(rule, side, side > 0 ? search_high : search_low);
    if (spans.empty()) continue;  // nothing searched on this side (a joint's ray has one side)
    double& end = side > 0 ? out.high : out.low;
    int& limiting = side > 0 ? out.face_high : out.face_low;
    for (int f : faces) {
      const double area = area0_[static_cast<std::size_t>(f)];
      if (!(area > 0)) continue;  // a degenerate face has no side to turn over to
      const Eigen::Vector3d& n0 = normal0_[static_cast<std::size_t>(f)];
      const std::array<int, 3> slot{slot_[static_cast<std::size_t>(mesh_.F(f, 0))],
                                    slot_[static_cast<std::size_t>(mesh_.F(f, 1))],
                                    slot_[static_cast<std::size_t>(mesh_.F(f, 2))]};
      std::array<Eigen::Vector3d, 3> P;
      for (int k = 0; k < 3; ++k) P[static_cast<std::size_t>(k)] = mesh_.V.row(mesh_.F(f, k)).transpose();
      const double threshold = margin * area;
      for (const Span& s : spans) {
        if (std::abs(s.from) >= std::abs(end)) break;  // past what another face already limits
        const double length = std::abs(s.to - s.from);
        std::array<Eigen::Vector3d, 3> G;
        for (int k = 0; k < 3; ++k)
          G[static_cast<std::size_t>(k)] = side * entry3(rule, slot[static_cast<std::size_t>(k)], s.interval);
        const Eigen::Vector3d E1 = P[1] - P[0], E2 = P[2] - P[0], G1 = G[1] - G[0], G2 = G[2] - G[0];
        const double alpha = n0.dot(E1.cross(E2)), beta = n0.dot(E1.cross(G2) + G1.cross(E2)),
                     gamma = n0.dot(G1.cross(G2));
        // A(t) = alpha + beta t + gamma t^2 >= alpha + min(0, beta) L + min(0, gamma) L^2 on [0, L]:
        // above the threshold there, the span holds (most spans of most faces).
        const double least = alpha + std::min(0.0, beta) * length + std::min(0.0, gamma) * length * length;
        const double t = least > threshold ? -1.0 : first_crossing(alpha, beta, gamma, threshold, length);
        if (t >= 0) {
          const double at = s.from + side * t;
          if (std::abs(at) < std::abs(end)) end = at, limiting = f;
          break;
        }
        for (int k = 0; k < 3; ++k) P[static_cast<std::size_t>(k)] += length * G[static_cast<std::size_t>(k)];
      }
    }
  }
  return out;
}

CertifiedRange FoldCertifier::certify_rotation(const Rule& rule, const std::vector<int>& faces,
                                               double search_low, double search_high,
                                               const FoldOptions& options) const {
  CertifiedRange out{search_low, search_high, -1, -1};
  const Eigen::Vector3d axis = rule.axis.cast<double>().normalized(), pivot = rule.pivot.cast<double>();
  std::vector<double> coverage(static_cast<std::size_t>(rule.intervals()));
  // Faces whose vertices turn by one angle law turn rigidly: left out.
  std::vector<int> bending;
  for (int f : faces) {
    std::array<int, 3> slot{};
    for (int k = 0; k < 3; ++k)
      slot[static_cast<std::size_t>(k)] = slot_[static_cast<std::size_t>(mesh_.F(f, k))];
    bool rigid = true;
    for (int k = 1; k < 3 && rigid; ++k)
      for (int i = 0; i < rule.intervals() && rigid; ++i) {
        const float a = slot[0] < 0 ? 0.f : rule.entry(static_cast<std::size_t>(slot[0]), i, 0);
        const float b = slot[static_cast<std::size_t>(k)] < 0
                            ? 0.f
                            : rule.entry(static_cast<std::size_t>(slot[static_cast<std::size_t>(k)]), i, 0);
        rigid = a == b;
      }
    if (!rigid && cross0_[static_cast<std::size_t>(f)].norm() > 0) bending.push_back(f);
  }
  // The rule's vertices the bending faces use, and their angles at one value.
  std::vector<int> slots;
  for (int f : bending)
    for (int k = 0; k < 3; ++k)
      if (const int q = slot_[static_cast<std::size_t>(mesh_.F(f, k))]; q >= 0) slots.push_back(q);
  std::sort(slots.begin(), slots.end());
  slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
  std::vector<double> angle(rule.vertices.size(), 0.0);
  // Whether every bending face keeps its margin at value F; the first that does not, or -1.
  auto failing = [&](double F) {
    interval_coverage(rule, F, coverage);
    if (rule.separable()) {
      double turn = 0;
      for (int k = 0; k < rule.intervals(); ++k)
        turn += coverage[static_cast<std::size_t>(k)] * rule.profile[static_cast<std::size_t>(k)];
      for (int q : slots) angle[static_cast<std::size_t>(q)] = turn * rule.table[static_cast<std::size_t>(q)];
    } else {
      for (int q : slots) {
        double a = 0;
        for (int k = 0; k < rule.intervals(); ++k)
          a += coverage[static_cast<std::size_t>(k)] * rule.entry(static_cast<std::size_t>(q), k, 0);
        angle[static_cast<std::size_t>(q)] = a;
      }
    }
    for (int f : bending) {
      const Eigen::Vector3d& c0 = cross0_[static_cast<std::size_t>(f)];
      std::array<Eigen::Vector3d, 3> P;
      double mean = 0;
      for (int k = 0; k < 3; ++k) {
        const int v = mesh_.F(f, k), q = slot_[static_cast<std::size_t>(v)];
        const double a = q < 0 ? 0.0 : angle[static_cast<std::size_t>(q)];
        mean += a / 3;
        const Eigen::Vector3d p = mesh_.V.row(v).transpose();
        P[static_cast<std::size_t>(k)] = pivot + Eigen::AngleAxisd(a, axis) * (p - pivot);
      }
      const Eigen::Vector3d n = Eigen::AngleAxisd(mean, axis) * c0.normalized();
      const Eigen::Vector3d cross = (P[1] - P[0]).cross(P[2] - P[0]);
      // Its margin against its normal turned with it, and its normal within 75 degrees of where it
      // was at neutral (head-room for the head's turn and the FAPs sent with it).
      if (n.dot(cross) <= options.margin * c0.norm() ||
          c0.dot(cross) <= kTurnCosine * c0.norm() * cross.norm())
        return f;
    }
    return -1;
  };
  const int N = std::max(1, options.rotation_samples);
  for (int side : {-1, 1}) {
    const double end = side > 0 ? search_high : search_low;
    double good = 0;
    for (int s = 1; s <= N; ++s) {
      const double F = end * s / N;
      if (int f = failing(F); f >= 0) {
        double bad = F;
        for (int i = 0; i < 10; ++i) {
          const double mid = 0.5 * (good + bad);
          (failing(mid) >= 0 ? bad : good) = mid;
        }
        (side > 0 ? out.high : out.low) = good;
        (side > 0 ? out.face_high : out.face_low) = f;
        break;
      }
      good = F;
    }
  }
  return out;
}

}  // namespace fae
