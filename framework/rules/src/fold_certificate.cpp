#include "fae/rules/fold_certificate.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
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

FoldCertifier::TurnAngles::TurnAngles(const Rule& rule, double low, double high)
    : rule_(rule),
      axis_(rule.axis.cast<double>().normalized()),
      pivot_(rule.pivot.cast<double>()),
      separable_(rule.separable()) {
  const auto& b = rule.borders;
  const int K = rule.intervals();
  const int zero = static_cast<int>(std::find(b.begin(), b.end(), 0.0f) - b.begin());
  values_ = {low, high};
  for (float x : b)
    if (x > low && x < high && x != 0) values_.push_back(x);
  const std::size_t S = values_.size();
  if (separable_) {
    profile_turn_.assign(S, 0.0);
    std::vector<double> coverage(static_cast<std::size_t>(K));
    for (std::size_t j = 0; j < S; ++j) {
      interval_coverage(rule, values_[j], coverage);
      double size = 0;
      for (int k = 0; k < K; ++k) {
        profile_turn_[j] += coverage[static_cast<std::size_t>(k)] * rule.profile[static_cast<std::size_t>(k)];
        size += std::abs(coverage[static_cast<std::size_t>(k)] * rule.profile[static_cast<std::size_t>(k)]);
      }
      most_turn_ = std::max(most_turn_, std::abs(profile_turn_[j]));
      most_size_ = std::max(most_size_, size);
    }
    return;
  }
  // Each vertex's angle at each border outward from 0, then at each value (the outer intervals
  // extended), as the neighbour test poses it.
  const std::size_t n = rule.vertices.size();
  angle_.assign(n * S, 0.0);
  std::vector<double> at(static_cast<std::size_t>(K) + 1);
  std::vector<int> interval(S);
  for (std::size_t s = 0; s < S; ++s)
    interval[s] = std::clamp(
        static_cast<int>(std::upper_bound(b.begin(), b.end(), values_[s]) - b.begin()) - 1, 0, K - 1);
  // The borders the values reach: from the interval of the lowest to that of the highest.
  const int first = std::min(zero, *std::min_element(interval.begin(), interval.end())),
            last = std::max(zero, *std::max_element(interval.begin(), interval.end()));
  for (std::size_t i = 0; i < n; ++i) {
    at[static_cast<std::size_t>(zero)] = 0;
    for (int j = zero + 1; j <= last; ++j)
      at[static_cast<std::size_t>(j)] =
          at[static_cast<std::size_t>(j) - 1] + (double(b[j]) - b[j - 1]) * rule.entry(i, j - 1, 0);
    for (int j = zero - 1; j >= first; --j)
      at[static_cast<std::size_t>(j)] =
          at[static_cast<std::size_t>(j) + 1] - (double(b[j + 1]) - b[j]) * rule.entry(i, j, 0);
    for (std::size_t s = 0; s < S; ++s) {
      const int k = interval[s];
      angle_[i * S + s] = at[static_cast<std::size_t>(k)] +
                          (values_[s] - b[static_cast<std::size_t>(k)]) * rule.entry(i, k, 0);
    }
  }
}

double FoldCertifier::TurnAngles::rounding(const std::array<int, 3>& q) const {
  // A separable rule's entry is its scale times the profile's rounded to float (a relative error of
  // 2^-24 at most), and an angle sums them: off the scale times the profile's turn by at most that
  // of the sum of their sizes, twice over for room.
  const double scale =
      std::max({std::abs(scale_of(q[0])), std::abs(scale_of(q[1])), std::abs(scale_of(q[2]))});
  return 2 * 0x1p-24 * scale * most_size_;
}

double FoldCertifier::TurnAngles::radius(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d r = p - pivot_;
  return (r - axis_ * axis_.dot(r)).norm();
}

