#include "fae/rules/eyeball_contact.hpp"

#include <algorithm>
#include <cmath>

namespace fae {
namespace {

const Rule* rule_of(const std::vector<Rule>& rules, int fap) {
  for (const Rule& r : rules)
    if (r.fap == fap) return &r;
  return nullptr;
}

}  // namespace

EyeballContact make_eyeball_contact(const Mesh& neutral, const std::vector<Rule>& rules) {
  EyeballContact out;
  const std::size_t nv = static_cast<std::size_t>(neutral.V.rows());
  struct Eye {
    int turns[2], thrust, lids[2];
  };
  for (const Eye& eye : {Eye{{23, 25}, 27, {19, 21}}, Eye{{24, 26}, 28, {20, 22}}}) {
    const Rule* turn = nullptr;
    for (int f : eye.turns)
      if (const Rule* r = rule_of(rules, f); r && r->kind == RuleKind::rotation && !r->vertices.empty()) {
        turn = r;
        break;
      }
    if (!turn) continue;
    EyeballContact::Ball ball;
    ball.centre = turn->pivot;
    std::vector<float> d;
    std::vector<char> on_ball(nv, 0);
    for (std::int32_t v : turn->vertices) {
      if (v < 0 || static_cast<std::size_t>(v) >= nv) continue;
      on_ball[static_cast<std::size_t>(v)] = 1;
      d.push_back(static_cast<float>((neutral.V.row(v).transpose().cast<float>() - ball.centre).norm()));
    }
    if (d.empty()) continue;
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    ball.radius = d[d.size() / 2];
    if (!(ball.radius > 0) || !std::isfinite(ball.radius)) continue;
    // The thrust: the ball's displacement at the thrust rule's borders (a vertex of the ball).
    if (const Rule* t = rule_of(rules, eye.thrust); t && t->kind == RuleKind::displacement) {
      const auto at = std::find_if(t->vertices.begin(), t->vertices.end(), [&](std::int32_t v) {
        return v >= 0 && static_cast<std::size_t>(v) < nv && on_ball[static_cast<std::size_t>(v)];
      });
      if (at != t->vertices.end() && t->intervals() > 0) {
        const std::size_t i = static_cast<std::size_t>(at - t->vertices.begin());
        const int K = t->intervals();
        const int zero =
            static_cast<int>(std::find(t->borders.begin(), t->borders.end(), 0.0f) - t->borders.begin());
        ball.thrust = eye.thrust;
        ball.borders = t->borders;
        ball.at.assign(3 * static_cast<std::size_t>(K + 1), 0.0f);
        for (int j = zero + 1; j <= K; ++j)
          for (int c = 0; c < 3; ++c)
            ball.at[3 * std::size_t(j) + std::size_t(c)] =
                ball.at[3 * std::size_t(j - 1) + std::size_t(c)] +
                (t->borders[std::size_t(j)] - t->borders[std::size_t(j - 1)]) * t->entry(i, j - 1, c);
        for (int j = zero - 1; j >= 0; --j)
          for (int c = 0; c < 3; ++c)
            ball.at[3 * std::size_t(j) + std::size_t(c)] =
                ball.at[3 * std::size_t(j + 1) + std::size_t(c)] -
                (t->borders[std::size_t(j + 1)] - t->borders[std::size_t(j)]) * t->entry(i, j, c);
      }
    }
    // Its lids: the vertices of the eye's lid rules within three radii, not on the ball.
    std::vector<std::int32_t> lid;
    for (int f : eye.lids)
      if (const Rule* r = rule_of(rules, f))
        for (std::int32_t v : r->vertices)
          if (v >= 0 && static_cast<std::size_t>(v) < nv && !on_ball[static_cast<std::size_t>(v)])
            lid.push_back(v);
    std::sort(lid.begin(), lid.end());
    lid.erase(std::unique(lid.begin(), lid.end()), lid.end());
    ball.first = out.lids.size();
    for (std::int32_t v : lid) {
      const float dist = (neutral.V.row(v).transpose().cast<float>() - ball.centre).norm();
      if (!(dist < 3 * ball.radius)) continue;
      out.lids.push_back({v, std::min(ball.radius, dist)});
    }
    ball.end = out.lids.size();
    out.balls.push_back(std::move(ball));
  }
  return out;
}

Eigen::Vector3f EyeballContact::centre(const Ball& ball, const FapValues& values) const noexcept {
  if (ball.thrust == 0) return ball.centre;
  const double F = values[static_cast<std::size_t>(ball.thrust)];
  if (F == 0) return ball.centre;
  const std::vector<float>& b = ball.borders;
  const int K = static_cast<int>(b.size()) - 1;
  // The interval holding F (the outer ones extend without bound).
  int k = 0;
  while (k < K - 1 && F > b[static_cast<std::size_t>(k + 1)]) ++k;
  const float t = static_cast<float>((F - b[std::size_t(k)]) / (b[std::size_t(k + 1)] - b[std::size_t(k)]));
  Eigen::Vector3f d;
  for (int c = 0; c < 3; ++c) {
    const float a = ball.at[3 * std::size_t(k) + std::size_t(c)],
                e = ball.at[3 * std::size_t(k + 1) + std::size_t(c)];
    d[c] = a + t * (e - a);
  }
  return ball.centre + d;
}

void EyeballContact::apply(const FapValues& values, std::span<float> p) const noexcept {
  for (const Ball& ball : balls) {
    const Eigen::Vector3f c = centre(ball, values);
    for (std::size_t i = ball.first; i < ball.end; ++i) {
      const Lid& lid = lids[i];
      float* q = p.data() + 3 * static_cast<std::size_t>(lid.vertex);
      const float rx = q[0] - c.x(), ry = q[1] - c.y(), rz = q[2] - c.z();
      const float d2 = rx * rx + ry * ry + rz * rz;
      if (!(d2 < lid.allowed * lid.allowed) || !(d2 > 0)) continue;
      const float s = lid.allowed / std::sqrt(d2);
      q[0] = c.x() + s * rx;
      q[1] = c.y() + s * ry;
      q[2] = c.z() + s * rz;
    }
  }
}

}  // namespace fae
