// The Simple profile's checks (conformance/simple/manifest.yaml).
#include <fmt/format.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "conformance_checks.hpp"
#include "fae/core/working_range.hpp"
#include "fae/model/model_source.hpp"
#include "fae/model/semantics.hpp"
#include "fae/stream/builtin_sequence.hpp"
#include "fae/stream/fap_decoder.hpp"
#include "fae/stream/fap_stream.hpp"
#include "fae/stream/fit.hpp"

namespace fae::conformance {
namespace {

Eigen::Vector3d at(std::span<const float> p, int v) {
  return {p[static_cast<std::size_t>(v) * 3], p[static_cast<std::size_t>(v) * 3 + 1],
          p[static_cast<std::size_t>(v) * 3 + 2]};
}

std::string movement_of(const FaceModel& m, int fap) {
  const std::string& s = m.fap[static_cast<std::size_t>(fap)].movement;
  if (!s.empty()) return s;
  return fap_rule(fap) ? fap_rule(fap)->movement : "";
}

double range_of(int fap) { return fap_info(fap).default_range_fapu(); }

// The FAP values of a case: fractions of the default range, positive ones only for a
// unidirectional FAP; within `exact` (the rules' exact range) when given, a value beyond it
// taken at its edge.
std::vector<double> values_of(const ConformanceCase& c, int fap,
                              std::array<double, 2> exact = {-1e300, 1e300}) {
  std::vector<double> out;
  auto it = c.numbers.find("values");
  if (it == c.numbers.end()) return out;
  for (double f : it->second) {
    if (fap_info(fap).direction == Direction::unidirectional && f < 0) continue;
    const double v = std::clamp(std::round(f * range_of(fap)), std::ceil(exact[0]), std::floor(exact[1]));
    if (v != 0 && std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  return out;
}

// The values a working-range case sends a FAP: the working range's ends (fae/core/working_range.hpp),
// the corpus's furthest values and half of each, on each side the range has.
std::vector<double> working_values(int fap) {
  const WorkingRange& r = working_range(fap);
  std::vector<double> out;
  for (double v : {r.low, r.corpus_low, 0.5 * r.corpus_low, 0.5 * r.corpus_high, r.corpus_high, r.high}) {
    v = std::round(v);
    if (v != 0 && v >= r.low && v <= r.high && std::find(out.begin(), out.end(), v) == out.end())
      out.push_back(v);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// "exact over [-0.07, 0.10] of the range": the rules' exact range as fractions of the default.
std::string exact_figure(const Subject& S, int fap) {
  const auto& x = S.exact[static_cast<std::size_t>(fap)];
  const double R = range_of(fap);
  return fmt::format("exact over [{:.2f}, {:.2f}] of the range", std::max(-1.0, x[0] / R),
                     std::min(1.0, x[1] / R));
}

// The exact range reaches at least `fraction` of the default range on each side the FAP uses.
bool exact_range_enough(const Subject& S, int fap, double fraction) {
  const auto& x = S.exact[static_cast<std::size_t>(fap)];
  const double R = range_of(fap);
  const bool uni = fap_info(fap).direction == Direction::unidirectional;
  return x[1] >= fraction * R && (uni || x[0] <= -fraction * R);
}

// The mirror of a feature point across the face's midline (2.4 <-> 2.5, 3.7 <-> 3.12, ...).
FeaturePointId mirror_of(FeaturePointId id) {
  static const std::map<FeaturePointId, FeaturePointId> pairs = [] {
    std::map<FeaturePointId, FeaturePointId> m;
    const int p[][4] = {{2, 4, 2, 5},    {2, 6, 2, 7},   {2, 8, 2, 9},   {2, 11, 2, 12}, {2, 13, 2, 14},
                        {3, 1, 3, 2},    {3, 3, 3, 4},   {3, 5, 3, 6},   {3, 7, 3, 12},  {3, 8, 3, 11},
                        {3, 9, 3, 10},   {3, 13, 3, 14}, {4, 1, 4, 2},   {4, 3, 4, 4},   {4, 5, 4, 6},
                        {5, 1, 5, 2},    {5, 3, 5, 4},   {6, 3, 6, 4},   {8, 3, 8, 4},   {8, 5, 8, 6},
                        {8, 7, 8, 8},    {8, 9, 8, 10},  {9, 1, 9, 2},   {9, 4, 9, 5},   {9, 6, 9, 7},
                        {9, 13, 9, 14},  {10, 1, 10, 2}, {10, 3, 10, 4}, {10, 5, 10, 6}, {10, 7, 10, 8},
                        {10, 9, 10, 10}, {11, 2, 11, 3}};
    for (const auto& q : p) {
      const FeaturePointId a{std::uint8_t(q[0]), std::uint8_t(q[1])},
          b{std::uint8_t(q[2]), std::uint8_t(q[3])};
      m[a] = b;
      m[b] = a;
    }
    return m;
  }();
  auto it = pairs.find(id);
  return it == pairs.end() ? id : it->second;
}

// Distance from p to the nearest of the faces (of the neutral mesh) near it.
double distance_to_surface(const Mesh& mesh, const std::vector<int>& faces, const Eigen::Vector3d& p) {
  double best = 1e300;
  for (int f : faces) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                          c = mesh.V.row(mesh.F(f, 2));
    // Closest point on triangle (Ericson, Real-Time Collision Detection, 5.1.5).
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    Eigen::Vector3d q;
    if (d1 <= 0 && d2 <= 0) {
      q = a;
    } else {
      const Eigen::Vector3d bp = p - b;
      const double d3 = ab.dot(bp), d4 = ac.dot(bp);
      const Eigen::Vector3d cp = p - c;
      const double d5 = ab.dot(cp), d6 = ac.dot(cp);
      const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
      if (d3 >= 0 && d4 <= d3)
        q = b;
      else if (d6 >= 0 && d5 <= d6)
        q = c;
      else if (vc <= 0 && d1 >= 0 && d3 <= 0)
        q = a + d1 / (d1 - d3) * ab;
      else if (vb <= 0 && d2 >= 0 && d6 <= 0)
        q = a + d2 / (d2 - d6) * ac;
      else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        q = b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
      else {
        const double den = 1 / (va + vb + vc);
        q = a + ab * (vb * den) + ac * (vc * den);
      }
    }
    best = std::min(best, (p - q).norm());
  }
  return best;
}

// Mean length of the mesh edges at vertex v.
double edge_at(const Subject& S, int v) {
  double sum = 0;
  int n = 0;
  for (const auto& e : S.sound_mesh->edges())
    if (e[0] == v || e[1] == v) {
      sum += (S.model.mesh.V.row(e[0]) - S.model.mesh.V.row(e[1])).norm();
      ++n;
    }
  return n ? sum / n : 0.0;
}

}  // namespace

Runner::Runner(const Registry& registry, const ConformanceProfile& profile, const ConformanceOptions& options,
               std::function<void(ConformanceLine)> emit)
    : registry_(registry), profile_(profile), options_(options), emit_(std::move(emit)) {}

std::vector<std::string> Runner::models() const {
  if (!model_override_.empty()) return model_override_;
  return !options_.models.empty() ? options_.models : profile_.models;
}

std::vector<std::string> Runner::weightings() const {
  if (options_.weightings.size() == 1 && options_.weightings[0] == "all") {
    std::vector<std::string> out;
    for (const auto* e : registry_.of_kind(PluginKind::weighting)) out.push_back(e->descriptor->id);
    return out;
  }
  if (!options_.weightings.empty()) return options_.weightings;
  return {profile_.weighting.empty() ? kDefaultWeighting : profile_.weighting};
}

void Runner::line(const ConformanceCase& c, const std::string& subject, bool pass, std::string figure) {
  emit_({c.id, subject, pass, std::move(figure)});
}

Expected<FaceModel> Runner::model(const std::string& spec) const {
  if (auto prepared = prepared_.find(spec); prepared != prepared_.end()) return prepared->second;
  Diagnostics diag;
  return load_model_source(spec, diag);
}

Expected<void> Runner::each_subject(const std::function<Expected<void>(const Subject&)>& check) {
  for (const auto& m : models())
    for (const auto& w : weightings()) {
      auto s = subject(m, w);
      if (!s) return s.error();
      if (auto r = check(**s); !r) return r;
    }
  return {};
}

Expected<Subject*> Runner::subject(const std::string& spec, const std::string& weighting) {
  const std::string key = spec + "|" + weighting;
  if (auto it = subjects_.find(key); it != subjects_.end()) return it->second.get();
  auto s = std::make_unique<Subject>();
  s->model_spec = spec;
  s->weighting = weighting;
  Diagnostics diag;
  auto loaded = model(spec);
  if (!loaded) return loaded.error().with_context("conformance model " + spec);
  s->model = std::move(*loaded);
  RuleOptions ro;
  ro.weighting = weighting;
  auto rules = generate_rules(s->model, registry_, ro, diag);
  if (!rules) return rules.error().with_context(fmt::format("conformance model {} with {}", spec, weighting));
  s->rules = std::move(*rules);
  s->fapu = s->rules.fapu;
  s->animator = std::make_unique<Animator>(s->model.mesh, s->rules);
  {
    RuleSet alone = s->rules;
    alone.lip_contact = {};
    alone.lid_contact = {};
    alone.joints = {};
    s->rules_alone = std::make_unique<Animator>(s->model.mesh, alone, AnimatorOptions{false, false});
  }
  const auto n = s->animator->neutral();
  s->neutral.assign(n.begin(), n.end());
  const Mesh& mesh = s->model.mesh;
  s->sound_mesh = std::make_unique<SoundMesh>(mesh);
  s->all_faces.resize(static_cast<std::size_t>(mesh.F.rows()));
  for (std::size_t f = 0; f < s->all_faces.size(); ++f) s->all_faces[f] = int(f);
  s->all_edges.resize(s->sound_mesh->edges().size());
  for (std::size_t e = 0; e < s->all_edges.size(); ++e) s->all_edges[e] = int(e);
  for (auto& r : s->exact)
    r = {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (const Rule& r : s->rules.rules) {
    auto& x = s->exact[static_cast<std::size_t>(r.fap)];
    x = {std::max(x[0], double(r.low)), std::min(x[1], double(r.high))};
  }
  for (int n2 = kFirstLowLevelFap; n2 <= kFapCount; ++n2) {
    auto& moved = s->moved[static_cast<std::size_t>(n2)];
    moved.assign(static_cast<std::size_t>(mesh.V.rows()), 0);
    const FapSemantics& sem = s->model.fap[static_cast<std::size_t>(n2)];
    for (int v : sem.domain) moved[static_cast<std::size_t>(v)] = 1;
    for (const std::string& b : sem.carries)
      if (const RigidPart* body = s->model.rigid_part(b))
        for (int v : body->vertices) moved[static_cast<std::size_t>(v)] = 1;
    if (is_eyeball_thrust(n2))  // a thrust carries its lids (fae/rules/rule_generation.hpp)
      for (int lid : eyeball_thrust_lids(n2))
        for (int v : s->model.fap[static_cast<std::size_t>(lid)].domain)
          moved[static_cast<std::size_t>(v)] = 1;
  }
  // And the skin its reach took on (fae/rules/reach.hpp), within the FAP's region: at most
  // max_reach_es ES0 from its feature point.
  for (const Rule& r : s->rules.rules) {
    auto& moved = s->moved[static_cast<std::size_t>(r.fap)];
    const int fp = s->model.vertex_of(fap_info(r.fap).feature_point);
    if (fp < 0) continue;
    const double region = max_reach_es(r.fap) * s->fapu.es0 * (1 + 1e-9);
    for (int v : r.vertices)
      if ((mesh.V.row(v) - mesh.V.row(fp)).norm() <= region) moved[static_cast<std::size_t>(v)] = 1;
  }
  for (int lid : {19, 20, 21, 22})
    for (int v : s->model.fap[static_cast<std::size_t>(lid)].domain) s->lid_vertices.push_back(v);
  std::sort(s->lid_vertices.begin(), s->lid_vertices.end());
  s->lid_vertices.erase(std::unique(s->lid_vertices.begin(), s->lid_vertices.end()), s->lid_vertices.end());
  for (const char* name : {"eye_l", "eye_r"}) {
    const RigidPart* body = s->model.rigid_part(name);
    if (!body || body->vertices.size() < 3) continue;
    // The ball turns about its pivot.
    Subject::Eye eye;
    eye.vertices = body->vertices;
    eye.centre = body->pivot;
    eye.radius = body_radius(mesh, *body);
    for (int v : s->lid_vertices) eye.lid_distance.push_back((mesh.V.row(v).transpose() - eye.centre).norm());
    s->eyes.push_back(std::move(eye));
  }
  for (const auto& pr : {std::array<int, 4>{2, 2, 2, 3}, {2, 6, 2, 8}, {2, 7, 2, 9}}) {
    const int u = s->model.vertex_of({std::uint8_t(pr[0]), std::uint8_t(pr[1])});
    const int l = s->model.vertex_of({std::uint8_t(pr[2]), std::uint8_t(pr[3])});
    if (u >= 0 && l >= 0) s->lip_pairs.push_back({u, l, mesh.V(u, 1) - mesh.V(l, 1)});
  }
  Subject* out = s.get();
  subjects_[key] = std::move(s);
  return out;
}

Soundness soundness(const Subject& s, std::span<const float> p, const FapValues& values) {
  Soundness q;
  for (float x : p)
    if (!std::isfinite(x)) {
      q.finite = false;
      return q;
    }
  const Eigen::Index n = s.model.mesh.V.rows();
  MatrixX3d P(n, 3);
  for (Eigen::Index v = 0; v < n; ++v) P.row(v) = at(p, int(v)).transpose();
  // Folds (a face whose normal opposes its neighbours'; rotation does not count) and strain,
  // measured as rule generation measures them (fae/rules/sound_mesh.hpp).
  q.folds = s.sound_mesh->folds(P, s.all_faces);
  q.turned = s.sound_mesh->turned(P, s.all_faces);
  q.strain = s.sound_mesh->strain(P, s.all_edges);
  // Eyelids outside the eyeballs: each eyeball's centre where the rigid motion of its vertices
  // (a least-squares fit) now puts it.
  for (const Subject::Eye& eye : s.eyes) {
    const Eigen::Index k = Eigen::Index(eye.vertices.size());
    Eigen::Matrix3Xd from(3, k), to(3, k);
    for (Eigen::Index i = 0; i < k; ++i) {
      from.col(i) = s.model.mesh.V.row(eye.vertices[std::size_t(i)]).transpose();
      to.col(i) = P.row(eye.vertices[std::size_t(i)]).transpose();
    }
    const Eigen::Matrix4d T = Eigen::umeyama(from, to, false);
    const Eigen::Vector3d c = T.topLeftCorner<3, 3>() * eye.centre + T.topRightCorner<3, 1>();
    for (std::size_t i = 0; i < s.lid_vertices.size(); ++i) {
      const double allowed = std::min(eye.radius, eye.lid_distance[i]);
      const double d = (P.row(s.lid_vertices[i]).transpose() - c).norm();
      if (d < allowed) q.lid_depth = std::max(q.lid_depth, (allowed - d) / eye.radius);
    }
  }
  // Inner lips: the upper contour points stay above the lower ones, along the head's up, by
  // no less than at neutral.
  auto turn = [&](int fap) {  // the head FAP's value as its rule takes it (held beyond its exact range)
    const auto& x = s.exact[static_cast<std::size_t>(fap)];
    return std::clamp(values[static_cast<std::size_t>(fap)], x[0], x[1]) * kAngleUnitRad;
  };
  const Eigen::Quaterniond head = Eigen::AngleAxisd(turn(50), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(turn(49), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(turn(48), Eigen::Vector3d::UnitX());
  const Eigen::Vector3d up = head * Eigen::Vector3d::UnitY();
  for (const Subject::LipPair& lp : s.lip_pairs) {
    const double gap = (P.row(lp.upper) - P.row(lp.lower)).dot(up.transpose());
    const double crossing = std::min(0.0, lp.gap) - gap;
    if (crossing > 0) q.lip_crossing = std::max(q.lip_crossing, crossing / s.fapu.mns0);
  }
  return q;
}

bool sound(const Soundness& q, const ConformanceCase& c) {
  return q.finite && q.folds == 0 && q.turned == 0 && q.strain <= c.number("strain", 4.0) &&
         q.lip_crossing <= c.number("lips_tolerance", 0.02) &&
         q.lid_depth <= c.number("eyelid_tolerance", 0.01);
}

std::string describe(const Soundness& q) {
  if (!q.finite) return "NaN or infinite position";
  return fmt::format(
      "folds {}, turned over {}, strain {:.3f}, lips cross {:.4f} MNS0, lids in eyeball {:.4f} of radius",
      q.folds, q.turned, q.strain, q.lip_crossing, q.lid_depth);
}

// The one list of checks a manifest's `check:` may name, of both profiles.
Expected<void> Runner::run(const ConformanceCase& c) {
  using Check = Expected<void> (Runner::*)(const ConformanceCase&);
  static const std::map<std::string, Check, std::less<>> checks{
      {"neutral", &Runner::neutral},
      {"translation", &Runner::translation},
      {"working_range_exact", &Runner::working_range_exact},
      {"rotation", &Runner::rotation},
      {"outside_domain", &Runner::outside_domain},
      {"sweep", &Runner::sweep},
      {"corpus", &Runner::corpus},
      {"mirror", &Runner::mirror},
      {"hold", &Runner::hold},
      {"viseme_blend", &Runner::viseme_blend},
      {"expression_blend", &Runner::expression_blend},
      {"high_level_full", &Runner::high_level_full},
      {"calibration_exact", &Runner::calibration_exact},
      {"calibration_subsets", &Runner::calibration_subsets},
      {"calibration_inversion", &Runner::calibration_inversion},
      {"calibration_distortion", &Runner::calibration_distortion},
      {"calibration_rigid", &Runner::calibration_rigid},
      {"calibration_eyeballs", &Runner::calibration_eyeballs},
      {"calibration_texture", &Runner::calibration_texture},
      {"calibration_simple", &Runner::calibration_simple},
      {"calibration_simple_mirror", &Runner::calibration_simple},
      {"calibration_simple_known_open", &Runner::calibration_simple},
      {"calibration_degenerate", &Runner::calibration_degenerate},
      {"fit_linear_copy", &Runner::fit_hand_worked},
      {"fit_polynomial", &Runner::fit_hand_worked},
      {"fit_impulse", &Runner::fit_hand_worked},
      {"fit_denominator", &Runner::fit_hand_worked},
      {"fit_priority_fallback", &Runner::fit_hand_worked},
      {"fit_transmitted_untouched", &Runner::fit_hand_worked},
      {"fit_refused", &Runner::fit_refused},
      {"fit_shipped_corpus", &Runner::fit_shipped_corpus},
  };
  const auto it = checks.find(c.check);
  if (it == checks.end())
    return make_error(ErrorCode::not_found, fmt::format("conformance case {}: no check '{}'", c.id, c.check));
  return (this->*(it->second))(c);
}

Expected<void> Runner::neutral(const ConformanceCase& c) {
  return each_subject([&](const Subject& S) -> Expected<void> {
    std::vector<float> out(S.neutral.size());
    FapValues zero{};
    S.animator->animate(zero, out);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < out.size(); ++i)
      differ += out[i] != float(S.model.mesh.V(Eigen::Index(i / 3), Eigen::Index(i % 3)));
    line(c, S.label(), differ == 0, fmt::format("{} coordinates differ from the neutral mesh", differ));
    return {};
  });
}

Expected<void> Runner::translation(const ConformanceCase& c) {
  const double tol = c.number("tolerance", 1e-3), surf_tol = c.number("surface_tolerance", 0.05);
  const double min_exact = c.number("min_exact_range", 0.05);
  const double surf_edge = c.number("surface_edge_fraction", 0.1);
  const bool working = c.number("working_range", 0) != 0;
  return each_subject([&](const Subject& S) -> Expected<void> {
    const Mesh& mesh = S.model.mesh;
    std::vector<float> out(S.neutral.size()), full(S.neutral.size());
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      const FapInfo& info = fap_info(n);
      if (info.is_rotation() || info.axis() < 0 || !S.model.fap[static_cast<std::size_t>(n)].defined)
        continue;
      const int fp = S.model.vertex_of(info.feature_point);
      const std::string mv = movement_of(S.model, n);
      const double unit = S.fapu.unit(info.unit);
      const auto& exact = S.exact[static_cast<std::size_t>(n)];
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[info.axis()] = info.sign();
      double worst = 0, worst_off = 0, worst_surface = 0;
      bool any_straight = false;
      std::string contact;
      // Over the working range, the values the rules are exact at (the part their certificate
      // covers: the working_range_exact case reports the rest); else fractions of the default range.
      std::vector<double> values = working ? working_values(n) : values_of(c, n, exact);
      if (working)
        values.erase(std::remove_if(values.begin(), values.end(),
                                    [&](double v) { return v < exact[0] || v > exact[1]; }),
                     values.end());
      for (double v : values) {
        FapValues fv{};
        fv[static_cast<std::size_t>(n)] = v;
        S.rules_alone->pose(fv, out);
        const Eigen::Vector3d d = at(out, fp) - mesh.V.row(fp).transpose();
        // Outputs are float32: an error within 4 ulp of the point's coordinates is rounding.
        const double ulp = 4 * std::numeric_limits<float>::epsilon() * at(out, fp).cwiseAbs().maxCoeff();
        worst = std::max(worst, std::max(0.0, std::abs(d.dot(axis) - v * unit) - ulp) / unit);
        // A translate_surface side that heads toward an eye moves straight, as translate_axis does.
        const bool straight = mv == "translate_axis" || (mv == "translate_surface" &&
                                                         heads_toward_eye(S.model, mesh.V.row(fp).transpose(),
                                                                          info.axis(), v * info.sign()));
        any_straight = any_straight || straight;
        if (straight) worst_off = std::max(worst_off, (d - d.dot(axis) * axis).norm() / unit);
        if (mv == "translate_surface" && !straight && d.norm() > 0) {
          // The surface is known to the mesh's resolution: the allowance is the larger of
          // surface_tolerance x the move and surface_edge_fraction x the mean edge at the point.
          const double allowed = std::max(surf_tol * d.norm(), surf_edge * edge_at(S, fp));
          worst_surface =
              std::max(worst_surface, distance_to_surface(mesh, S.all_faces, at(out, fp)) / allowed);
        }
        if (!working) continue;
        // The decoder with its contacts: where they stop the feature point (the lips or lids
        // met), the value is contact-limited, reported apart from the exact ones.
        S.animator->animate(fv, full);
        const double got = (at(full, fp) - mesh.V.row(fp).transpose()).dot(axis) / (v * unit);
        if (std::abs(got - 1) * std::abs(v) > tol)
          contact += fmt::format("{}{}: {:.2f}", contact.empty() ? "contact-limited at " : ", ", v, got);
      }
      // Over the working range the case checks exactness where the rules are exact; how far that
      // reaches is the working_range_exact case's.
      const bool pass = worst <= tol && worst_off <= tol && worst_surface <= 1 &&
                        (working || exact_range_enough(S, n, min_exact));
      std::string fig;
      if (working) {
        const WorkingRange& r = working_range(n);
        fig = fmt::format(
            "exact over [{:.1f}, {:.1f}] of its working range [{}, {}] ({:.2f} and {:.2f} of its ends)",
            std::max(exact[0], r.low), std::min(exact[1], r.high), r.low, r.high,
            r.low < 0 ? std::min(1.0, exact[0] / r.low) : 1.0, std::min(1.0, exact[1] / r.high));
      } else {
        fig = exact_figure(S, n);
      }
      fig += fmt::format("; along the axis off by {:.2e} FAPU", worst);
      if (any_straight) fig += fmt::format(", across it {:.2e} FAPU", worst_off);
      if (mv == "translate_surface")
        fig += fmt::format(", off the surface {:.2f} of the allowance", worst_surface);
      if (!contact.empty()) fig += "; " + contact;
      line(c, fmt::format("{} FAP {} {} ({})", S.label(), n, info.name, mv), pass, fig);
    }
    return {};
  });
}

// Each FAP's rules are exact over its whole working range (their certificate covers it).
Expected<void> Runner::working_range_exact(const ConformanceCase& c) {
  return each_subject([&](const Subject& S) -> Expected<void> {
    int faps = 0;
    std::string short_of;
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      if (!S.model.fap[static_cast<std::size_t>(n)].defined) continue;
      ++faps;
      const WorkingRange& r = working_range(n);
      const auto& x = S.exact[static_cast<std::size_t>(n)];
      const double lo = r.low < 0 ? std::min(1.0, x[0] / r.low) : 1.0, hi = std::min(1.0, x[1] / r.high);
      if (lo < 1 - 1e-6 || hi < 1 - 1e-6)
        short_of += fmt::format("{}{} {:.2f}/{:.2f}", short_of.empty() ? "" : ", ", n, lo, hi);
    }
    line(c, fmt::format("{} ({} FAPs)", S.label(), faps), short_of.empty(),
         short_of.empty() ? "every FAP exact over its working range"
                          : "exact over part of it only (FAP low/high fraction): " + short_of);
    return {};
  });
}

Expected<void> Runner::rotation(const ConformanceCase& c) {
  const double tol = c.number("tolerance", 1e-6);
  return each_subject([&](const Subject& S) -> Expected<void> {
    const Mesh& mesh = S.model.mesh;
    std::vector<float> out(S.neutral.size());
    for (int n : {23, 24, 25, 26, 48, 49, 50}) {
      const FapInfo& info = fap_info(n);
      if (!S.model.fap[static_cast<std::size_t>(n)].defined) continue;
      const std::string mv = movement_of(S.model, n);
      const Eigen::Vector3d pivot = movement_pivot(S.model, n, mv);
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[info.axis()] = 1;
      // The part that turns whole: the eyeball, or the head above the chin.
      std::vector<int> part;
      if (n >= 48) {
        const double chin = S.model.feature_point({2, 1})->y();
        for (int v : S.model.fap[static_cast<std::size_t>(n)].domain)
          if (mesh.V(v, 1) >= chin) part.push_back(v);
      } else {
        part = S.model.fap[static_cast<std::size_t>(n)].domain;
      }
      // Measured on the vertices at least half the part's reach from the axis: nearer ones
      // carry float32 rounding (outputs are float) magnified by their small radius.
      double reach = 0;
      for (int q : part) {
        Eigen::Vector3d a = mesh.V.row(q).transpose() - pivot;
        reach = std::max(reach, (a - a.dot(axis) * axis).norm());
      }
      double worst = 0, worst_r = 0;
      for (double v : values_of(c, n, S.exact[static_cast<std::size_t>(n)])) {
        FapValues values{};
        values[static_cast<std::size_t>(n)] = v;
        S.rules_alone->pose(values, out);
        const double want = v * kAngleUnitRad;
        for (int q : part) {
          Eigen::Vector3d a = mesh.V.row(q).transpose() - pivot, b = at(out, q) - pivot;
          a -= a.dot(axis) * axis;
          b -= b.dot(axis) * axis;
          if (a.norm() < 0.5 * reach) continue;
          const double got = std::atan2(axis.dot(a.cross(b)), a.dot(b));
          worst = std::max(worst, std::abs(got - want));
          worst_r = std::max(worst_r, std::abs(b.norm() - a.norm()) / a.norm());
        }
      }
      line(c, fmt::format("{} FAP {} {} ({} vertices)", S.label(), n, info.name, part.size()),
           worst <= tol && worst_r <= 1e-5 && exact_range_enough(S, n, c.number("min_exact_range", 0.05)),
           fmt::format("{}; angle off by {:.2e} rad, radius by {:.2e}", exact_figure(S, n), worst, worst_r));
    }
    return {};
  });
}

Expected<void> Runner::outside_domain(const ConformanceCase& c) {
  return each_subject([&](const Subject& S) -> Expected<void> {
    std::vector<float> out(S.neutral.size());
    std::size_t worst = 0;
    int worst_fap = 0, faps = 0;
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      if (!S.model.fap[static_cast<std::size_t>(n)].defined) continue;
      ++faps;
      for (double v : values_of(c, n)) {
        FapValues values{};
        values[static_cast<std::size_t>(n)] = v;
        S.rules_alone->pose(values, out);
        std::size_t moved = 0;
        const auto& in = S.moved[static_cast<std::size_t>(n)];
        for (std::size_t q = 0; q < in.size(); ++q)
          if (!in[q] && (out[3 * q] != S.neutral[3 * q] || out[3 * q + 1] != S.neutral[3 * q + 1] ||
                         out[3 * q + 2] != S.neutral[3 * q + 2]))
            ++moved;
        if (moved > worst) worst = moved, worst_fap = n;
      }
    }
    line(c, fmt::format("{} ({} FAPs)", S.label(), faps), worst == 0,
         worst == 0 ? "no vertex outside a domain moved"
                    : fmt::format("{} vertices outside the domain of FAP {} moved", worst, worst_fap));
    return {};
  });
}

Expected<void> Runner::sweep(const ConformanceCase& c) {
  const int steps = std::max(2, static_cast<int>(c.number("steps", 9)));
  const bool working = c.number("working_range", 0) != 0;
  return each_subject([&](const Subject& S) -> Expected<void> {
    std::vector<float> out(S.neutral.size());
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      if (!S.model.fap[static_cast<std::size_t>(n)].defined) continue;
      const double R = range_of(n);
      const bool uni = fap_info(n).direction == Direction::unidirectional;
      // Over the working range, or the default range (0..R for a unidirectional FAP).
      const double lo = working ? working_range(n).low
                        : uni   ? 0
                                : -R,
                   hi = working ? working_range(n).high : R;
      Soundness worst;
      double at_value = 0;
      bool ok = true;
      std::string guarded, worst_note;
      for (int k = 0; k < steps; ++k) {
        const double v = lo + (hi - lo) * k / (steps - 1);
        FapValues values{}, adjusted{};
        values[static_cast<std::size_t>(n)] = v;
        if (S.animator->animate(values, out, &adjusted)) {
          guarded += fmt::format("{}{} to {:.4g}", guarded.empty() ? "" : ", ", v,
                                 adjusted[static_cast<std::size_t>(n)]);
          // Inside its working range a FAP alone must be sound by its rule, not by the guard.
          if (ok && v >= working_range(n).low && v <= working_range(n).high) {
            ok = false;
            at_value = v;
            worst = soundness(S, out, values);
            worst_note = "; its rule alone folds there (the fold guard drew it back)";
          }
        }
        const Soundness q = soundness(S, out, values);
        if (!sound(q, c) && ok) {
          ok = false;
          worst = q;
          at_value = v;
        }
        if (ok) {
          worst.strain = std::max(worst.strain, q.strain);
          worst.lip_crossing = std::max(worst.lip_crossing, q.lip_crossing);
          worst.lid_depth = std::max(worst.lid_depth, q.lid_depth);
        }
      }
      line(c, fmt::format("{} FAP {} {} over [{}, {}]", S.label(), n, fap_info(n).name, lo, hi), ok,
           (ok ? describe(worst) : fmt::format("at {}: {}{}", at_value, describe(worst), worst_note)) +
               (guarded.empty() ? std::string() : "; the fold guard drew back " + guarded));
    }
    return {};
  });
}

Expected<void> Runner::corpus(const ConformanceCase& c) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  const std::filesystem::path dir = options_.corpus_dir / "fap";
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".fap") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    line(c, "corpus", false, fmt::format("no .fap files in {}", dir.string()));
    return {};
  }
  return each_subject([&](const Subject& S) -> Expected<void> {
    std::vector<float> out(S.neutral.size());
    for (const auto& file : files) {
      Diagnostics diag;
      auto stream = open_fap_stream(registry_, file, {}, diag);
      if (!stream) {
        line(c, fmt::format("{} {}", S.label(), file.filename().string()), false, stream.error().message);
        continue;
      }
      std::vector<std::unique_ptr<Fit>> fits;
      if (auto fit = registry_.create<Fit>(profile_.fit.empty() ? "symmetry" : profile_.fit))
        fits.push_back(std::move(*fit));
      FapDecoder decoder(builtin_high_level_tables(), std::move(fits));
      FapFrame frame;
      FapValues values{};
      Soundness worst;
      std::int64_t frames = 0, bad_frame = -1, guarded = 0;
      std::string failure;
      for (;;) {
        auto more = stream->reader->next(frame);
        if (!more) {
          failure = more.error().message;
          break;
        }
        if (!*more) break;
        decoder.push(frame, values);
        guarded += S.animator->animate(values, out);
        const Soundness q = soundness(S, out, values);
        if (!sound(q, c) && bad_frame < 0) {
          bad_frame = frame.number;
          failure = describe(q);
        }
        worst.strain = std::max(worst.strain, q.strain);
        worst.lip_crossing = std::max(worst.lip_crossing, q.lip_crossing);
        worst.lid_depth = std::max(worst.lid_depth, q.lid_depth);
        worst.folds = std::max(worst.folds, q.folds);
        worst.turned = std::max(worst.turned, q.turned);
        ++frames;
      }
      const bool pass = failure.empty();
      const std::string guard =
          guarded ? fmt::format("; the fold guard drew FAPs back in {} frames", guarded) : std::string();
      line(c, fmt::format("{} {} ({} frames)", S.label(), file.filename().string(), frames), pass,
           (pass ? describe(worst) : fmt::format("frame {}: {}", bad_frame, failure)) + guard);
    }
    return {};
  });
}

