// fae: the Facial Animation Engine command. Exit codes: 0 success, 1 bad input, 2 bad usage.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdlib>

#include "commands.hpp"
#include "fae/render/render.hpp"

int main(int argc, char** argv) {
  using namespace fae::cli;
  CLI::App app{"fae: the Facial Animation Engine, an MPEG-4 face animation decoder"};
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  HostOptions host;
  app.add_option("--plugin-dir", host.plugin_dirs,
                 "Load plugin modules (lib*.so) from DIR; may be repeated (also: $FAE_PLUGIN_PATH, "
                 "colon-separated)")
      ->type_name("DIR");
  app.add_flag("--no-builtins", host.no_builtins, "Use only plugins loaded from modules");
  app.add_flag("-q,--quiet", host.quiet, "Print no warnings or progress");
  app.set_version_flag("--version", "fae 0.1.0");

  auto* plugins = app.add_subcommand("plugins", "List every plugin: kind, id, version, origin");

  InspectOptions inspect;
  auto* ins =
      app.add_subcommand("inspect", "Describe a FAP stream: format, frames, rate, FAPs used and their range");
  ins->add_option("FILE", inspect.file, "FAP stream (.fap text, ...)")->required();
  ins->add_option("--format", inspect.format, "Read with this fap_source plugin instead of probing")
      ->type_name("ID");
  ins->add_option("--fps", inspect.fps, "Frame rate to use when the stream gives none, or to override it")
      ->check(CLI::PositiveNumber);

  ConvertOptions conv;
  auto* cv = app.add_subcommand(
      "convert", "Convert a FAP stream to another format, chosen by the output's extension (.fap, .fba)");
  cv->add_option("INPUT", conv.input, "FAP stream to read (.fap text, .fba bitstream, ...)")->required();
  cv->add_option("-o,--output", conv.output, "Stream to write; its extension chooses the format")->required();
  cv->add_option("--format", conv.format, "Read with this fap_source plugin instead of probing")
      ->type_name("ID");
  cv->add_option("--to", conv.to, "Write with this fap_source plugin instead of choosing by extension")
      ->type_name("ID");
  cv->add_option("--fps", conv.fps, "Frame rate to use when the input gives none, or to override it")
      ->check(CLI::PositiveNumber);
  cv->add_option("--fap-quant", conv.fap_quant,
                 ".fba: quantiser scale 0..31 (step QP x fap_quant; 0 codes integers exactly; default 1)")
      ->check(CLI::Range(0, 31));
  cv->add_option("--intra-period", conv.intra_period,
                 ".fba: an intra frame at least every N frames (default 25)")
      ->check(CLI::Range(1, 4096));
  cv->add_option(
        "--groups", conv.groups,
        ".fba: send only these FAP groups, e.g. 2,3,8 (1 visemes/expressions, 2 jaw and inner lips, 3 "
        "eyes, 4 brows, 5 cheeks, 6 tongue, 7 head, 8 outer lips, 9 nose, 10 ears)")
      ->type_name("LIST");
  cv->add_flag("--plane-start-codes", conv.plane_start_codes,
               ".fba: a plane start code before every intra frame");

  DecodeOptions decode;
  auto* dec = app.add_subcommand("decode", "Decode a FAP stream and animate a face model with it");
  dec->add_option("--model", decode.model, "Semantics file, or builtin[:VERTICES[:SHAPE]]")
      ->capture_default_str();
  dec->add_option("--fap", decode.fap, "FAP stream to decode, or builtin (10 s showing what FAPs do)")
      ->capture_default_str();
  dec->add_option("--format", decode.format, "Read with this fap_source plugin instead of probing")
      ->type_name("ID");
  dec->add_option("--fps", decode.fps, "Frame rate to use when the stream gives none")
      ->check(CLI::PositiveNumber);
  dec->add_option("-o,--output", decode.output_dir, "Output directory")->capture_default_str();
  dec->add_option("--weighting", decode.weighting,
                  "Weighting plugin for every FAP (default: the model's, else fae_bounds)");
  dec->add_option(
         "--fit", decode.fits,
         "Fill-in plugins in order, ID or ID:ARG, comma-separated (fit_table:FILE or fit_table:NAME, "
         "symmetry; none: no fill-in)")
      ->capture_default_str();
  dec->add_flag("--obj,!--no-obj", decode.obj,
                "Also write an OBJ per frame (obj/; off by default: 184 MB for the built-in 10 s sequence)");
  dec->add_option("--gltf", decode.gltf,
                  "glTF output: rig (the model's rig with the stream as its animation), baked (one morph "
                  "target per frame), none")
      ->check(CLI::IsMember({"rig", "baked", "none"}))
      ->capture_default_str();
  dec->add_flag_callback(
      "--no-gltf", [&decode] { decode.gltf = "none"; }, "The same as --gltf none");
  dec->add_flag("!--gltf-json", decode.glb, "Write animation.gltf + .bin instead of animation.glb");
  dec->add_flag("!--no-png", decode.png, "No PNG per frame");
  dec->add_flag("!--no-sheet", decode.sheet, "No contact sheet");
  dec->add_flag("!--no-mp4", decode.mp4, "No mp4 (needs ffmpeg)");
  dec->add_option("--view", decode.view, "View of the pictures: front, side, three_quarter, back, top")
      ->capture_default_str();
  dec->add_option("--width", decode.width, "Picture width")->check(CLI::Range(16, 4096));
  dec->add_option("--height", decode.height, "Picture height")->check(CLI::Range(16, 4096));
  dec->add_option("--frames", decode.max_frames, "Decode at most N frames")->check(CLI::PositiveNumber);
  dec->add_flag("!--no-cache", decode.cache,
                "Make the rules anew and keep none (default: kept beside the model, or in ~/.cache/fae, "
                "and reused)");

  dec->add_option(
      "--fdp", decode.fdp,
      "Calibrate the model to this FDP (file, or target:NAME) first; rules are made on the result");

  auto* fdp =
      app.add_subcommand("fdp", "Facial definition parameters: extract them, list the built-in targets");
  fdp->require_subcommand(1);
  fdp->fallthrough();
  FdpExtractOptions extract;
  auto* fx =
      fdp->add_subcommand("extract", "Write the FDP (every feature point) of a model or a built-in target");
  fx->add_option("MODEL", extract.model,
                 "Semantics file, builtin[:VERTICES[:SHAPE]] or quad (default: builtin)");
  fx->add_option("--target", extract.target, "A built-in calibration target instead (fae fdp targets)")
      ->type_name("NAME");
  fx->add_option("--vertices", extract.vertices, "Resolution of the target's head")
      ->check(CLI::Range(500, 4000000));
  fx->add_option("--texture-size", extract.texture_size,
                 "Pixels of the target's texture picture (written beside the FDP as .png; 0: none)")
      ->check(CLI::Range(0, 8192));
  fx->add_option("-o,--output", extract.output, "FDP file to write (.yaml)")->required();
  auto* ft = fdp->add_subcommand("targets", "List the built-in calibration targets");

  CalibrateOptions cal;
  auto* ca = app.add_subcommand("calibrate", "Reshape a face model so its feature points land on an FDP's");
  ca->add_option("--model", cal.model, "Semantics file, or builtin[:VERTICES[:SHAPE]], or quad")
      ->capture_default_str();
  ca->add_option("--fdp", cal.fdp, "FDP file (.yaml, docs/calibration.md; or an Xface .fdp), or target:NAME")
      ->required();
  ca->add_option("--fdp-mesh", cal.settings.fdp_mesh,
                 "The head mesh an Xface .fdp indexes (default: the one the file names)");
  ca->add_option("-o,--output", cal.output_dir, "Output directory (model.yaml, head.obj, texture)")
      ->required();
  ca->add_option("--kernel", cal.settings.kernels,
                 "RBF kernel plugin(s), coarse to fine (default: wu_c4 wu_c2)")
      ->type_name("ID");
  auto* levels_opt =
      ca->add_option("--levels", cal.settings.levels, "At most N levels")->check(CLI::PositiveNumber);
  ca->add_flag("--single-level", cal.settings.single_level, "One level through every point")
      ->excludes(levels_opt);
  ca->add_flag("!--no-texture", cal.settings.texture, "Ignore the FDP's texture coordinates");
  ca->add_option("--support-factor", cal.settings.support_factor,
                 "Support of level 0 in fill distances of its points")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  ca->add_option("--global-scale", cal.settings.global_scale,
                 "A global kernel's shape scale per level, as a fraction of the level's support")
      ->check(CLI::Range(0.001, 1000.0))
      ->capture_default_str();
  ca->add_option("--coarsest", cal.settings.coarsest_size, "Points of level 0")
      ->check(CLI::Range(1, 84))
      ->capture_default_str();

  FitCommandOptions fitc;
  fitc.corpus_dir = std::getenv("FAE_CORPUS_DIR") ? std::getenv("FAE_CORPUS_DIR") : FAE_CORPUS_DIR_DEFAULT;
  auto* fit = app.add_subcommand("fit", "FAP Interpolation Tables: list, check, apply, measure, derive");
  fit->require_subcommand(1);
  fit->fallthrough();
  auto* fit_tables = fit->add_subcommand("tables", "List the FITs FAE ships");
  auto* fit_check = fit->add_subcommand("check", "Load FIT files or shipped tables; say what each computes");
  fit_check->add_option("TABLE", fitc.tables, "A .yaml or .wrl FIT file, or a shipped table's name")
      ->required();
  fit_check->add_option("--plugin", fitc.plugin, "The fit plugin that reads them")->capture_default_str();
  auto* fit_apply = fit->add_subcommand("apply", "Write a FAP stream as the decoder fills it in (.fap)");
  fit_apply->add_option("--fap", fitc.fap, "FAP stream")->required();
  fit_apply->add_option("--fit", fitc.fits, "Fill-in plugins, as fae decode takes them")->required();
  fit_apply->add_option("-o,--output", fitc.output, ".fap file to write")->required();
  fit_apply->add_option("--format", fitc.format, "Read with this fap_source plugin")->type_name("ID");
  fit_apply->add_option("--fps", fitc.fps, "Frame rate when the stream gives none")
      ->check(CLI::PositiveNumber);
  auto* fit_measure = fit->add_subcommand(
      "measure", "Leave out what fill-in computes, compare with the values sent (default: each shipped FIT)");
  fit_measure->add_option("--fit", fitc.fits, "A chain to measure (may be repeated)");
  fit_measure->add_option("--fap", fitc.fap, "One stream instead of the corpus");
  fit_measure->add_option("--corpus", fitc.corpus_dir, "Directory holding fap/*.fap")->capture_default_str();
  fit_measure->add_flag("--per-fap", fitc.per_fap, "Also the error of each FAP over all files");
  auto* fit_derive =
      fit->add_subcommand("derive", "Fit a FIT's coefficients on the corpus by least squares, from a spec");
  fit_derive->add_option("SPEC", fitc.spec, "The spec (framework/data/fit/derive/*.yaml)")->required();
  fit_derive->add_option("-o,--output", fitc.output, "FIT file to write (.yaml)")->required();
  fit_derive->add_option("--corpus", fitc.corpus_dir, "Directory holding fap/*.fap")->capture_default_str();

  auto* model = app.add_subcommand("model", "Build the built-in head, or check a face model");
  model->require_subcommand(1);
  model->fallthrough();
  ModelBuildOptions build;
  auto* mb = model->add_subcommand("build", "Write the built-in head (mesh and semantics) to a directory");
  mb->add_option("--vertices", build.vertices, "Vertex count to aim for (about 1000 .. 1000000)")
      ->check(CLI::Range(500, 4000000));
  mb->add_option("--shape", build.shape,
                 "A shape preset (default, broad, narrow, long_nose, close_set, full_lips, extreme) or "
                 "key=value,... with keys face_width, jaw, nose, eye_spacing, lip_fullness (0.6 .. 1.5)");
  mb->add_option("-o,--output", build.output_dir, "Output directory (model.yaml and head.obj)")->required();
  ModelCheckOptions check;
  auto* mc = model->add_subcommand(
      "check", "Check that a face model can be animated; prints a report, exit 1 on a failure");
  mc->add_option("MODEL", check.model, "Semantics file, or builtin[:VERTICES[:SHAPE]]")->required();

  SemanticsOptions sem;
  auto* se = app.add_subcommand("semantics", "Derive a model's semantics from its mesh and feature points");
  se->add_option("MESH", sem.mesh, "Mesh (.obj, .wrl, .ply) annotated only with feature points");
  se->add_option("--feature-points", sem.feature_points,
                 "YAML file: feature point -> vertex index or [x, y, z]");
  se->add_option("--complete", sem.model, "Instead: a semantics file whose undefined parts to derive");
  se->add_option("-o,--output", sem.output, "Semantics file to write")->required();
  se->add_flag("--strict", sem.strict,
               "Refuse placeholders (points sharing a vertex) and points far from where the others put them, "
               "instead of setting them aside");
  se->add_flag("!--no-estimate", sem.estimate, "Leave missing feature points missing (do not estimate them)");

  RenderCommandOptions rend;
  RigCommandOptions rigc;
  auto* rig = app.add_subcommand("rig",
                                 "Write a face model's rig as glTF 2.0: a morph target per FAP interval, a "
                                 "skeleton for the jaw, eyeballs and head (docs/rig.md)");
  rig->add_option("--model", rigc.model, "Semantics file, or builtin[:VERTICES[:SHAPE]]")
      ->capture_default_str();
  rig->add_option("--fdp", rigc.fdp, "Calibrate the model to this FDP (file, or target:NAME) first");
  rig->add_option("--weighting", rigc.weighting,
                  "Weighting plugin for every FAP (default: the model's, else "
                  "fae_bounds)");
  rig->add_option("-o,--output", rigc.output, "File to write: .glb, or .gltf with its .bin")
      ->capture_default_str();
  rig->add_option("--tolerance", rigc.tolerance,
                  "Largest distance of a morph target's chord from its rule's path, in head heights")
      ->check(CLI::Range(1e-7, 1e-2))
      ->capture_default_str();
  rig->add_flag("!--no-cache", rigc.cache, "Make the rules anew and keep none");

  ViewOptions view;
  auto* vw = app.add_subcommand("view",
                                "Write a viewer folder: one rig per weighting playing a stream side by "
                                "side, sliders, timeline, difference view (docs/viewer.md)");
  vw->add_option("--model", view.model, "Semantics file, or builtin[:VERTICES[:SHAPE]]")
      ->capture_default_str();
  vw->add_option("--fdp", view.fdp, "Calibrate the model to this FDP (file, or target:NAME) first");
  vw->add_option("--fap", view.fap, "FAP stream to play, or builtin")->capture_default_str();
  vw->add_option("--fps", view.fps, "Frame rate when the stream gives none")->check(CLI::PositiveNumber);
  vw->add_option("--fit", view.fits, "Fill-in plugins, as fae decode takes them")->capture_default_str();
  vw->add_option("--weighting", view.weightings,
                 "Weighting plugins to compare, comma-separated (default: the model's)")
      ->delimiter(',');
  vw->add_option("-o,--output", view.output_dir, "Folder to write")->capture_default_str();
  vw->add_option("--frames", view.max_frames, "At most N frames of the stream")->check(CLI::PositiveNumber);
  auto* serve = vw->add_option("--serve", view.port, "Then serve the folder on 127.0.0.1:PORT (default 8080)")
                    ->expected(0, 1)
                    ->default_str("8080");
  vw->add_flag("!--no-cache", view.cache, "Make the rules anew and keep none");
  vw->add_option("--viewer-dir", view.viewer_dir,
                 "Take index.html and viewer.js from DIR (default: the build's)");

  auto* re = app.add_subcommand("render", "Draw a face model to a PNG picture (headless)");
  re->add_option("MODEL", rend.model, "Semantics file, or builtin[:VERTICES[:SHAPE]] (default: builtin)");
  re->add_option("-o,--output", rend.output, "PNG file to write")->required();
  re->add_option("--view", rend.view, "front, side, three_quarter, back or top")->capture_default_str();
  re->add_option("--yaw", rend.yaw, "Extra turn about the vertical axis, degrees");
  re->add_option("--pitch", rend.pitch, "Extra tilt, degrees");
  re->add_option("--width", rend.width, "Image width in pixels")->check(CLI::Range(16, 8192));
  re->add_option("--height", rend.height, "Image height in pixels")->check(CLI::Range(16, 8192));
  re->add_flag("--feature-points", rend.feature_points, "Overlay the feature points with their labels");
  re->add_flag("!--no-labels", rend.labels, "With --feature-points: dots only");
  re->add_option("--fap", rend.fap, "Overlay FAP N's domain, its weights as a colour map")
      ->check(CLI::Range(3, 68));
  re->add_option("--weighting", rend.weighting,
                 "Weighting plugin for --fap (default: the model's, else fae_bounds)");
  re->add_option("--texture", rend.texture,
                 "Texture image (PNG or JPEG) for a model with texture coordinates");

  ConformanceCommandOptions conf;
  conf.corpus_dir = std::getenv("FAE_CORPUS_DIR") ? std::getenv("FAE_CORPUS_DIR") : FAE_CORPUS_DIR_DEFAULT;
  auto* co = app.add_subcommand("conformance", "Run a profile's conformance suite on the plugins at hand");
  co->add_option("--profile", conf.profile, "simple or calibration")->capture_default_str();
  co->add_option("--model", conf.models, "Model(s) to check (default: the profile's)")->type_name("MODEL");
  co->add_option("--weighting", conf.weightings, "Weighting plugin(s), or all (default: the profile's)")
      ->type_name("ID");
  co->add_option("--kernel", conf.kernels, "Calibration: RBF kernel plugin(s), or all")->type_name("ID");
  co->add_option("--case", conf.cases, "Run only these cases")->type_name("ID");
  co->add_option("--corpus", conf.corpus_dir, "Directory holding fap/*.fap for the corpus case")
      ->capture_default_str();
  co->add_flag("--failures", conf.failures_only, "Print only the checks that fail (and the summary)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadUsage;
  }
  if (plugins->parsed()) return run_plugins(host);
  if (ins->parsed()) return run_inspect(host, inspect);
  if (cv->parsed()) return run_convert(host, conv);
  if (dec->parsed()) {
    if (!fae::parse_view_preset(decode.view)) {
      fmt::print(stderr, "fae decode: --view {}: expected front, side, three_quarter, back or top\n",
                 decode.view);
      return kBadUsage;
    }
    return run_decode(host, decode);
  }
  if (fit_tables->parsed()) return run_fit_tables(host);
  if (fit_check->parsed()) return run_fit_check(host, fitc);
  if (fit_apply->parsed()) return run_fit_apply(host, fitc);
  if (fit_measure->parsed()) return run_fit_measure(host, fitc);
  if (fit_derive->parsed()) return run_fit_derive(host, fitc);
  if (mb->parsed()) return run_model_build(host, build);
  if (fx->parsed()) return run_fdp_extract(host, extract);
  if (ft->parsed()) return run_fdp_targets(host);
  if (ca->parsed()) return run_calibrate(host, cal);
  if (re->parsed()) return run_render(host, rend);
  if (rig->parsed()) return run_rig(host, rigc);
  if (vw->parsed()) {
    view.serve = serve->count() > 0;
    return run_view(host, view);
  }
  if (co->parsed()) return run_conformance_command(host, conf);
  if (mc->parsed()) return run_model_check(host, check);
  if (se->parsed()) {
    if (sem.model.empty() == (sem.mesh.empty() || sem.feature_points.empty())) {
      fmt::print(stderr, "fae semantics: give MESH with --feature-points, or --complete MODEL\n");
      return kBadUsage;
    }
    return run_semantics(host, sem);
  }
  return kBadUsage;
}