FoldCertifier::TurnAngles::Offsets FoldCertifier::TurnAngles::offsets(const std::array<int, 3>& q) const {
  Offsets o;
  if (separable_) {  // angle = scale x the profile's turn: every difference is the scales' times it
    const std::array<double, 3> scale{scale_of(q[0]), scale_of(q[1]), scale_of(q[2])};
    const double mean = (scale[0] + scale[1] + scale[2]) / 3;
    const double slack = rounding(q);
    for (std::size_t k = 0; k < 3; ++k) o.off[k] = std::abs(scale[k] - mean) * most_turn_ + slack;
    return o;
  }
  for (std::size_t s = 0; s < values_.size(); ++s) {
    const std::array<double, 3> a{angle(q[0], s), angle(q[1], s), angle(q[2], s)};
    const double mean = (a[0] + a[1] + a[2]) / 3;
    for (std::size_t k = 0; k < 3; ++k) o.off[k] = std::max(o.off[k], std::abs(a[k] - mean));
  }
  return o;
}

double FoldCertifier::TurnAngles::apart(const std::array<int, 3>& f, const std::array<int, 3>& g) const {
  auto mean = [&](const std::array<int, 3>& q, std::size_t s) {
    return (angle(q[0], s) + angle(q[1], s) + angle(q[2], s)) / 3;
  };
  if (separable_) {
    const double a = (scale_of(f[0]) + scale_of(f[1]) + scale_of(f[2])) / 3,
                 b = (scale_of(g[0]) + scale_of(g[1]) + scale_of(g[2])) / 3;
    return std::abs(a - b) * most_turn_ + rounding(f) + rounding(g);
  }
  double most = 0;
  for (std::size_t s = 0; s < values_.size(); ++s) most = std::max(most, std::abs(mean(f, s) - mean(g, s)));
  return most;
}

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
  turn_.assign(static_cast<std::size_t>(nf), 0.0);
  edge_.resize(static_cast<std::size_t>(nf));
  for (Eigen::Index f = 0; f < nf; ++f)
    edge_[static_cast<std::size_t>(f)] = {
        (neutral.V.row(neutral.F(f, 1)) - neutral.V.row(neutral.F(f, 0))).norm(),
        (neutral.V.row(neutral.F(f, 2)) - neutral.V.row(neutral.F(f, 0))).norm()};
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int g : sound_.neighbours(static_cast<int>(f)))
      neighbour_angle_.push_back(std::acos(std::clamp(
          normal0_[static_cast<std::size_t>(f)].dot(normal0_[static_cast<std::size_t>(g)]), -1.0, 1.0)));
}

double FoldCertifier::turn_bound(int f, double g1, double g2) const {
  const double area = area0_[static_cast<std::size_t>(f)];
  if (g1 == 0 && g2 == 0) return 0;
  const auto& [e1, e2] = edge_[static_cast<std::size_t>(f)];
  const double change = e1 * g2 + g1 * e2 + g1 * g2;
  return area > 0 && change < area ? std::asin(change / area) : std::numbers::pi;
}

bool FoldCertifier::keeps_neighbours(int f, const std::vector<double>& turn) const {
  return keeps_neighbours(f, turn, [](int, int) { return 0.0; });
}

template <class Apart>
bool FoldCertifier::keeps_neighbours(int f, const std::vector<double>& turn, Apart apart) const {
  if (sound_.left_out(f)) return true;  // the test passes over it
  const std::span<const int> around = sound_.neighbours(f);
  const double* angle = neighbour_angle_.data() + (around.data() - sound_.neighbours(0).data());
  const double own = turn[static_cast<std::size_t>(f)];
  // Each neighbour's term: the cosine of its normal's widest angle from f's, or (degenerate at
  // neutral, no normal to widen) -1 once moved, else 0. First between bounds of the cosines, which
  // decide all but the sums within about 0.1 of the slack without one: T6(x) <= cos x <= T4(x) for
  // every x (T the Taylor polynomials at 0), used up to pi/2 and as -T4(pi - x) <= cos x <=
  // -T6(pi - x) beyond. The rest are summed themselves, in the same order.
  // (The widest angle, or below 0 a degenerate term as x + 1.)
  auto widest = [&](std::size_t q) {
    const auto g = static_cast<std::size_t>(around[q]);
    return area0_[g] > 0 ? std::min(std::numbers::pi, angle[q] + own + turn[g] + apart(f, around[q]))
                         : (turn[g] > 0 ? -2.0 : -1.0);
  };
  constexpr std::size_t kFew = 8;
  std::array<double, kFew> x{};
  double below = 0, above = 0;  // bounds of the sum
  const bool few = around.size() <= kFew;
  for (std::size_t q = 0; q < around.size() && few; ++q) {
    x[q] = widest(q);
    if (x[q] < 0) {
      below += x[q] + 1, above += x[q] + 1;
      continue;
    }
    const bool near = x[q] <= std::numbers::pi / 2;
    const double z = near ? x[q] : std::numbers::pi - x[q], y = z * z;
    const double four = 1 + y * (-0.5 + y / 24), six = four - y * y * y / 720;
    below += near ? six : -four;
    above += near ? four : -six;
  }
  if (few && below > kBoundSlack) return true;
  if (few && !(above > kBoundSlack)) return false;
  double least = 0;
  for (std::size_t q = 0; q < around.size(); ++q) {
    const double a = few ? x[q] : widest(q);
    least += a >= 0 ? std::cos(a) : a + 1;
  }
  return least > kBoundSlack;
}

