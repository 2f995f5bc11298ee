// fae view: a viewer folder (docs/viewer.md) — the page and its script (three.js bundled in at
// build time), one rig per weighting with the stream as its animation, and data.js, which holds
// all of it so that index.html opens offline from the folder; --serve serves the folder on
// 127.0.0.1.
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "fae/animation/animator.hpp"
#include "fae/core/working_range.hpp"
#include "fae/model/model_source.hpp"
#include "fae/render/render.hpp"
#include "fae/rig/rig.hpp"
#include "fae/rules/rule_generation.hpp"
#include "fae/sinks/gltf_builder.hpp"
#include "fae/stream/builtin_sequence.hpp"
#include "fae/stream/fap_decoder.hpp"
#include "fae/stream/fap_stream.hpp"
#include "fit_chain.hpp"
#include "http_server.hpp"

#ifndef FAE_VIEWER_DIR
#define FAE_VIEWER_DIR ""
#endif

namespace fae::cli {
namespace {

struct Fail {
  int code;
};

std::string base64(const std::string& bytes) {
  static constexpr char k[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto b0 = static_cast<unsigned char>(bytes[i]);
    const auto b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0u;
    const auto b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0u;
    out += k[b0 >> 2];
    out += k[((b0 & 3) << 4) | (b1 >> 4)];
    out += i + 1 < bytes.size() ? k[((b1 & 15) << 2) | (b2 >> 6)] : '=';
    out += i + 2 < bytes.size() ? k[b2 & 63] : '=';
  }
  return out;
}

Expected<std::string> read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return make_error(ErrorCode::io, fmt::format("cannot read {}", file.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int run_view(const HostOptions& host, const ViewOptions& o) {
  Registry registry;
  for (const auto& e : setup_registry(registry, host))
    if (!host.quiet) fmt::print(stderr, "fae: warning: {}\n", e.message);
  Diagnostics diag;
  auto take = [&](auto e) {
    if (!e) {
      print_warnings(diag, host);
      print_error(e.error());
      throw Fail{exit_code(e.error())};
    }
    return std::move(*e);
  };
  try {
    const std::filesystem::path viewer =
        std::filesystem::path(o.viewer_dir.empty() ? std::string(FAE_VIEWER_DIR) : o.viewer_dir);
    if (viewer.empty() || !std::filesystem::exists(viewer / "viewer.js"))
      take(Expected<int>(make_error(
          ErrorCode::io, fmt::format("the viewer's script is not at {} (it is built from web/ with "
                                     "npm's packages: run .ci/install-deps, then build again)",
                                     (viewer / "viewer.js").string()))));
    const std::filesystem::path out = o.output_dir;
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec)
      take(Expected<int>(
          make_error(ErrorCode::io, fmt::format("cannot create {}: {}", out.string(), ec.message()))));

    // The stream, decoded once for every rig.
    FapDecoder decoder(builtin_high_level_tables(), take(make_fit_chain(registry, o.fits)));
    std::unique_ptr<FapReader> reader;
    FapStream stream;
    if (o.fap.empty() || o.fap == "builtin") {
      reader = builtin_sequence();
    } else {
      stream = take(open_fap_stream(registry, o.fap, FapReadOptions{o.fps}, diag));
      reader = std::move(stream.reader);
    }
    RigAnimation animation;
    animation.name = reader->info().name.empty() ? std::string("stream") : reader->info().name;
    FapFrame frame;
    FapValues values{};
    std::array<bool, kFapCount + 1> sent{};
    while (o.max_frames <= 0 || static_cast<std::int64_t>(animation.values.size()) < o.max_frames) {
      if (!take(reader->next(frame))) break;
      decoder.push(frame, values);
      animation.times.push_back(static_cast<float>(frame.time_s));
      animation.values.push_back(values);
      for (int n = 1; n <= kFapCount; ++n)
        sent[std::size_t(n)] = sent[std::size_t(n)] || values[std::size_t(n)] != 0;
    }

    // One rig per weighting.
    FaceModel model = take(load_model_source(o.model, diag));
    if (!o.fdp.empty()) model = take(calibrate_model(model, o.fdp, host)).model;
    std::vector<std::string> weightings = o.weightings;
    if (weightings.empty()) weightings.push_back("");
    gltf::Json data;
    data["title"] =
        fmt::format("{} on {}",
                    o.fap.empty() || o.fap == "builtin" ? std::string("the built-in sequence")
                                                        : std::filesystem::path(o.fap).filename().string(),
                    o.model);
    data["rigs"] = gltf::Json::array();
    std::array<bool, kFapCount + 1> rigged{};
    for (const std::string& w : weightings) {
      RuleOptions ro;
      ro.weighting = w;
      const RuleSet rules = take(model_rules(model, o.model, registry, ro, o.cache, diag, host));
      const Rig rig = take(make_rig(model.mesh, rules));
      for (const auto& t : rig.targets) rigged[std::size_t(t.fap)] = true;
      for (const auto& j : rig.joints)
        for (const auto& t : j.turns) rigged[std::size_t(t.fap)] = true;
      const std::string label = w.empty() ? std::string("default weighting") : w;
      RigFileOptions file;
      file.file = out / fmt::format("rig_{}.glb", w.empty() ? std::string("default") : w);
      file.name = label;
      // The stream as this weighting's animator runs it (the fold guard's drawing back in it).
      RigAnimation on_rig = animation;
      const Animator animator(model.mesh, rules);
      std::vector<float> scratch(animator.vertex_count() * 3);
      for (std::size_t f = 0; f < animation.values.size(); ++f)
        animator.animate(animation.values[f], scratch, &on_rig.values[f]);
      on_rig.stream_targets = contact_targets(rig, model.mesh, rules, on_rig.values);
      const std::string report = take(write_rig(rig, model.mesh, file, &on_rig));
      if (!host.quiet) fmt::print("wrote {}\n", report);
      data["rigs"].push_back({{"label", label},
                              {"file", file.file.filename().string()},
                              {"glb", base64(take(read_file(file.file)))}});
    }

    // The stream's timeline, the sliders, FAE's camera.
    gltf::Json sent_values = gltf::Json::object();
    for (int n = 1; n <= kFapCount; ++n) {
      if (!sent[std::size_t(n)]) continue;
      std::vector<float> v;
      for (const auto& f : animation.values) v.push_back(static_cast<float>(f[std::size_t(n)]));
      sent_values[std::to_string(n)] = v;
    }
    data["stream"] = {{"name", animation.name}, {"times", animation.times}, {"sent", sent_values}};
    gltf::Json faps = gltf::Json::array();
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n)
      if (rigged[std::size_t(n)]) {
        const WorkingRange& r = working_range(n);
        faps.push_back({{"number", n},
                        {"name", fap_info(n).name},
                        {"low", std::floor(r.low)},
                        {"high", std::ceil(r.high)}});
      }
    data["faps"] = faps;
    RenderOptions front;
    const Camera cam = take(frame_camera(model.mesh, front));
    data["camera"] = {{"target", {cam.target.x(), cam.target.y(), cam.target.z()}},
                      {"radius", cam.radius},
                      {"fov_deg", front.fov_deg},
                      {"margin", front.margin},
                      {"anchor_scale", 1.1}};
    data["head_height"] = model.mesh.V.col(1).maxCoeff() - model.mesh.V.col(1).minCoeff();

    {
      std::ofstream js(out / "data.js", std::ios::binary);
      js << "// Written by fae view: the rigs (base64 .glb), the stream, the sliders, FAE's camera.\n"
         << "window.FAE_DATA = " << data.dump(-1, ' ', false, gltf::Json::error_handler_t::replace) << ";\n";
      if (!js)
        take(Expected<int>(
            make_error(ErrorCode::io, fmt::format("cannot write {}", (out / "data.js").string()))));
    }
    for (const char* f : {"index.html", "viewer.js"}) {
      std::filesystem::copy_file(viewer / f, out / f, std::filesystem::copy_options::overwrite_existing, ec);
      if (ec)
        take(Expected<int>(make_error(
            ErrorCode::io,
            fmt::format("cannot copy {} to {}: {}", (viewer / f).string(), out.string(), ec.message()))));
    }
    print_warnings(diag, host);
    if (!host.quiet)
      fmt::print("wrote {}: the viewer, {} rigs, {} frames (open {} in a browser)\n", out.string(),
                 weightings.size(), animation.values.size(), (out / "index.html").string());
    if (o.serve) {
      auto served = serve_folder(out, o.port, [&](int port) {
        fmt::print("serving {} at http://127.0.0.1:{}/ (Ctrl-C to stop)\n", out.string(), port);
        std::fflush(stdout);
      });
      if (!served) take(Expected<int>(served.error()));
    }
    return kOk;
  } catch (const Fail& f) {
    return f.code;
  }
}

}  // namespace fae::cli
