// fae: the Facial Animation Engine command. Exit codes: 0 success, 1 bad input, 2 bad usage.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace fae::cli;
  CLI::App app{"fae: the Facial Animation Engine, an MPEG-4 face animation decoder"};
  app.require_subcommand(1);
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

  DecodeOptions decode;
  auto* dec = app.add_subcommand("decode", "Decode a FAP stream and animate a face model with it");
  dec->add_option("--fap", decode.fap, "FAP stream to decode")->required();
  dec->add_option("--format", decode.format, "Read with this fap_source plugin instead of probing")
      ->type_name("ID");
  dec->add_option("--fps", decode.fps, "Frame rate to use when the stream gives none")
      ->check(CLI::PositiveNumber);
  dec->add_option("-o,--output", decode.output_dir, "Output directory")->type_name("DIR");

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
  if (dec->parsed()) return run_decode(host, decode);
  return kBadUsage;
}