std::vector<int> FoldCertifier::may_fold(const Rule& rule, const std::vector<int>& faces,
                                         const std::vector<int>& tested, const CertifiedRange& range) const {
  if (rule.kind != RuleKind::displacement) return may_fold_turning(rule, faces, tested, range);
  for (int f : faces) {
    const std::array<int, 3> slot{slot_[static_cast<std::size_t>(mesh_.F(f, 0))],
                                  slot_[static_cast<std::size_t>(mesh_.F(f, 1))],
                                  slot_[static_cast<std::size_t>(mesh_.F(f, 2))]};
    double t = 0;
    for (double end : {range.low, range.high}) {
      const FaceBound b = face_bound(rule, mesh_, f, slot, end);
      t = std::max(t, turn_bound(f, b.c1, b.c2));
    }
    turn_[static_cast<std::size_t>(f)] = t;
  }
  std::vector<int> out;
  for (int f : tested)
    if (!keeps_neighbours(f, turn_)) out.push_back(f);
  for (int f : faces) turn_[static_cast<std::size_t>(f)] = 0;
  return out;
}

std::vector<int> FoldCertifier::may_fold_turning(const Rule& rule, const std::vector<int>& faces,
                                                 const std::vector<int>& tested,
                                                 const CertifiedRange& range) const {
  const TurnAngles angles(rule, range.low, range.high);
  for (int f : faces) turn_[static_cast<std::size_t>(f)] = face_turn(angles, f);
  auto apart = [&](int f, int g) { return angles.apart(corners(f), corners(g)); };
  std::vector<int> out;
  for (int f : tested)
    if (!keeps_neighbours(f, turn_, apart)) out.push_back(f);
  for (int f : faces) turn_[static_cast<std::size_t>(f)] = 0;
  return out;
}

std::array<int, 3> FoldCertifier::corners(int f) const {
  return {slot_[static_cast<std::size_t>(mesh_.F(f, 0))], slot_[static_cast<std::size_t>(mesh_.F(f, 1))],
          slot_[static_cast<std::size_t>(mesh_.F(f, 2))]};
}

