#include "fae/animation/animator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace fae {
namespace {

// Effect at each border from slopes per interval (entry floats each), 0 at the border 0.
std::vector<float> effect_at_borders(const std::vector<float>& borders, const std::vector<float>& slope_im,
                                     std::size_t n, int entry) {
  const int K = static_cast<int>(borders.size()) - 1;
  const int z = static_cast<int>(std::find(borders.begin(), borders.end(), 0.0f) - borders.begin());
  const std::size_t row = n * static_cast<std::size_t>(entry);
  std::vector<float> at(static_cast<std::size_t>(K + 1) * row, 0.0f);
  for (int j = z + 1; j <= K; ++j)
    for (std::size_t q = 0; q < row; ++q)
      at[static_cast<std::size_t>(j) * row + q] =
          at[static_cast<std::size_t>(j - 1) * row + q] +
          (borders[static_cast<std::size_t>(j)] - borders[static_cast<std::size_t>(j - 1)]) *
              slope_im[static_cast<std::size_t>(j - 1) * row + q];
  for (int j = z - 1; j >= 0; --j)
    for (std::size_t q = 0; q < row; ++q)
      at[static_cast<std::size_t>(j) * row + q] =
          at[static_cast<std::size_t>(j + 1) * row + q] -
          (borders[static_cast<std::size_t>(j + 1)] - borders[static_cast<std::size_t>(j)]) *
              slope_im[static_cast<std::size_t>(j) * row + q];
  return at;
}

// Vertex-major rule table -> interval-major.
std::vector<float> interval_major(const Rule& r) {
  const std::size_t n = r.vertices.size();
  const int K = r.intervals(), e = r.entry_size();
  std::vector<float> out(r.table.size());
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < K; ++k)
      for (int c = 0; c < e; ++c)
        out[(static_cast<std::size_t>(k) * n + i) * static_cast<std::size_t>(e) +
            static_cast<std::size_t>(c)] =
            r.table[(i * static_cast<std::size_t>(K) + static_cast<std::size_t>(k)) *
                        static_cast<std::size_t>(e) +
                    static_cast<std::size_t>(c)];
  return out;
}

// sin and cos of x by their series to x^9 and x^8, for |x| <= kSeriesReach (the first terms
// left out are below 2e-8 there, under float's resolution near 1); the library's beyond.
constexpr float kSeriesReach = 0.75f;
inline float sin_series(float x, float x2) noexcept {
  return x * (1 - x2 * (1.0f / 6) * (1 - x2 * (1.0f / 20) * (1 - x2 * (1.0f / 42) * (1 - x2 * (1.0f / 72)))));
}
inline float cos_series(float x2) noexcept {
  return 1 - x2 * 0.5f * (1 - x2 * (1.0f / 12) * (1 - x2 * (1.0f / 30) * (1 - x2 * (1.0f / 56))));
}
inline void sin_cos(float x, float& s, float& c) noexcept {
  if (std::abs(x) > kSeriesReach) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  s = sin_series(x, x * x);
  c = cos_series(x * x);
}

// Adds f times 3 floats a vertex (d) to the n vertices vs of o.
inline void add_scaled(float* o, const std::int32_t* vs, std::size_t n, float f, const float* d) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    float* q = o + static_cast<std::size_t>(vs[i]) * 3;
    q[0] += f * d[3 * i];
    q[1] += f * d[3 * i + 1];
    q[2] += f * d[3 * i + 2];
  }
}

Eigen::Quaternionf turn(const Eigen::Vector3f& axis, float angle) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, axis));
}

}  // namespace

// Turns vertex v by R about the pass's pivot: the local stage adds the turn of its neutral
// position, the other stages turn where it is.
inline void Animator::turn_vertex(const Compiled& c, const Eigen::Matrix3f& R, float* o, const float* p0,
                                  std::size_t v) noexcept {
  float* q = o + v * 3;
  if (c.stage == RuleStage::local) {
    const Eigen::Vector3f r = Eigen::Map<const Eigen::Vector3f>(p0 + v * 3) - c.pivot;
    Eigen::Map<Eigen::Vector3f>(q) += R * r - r;
  } else {
    Eigen::Map<Eigen::Vector3f> m(q);
    m = c.pivot + R * (Eigen::Vector3f(m) - c.pivot);
  }
}

