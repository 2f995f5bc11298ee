#include <fmt/format.h>

#include "commands.hpp"
#include "fae/fap_stream.hpp"

namespace fae::cli {

int run_decode(const HostOptions& host, const DecodeOptions& options) {
  Registry registry;
  for (const auto& e : setup_registry(registry, host))
    if (!host.quiet) fmt::print(stderr, "fae: warning: {}\n", e.message);
  Diagnostics diag;
  auto stream = open_fap_stream(registry, options.fap, FapReadOptions{options.fps}, diag, options.format);
  if (!stream) {
    print_warnings(diag, host);
    print_error(stream.error());
    return exit_code(stream.error());
  }
  FapFrame frame;
  std::int64_t frames = 0;
  for (;;) {
    auto more = stream->reader->next(frame);
    if (!more) {
      print_warnings(diag, host);
      print_error(more.error());
      return exit_code(more.error());
    }
    if (!*more) break;
    ++frames;
  }
  print_warnings(diag, host);
  if (!host.quiet) fmt::print("decoded {} frames of {}\n", frames, options.fap);
  return kOk;
}

}  // namespace fae::cli