// Left FAP, right FAP, and the sign that makes "right at s*v" the mirror of "left at v".
struct MirrorPairView {
  int left, right, sign;
};

Expected<void> Runner::mirror(const ConformanceCase& c) {
  const double tol = c.number("tolerance", 1e-3);
  for (const auto& m : models())
    for (const auto& w : weightings()) {
      // The model with semantics derived from its feature points, and its mirror image.
      Diagnostics diag;
      auto original = model(m);
      if (!original) return original.error();
      FaceModel a, b;
      a.mesh = original->mesh;
      a.feature_vertex = original->feature_vertex;
      b.mesh = original->mesh;
      b.mesh.V.col(0) *= -1;
      b.mesh.F.col(1).swap(b.mesh.F.col(2));
      for (const FeaturePointInfo& fp : feature_points())
        b.feature_vertex[static_cast<std::size_t>(feature_point_slot(mirror_of(fp.id)))] = a.vertex_of(fp.id);
      if (auto r = derive_semantics(a); !r) return r.error();
      if (auto r = derive_semantics(b); !r) return r.error();
      RuleOptions ro;
      ro.weighting = w;
      auto ra = generate_rules(a, registry_, ro, diag);
      auto rb = generate_rules(b, registry_, ro, diag);
      if (!ra) return ra.error();
      if (!rb) return rb.error();
      const Animator A(a.mesh, *ra), B(b.mesh, *rb);
      std::vector<float> pa(A.vertex_count() * 3), pb(B.vertex_count() * 3);
      double worst = 0, worst_value = 0;
      int worst_pair = 0, worst_vertex = -1;
      for (int left = kFirstLowLevelFap; left <= kFapCount; ++left) {
        const FapMirror mirror = fap_mirror(left);
        if (mirror.fap <= left) continue;  // each pair once, left first
        const MirrorPairView pair{left, mirror.fap, mirror.sign};
        if (!a.fap[static_cast<std::size_t>(pair.right)].defined ||
            !b.fap[static_cast<std::size_t>(pair.left)].defined)
          continue;
        const FapInfo& info = fap_info(pair.left);
        const double unit = ra->fapu.unit(info.unit);
        for (double f : c.numbers.count("values") ? c.numbers.at("values") : std::vector<double>{0.3}) {
          // A fraction of the default range, or of the working range's end on its side.
          const WorkingRange& wr = working_range(pair.left);
          const double v = std::round(c.number("working_range", 0) != 0 ? f * (f < 0 ? -wr.low : wr.high)
                                                                        : f * range_of(pair.left));
          if (v == 0) continue;
          FapValues va{}, vb{};
          va[static_cast<std::size_t>(pair.right)] = pair.sign * v;
          vb[static_cast<std::size_t>(pair.left)] = v;
          A.animate(va, pa);
          B.animate(vb, pb);
          // Displacement scale: for rotations, ESU (ES0 / 1024), the finest length unit of the
          // eye region (value x AU x radius would be far below float precision).
          const double scale = info.is_rotation() ? ra->fapu.es0 / 1024 : unit;
          for (std::size_t q = 0; q < A.vertex_count(); ++q) {
            const double dx = -pa[3 * q] - pb[3 * q], dy = pa[3 * q + 1] - pb[3 * q + 1],
                         dz = pa[3 * q + 2] - pb[3 * q + 2];
            const double d = std::sqrt(dx * dx + dy * dy + dz * dz) / scale;
            if (d > worst)
              worst = d, worst_pair = pair.left, worst_value = v, worst_vertex = static_cast<int>(q);
          }
        }
      }
      line(c, fmt::format("{} {} (left FAPs on the mirror)", m, w), worst <= tol,
           fmt::format("largest difference {:.2e} FAPU (FAP {} at {}, vertex {})", worst, worst_pair,
                       worst_value, worst_vertex));
    }
  return {};
}