Animator::Place Animator::locate(const std::vector<float>& b, double F) noexcept {
  const int K = static_cast<int>(b.size()) - 1;
  int base = 0;
  if (F >= b[static_cast<std::size_t>(K)]) {
    base = K;
  } else if (F > b[0]) {
    base = static_cast<int>(std::upper_bound(b.begin(), b.end(), static_cast<float>(F)) - b.begin()) - 1;
    base = std::clamp(base, 0, K - 1);
  }
  return {base, std::min(base, K - 1), static_cast<float>(F - b[static_cast<std::size_t>(base)])};
}

Animator::Animator(const Mesh& neutral, const RuleSet& rules, const AnimatorOptions& options) {
  neutral_.resize(static_cast<std::size_t>(neutral.V.rows()) * 3);
  for (Eigen::Index v = 0; v < neutral.V.rows(); ++v)
    for (int c = 0; c < 3; ++c)
      neutral_[static_cast<std::size_t>(v) * 3 + static_cast<std::size_t>(c)] = float(neutral.V(v, c));

  for (const Rule& r : rules.rules) {
    Compiled c;
    c.stage = r.stage;
    c.fap[0] = r.fap;
    c.borders[0] = r.borders;
    c.zero = static_cast<int>(std::find(r.borders.begin(), r.borders.end(), 0.0f) - r.borders.begin());
    c.vertices = r.vertices;
    c.axis[0] = r.axis.normalized();
    c.pivot = r.pivot;
    if (r.kind == RuleKind::displacement && r.separable()) {
      c.pass = Pass::displace_shared;
      c.slope[0] = r.profile;
      c.at_border[0] = effect_at_borders(r.borders, r.profile, 1, 1);
      c.scale = r.table;
    } else if (r.kind == RuleKind::displacement) {
      c.pass = Pass::displace;
      c.slope[0] = interval_major(r);
      c.at_border[0] = effect_at_borders(r.borders, c.slope[0], r.vertices.size(), 3);
    } else {
      std::vector<float> profile, scale;
      if (turn_profile(r, profile, scale)) {
        c.pass = Pass::rotate_shared;
        c.slope[0] = profile;
        c.at_border[0] = effect_at_borders(r.borders, profile, 1, 1);
        c.scale = std::move(scale);
        // Fuse with the previous pass when it turns the same vertices the same way.
        if (!passes_.empty()) {
          Compiled& p = passes_.back();
          if (p.pass == Pass::rotate_shared && p.stage == c.stage && p.rules < 3 &&
              p.vertices == c.vertices && (p.pivot - c.pivot).norm() < 1e-6f && p.scale == c.scale) {
            const int k = p.rules++;
            p.fap[k] = c.fap[0];
            p.borders[k] = std::move(c.borders[0]);
            p.slope[k] = std::move(c.slope[0]);
            p.at_border[k] = std::move(c.at_border[0]);
            p.axis[k] = c.axis[0];
            continue;
          }
        }
      } else {
        c.pass = Pass::rotate_each;
        c.slope[0] = interval_major(r);
        c.at_border[0] = effect_at_borders(r.borders, c.slope[0], r.vertices.size(), 1);
      }
    }
    passes_.push_back(std::move(c));
  }
  for (Compiled& c : passes_) {
    if (c.pass != Pass::rotate_shared) continue;
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      if (c.scale[i] != 1.0f) {
        if (c.scale[i] != 0.0f) c.bending.push_back(static_cast<std::uint32_t>(i));
        continue;
      }
      auto& runs = c.rigid_runs;
      if (!runs.empty() && runs.back()[1] == i && c.vertices[i] == c.vertices[i - 1] + 1)
        ++runs.back()[1];
      else
        runs.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1)});
    }
  }
  first_head_pass_ = passes_.size();
  for (std::size_t i = 0; i < passes_.size(); ++i)
    if (passes_[i].stage == RuleStage::head) {
      first_head_pass_ = i;
      break;
    }
  if (rules.lip_contact.knots.size() <= LipContact::kMaxKnots) lip_contact_ = rules.lip_contact;
  lid_contact_ = rules.lid_contact;
  joints_ = rules.joints;
  if (options.eyeball_contact) eyeball_contact_ = make_eyeball_contact(neutral, rules.rules);
  if (options.fold_guard) guard_ = FoldGuard(neutral, rules.rules);
}

