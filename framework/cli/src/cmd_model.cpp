#include <fmt/format.h>
#include <filesystem>

#include "commands.hpp"
#include "fae/calibration/feature_point_estimation.hpp"
#include "fae/mesh/mesh_io.hpp"
#include "fae/model/head.hpp"
#include "fae/model/model_check.hpp"
#include "fae/model/model_io.hpp"
#include "fae/model/model_source.hpp"
#include "fae/model/semantics.hpp"

namespace fae::cli {

// The built-in head's resolution when it is the reference of feature-point estimation.
constexpr int kEstimationReferenceVertices = 2000;

Expected<FaceModel> load_model_spec(const std::string& spec, const HostOptions& host) {
  Diagnostics diag;
  auto model = load_model_source(spec, diag);
  print_warnings(diag, host);
  return model;
}

int run_model_build(const HostOptions& host, const ModelBuildOptions& options) {
  HeadOptions head;
  head.vertices = options.vertices;
  if (!options.shape.empty()) {
    bool preset = false;
    for (const NamedShape& p : head_shape_presets())
      if (options.shape == p.name) {
        head.shape = p.shape;
        preset = true;
      }
    if (!preset) {
      auto s = parse_head_shape(options.shape);
      if (!s) {
        print_error(s.error());
        return kBadUsage;
      }
      head.shape = *s;
    }
  }
  auto model = build_head(head);
  if (!model) {
    print_error(model.error());
    return exit_code(model.error());
  }
  std::error_code ec;
  std::filesystem::create_directories(options.output_dir, ec);
  if (ec) {
    print_error(make_error(ErrorCode::io,
                           fmt::format("{}: cannot create directory: {}", options.output_dir, ec.message())));
    return kBadInput;
  }
  const std::filesystem::path dir = options.output_dir;
  if (auto r = save_model(*model, dir / "model.yaml", dir / "head.obj"); !r) {
    print_error(r.error());
    return kBadInput;
  }
  if (!host.quiet)
    fmt::print("wrote {} and {} ({} vertices, {} faces)\n", (dir / "model.yaml").string(),
               (dir / "head.obj").string(), model->mesh.V.rows(), model->mesh.F.rows());
  return kOk;
}

int run_model_check(const HostOptions& host, const ModelCheckOptions& options) {
  auto model = load_model_spec(options.model, host);
  if (!model) return fail(model.error());
  const ModelReport report = check_model(*model);
  fmt::print("{}", to_text(report));
  return report.ok() ? kOk : kBadInput;
}

namespace {

// Sets aside the far feature points and estimates the missing ones from the built-in head; prints
// what it did.
Expected<void> settle_feature_points(FaceModel& model, const FeaturePointReading& reading,
                                     const HostOptions& host, const SemanticsOptions& options) {
  Registry registry;
  for (const auto& e : setup_registry(registry, host))
    if (!host.quiet) fmt::print(stderr, "fae: warning: {}\n", e.message);
  auto co = calibration_options(registry, CalibrateSettings{});
  if (!co) return co.error();
  HeadOptions ho;
  ho.vertices = kEstimationReferenceVertices;
  auto reference = build_head(ho);
  if (!reference) return reference.error().with_context("the reference head of the estimation");
  EstimationOptions eo;
  eo.calibration = std::move(*co);
  eo.set_aside_outliers = !options.strict;
  eo.estimate = options.estimate;
  auto est = estimate_feature_points(model, *reference, eo, options.feature_points);
  if (!est) return est.error();
  if (host.quiet) return {};
  fmt::print("feature points given: {} ({} kept)\n", reading.given.size(), est->kept);
  for (const auto& s : reading.set_aside)
    fmt::print("set aside {} ({}:{}): {}\n", s.id.str(), options.feature_points, s.line, s.reason);
  for (const auto& s : est->set_aside)
    fmt::print("set aside {} (vertex {}): {}\n", s.id.str(), s.vertex, s.reason);
  if (!est->estimated.empty())
    fmt::print(
        "estimated from the built-in head (similarity scale {:.4g}, turned {:.3g} degrees; typical "
        "residual {:.3g}):\n",
        est->placed.scale, est->placed.degrees(), est->typical_residual);
  for (const auto& e : est->estimated)
    fmt::print("estimated {} at vertex {} (uncertainty {:.3g}){}\n", e.id.str(), e.vertex, e.uncertainty,
               e.refined_on.empty() ? "" : ", on " + e.refined_on);
  for (const auto& line : est->not_estimated) fmt::print("not estimated {}\n", line);
  return {};
}

}  // namespace

int run_semantics(const HostOptions& host, const SemanticsOptions& options) {
  Diagnostics diag;
  FaceModel model;
  if (options.model.empty()) {
    auto mesh = read_mesh(options.mesh, diag);
    if (!mesh) {
      print_warnings(diag, host);
      print_error(mesh.error());
      return exit_code(mesh.error());
    }
    model.mesh = std::move(*mesh);
    model.mesh_file = std::filesystem::absolute(options.mesh);
    model.name = std::filesystem::path(options.mesh).stem().string();
    auto reading = read_feature_points(model, options.feature_points, diag, options.strict);
    print_warnings(diag, host);
    if (!reading) {
      print_error(reading.error());
      return exit_code(reading.error());
    }
    if (auto r = settle_feature_points(model, *reading, host, options); !r) {
      print_error(r.error());
      return exit_code(r.error());
    }
  } else {
    // Complete a semantics file: what it defines wins.
    auto m = load_model(options.model, diag);
    if (!m) {
      print_warnings(diag, host);
      print_error(m.error());
      return exit_code(m.error());
    }
    model = std::move(*m);
    model.mesh_file =
        std::filesystem::absolute(std::filesystem::path(options.model).parent_path() / model.mesh_file);
    print_warnings(diag, host);
  }
  auto report = derive_semantics(model);
  if (!report) {
    print_error(report.error());
    return exit_code(report.error());
  }
  if (!host.quiet) {
    for (const auto& line : report->derived) fmt::print("derived  {}\n", line);
    for (const auto& line : report->not_applicable_why) fmt::print("not applicable {}\n", line);
    for (const auto& line : report->kept) fmt::print("kept     {}\n", line);
  }
  // The semantics name the mesh relative to where they are written.
  const std::filesystem::path out = options.output;
  const std::filesystem::path base = out.parent_path().empty() ? std::filesystem::current_path()
                                                               : std::filesystem::absolute(out.parent_path());
  model.mesh_file = std::filesystem::absolute(model.mesh_file).lexically_relative(base);
  if (auto r = save_model(model, out); !r) {
    print_error(r.error());
    return kBadInput;
  }
  if (!host.quiet) fmt::print("wrote {}\n", out.string());
  return kOk;
}

}  // namespace fae::cli