double FoldCertifier::face_turn(const TurnAngles& angles, int f) const {
  const std::array<int, 3> q = corners(f);
  std::array<double, 3> radius{};
  for (std::size_t k = 0; k < 3; ++k)
    radius[k] = angles.radius(mesh_.V.row(mesh_.F(f, static_cast<Eigen::Index>(k))).transpose());
  const TurnAngles::Offsets o = angles.offsets(q);
  return turn_bound(f, o.off[1] * radius[1] + o.off[0] * radius[0],
                    o.off[2] * radius[2] + o.off[0] * radius[0]);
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

FaceBound face_bound(const Rule& rule, const Mesh& mesh, int f, const std::array<int, 3>& slot, double end) {
  FaceBound out;
  if (end == 0) return out;
  const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                        c = mesh.V.row(mesh.F(f, 2));
  const Eigen::Vector3d E1 = b - a, E2 = c - a, cross = E1.cross(E2);
  const double A0 = cross.norm();
  const Eigen::Vector3d n0 = A0 > 0 ? Eigen::Vector3d(cross / A0) : Eigen::Vector3d::Zero();
  auto rate = [&](int k) {  // G1's and G2's change per unit value in interval k
    std::array<Eigen::Vector3d, 3> e;
    for (std::size_t i = 0; i < 3; ++i)
      e[i] = slot[i] < 0 ? Eigen::Vector3d::Zero()
                         : Eigen::Vector3d(rule.entry(static_cast<std::size_t>(slot[i]), k, 0),
                                           rule.entry(static_cast<std::size_t>(slot[i]), k, 1),
                                           rule.entry(static_cast<std::size_t>(slot[i]), k, 2));
    return std::array<Eigen::Vector3d, 2>{e[1] - e[0], e[2] - e[0]};
  };
  auto across = [&](const Eigen::Vector3d& x) { return (x - n0 * n0.dot(x)).norm(); };
  Eigen::Vector3d g1 = Eigen::Vector3d::Zero(), g2 = Eigen::Vector3d::Zero();
  double least = A0;
  const auto& borders = rule.borders;
  const int K = rule.intervals(), side = end > 0 ? 1 : -1;
  const int zero = static_cast<int>(std::find(borders.begin(), borders.end(), 0.0f) - borders.begin());
  for (int k = side > 0 ? zero : zero - 1; k >= 0 && k < K; k += side) {
    // The interval's part on the way to `end`, outward from 0: [from, to], the outer ones unbounded.
    const double from = borders[static_cast<std::size_t>(side > 0 ? k : k + 1)];
    if (from * side >= end * side) break;
    const double to =
        side > 0 ? (k == K - 1 ? end : std::min<double>(borders[static_cast<std::size_t>(k) + 1], end))
                 : (k == 0 ? end : std::max<double>(borders[static_cast<std::size_t>(k)], end));
    const double L = std::abs(to - from);
    auto [r1, r2] = rate(k);
    r1 *= side, r2 *= side;
    const Eigen::Vector3d p1 = E1 + g1, p2 = E2 + g2;
    const double alpha = n0.dot(p1.cross(p2)), beta = n0.dot(p1.cross(r2) + r1.cross(p2)),
                 gamma = n0.dot(r1.cross(r2));
    least = std::min({least, alpha, alpha + beta * L + gamma * L * L});
    if (gamma > 0 && -beta > 0 && -beta < 2 * gamma * L)
      least = std::min(least, alpha - beta * beta / (4 * gamma));
    g1 += L * r1, g2 += L * r2;
    out.t1 = std::max(out.t1, across(g1)), out.t2 = std::max(out.t2, across(g2));
    out.c1 = std::max(out.c1, g1.norm()), out.c2 = std::max(out.c2, g2.norm());
  }
  out.drop = std::min(0.0, least - A0);
  return out;
}

CertifiedRange FoldCertifier::certify(const Rule& rule, double search_low, double search_high,
                                      const FoldOptions& options) const {
  std::vector<int> faces;
  touched(rule, faces);
  CertifiedRange r = rule.kind == RuleKind::displacement
                         ? certify_displacement(rule, faces, search_low, search_high, options.margin)
                         : certify_rotation(rule, faces, search_low, search_high, options);
  if (options.neighbour_samples > 0 && !faces.empty()) {
    // The neighbour test samples only the faces the rule's bounds over the range found leave room
    // to fold.
    const std::vector<int> tested = may_fold(rule, faces, sound_.with_neighbours(faces), r);
    neighbour_test(rule, tested, options, r);
  }
  for (int v : rule.vertices) slot_[static_cast<std::size_t>(v)] = -1;
  return r;
}

void FoldCertifier::neighbour_test(const Rule& rule, const std::vector<int>& tested,
                                   const FoldOptions& options, CertifiedRange& range) const {
  if (tested.empty() || options.neighbour_samples <= 0) return;
  const int K = rule.intervals(), e = rule.kind == RuleKind::displacement ? 3 : 1;
  const std::size_t n = rule.vertices.size();
  const auto& b = rule.borders;
  const int zero = static_cast<int>(std::find(b.begin(), b.end(), 0.0f) - b.begin());
  // The rule's vertices the test reads: those of the tested faces and of their neighbours.
  std::vector<char> read(n, 0);
  auto mark = [&](int f) {
    for (int k = 0; k < 3; ++k)
      if (const int q = slot_[static_cast<std::size_t>(mesh_.F(f, k))]; q >= 0)
        read[static_cast<std::size_t>(q)] = 1;
  };
  for (int f : tested) {
    mark(f);
    for (int g : sound_.neighbours(f)) mark(g);
  }
  std::vector<std::size_t> posed;
  for (std::size_t i = 0; i < n; ++i)
    if (read[i]) posed.push_back(i);
  // Each read vertex's effect at each border, once (e = entries a vertex: 3 for a displacement, 1
  // for an angle): at value F in interval k (the outer ones extended) it is at[k] + (F - b_k)
  // slope_k, one step a vertex for each of the many poses below. Row j of the table holds the
  // effects at border j of the vertices in `posed`, in their order; only the rows of the intervals
  // the samples below can reach, those of [range.low, range.high] (a jaw's turn is tabulated
  // far beyond its range).
  auto interval_of = [&](double F) {
    return std::clamp(static_cast<int>(std::upper_bound(b.begin(), b.end(), F) - b.begin()) - 1, 0, K - 1);
  };
  const int first_row = std::min(interval_of(range.low), zero),
            last_row = std::max(interval_of(range.high), zero);
  const std::size_t row = posed.size() * static_cast<std::size_t>(e);
  std::vector<double> at(static_cast<std::size_t>(last_row - first_row + 1) * row, 0.0);
  auto effect_row = [&](int j) { return at.data() + static_cast<std::size_t>(j - first_row) * row; };
  for (int j = zero + 1; j <= last_row; ++j)
    for (std::size_t p = 0; p < posed.size(); ++p)
      for (int c = 0; c < e; ++c)
        effect_row(j)[p * e + c] =
            effect_row(j - 1)[p * e + c] + (double(b[j]) - b[j - 1]) * rule.entry(posed[p], j - 1, c);
  for (int j = zero - 1; j >= first_row; --j)
    for (std::size_t p = 0; p < posed.size(); ++p)
      for (int c = 0; c < e; ++c)
        effect_row(j)[p * e + c] =
            effect_row(j + 1)[p * e + c] - (double(b[j + 1]) - b[j]) * rule.entry(posed[p], j, c);
  // Each vertex's place at value F: the rule's effect added to (or turning) its neutral place.
  const Eigen::Vector3d axis = rule.axis.cast<double>().normalized(), pivot = rule.pivot.cast<double>();
  auto pose = [&](double F) {
    const int k = interval_of(F);
    const double offset = F - b[static_cast<std::size_t>(k)];
    const double* base = effect_row(k);
    for (std::size_t p = 0; p < posed.size(); ++p) {
      const std::size_t i = posed[p];
      const int v = rule.vertices[i];
      const Eigen::Vector3d q = mesh_.V.row(v).transpose();
      if (e == 3) {
        const Eigen::Vector3d d(base[3 * p] + offset * rule.entry(i, k, 0),
                                base[3 * p + 1] + offset * rule.entry(i, k, 1),
                                base[3 * p + 2] + offset * rule.entry(i, k, 2));
        posed_.row(v) = (q + d).transpose();
      } else {
        const double a = base[p] + offset * rule.entry(i, k, 0);
        posed_.row(v) = (pivot + Eigen::AngleAxisd(a, axis) * (q - pivot)).transpose();
      }
    }
  };
  auto folds_at = [&](double F) {
    pose(F);
    return sound_.any_fold(posed_, tested);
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
  for (std::size_t i : posed) posed_.row(rule.vertices[i]) = mesh_.V.row(rule.vertices[i]);
}

CertifiedRange FoldCertifier::certify(const Rule& rule, const std::vector<int>& faces, double search_low,
                                      double search_high, const FoldOptions& options) const {
  const std::vector<int> tested =
      options.neighbour_samples > 0 ? sound_.with_neighbours(faces) : std::vector<int>{};
  return certify(rule, faces, tested, search_low, search_high, options);
}

CertifiedRange FoldCertifier::certify(const Rule& rule, const std::vector<int>& faces,
                                      const std::vector<int>& tested, double search_low, double search_high,
                                      const FoldOptions& options) const {
  for (std::size_t i = 0; i < rule.vertices.size(); ++i)
    slot_[static_cast<std::size_t>(rule.vertices[i])] = static_cast<int>(i);
  CertifiedRange r = rule.kind == RuleKind::displacement
                         ? certify_displacement(rule, faces, search_low, search_high, options.margin)
                         : certify_rotation(rule, faces, search_low, search_high, options);
  neighbour_test(rule, tested, options, r);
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
      // Each corner's entries, 3 an interval (a rule that is not separable; nullptr: not moved).
      std::array<const float*, 3> entries{};
      if (!rule.separable())
        for (std::size_t k = 0; k < 3; ++k)
          if (slot[k] >= 0)
            entries[k] = rule.table.data() + static_cast<std::size_t>(slot[k]) * rule.vertex_stride();
      const double threshold = margin * area;
      for (const Span& s : spans) {
        if (std::abs(s.from) >= std::abs(end)) break;  // past what another face already limits
        const double length = std::abs(s.to - s.from);
        std::array<Eigen::Vector3d, 3> G;
        for (std::size_t k = 0; k < 3; ++k) {
          if (rule.separable()) {
            G[k] = side * entry3(rule, slot[k], s.interval);
          } else if (const float* e = entries[k]) {
            const float* x = e + static_cast<std::size_t>(s.interval) * 3;
            G[k] = side * Eigen::Vector3d(x[0], x[1], x[2]);
          } else {
            G[k] = Eigen::Vector3d::Zero();
          }
        }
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
  // Faces whose vertices turn by one angle law turn rigidly: left out. Two vertices (slots, -1: not
  // in the rule, no turn) turn by one law when their entries are equal in every interval; for a
  // separable rule the intervals of a zero profile entry are equal (0) whatever the scales.
  const int K = rule.intervals();
  auto one_law = [&](int p, int q) {
    if (rule.separable()) {
      const float sp = p < 0 ? 0.f : rule.table[static_cast<std::size_t>(p)],
                  sq = q < 0 ? 0.f : rule.table[static_cast<std::size_t>(q)];
      if (sp == sq) return true;
      for (int i = 0; i < K; ++i)
        if (const float law = rule.profile[static_cast<std::size_t>(i)]; law != 0 && sp * law != sq * law)
          return false;
      return true;
    }
    const float* a = p < 0 ? nullptr : rule.table.data() + static_cast<std::size_t>(p) * rule.vertex_stride();
    const float* b = q < 0 ? nullptr : rule.table.data() + static_cast<std::size_t>(q) * rule.vertex_stride();
    for (int i = 0; i < K; ++i)
      if ((a ? a[i] : 0.f) != (b ? b[i] : 0.f)) return false;
    return true;
  };
  std::vector<int> bending;
  for (int f : faces) {
    std::array<int, 3> slot{};
    for (int k = 0; k < 3; ++k)
      slot[static_cast<std::size_t>(k)] = slot_[static_cast<std::size_t>(mesh_.F(f, k))];
    const bool rigid = one_law(slot[0], slot[1]) && one_law(slot[0], slot[2]);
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
  // Each vertex's place at the value sampled, turned once for all the faces it is a corner of: the
  // rule's vertices by their angles (`placed`), the bending faces' other corners by none (`still`,
  // once); each bending face's corners point into them.
  std::vector<Eigen::Vector3d> placed(rule.vertices.size(), Eigen::Vector3d::Zero()), still;
  std::vector<std::array<int, 3>> corner(bending.size());     // q >= 0: placed[q]; q < 0: still[-1 - q]
  std::vector<std::array<double, 3>> radius(bending.size());  // each corner's distance from the axis
  for (std::size_t i = 0; i < bending.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh_.F(bending[i], k), q = slot_[static_cast<std::size_t>(v)];
      const Eigen::Vector3d p = mesh_.V.row(v).transpose(), r = p - pivot;
      radius[i][static_cast<std::size_t>(k)] = (r - axis * axis.dot(r)).norm();
      if (q >= 0) {
        corner[i][static_cast<std::size_t>(k)] = q;
        continue;
      }
      still.push_back(pivot + Eigen::AngleAxisd(0.0, axis) * (p - pivot));
      corner[i][static_cast<std::size_t>(k)] = -static_cast<int>(still.size());
    }
  // A vertex is turned at a value only for a face the bound below leaves in doubt: placed_at says
  // at which call of `failing` each was last placed.
  std::vector<int> placed_at(rule.vertices.size(), -1);
  int call = 0;
  const double most_turned = std::acos(kTurnCosine) - kBoundSlack;
  // Whether every bending face keeps its margin at value F; the first that does not, or -1.
  auto failing = [&](double F) {
    interval_coverage(rule, F, coverage);
    if (rule.separable()) {
      double turn = 0;
      for (int k = 0; k < rule.intervals(); ++k)
        turn += coverage[static_cast<std::size_t>(k)] * rule.profile[static_cast<std::size_t>(k)];
      for (int q : slots) angle[static_cast<std::size_t>(q)] = turn * rule.table[static_cast<std::size_t>(q)];
    } else {
      // The intervals F covers (the others add nothing: 0 times an entry, exactly).
      int first = 0, last = rule.intervals();
      while (first < last && coverage[static_cast<std::size_t>(first)] == 0) ++first;
      while (last > first && coverage[static_cast<std::size_t>(last) - 1] == 0) --last;
      for (int q : slots) {
        double a = 0;
        for (int k = first; k < last; ++k)
          a += coverage[static_cast<std::size_t>(k)] * rule.entry(static_cast<std::size_t>(q), k, 0);
        angle[static_cast<std::size_t>(q)] = a;
      }
    }
    ++call;
    for (std::size_t i = 0; i < bending.size(); ++i) {
      const int f = bending[i];
      const Eigen::Vector3d& c0 = cross0_[static_cast<std::size_t>(f)];
      std::array<double, 3> a{};
      double mean = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        const int q = corner[i][k];
        a[k] = q < 0 ? 0.0 : angle[static_cast<std::size_t>(q)];
        mean += a[k] / 3;
      }
      // First the bound (TurnAngles at this value alone): the face turned rigidly by its mean angle,
      // its corners off that by their angles' differences times their distances from the axis, its
      // edges' change from the rigid turn bounded by those and E1 x E2's by `change`: against its
      // normal turned with it the face keeps |c0| - change at least, and its normal is within
      // |mean| + asin(change / |c0|) of where it was. Where both hold with room the face passes.
      {
        const std::array<double, 3> off{std::abs(a[0] - mean) * radius[i][0],
                                        std::abs(a[1] - mean) * radius[i][1],
                                        std::abs(a[2] - mean) * radius[i][2]};
        const double g1 = off[1] + off[0], g2 = off[2] + off[0];
        const auto& [e1, e2] = edge_[static_cast<std::size_t>(f)];
        const double change = e1 * g2 + g1 * e2 + g1 * g2, area = area0_[static_cast<std::size_t>(f)];
        if (change < (1 - options.margin - kBoundSlack) * area &&
            std::abs(mean) + std::asin(change / area) < most_turned)
          continue;
      }
      std::array<const Eigen::Vector3d*, 3> P{};
      for (std::size_t k = 0; k < 3; ++k) {
        const int q = corner[i][k];
        if (q >= 0 && placed_at[static_cast<std::size_t>(q)] != call) {
          const Eigen::Vector3d p = mesh_.V.row(rule.vertices[static_cast<std::size_t>(q)]).transpose();
          placed[static_cast<std::size_t>(q)] =
              pivot + Eigen::AngleAxisd(angle[static_cast<std::size_t>(q)], axis) * (p - pivot);
          placed_at[static_cast<std::size_t>(q)] = call;
        }
        P[k] = q < 0 ? &still[static_cast<std::size_t>(-1 - q)] : &placed[static_cast<std::size_t>(q)];
      }
      const Eigen::Vector3d n = Eigen::AngleAxisd(mean, axis) * c0.normalized();
      const Eigen::Vector3d cross = (*P[1] - *P[0]).cross(*P[2] - *P[0]);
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