bool Animator::animate(const FapValues& sent, std::span<float> out, FapValues* adjusted) const noexcept {
  FapValues values = sent;
  joints_.apply(values);
  lid_contact_.apply(values);
  pose(values, out);
  const bool drawn = guard(values, out);
  if (adjusted) *adjusted = values;
  return drawn;
}

void Animator::pose(const FapValues& values, std::span<float> out) const noexcept {
  std::copy(neutral_.begin(), neutral_.end(), out.begin());
  for (std::size_t pass = 0; pass <= passes_.size(); ++pass) {
    if (pass == first_head_pass_) {
      lip_contact_.apply(out, neutral_);
      eyeball_contact_.apply(values, out);
    }
    if (pass < passes_.size()) apply(passes_[pass], values, out.data(), neutral_.data());
  }
}

// The fold guard (fae/animation/fold_guard.hpp) on the posed frame, the head's turn included (a
// face is compared with its neutral normal, as the suites compare it): when faces are turned over,
// the FAPs moving them are drawn back by a common factor t, the largest (to 2^-kGuardHalvings)
// that leaves none turned. t = 0 must leave none: when it does not, the FAPs moving what is still
// turned join in (at last every FAP but the head's: the neutral face, turned rigidly).
bool Animator::guard(FapValues& values, std::span<float> out) const noexcept {
  if (guard_.empty()) return false;
  FapMask active;
  for (int n = 1; n <= kFapCount; ++n) active[std::size_t(n)] = values[std::size_t(n)] != 0;
  FapMask moving;
  if (!guard_.turned(out, active, moving)) return false;
  FapValues trial = values;
  auto scaled = [&](double t) {
    for (int n = 1; n <= kFapCount; ++n)
      trial[std::size_t(n)] = moving[std::size_t(n)] ? t * values[std::size_t(n)] : values[std::size_t(n)];
  };
  for (int round = 0;; ++round) {
    scaled(0);
    pose(trial, out);
    FapMask more;
    if (!guard_.turned(out, active & ~moving, more)) break;
    moving |= round < 3 ? more : active;
  }
  // out holds the pose at lo (0 here) whenever the last trial was lo's.
  double lo = 0, hi = 1;
  bool at_lo = true;
  for (int i = 0; i < kGuardHalvings; ++i) {
    const double mid = 0.5 * (lo + hi);
    scaled(mid);
    pose(trial, out);
    FapMask turned_by;
    at_lo = !guard_.turned(out, active, turned_by);
    (at_lo ? lo : hi) = mid;
  }
  scaled(lo);
  values = trial;
  if (!at_lo) pose(values, out);
  return true;
}

