// The working-range table was made from the shared corpus: its corpus columns are the furthest
// values the corpus's files send, read with FAE's own parser (tools/working_ranges.py makes the
// table from `fae inspect`; this test fails when the two drift apart). A left/right pair's columns
// are the pair's together.
#include <gtest/gtest.h>

#include <algorithm>

#include "fae/core/builtin_plugins.hpp"
#include "fae/core/working_range.hpp"
#include "fae/stream/fap_stats.hpp"
#include "fae/stream/fap_stream.hpp"
#include "testing.hpp"

namespace fae {
namespace {

TEST(WorkingRange, CorpusColumnsAreTheCorpusExtremes) {
  FAE_REQUIRE_CORPUS();
  const Registry& registry = build_plugins();
  std::array<double, kFapCount + 1> lo{}, hi{};
  for (const auto& file : testing::corpus_fap_files()) {
    Diagnostics diagnostics;
    auto stream = open_fap_stream(registry, file, {}, diagnostics);
    ASSERT_TRUE(stream) << file << ": " << stream.error().message;
    auto stats = gather_stats(*stream->reader);
    ASSERT_TRUE(stats) << file << ": " << stats.error().message;
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      const FapUsage& u = stats->fap[static_cast<std::size_t>(n)];
      if (u.frames == 0) continue;
      lo[static_cast<std::size_t>(n)] = std::min(lo[static_cast<std::size_t>(n)], u.min);
      hi[static_cast<std::size_t>(n)] = std::max(hi[static_cast<std::size_t>(n)], u.max);
    }
  }
  // A mirror pair's columns are both FAPs' together (the right one's values times the sign).
  auto both = lo, both_hi = hi;
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    const FapMirror m = fap_mirror(n);
    if (m.fap == 0) continue;
    const double a = m.sign * lo[static_cast<std::size_t>(m.fap)],
                 b = m.sign * hi[static_cast<std::size_t>(m.fap)];
    both[static_cast<std::size_t>(n)] = std::min({lo[static_cast<std::size_t>(n)], a, b});
    both_hi[static_cast<std::size_t>(n)] = std::max({hi[static_cast<std::size_t>(n)], a, b});
  }
  lo = both, hi = both_hi;
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    EXPECT_DOUBLE_EQ(working_range(n).corpus_low, lo[static_cast<std::size_t>(n)]) << "FAP " << n;
    EXPECT_DOUBLE_EQ(working_range(n).corpus_high, hi[static_cast<std::size_t>(n)]) << "FAP " << n;
  }
}

}  // namespace
}  // namespace fae
