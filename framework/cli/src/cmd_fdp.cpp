// fae fdp extract / fae fdp targets / fae calibrate: facial definition parameters and the
// calibration block (docs/calibration.md).
#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "commands.hpp"
#include "fae/calibration/calibration.hpp"
#include "fae/calibration/calibration_targets.hpp"
#include "fae/calibration/rbf_interpolation.hpp"
#include "fae/mesh/mesh_io.hpp"
#include "fae/model/model_io.hpp"
#include "fae/model/model_source.hpp"
#include "fae/render/image.hpp"

namespace fae::cli {
namespace {

constexpr const char* kTargetPrefix = "target:";

// A picture to calibrate a texture with: a skin-toned grid (lines every 1/16 of u and v) and a
// red dot with its name at each feature point's texture coordinates. v = 0 is the bottom row.
Image target_texture(const Fdp& fdp, int size) {
  Image image(size, size, {0.86f, 0.70f, 0.60f});
  auto put = [&](int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= size || y >= size) return;
    std::uint8_t* p = image.pixel(x, y);
    for (int k = 0; k < 3; ++k)
      p[k] = static_cast<std::uint8_t>(std::lround(255 * c[static_cast<std::size_t>(k)]));
  };
  const int cell = std::max(1, size / 16);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      if (x % cell == 0 || y % cell == 0) put(x, y, {0.55f, 0.42f, 0.36f});
  const int r = std::max(2, size / 128);
  for (const FdpTexturePoint& t : fdp.texture_coordinates) {
    const int cx = static_cast<int>(std::lround(t.uv.x() * size)),
              cy = static_cast<int>(std::lround((1 - t.uv.y()) * size));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r) put(cx + dx, cy + dy, {0.80f, 0.05f, 0.05f});
    if (size >= 384) draw_text(image, cx + r + 1, cy - 4, t.id.str(), {0.15f, 0.05f, 0.05f}, 1);
  }
  return image;
}

Expected<std::filesystem::path> create_parent(const std::filesystem::path& file) {
  const auto dir = file.parent_path();
  if (dir.empty()) return file;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    return make_error(ErrorCode::io,
                      fmt::format("{}: cannot create directory: {}", dir.string(), ec.message()));
  return file;
}

}  // namespace

Expected<Fdp> load_fdp_source(const std::string& spec, const std::string& xface_mesh,
                              const HostOptions* host) {
  if (spec.rfind(kTargetPrefix, 0) == 0) {
    auto t = builtin_calibration_target(spec.substr(std::string_view(kTargetPrefix).size()));
    if (!t) return t.error();
    return std::move(t->fdp);
  }
  if (is_xface_fdp(spec)) {
    auto x = read_xface_fdp(spec);
    if (!x) return x.error();
    const std::filesystem::path mesh_file = !xface_mesh.empty() ? std::filesystem::path(xface_mesh)
                                            : x->mesh.empty()   ? std::filesystem::path()
                                                                : x->directory / x->mesh;
    if (mesh_file.empty())
      return make_error(
          ErrorCode::invalid_argument,
          fmt::format("{}: names no head mesh (no Rest entity's <mesh file>): give it with --fdp-mesh",
                      spec));
    Diagnostics diag;
    auto mesh = read_mesh(mesh_file, diag);
    if (host) print_warnings(diag, *host);
    if (!mesh) return mesh.error().with_context(spec + ": its head mesh");
    std::vector<std::string> left_out;
    auto fdp = fdp_from_xface(*x, *mesh, &left_out);
    if (host && !host->quiet)
      for (const auto& line : left_out) fmt::print(stderr, "fae: warning: {}\n", line);
    return fdp;
  }
  return read_fdp(spec);
}

Expected<Calibration> calibrate_model(const FaceModel& model, const std::string& fdp_spec,
                                      const HostOptions& host, const CalibrateSettings& settings) {
  auto fdp = load_fdp_source(fdp_spec, settings.fdp_mesh, &host);
  if (!fdp) return fdp.error();
  return calibrate_model(model, *fdp, host, settings);
}

