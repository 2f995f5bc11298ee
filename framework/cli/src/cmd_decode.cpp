// fae decode: the whole pipeline. FAP stream -> held values, fill-in, visemes/expressions ->
// rules of the model -> animator -> sinks (OBJ per frame, glTF, PNG frames, contact sheet, mp4).
// The default glTF is the rig with the stream as its animation: the values of every frame are
// kept and written with the rig at the end (docs/rig.md).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <optional>

#include "commands.hpp"
#include "fae/animation/animator.hpp"
#include "fae/model/model_source.hpp"
#include "fae/rig/rig.hpp"
#include "fae/rules/rule_generation.hpp"
#include "fae/sinks/frame_sink.hpp"
#include "fae/sinks/progress.hpp"
#include "fae/stream/builtin_sequence.hpp"
#include "fae/stream/fap_decoder.hpp"
#include "fae/stream/fap_stream.hpp"
#include "fae/stream/fit.hpp"
#include "fit_chain.hpp"

namespace fae::cli {
namespace {

struct Fail {
  int code;
};

template <class T>
T take(Expected<T> e, const Diagnostics& diag, const HostOptions& host) {
  if (!e) {
    print_warnings(diag, host);
    print_error(e.error());
    throw Fail{exit_code(e.error())};
  }
  return std::move(*e);
}

void check(Expected<void> e, const Diagnostics& diag, const HostOptions& host) {
  if (!e) {
    print_warnings(diag, host);
    print_error(e.error());
    throw Fail{exit_code(e.error())};
  }
}

}  // namespace

int run_decode(const HostOptions& host, const DecodeOptions& o) {
  try {
    Registry registry;
    for (const auto& e : setup_registry(registry, host))
      if (!host.quiet) fmt::print(stderr, "fae: warning: {}\n", e.message);
    Diagnostics diag;
    const auto t0 = std::chrono::steady_clock::now();
    // Fill-in and high-level FAPs (first: a bad --fit fails before the model is made).
    FapDecoder decoder(builtin_high_level_tables(), take(make_fit_chain(registry, o.fits), diag, host));

    // The model and its rules.
    FaceModel model = take(load_model_source(o.model, diag), diag, host);
    if (!o.fdp.empty()) model = take(calibrate_model(model, o.fdp, host), diag, host).model;
    RuleOptions rule_options;
    rule_options.weighting = o.weighting;
    const RuleSet rules =
        take(model_rules(model, o.model, registry, rule_options, o.cache, diag, host), diag, host);
    const Animator animator(model.mesh, rules);
    const auto t1 = std::chrono::steady_clock::now();

    // The stream.
    std::unique_ptr<FapReader> reader;
    FapStream stream;
    if (o.fap.empty() || o.fap == "builtin") {
      reader = builtin_sequence();
    } else {
      stream = take(open_fap_stream(registry, o.fap, FapReadOptions{o.fps}, diag, o.format), diag, host);
      reader = std::move(stream.reader);
    }
    const FapStreamInfo& info = reader->info();

    // Sinks.
    const std::filesystem::path out =
        o.output_dir.empty() ? std::filesystem::path("fae-out") : std::filesystem::path(o.output_dir);
    MultiSink sinks;
    if (o.obj) sinks.add(make_obj_sequence_sink({out / "obj", "frame_", 6}));
    const std::filesystem::path gltf_file = out / (o.glb ? "animation.glb" : "animation.gltf");
    if (o.gltf == "baked") {
      GltfOptions g;
      g.file = gltf_file;
      sinks.add(make_gltf_sink(g, diag));
    }
    const bool rigged = o.gltf == "rig";
    std::optional<Rig> rig;
    if (rigged) rig = take(make_rig(model.mesh, rules), diag, host);
    RigAnimation stream_on_rig;
    stream_on_rig.name = info.name.empty() ? std::string("stream") : info.name;
    if (o.png || o.mp4 || o.sheet) {
      PictureOptions p;
      p.directory = out;
      p.render.width = o.width;
      p.render.height = o.height;
      p.render.view.preset = *parse_view_preset(o.view);
      p.frames = o.png;
      p.video = o.mp4;
      p.contact_sheet = o.sheet;
      sinks.add(make_picture_sink(p, diag));
    }
    SequenceInfo seq;
    seq.fps = info.fps;
    seq.frames = o.max_frames > 0 && info.frame_count
                     ? std::min<std::int64_t>(*info.frame_count, o.max_frames)
                 : info.frame_count ? *info.frame_count
                                    : -1;
    seq.name = info.name;
    check(sinks.begin(model.mesh, seq), diag, host);

    Progress progress(seq.frames, !host.quiet);
    FapFrame frame;
    FapValues values{};
    std::vector<float> positions(animator.vertex_count() * 3);
    FapValues adjusted{};
    std::int64_t frames = 0, guarded = 0, first_guarded = -1;
    double animate_s = 0;
    for (;;) {
      if (o.max_frames > 0 && frames >= o.max_frames) break;
      const bool more = take(reader->next(frame), diag, host);
      if (!more) break;
      decoder.push(frame, values);
      const auto a = std::chrono::steady_clock::now();
      if (animator.animate(values, positions, &adjusted)) {
        if (!guarded++) first_guarded = frames;
      }
      animate_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      check(sinks.frame(frames, frame.time_s, positions), diag, host);
      if (rigged) {  // as the animator ran them, so that the rig gives the same frame
        stream_on_rig.times.push_back(static_cast<float>(frame.time_s));
        stream_on_rig.values.push_back(adjusted);
      }
      progress.update(++frames);
    }
    progress.finish();
    check(sinks.end(), diag, host);
    std::vector<std::string> written = sinks.report();
    if (rigged) {
      RigFileOptions r;
      r.file = gltf_file;
      r.name = stream_on_rig.name;
      stream_on_rig.stream_targets = contact_targets(*rig, model.mesh, rules, stream_on_rig.values);
      written.push_back(take(write_rig(*rig, model.mesh, r, &stream_on_rig), diag, host));
    }
    decoder.report(diag);
    print_warnings(diag, host);
    if (!host.quiet) {
      const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fmt::print("decoded {} frames of {} ({} fps) on {} ({} vertices)\n", frames,
                 o.fap.empty() || o.fap == "builtin" ? std::string("the built-in sequence") : o.fap, info.fps,
                 o.model, animator.vertex_count());
      fmt::print(
          "rules: {} for {} FAPs, model and rules ready in {:.2f} s; animation {:.3f} ms a frame; "
          "{:.1f} s in all\n",
          rules.rules.size(),
          std::count_if(rules.count.begin(), rules.count.end(), [](int c) { return c > 0; }),
          std::chrono::duration<double>(t1 - t0).count(), frames ? 1000 * animate_s / double(frames) : 0.0,
          total);
      if (guarded)
        fmt::print(
            "fold guard: FAPs sent together would have turned over or folded faces in {} of {} frames "
            "(first: frame {}); drawn back there (docs/movements.md, \"Fold guard\")\n",
            guarded, frames, first_guarded);
      for (const std::string& line : written) fmt::print("wrote {}\n", line);
    }
    return kOk;
  } catch (const Fail& f) {
    return f.code;
  }
}

}  // namespace fae::cli
