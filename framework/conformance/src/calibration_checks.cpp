// The Calibration profile's checks (conformance/calibration/manifest.yaml).
#include <fmt/format.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "conformance_checks.hpp"
#include "fae/calibration/calibration.hpp"
#include "fae/calibration/calibration_targets.hpp"
#include "fae/calibration/rbf_interpolation.hpp"
#include "fae/calibration/texture_calibration.hpp"
#include "fae/model/model_source.hpp"

namespace fae::conformance {
namespace {

std::string kernel_label(const std::vector<std::string>& ids) {
  return fmt::format("{}", fmt::join(ids, ">"));
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

struct Distortion {
  double strain_median = 0, strain_p95 = 0, strain_max = 0;  // |l / l0 - 1|
  double angle_p95 = 0, angle_max = 0;                       // degrees
};

Distortion distortion(const Mesh& before, const Mesh& after) {
  std::vector<double> strain, angle;
  for (Eigen::Index f = 0; f < before.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = before.F(f, k), b = before.F(f, (k + 1) % 3), c = before.F(f, (k + 2) % 3);
      const double l0 = (before.V.row(a) - before.V.row(b)).norm(),
                   l1 = (after.V.row(a) - after.V.row(b)).norm();
      if (l0 > 0) strain.push_back(std::abs(l1 / l0 - 1));
      auto corner = [&](const MatrixX3d& v) {
        const Eigen::Vector3d u = v.row(b) - v.row(a), w = v.row(c) - v.row(a);
        return std::atan2(u.cross(w).norm(), u.dot(w)) * 180 / std::numbers::pi;
      };
      angle.push_back(std::abs(corner(after.V) - corner(before.V)));
    }
  Distortion d;
  d.strain_median = quantile(strain, 0.5);
  d.strain_p95 = quantile(strain, 0.95);
  d.strain_max = strain.empty() ? 0 : *std::max_element(strain.begin(), strain.end());
  d.angle_p95 = quantile(angle, 0.95);
  d.angle_max = angle.empty() ? 0 : *std::max_element(angle.begin(), angle.end());
  return d;
}

// Faces turned over: normal after against normal before.
// Faces turned over by the calibration: each face's normal before, turned as the similarity turned
// the whole model, against its normal after.
int inverted(const FaceModel& before, const Mesh& after, const Eigen::Matrix3d& rotation) {
  int turned = 0;
  const Mesh& m = before.mesh;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    auto normal = [&](const MatrixX3d& v) {
      const Eigen::Vector3d a = v.row(m.F(f, 0)), b = v.row(m.F(f, 1)), c = v.row(m.F(f, 2));
      return Eigen::Vector3d((b - a).cross(c - a));
    };
    turned += (rotation * normal(m.V)).dot(normal(after.V)) < 0;
  }
  return turned;
}

// Degenerate FDPs and the words their error must hold.
struct Degenerate {
  const char* name;
  std::string text;
  const char* expect;
};

std::vector<Degenerate> degenerate_fdps(const Fdp& good) {
  auto point = [&](const char* id) {
    const FdpPoint* p = good.point(*parse_feature_point(id));
    return p ? p->position : Eigen::Vector3d::Zero();
  };
  auto line = [](const char* id, const Eigen::Vector3d& p) {
    return fmt::format("  \"{}\": [{}, {}, {}]\n", id, p.x(), p.y(), p.z());
  };
  const std::string head = "fdp: 1\nfeature_points:\n";
  const std::string base = line("2.1", point("2.1")) + line("3.5", point("3.5")) + line("3.6", point("3.6")) +
                           line("9.3", point("9.3")) + line("11.4", point("11.4"));
  std::vector<Degenerate> out;
  out.push_back(
      {"unknown feature point", head + base + line("12.1", point("2.1")), "not an MPEG-4 feature point"});
  out.push_back({"NaN", head + base + "  \"8.1\": [1, .nan, 3]\n", "expected a finite number"});
  out.push_back({"duplicate", head + base + line("3.5", point("3.5")), "given twice"});
  out.push_back({"coincident", head + base + line("8.1", point("3.5")), "coincide"});
  // Every point on the plane z = 0, the model's are not.
  std::string flat = head;
  for (const char* id : {"2.1", "3.5", "3.6", "9.3", "11.4", "8.3", "8.4"}) {
    Eigen::Vector3d p = point(id);
    p.z() = 0;
    flat += line(id, p);
  }
  out.push_back({"coplanar", flat, "lie on one plane"});
  out.push_back({"far outside", head + base + line("8.1", point("8.1") + Eigen::Vector3d(0, 0, 5000)),
                 "far outside the head"});
  out.push_back({"no points", head, "no feature points"});
  return out;
}

// Why a kernel may fail to calibrate where the mathematics gives no guarantee ("" when it should
// not fail).
std::string no_guarantee(const RbfKernel& k, bool multilevel) {
  if (k.definiteness_sign() == 0)
    return "not positive definite on R^3: the system may be singular for some point sets";
  if (!multilevel)
    return fmt::format(
        "one level through every point with a support spanning the face ({}): points 0.2 mm apart make the "
        "system ill-conditioned, the reason for the multilevel scheme",
        k.compact() ? "compact" : "global");
  return "";
}

}  // namespace

std::vector<std::vector<std::string>> Runner::kernel_sets() const {
  std::vector<std::vector<std::string>> out;
  const auto& ks = options_.kernels;
  if (ks.size() == 1 && ks[0] == "all") {
    for (const auto* e : registry_.of_kind(PluginKind::rbf_kernel)) out.push_back({e->descriptor->id});
    return out;
  }
  for (const std::string& k : ks)
    if (k != "default") out.push_back({k});
  if (out.empty())
    out.push_back(std::vector<std::string>(std::begin(kDefaultCalibrationKernels),
                                           std::end(kDefaultCalibrationKernels)));
  return out;
}

namespace {

// What every calibration check needs: the models and the targets.
struct Setup {
  std::vector<std::pair<std::string, FaceModel>> models;
  std::vector<Fdp> targets;
};

// Loaded once per runner: models into `models` (by spec), targets into `targets` (by name).
Expected<Setup> make_setup(const std::vector<std::string>& specs, std::map<std::string, FaceModel>& models,
                           std::map<std::string, Fdp>& targets) {
  Setup setup;
  for (const auto& spec : specs) {
    if (!models.count(spec)) {
      Diagnostics diag;
      auto m = load_model_source(spec, diag);
      if (!m) return m.error().with_context("conformance model " + spec);
      models[spec] = std::move(*m);
    }
    setup.models.emplace_back(spec, models[spec]);
  }
  for (const std::string& name : builtin_calibration_target_names()) {
    if (!targets.count(name)) {
      auto t = builtin_calibration_target(name);
      if (!t) return t.error();
      targets[name] = std::move(t->fdp);
    }
    setup.targets.push_back(targets[name]);
  }
  return setup;
}

}  // namespace

namespace {

Expected<CalibrationOptions> options_for(const Registry& registry, const std::vector<std::string>& kernels,
                                         bool multilevel) {
  CalibrationOptions o;
  if (auto r = use_kernels(o, registry, kernels); !r) return r.error();
  o.multilevel = multilevel;
  return o;
}

}  // namespace

// Every model calibrated to every target with each kernel set (multilevel): body(subject,
// model, target, result) for each that calibrates; one line for each that does not (passing,
// as n/a, where the kernel's mathematics gives no guarantee). The subject names the projection
// too when with_projection.
Expected<void> Runner::each_calibration(const ConformanceCase& c, bool with_projection,
                                        const CalibratedBody& body) {
  auto setup_or = make_setup(models(), prepared_, targets_);
  if (!setup_or) return setup_or.error();
  const Setup& setup = *setup_or;
  for (const auto& ks : kernel_sets()) {
    auto o = options_for(registry_, ks, true);
    if (!o) return o.error();
    for (const auto& [spec, model] : setup.models)
      for (const Fdp& t : setup.targets) {
        auto r = calibrate(model, t, *o);
        const std::string subject =
            with_projection
                ? fmt::format("{} to {} ({}, {})", spec, t.name, kernel_label(ks), to_string(t.projection))
                : fmt::format("{} to {} ({})", spec, t.name, kernel_label(ks));
        if (!r) {
          const std::string why = no_guarantee(*o->kernels.front(), true);
          line(c, subject, !why.empty(),
               why.empty() ? r.error().message : fmt::format("n/a: {}: {}", why, r.error().message));
          continue;
        }
        body(subject, model, t, *r);
      }
  }
  return {};
}

Expected<void> Runner::calibration_exact(const ConformanceCase& c) {
  const double tol = c.number("tolerance", 1e-6);
  return each_calibration(
      c, false, [&](const std::string& subject, const FaceModel&, const Fdp&, const Calibration& r) {
        std::string rigid;
        for (const auto& id : r.report.inexact) rigid.append(" ").append(id.str());
        line(c, subject, r.report.max_miss <= tol,
             fmt::format("{} points, largest miss {:.3g} head heights (at most {:.3g}), {} levels{}",
                         r.report.points, r.report.max_miss, tol, r.report.levels,
                         rigid.empty()
                             ? std::string()
                             : fmt::format("; on rigid parts that cannot meet them all (not counted):{}, "
                                           "within {:.3g}",
                                           rigid, r.report.rigid_max_miss)));
      });
}

Expected<void> Runner::calibration_subsets(const ConformanceCase& c) {
  auto setup_or = make_setup(models(), prepared_, targets_);
  if (!setup_or) return setup_or.error();
  const Setup& setup = *setup_or;
  const double tol = c.number("tolerance", 1e-6);
  const auto seed = static_cast<unsigned>(c.number("seed", 1));
  const int min_size = static_cast<int>(c.number("min_size", 3));
  for (const auto& ks : kernel_sets()) {
    auto o = options_for(registry_, ks, true);
    if (!o) return o.error();
    for (const auto& [spec, model] : setup.models)
      for (const Fdp& t : {setup.targets[5], setup.targets[6]}) {
        std::mt19937 rng(seed);
        int failed = 0, runs = 0, fewest_levels = 1000, not_covered = 0;
        double worst = 0;
        std::string first_failure;
        const std::string why = no_guarantee(*o->kernels.front(), true);
        for (int size = min_size; size <= static_cast<int>(t.points.size()); ++size) {
          Fdp sub = t;
          std::shuffle(sub.points.begin(), sub.points.end(), rng);
          sub.points.resize(static_cast<std::size_t>(size));
          sub.texture_coordinates.clear();
          ++runs;
          auto r = calibrate(model, sub, *o);
          if (!r && !why.empty()) {
            ++not_covered;
            continue;
          }
          if (!r || r->report.max_miss > tol) {
            if (first_failure.empty())
              first_failure =
                  fmt::format("size {}: {}", size,
                              r ? fmt::format("miss {:.3g}", r->report.max_miss) : r.error().message);
            ++failed;
            continue;
          }
          worst = std::max(worst, r->report.max_miss);
          fewest_levels = std::min(fewest_levels, r->report.levels);
        }
        line(c, fmt::format("{} to {} ({})", spec, t.name, kernel_label(ks)), failed == 0,
             failed ? fmt::format("{} of {} subsets failed; first: {}", failed, runs, first_failure)
                    : fmt::format(
                          "{} subsets of {}..{} points exact, largest miss {:.3g} head heights, {}+ levels{}",
                          runs - not_covered, min_size, t.points.size(), worst, fewest_levels,
                          not_covered ? fmt::format("; {} n/a: {}", not_covered, why) : std::string()));
      }
  }
  return {};
}

Expected<void> Runner::calibration_inversion(const ConformanceCase& c) {
  return each_calibration(
      c, false, [&](const std::string& subject, const FaceModel& model, const Fdp&, const Calibration& r) {
        const int turned = inverted(model, r.model.mesh, r.report.similarity.rotation);
        line(c, subject, turned == 0,
             fmt::format("{} faces turned over of {} (expected none); {} vertices moved to turn faces back",
                         turned, model.mesh.F.rows(), r.report.untangled));
      });
}

Expected<void> Runner::calibration_distortion(const ConformanceCase& c) {
  auto setup_or = make_setup(models(), prepared_, targets_);
  if (!setup_or) return setup_or.error();
  const Setup& setup = *setup_or;
  const auto ti = static_cast<std::size_t>(
      std::clamp<double>(c.number("target_index", 5), 0, double(setup.targets.size() - 1)));
  const Fdp& t = setup.targets[ti];
  // Per kernel: every rbf_kernel plugin unless kernels were given.
  std::vector<std::vector<std::string>> sets;
  if (options_.kernels.empty()) {
    sets.push_back(std::vector<std::string>(std::begin(kDefaultCalibrationKernels),
                                            std::end(kDefaultCalibrationKernels)));
    for (const auto* e : registry_.of_kind(PluginKind::rbf_kernel)) sets.push_back({e->descriptor->id});
  } else {
    sets = kernel_sets();
  }
  for (const auto& [spec, model] : setup.models)
    for (const auto& ks : sets)
      for (bool multilevel : {false, true}) {
        if (!multilevel && ks.size() > 1) continue;  // a single level uses one kernel
        auto o = options_for(registry_, ks, multilevel);
        if (!o) return o.error();
        const std::string subject = fmt::format("{} to {} ({}, {})", spec, t.name, kernel_label(ks),
                                                multilevel ? "multilevel" : "single level");
        auto r = calibrate(model, t, *o);
        if (!r) {
          // Say why instead of failing where the mathematics gives no guarantee.
          const std::string why = no_guarantee(*o->kernels.front(), multilevel);
          line(c, subject, !why.empty(),
               fmt::format("{}{}", why.empty() ? "" : "n/a: " + why + ": ", r.error().message));
          continue;
        }
        const Distortion d = distortion(model.mesh, r->model.mesh);
        const int turned = inverted(model, r->model.mesh, r->report.similarity.rotation);
        line(c, subject, r->report.max_miss <= 1e-6,
             fmt::format(
                 "edge strain median {:.4f} p95 {:.4f} max {:.3f}; angle change p95 {:.2f} max {:.1f} deg; "
                 "{} faces turned over; {} levels",
                 d.strain_median, d.strain_p95, d.strain_max, d.angle_p95, d.angle_max, turned,
                 r->report.levels));
      }
  return {};
}

Expected<void> Runner::calibration_rigid(const ConformanceCase& c) {
  const double tol = c.number("tolerance", 1e-6);
  return each_calibration(
      c, false, [&](const std::string& subject, const FaceModel& model, const Fdp&, const Calibration& r) {
        const double h = r.report.head_height;
        double worst = 0, largest = 0;
        int parts = 0;
        for (std::size_t i = 0; i < model.rigid_parts.size(); ++i) {
          const RigidPart& part = model.rigid_parts[i];
          if (part.vertices.empty()) continue;
          ++parts;
          // The report's similarity and the body's own scale, then one translation: every vertex
          // moved as the first one.
          const Similarity& s = r.report.similarity;
          const Eigen::Matrix3d a =
              i < r.report.body_maps.size() ? r.report.body_maps[i] : Eigen::Matrix3d(s.scale * s.rotation);
          auto placed = [&](int v) -> Eigen::Vector3d { return a * model.mesh.V.row(v).transpose(); };
          const int v0 = part.vertices.front();
          const Eigen::Vector3d t = r.model.mesh.V.row(v0).transpose() - placed(v0);
          largest = std::max(largest, (t - r.report.similarity.translation).norm());
          for (int v : part.vertices)
            worst = std::max(worst, (r.model.mesh.V.row(v).transpose() - placed(v) - t).norm() / h);
        }
        line(c, subject, worst <= tol,
             fmt::format("{} bodies (eyeballs, teeth, tongue, ...) each moved by the similarity (scale "
                         "{:.4g}) and one of its own (largest translation beyond the similarity's "
                         "{:.3g}): largest departure {:.3g} head heights (at most {:.3g})",
                         parts, r.report.similarity.scale, largest, worst, tol));
      });
}

Expected<void> Runner::calibration_eyeballs(const ConformanceCase& c) {
  const double tol = c.number("tolerance", 1e-6);
  return each_calibration(
      c, false, [&](const std::string& subject, const FaceModel& model, const Fdp&, const Calibration& r) {
        // The eyeballs: the bodies holding the pupils; their centre after: the pivot as
        // calibrate() moved it.
        std::vector<char> skin(static_cast<std::size_t>(model.mesh.V.rows()), 1);
        for (const RigidPart& part : model.rigid_parts)
          for (int v : part.vertices) skin[static_cast<std::size_t>(v)] = 0;
        const int pupils[] = {model.vertex_of({3, 5}), model.vertex_of({3, 6})};
        double deepest = 0;
        int balls = 0, inside = 0;
        for (std::size_t i = 0; i < model.rigid_parts.size(); ++i) {
          const RigidPart& ball = model.rigid_parts[i];
          if (std::none_of(ball.vertices.begin(), ball.vertices.end(),
                           [&](int v) { return v == pupils[0] || v == pupils[1]; }))
            continue;
          ++balls;
          const double before = body_radius(model.mesh, ball),
                       radius = body_radius(r.model.mesh, r.model.rigid_parts[i]);
          const Eigen::Vector3d centre = r.model.rigid_parts[i].pivot;
          for (Eigen::Index v = 0; v < model.mesh.V.rows(); ++v) {
            if (!skin[static_cast<std::size_t>(v)] ||
                (model.mesh.V.row(v).transpose() - ball.pivot).norm() < before)
              continue;
            const double depth = (radius - (r.model.mesh.V.row(v).transpose() - centre).norm()) / radius;
            if (depth > tol) ++inside;
            deepest = std::max(deepest, depth);
          }
        }
        line(c, subject, balls > 0 && inside == 0,
             balls == 0
                 ? std::string("no eyeball (a body holding 3.5 or 3.6)")
                 : fmt::format("{} eyeballs: {} skin vertices inside, deepest {:.3g} of the radius (at most "
                               "{:.3g})",
                               balls, inside, std::max(0.0, deepest), tol));
      });
}

Expected<void> Runner::calibration_texture(const ConformanceCase& c) {
  const double tol = c.number("tolerance", 1e-6);
  const int max_folds = static_cast<int>(c.number("max_folds", 0));
  return each_calibration(
      c, true, [&](const std::string& subject, const FaceModel& model, const Fdp& t, const Calibration& r) {
        // Measured here rather than taken from the report.
        double miss = 0;
        for (const FdpTexturePoint& p : t.texture_coordinates)
          miss = std::max(miss, (r.model.mesh.UV.row(model.vertex_of(p.id)).transpose() - p.uv).norm());
        const int folds = count_uv_folds(r.model.mesh, t.projection,
                                         project_texture(r.model.mesh, t.projection), r.model.mesh.UV);
        line(c, subject, r.report.textured && miss <= tol && folds <= max_folds,
             fmt::format(
                 "{} texture points, largest miss {:.3g} (at most {:.3g}), {} faces folded (at most {})",
                 t.texture_coordinates.size(), miss, tol, folds, max_folds));
      });
}

Expected<void> Runner::calibration_simple(const ConformanceCase& c) {
  auto setup_or = make_setup(models(), prepared_, targets_);
  if (!setup_or) return setup_or.error();
  const Setup& setup = *setup_or;
  auto simple = load_conformance_profile("simple");
  if (!simple) return simple.error();
  std::vector<std::size_t> which;
  if (auto it = c.numbers.find("targets"); it != c.numbers.end())
    for (double v : it->second)
      which.push_back(static_cast<std::size_t>(std::clamp<double>(v, 0, double(setup.targets.size() - 1))));
  std::vector<std::string> specs;
  const auto ks = kernel_sets().front();
  auto o = options_for(registry_, ks, true);
  if (!o) return o.error();
  for (const auto& [spec, model] : setup.models)
    for (std::size_t ti : which) {
      const Fdp& t = setup.targets[ti];
      auto r = calibrate(model, t, *o);
      const std::string name = fmt::format("{}>{}", spec, t.name);
      if (!r) {
        line(c, name, false, r.error().message);
        continue;
      }
      prepared_[name] = std::move(r->model);
      specs.push_back(name);
    }
  // The whole Simple suite, its corpus case included, on the calibrated models.
  std::vector<ConformanceLine> calibrated_lines;
  auto emit = emit_;
  Expected<void> result;
  model_override_ = specs;
  emit_ = [&](ConformanceLine l) { calibrated_lines.push_back(std::move(l)); };
  // (But its known-open cases: tracked failures of the engine, which the Simple profile reports;
  // the mirror case is a case of its own here, calibration_simple_mirror, tracked apart, and so
  // are the cases known open on calibrated models only, calibration_simple_known_open.)
  auto part = [](const ConformanceCase& sc) {
    return sc.check == "mirror" ? 1 : !sc.known_open_calibrated.empty() ? 2 : 0;
  };
  const int want = c.check == "calibration_simple_mirror"       ? 1
                   : c.check == "calibration_simple_known_open" ? 2
                                                                : 0;
  for (const ConformanceCase& sc : simple->cases) {
    if (!sc.known_open.empty() || part(sc) != want) continue;
    if (result = run(sc); !result) break;
  }
  emit_ = emit;
  model_override_.clear();
  if (!result) return result;
  for (const ConformanceLine& l : calibrated_lines) line(c, l.case_id + " on " + l.subject, l.pass, l.figure);
  return {};
}

Expected<void> Runner::calibration_degenerate(const ConformanceCase& c) {
  auto setup_or = make_setup(models(), prepared_, targets_);
  if (!setup_or) return setup_or.error();
  const Setup& setup = *setup_or;
  for (const auto& [spec, model] : setup.models) {
    const Fdp good = extract_fdp(model);
    CalibrationOptions o;
    auto k = kernel_sets().front();
    if (auto r = use_kernels(o, registry_, k); !r) return r.error();
    for (const Degenerate& d : degenerate_fdps(good)) {
      auto fdp = parse_fdp(d.text, fmt::format("degenerate-{}.yaml", d.name));
      std::string message;
      if (!fdp) {
        message = fdp.error().message;
      } else {
        auto r = calibrate(model, *fdp, o);
        message = r ? "calibrated without an error" : r.error().message;
      }
      line(c, fmt::format("{}: {}", spec, d.name), message.find(d.expect) != std::string::npos, message);
    }
  }
  return {};
}

}  // namespace fae::conformance