Expected<Calibration> calibrate_model(const FaceModel& model, const Fdp& fdp, const HostOptions& host,
                                      const CalibrateSettings& settings) {
  Registry registry;
  for (const auto& e : setup_registry(registry, host))
    if (!host.quiet) fmt::print(stderr, "fae: warning: {}\n", e.message);
  auto options = calibration_options(registry, settings);
  if (!options) return options.error();
  // Points the model has no vertex for (a head without eyeballs sent the pupils) are left out,
  // loudly.
  Fdp usable = fdp;
  std::vector<std::string> left_out;
  std::erase_if(usable.points, [&](const FdpPoint& p) {
    const bool out = model.vertex_of(p.id) < 0;
    if (out) left_out.push_back(p.id.str());
    return out;
  });
  std::erase_if(usable.texture_coordinates,
                [&](const FdpTexturePoint& p) { return model.vertex_of(p.id) < 0; });
  if (!left_out.empty() && !host.quiet)
    fmt::print(stderr, "fae: warning: {}: {} feature point{} the model {} has no vertex for, left out: {}\n",
               fdp.source, left_out.size(), left_out.size() == 1 ? "" : "s", model.name,
               fmt::join(left_out, ", "));
  if (usable.points.empty() && !fdp.points.empty())
    return make_error(ErrorCode::not_found,
                      fmt::format("{}: the model {} has none of its feature points", fdp.source, model.name));
  return calibrate(model, usable, *options);
}

Expected<CalibrationOptions> calibration_options(const Registry& registry,
                                                 const CalibrateSettings& settings) {
  CalibrationOptions options;
  std::vector<std::string> ids = settings.kernels;
  if (ids.empty()) ids.assign(std::begin(kDefaultCalibrationKernels), std::end(kDefaultCalibrationKernels));
  if (auto r = use_kernels(options, registry, ids); !r) return r.error();
  options.multilevel = !settings.single_level;
  options.max_levels = settings.levels;
  options.texture = settings.texture;
  options.support_factor = settings.support_factor;
  options.global_scale = settings.global_scale;
  options.coarsest_size = settings.coarsest_size;
  return options;
}

std::string describe(const CalibrationReport& r) {
  std::string out = fmt::format(
      "calibrated to {} feature points: {} level{}, largest miss {:.3g} head heights, {} faces turned over\n",
      r.points, r.levels, r.levels == 1 ? "" : "s", r.max_miss, r.inverted_faces);
  {
    const Similarity& s = r.similarity;
    const Eigen::AngleAxisd turn(s.rotation);
    out += fmt::format(
        "similarity: scale {:.6g}, rotation {:.4g} degrees about ({:.3f}, {:.3f}, {:.3f}), translation "
        "({:.6g}, {:.6g}, {:.6g})\n",
        s.scale, s.degrees(), turn.axis().x(), turn.axis().y(), turn.axis().z(), s.translation.x(),
        s.translation.y(), s.translation.z());
  }
  out += fmt::format("FAPU before: ES0 {:.4g}, ENS0 {:.4g}, MNS0 {:.4g}, MW0 {:.4g}, IRISD0 {:.4g}\n",
                     r.fapu_before.es0, r.fapu_before.ens0, r.fapu_before.mns0, r.fapu_before.mw0,
                     r.fapu_before.irisd0);
  out += fmt::format("FAPU after:  ES0 {:.4g}, ENS0 {:.4g}, MNS0 {:.4g}, MW0 {:.4g}, IRISD0 {:.4g}\n",
                     r.fapu_after.es0, r.fapu_after.ens0, r.fapu_after.mns0, r.fapu_after.mw0,
                     r.fapu_after.irisd0);
  for (const auto& line : r.rigid) out += "rigid " + line + "\n";
  if (!r.inexact.empty()) {
    std::string ids;
    for (const auto& id : r.inexact) ids.append(ids.empty() ? "" : ", ").append(id.str());
    out += fmt::format("on rigid parts, not exact: {} (within {:.3g} head heights)\n", ids, r.rigid_max_miss);
  }
  if (r.textured)
    out += fmt::format("texture: {} level{}, largest miss {:.3g}, {} UV folds\n", r.texture_levels,
                       r.texture_levels == 1 ? "" : "s", r.texture_max_miss, r.uv_folds);
  for (const auto& note : r.notes) out += "note: " + note + "\n";
  return out;
}