void Animator::apply(const Compiled& c, const FapValues& values, float* o, const float* p0) noexcept {
  const std::size_t n = c.vertices.size();
  const std::int32_t* vs = c.vertices.data();
  switch (c.pass) {
    case Pass::displace: {
      const double F = values[static_cast<std::size_t>(c.fap[0])];
      if (F == 0) break;
      const Place p = locate(c.borders[0], F);
      // In an interval next to 0 the effect is F times its slope (the effect at 0 is nothing):
      // half the table read, and the common case (most values lie there for a linear rule).
      if (const int z = c.zero; (p.slope == z || p.slope == z - 1) && (F > 0) == (p.slope == z)) {
        add_scaled(o, vs, n, static_cast<float>(F),
                   c.slope[0].data() + static_cast<std::size_t>(p.slope) * n * 3);
        break;
      }
      const float* at = c.at_border[0].data() + static_cast<std::size_t>(p.at) * n * 3;
      const float* sl = c.slope[0].data() + static_cast<std::size_t>(p.slope) * n * 3;
      const float t = p.offset;
      for (std::size_t i = 0; i < n; ++i) {
        float* q = o + static_cast<std::size_t>(vs[i]) * 3;
        q[0] += at[3 * i] + t * sl[3 * i];
        q[1] += at[3 * i + 1] + t * sl[3 * i + 1];
        q[2] += at[3 * i + 2] + t * sl[3 * i + 2];
      }
      break;
    }
    case Pass::displace_shared: {
      const double F = values[static_cast<std::size_t>(c.fap[0])];
      if (F == 0) break;
      const Place p = locate(c.borders[0], F);
      const float f = c.at_border[0][static_cast<std::size_t>(p.at)] +
                      p.offset * c.slope[0][static_cast<std::size_t>(p.slope)];
      if (f == 0) break;
      add_scaled(o, vs, n, f, c.scale.data());
      break;
    }
    case Pass::rotate_each: {
      const double F = values[static_cast<std::size_t>(c.fap[0])];
      if (F == 0) break;
      const Place p = locate(c.borders[0], F);
      const float* at = c.at_border[0].data() + static_cast<std::size_t>(p.at) * n;
      const float* sl = c.slope[0].data() + static_cast<std::size_t>(p.slope) * n;
      const float t = p.offset;
      const Eigen::Vector3f a = c.axis[0];
      for (std::size_t i = 0; i < n; ++i) {
        const float angle = at[i] + t * sl[i];
        if (angle == 0) continue;
        const Eigen::Matrix3f R = Eigen::AngleAxisf(angle, a).toRotationMatrix();
        turn_vertex(c, R, o, p0, static_cast<std::size_t>(vs[i]));
      }
      break;
    }
    case Pass::rotate_shared: {
      // The fused turns, first rule first: q = q_last ... q_first.
      Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
      bool any = false;
      for (int r = 0; r < c.rules; ++r) {
        const double F = values[static_cast<std::size_t>(c.fap[r])];
        if (F == 0) continue;
        const Place p = locate(c.borders[r], F);
        const float angle = c.at_border[r][static_cast<std::size_t>(p.at)] +
                            p.offset * c.slope[r][static_cast<std::size_t>(p.slope)];
        q = turn(c.axis[r], angle) * q;
        any = true;
      }
      if (!any) break;
      // A vertex of scale s turns by s times the whole turn theta about its axis u (slerp from
      // rest), by Rodrigues: R r = r + sin(phi) u x r + (1 - cos(phi)) u x (u x r), phi = s theta,
      // with sin(phi) = 2 sin(phi/2) cos(phi/2) and 1 - cos(phi) = 2 sin^2(phi/2).
      const float sin_half = q.vec().norm();
      const float theta = 2 * std::atan2(sin_half, q.w());
      const Eigen::Vector3f u = sin_half > 0 ? Eigen::Vector3f(q.vec() / sin_half) : Eigen::Vector3f::UnitX();
      const float ux = u.x(), uy = u.y(), uz = u.z();
      const float px = c.pivot.x(), py = c.pivot.y(), pz = c.pivot.z();
      const bool local = c.stage == RuleStage::local;
      const float* sc = c.scale.data();
      // A vertex's a = sin(phi), b = 1 - cos(phi), then its turn about the pivot.
      auto turn_one = [&](std::size_t i, float a, float b) {
        const std::size_t v = static_cast<std::size_t>(vs[i]) * 3;
        float* w = o + v;
        const float* from = local ? p0 + v : w;
        const float rx = from[0] - px, ry = from[1] - py, rz = from[2] - pz;
        const float cx = uy * rz - uz * ry, cy = uz * rx - ux * rz, cz = ux * ry - uy * rx;
        const float dx = uy * cz - uz * cy, dy = uz * cx - ux * cz, dz = ux * cy - uy * cx;
        w[0] += a * cx + b * dx;
        w[1] += a * cy + b * dy;
        w[2] += a * cz + b * dz;
      };
      // Scale 1: the whole turn, r -> r + a u x r + b u x (u x r) = r + M r, one matrix for every
      // vertex of a run (consecutive in the mesh: a loop the compiler vectorises).
      const float a1 = 2 * sin_half * q.w(), b1 = 2 * sin_half * sin_half;
      const float m00 = -b1 * (uy * uy + uz * uz), m11 = -b1 * (ux * ux + uz * uz),
                  m22 = -b1 * (ux * ux + uy * uy);
      const float m01 = b1 * ux * uy - a1 * uz, m10 = b1 * ux * uy + a1 * uz;
      const float m02 = b1 * ux * uz + a1 * uy, m20 = b1 * ux * uz - a1 * uy;
      const float m12 = b1 * uy * uz - a1 * ux, m21 = b1 * uy * uz + a1 * ux;
      for (const auto& [first, last] : c.rigid_runs) {
        const std::size_t v = static_cast<std::size_t>(vs[first]) * 3;
        float* w = o + v;
        const float* from = local ? p0 + v : w;
        const std::size_t count = (last - first) * std::size_t{3};
        for (std::size_t k = 0; k < count; k += 3) {
          const float rx = from[k] - px, ry = from[k + 1] - py, rz = from[k + 2] - pz;
          const float dx = m00 * rx + m01 * ry + m02 * rz, dy = m10 * rx + m11 * ry + m12 * rz,
                      dz = m20 * rx + m21 * ry + m22 * rz;
          w[k] += dx;
          w[k + 1] += dy;
          w[k + 2] += dz;
        }
      }
      for (std::uint32_t i : c.bending) {
        float sh = 0, ch = 1;
        sin_cos(0.5f * sc[i] * theta, sh, ch);
        turn_one(i, 2 * sh * ch, 2 * sh * sh);
      }
      break;
    }
  }
}