Expected<void> Runner::hold(const ConformanceCase& c) {
  FapDecoder decoder(builtin_high_level_tables(), {});
  FapFrame f0, f1, f2;
  f0.set(31, 120);
  f0.set(3, 300);
  f1.set(3, 200);  // 31 masked out
  FapValues out{};
  decoder.push(f0, out);
  decoder.push(f1, out);
  const bool held = out[31] == 120 && out[3] == 200;
  decoder.push(f2, out);  // nothing sent
  const bool still = out[31] == 120 && out[3] == 200;
  line(c, "FapDecoder", held && still,
       fmt::format("after a frame without FAP 31: {}, after an empty frame: {} and {}", out[31], out[31],
                   out[3]));
  return {};
}

namespace {

// The largest difference, over the low-level FAPs, between what a fresh decoder makes of frame
// f and want(n).
template <class Want>
double decoded_difference(const HighLevelTables& t, const FapFrame& f, const Want& want) {
  FapDecoder decoder(t, {});
  FapValues out{};
  decoder.push(f, out);
  double worst = 0;
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n)
    worst = std::max(worst, std::abs(out[static_cast<std::size_t>(n)] - want(static_cast<std::size_t>(n))));
  return worst;
}

}  // namespace

Expected<void> Runner::viseme_blend(const ConformanceCase& c) {
  const HighLevelTables& t = builtin_high_level_tables();
  const double tol = c.number("tolerance", 1e-9);
  double worst = 0;
  for (int v1 = 0; v1 < 15; ++v1)
    for (int v2 : {0, 10, 14})
      for (int blend : {0, 21, 40, 63}) {
        FapFrame f;
        f.mask.set(1);
        f.viseme = {v1, v2, blend, false};
        f.set(3, 50);  // a low-level FAP sent with it adds on top
        const auto &a = t.visemes[static_cast<std::size_t>(v1)], &b = t.visemes[static_cast<std::size_t>(v2)];
        worst = std::max(worst, decoded_difference(t, f, [&](std::size_t n) {
                           return a[n] * blend / 63.0 + b[n] * (1 - blend / 63.0) + (n == 3 ? 50 : 0);
                         }));
      }
  line(c, "FapDecoder, visemes 0..14", worst <= tol, fmt::format("largest difference {:.2e} FAPU", worst));
  return {};
}