int run_fdp_extract(const HostOptions& host, const FdpExtractOptions& options) {
  Fdp fdp;
  if (!options.target.empty()) {
    auto t = builtin_calibration_target(options.target, options.vertices);
    if (!t) {
      print_error(t.error());
      return kBadUsage;
    }
    fdp = std::move(t->fdp);
  } else {
    auto model = load_model_spec(options.model, host);
    if (!model) return fail(model.error());
    fdp = extract_fdp(*model);
  }
  const std::filesystem::path out = options.output;
  if (auto r = create_parent(out); !r) {
    print_error(r.error());
    return kBadInput;
  }
  if (fdp.has_texture() && options.texture_size > 0) {
    // The texture picture beside the FDP, named relative to it.
    std::filesystem::path image = out;
    image.replace_extension(".png");
    if (auto r = write_png(target_texture(fdp, options.texture_size), image); !r) {
      print_error(r.error());
      return kBadInput;
    }
    fdp.texture = image.filename();
    if (!host.quiet)
      fmt::print("wrote {} ({}x{})\n", image.string(), options.texture_size, options.texture_size);
  }
  if (auto r = write_fdp(fdp, out); !r) {
    print_error(r.error());
    return kBadInput;
  }
  if (!host.quiet)
    fmt::print(
        "wrote {} ({} feature points{})\n", out.string(), fdp.points.size(),
        fdp.has_texture() ? fmt::format(", {} texture coordinates", fdp.texture_coordinates.size()) : "");
  return kOk;
}

int run_fdp_targets(const HostOptions&) {
  for (const std::string& name : builtin_calibration_target_names())
    fmt::print("{:<10} {}\n", name, builtin_calibration_target_description(name));
  return kOk;
}

int run_calibrate(const HostOptions& host, const CalibrateOptions& options) {
  auto model = load_model_spec(options.model, host);
  if (!model) return fail(model.error());
  auto fdp = load_fdp_source(options.fdp, options.settings.fdp_mesh, &host);
  if (!fdp) {
    print_error(fdp.error());
    return exit_code(fdp.error());
  }
  auto result = calibrate_model(*model, *fdp, host, options.settings);
  if (!result) {
    print_error(result.error());
    return exit_code(result.error());
  }
  const std::filesystem::path dir = options.output_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    print_error(make_error(ErrorCode::io,
                           fmt::format("{}: cannot create directory: {}", dir.string(), ec.message())));
    return kBadInput;
  }
  // The texture goes beside the model: the FDP's image copied, or a grid made for a built-in target.
  std::string texture_note;
  if (result->report.textured) {
    if (!fdp->texture_path().empty()) {
      const std::filesystem::path to = dir / ("texture" + fdp->texture_path().extension().string());
      std::filesystem::copy_file(fdp->texture_path(), to, std::filesystem::copy_options::overwrite_existing,
                                 ec);
      if (ec) {
        print_error(
            make_error(ErrorCode::io, fmt::format("{}: cannot copy the texture to {}: {}",
                                                  fdp->texture_path().string(), to.string(), ec.message())));
        return kBadInput;
      }
      texture_note = to.string();
    } else if (options.fdp.rfind(kTargetPrefix, 0) == 0) {
      const std::filesystem::path to = dir / "texture.png";
      if (auto r = write_png(target_texture(*fdp, 512), to); !r) {
        print_error(r.error());
        return kBadInput;
      }
      texture_note = to.string();
    }
  }
  if (auto r = save_model(result->model, dir / "model.yaml", dir / "head.obj"); !r) {
    print_error(r.error());
    return kBadInput;
  }
  if (!host.quiet) {
    fmt::print("{}", describe(result->report));
    fmt::print("wrote {} and {} ({} vertices)\n", (dir / "model.yaml").string(), (dir / "head.obj").string(),
               result->model.mesh.V.rows());
    if (!texture_note.empty()) fmt::print("wrote {} (render with --texture)\n", texture_note);
  }
  return kOk;
}

}  // namespace fae::cli