MatrixX3d animate_reference(const Mesh& neutral, const RuleSet& rules, const FapValues& values) {
  MatrixX3d V = neutral.V;
  MatrixX3d local = MatrixX3d::Zero(V.rows(), 3);
  for (RuleStage stage : {RuleStage::rigid_parts, RuleStage::local, RuleStage::head}) {
    if (stage == RuleStage::head) {
      V += local;
      const EyeballContact eyeballs = make_eyeball_contact(neutral, rules.rules);
      if (!rules.lip_contact.empty() || !eyeballs.empty()) {
        std::vector<float> p(static_cast<std::size_t>(V.size())), p0(p.size());
        for (Eigen::Index v = 0; v < V.rows(); ++v)
          for (int k = 0; k < 3; ++k) {
            p[static_cast<std::size_t>(v * 3 + k)] = static_cast<float>(V(v, k));
            p0[static_cast<std::size_t>(v * 3 + k)] = static_cast<float>(neutral.V(v, k));
          }
        rules.lip_contact.apply(p, p0);
        eyeballs.apply(values, p);
        for (Eigen::Index v = 0; v < V.rows(); ++v)  // only what the contacts moved
          for (int k = 0; k < 3; ++k)
            if (const float x = p[static_cast<std::size_t>(v * 3 + k)]; x != static_cast<float>(V(v, k)))
              V(v, k) = x;
      }
    }
    for (const Rule& r : rules.rules) {
      if (r.stage != stage) continue;
      const double F = values[static_cast<std::size_t>(r.fap)];
      if (stage == RuleStage::local) {
        MatrixX3d moved = neutral.V;
        apply_rule_reference(r, F, moved);
        local += moved - neutral.V;
      } else {
        apply_rule_reference(r, F, V);
      }
    }
  }
  return V;
}

}  // namespace fae