// Each expression (1..6) and each viseme (1..14) alone at full intensity keeps the face sound.
// The line also gives the least fraction of a sent value the rules ran with (after the joint
// limits, the lid contact and the fold guard), and fails when `<what>_delivered` is given and
// some face delivers less.
Expected<void> Runner::high_level_full(const ConformanceCase& c) {
  const HighLevelTables& t = builtin_high_level_tables();
  return each_subject([&](const Subject& S) -> Expected<void> {
    std::vector<float> out(S.neutral.size());
    auto check = [&](const char* what, int count, const std::function<void(FapFrame&, int)>& set) {
      const double wanted = c.number(fmt::format("{}_delivered", what), 0);
      std::string failed, guarded;
      double least = 1;
      int least_face = 0, least_fap = 0;
      for (int k = 1; k <= count; ++k) {
        FapFrame f;
        set(f, k);
        FapDecoder decoder(t, {});
        FapValues values{}, adjusted{};
        decoder.push(f, values);
        if (S.animator->animate(values, out, &adjusted))
          guarded += fmt::format("{}{}", guarded.empty() ? "" : ", ", k);
        for (int n = 3; n <= kFapCount; ++n)
          if (values[n] != 0 && adjusted[n] / values[n] < least)
            least = adjusted[n] / values[n], least_face = k, least_fap = n;
        const Soundness q = soundness(S, out, values);
        if (!sound(q, c))
          failed += fmt::format("{}{} {}: {}", failed.empty() ? "" : "; ", what, k, describe(q));
      }
      const bool delivered = least >= wanted;
      const std::string figure =
          least_face
              ? fmt::format("; least delivered {:.2f} of a value ({} {}, {}){}", least, what, least_face,
                            fap_info(least_fap).name, delivered ? "" : fmt::format(", below {:.2f}", wanted))
              : std::string("; every value delivered");
      line(c, fmt::format("{} {} 1..{} at 63", S.label(), what, count), failed.empty() && delivered,
           (failed.empty() ? std::string("every one sound") : failed) + figure +
               (guarded.empty() ? std::string()
                                : fmt::format("; the fold guard drew back {} {}", what, guarded)));
    };
    check("expression", 6, [](FapFrame& f, int k) {
      f.mask.set(2);
      f.expression = {k, 63, 0, 0, false, false};
    });
    check("viseme", 14, [](FapFrame& f, int k) {
      f.mask.set(1);
      f.viseme = {k, 0, 63, false};
    });
    return {};
  });
}

Expected<void> Runner::expression_blend(const ConformanceCase& c) {
  const HighLevelTables& t = builtin_high_level_tables();
  const double tol = c.number("tolerance", 1e-9);
  double worst = 0;
  for (int e1 = 0; e1 < 7; ++e1)
    for (int e2 = 0; e2 < 7; ++e2)
      for (auto [i1, i2] : {std::pair{63, 0}, std::pair{40, 20}, std::pair{10, 63}}) {
        FapFrame f;
        f.mask.set(2);
        f.expression = {e1, i1, e2, i2, false, false};
        f.set(31, 40);
        const auto &a = t.expressions[static_cast<std::size_t>(e1)],
                   &b = t.expressions[static_cast<std::size_t>(e2)];
        worst = std::max(worst, decoded_difference(t, f, [&](std::size_t n) {
                           return a[n] * i1 / 63.0 + b[n] * i2 / 63.0 + (n == 31 ? 40 : 0);
                         }));
      }
  line(c, "FapDecoder, expressions 0..6", worst <= tol, fmt::format("largest difference {:.2e} FAPU", worst));
  return {};
}

}  // namespace fae::conformance
