// The animation block's cost against model size: one animated frame with every FAP active, and
// rule generation, on the built-in head at 1k to 1M vertices, per weighting plugin.
// Figures: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "fae/animation/animator.hpp"
#include "fae/core/builtin_plugins.hpp"
#include "fae/core/registry.hpp"
#include "fae/model/head.hpp"
#include "fae/rules/rule_generation.hpp"

namespace {

using namespace fae;

const char* const kWeightings[] = {"fae_bounds", "raised_cosine", "geodesic", "biharmonic"};

const Registry& registry() { return build_plugins(); }

const FaceModel& head(int vertices) {
  static std::map<int, FaceModel> cache;
  auto it = cache.find(vertices);
  if (it == cache.end()) {
    HeadOptions o;
    o.vertices = vertices;
    auto m = build_head(o);
    if (!m) std::abort();
    it = cache.emplace(vertices, std::move(*m)).first;
  }
  return it->second;
}

const RuleSet& rules(int vertices, int weighting) {
  static std::map<std::pair<int, int>, RuleSet> cache;
  auto key = std::pair{vertices, weighting};
  auto it = cache.find(key);
  if (it == cache.end()) {
    Diagnostics diag;
    RuleOptions o;
    o.weighting = kWeightings[weighting];
    auto r = generate_rules(head(vertices), registry(), o, diag);
    if (!r) std::abort();
    it = cache.emplace(key, std::move(*r)).first;
  }
  return it->second;
}

// Every low-level FAP at `fraction` of its default range, the sign alternating frame to frame. At
// 5% the frame is sound as the rules and joint limits leave it (the fold guard finds nothing to
// draw back on the built-in heads up to 10 000 vertices); at 20% faces would turn over by the
// dozen and the guard draws the frame back (BM_GuardedFrame).
FapValues all_faps(int frame, double fraction = 0.05) {
  FapValues v{};
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    const double r = fraction * fap_info(n).default_range_fapu();
    v[static_cast<std::size_t>(n)] =
        fap_info(n).direction == Direction::unidirectional ? r : ((frame + n) % 2 ? r : -r);
  }
  return v;
}

void BM_AnimateFrame(benchmark::State& state) {
  const int vertices = static_cast<int>(state.range(0)), weighting = static_cast<int>(state.range(1));
  const FaceModel& m = head(vertices);
  const Animator animator(m.mesh, rules(vertices, weighting));
  std::vector<float> out(animator.vertex_count() * 3);
  const FapValues frames[2] = {all_faps(0), all_faps(1)};
  int f = 0;
  for (auto _ : state) {
    animator.animate(frames[f ^= 1], out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetComplexityN(static_cast<benchmark::IterationCount>(animator.vertex_count()));
  state.SetLabel(kWeightings[weighting]);
  state.counters["vertices"] = static_cast<double>(animator.vertex_count());
}

// The baseline: the neutral copy plus, for each FAP, a CSR list of vertex index and float3
// displacement per unit value (the rule's first interval on each side; a rotation taken as its
// tangent displacement at the neutral pose). It turns nothing: the least a frame can cost.
class NaiveKernel {
 public:
  NaiveKernel(const Mesh& neutral, const RuleSet& set) {
    for (Eigen::Index v = 0; v < neutral.V.rows(); ++v)
      for (int c = 0; c < 3; ++c) neutral_.push_back(static_cast<float>(neutral.V(v, c)));
    for (int side = 0; side < 2; ++side) offsets_[side].assign(kFapCount + 2, 0);
    for (int side = 0; side < 2; ++side)
      for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
        for (const Rule& r : set.rules) {
          if (r.fap != n) continue;
          const int zero =
              static_cast<int>(std::find(r.borders.begin(), r.borders.end(), 0.0f) - r.borders.begin());
          const int k = side ? std::min(zero, r.intervals() - 1) : std::max(zero - 1, 0);
          for (std::size_t i = 0; i < r.vertices.size(); ++i) {
            Eigen::Vector3f d;
            if (r.kind == RuleKind::displacement) {
              d = {r.entry(i, k, 0), r.entry(i, k, 1), r.entry(i, k, 2)};
            } else {
              const Eigen::Vector3f p = neutral.V.row(r.vertices[i]).cast<float>().transpose() - r.pivot;
              d = r.entry(i, k, 0) * r.axis.cross(p);
            }
            index_[side].push_back(r.vertices[i]);
            delta_[side].insert(delta_[side].end(), {d.x(), d.y(), d.z()});
          }
        }
        offsets_[side][static_cast<std::size_t>(n) + 1] = static_cast<int>(index_[side].size());
      }
  }
  void animate(const FapValues& values, std::span<float> out) const {
    std::copy(neutral_.begin(), neutral_.end(), out.begin());
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      const float v = static_cast<float>(values[static_cast<std::size_t>(n)]);
      if (v == 0) continue;
      const int side = v > 0;
      const auto& off = offsets_[side];
      const int* index = index_[side].data();
      const float* delta = delta_[side].data();
      for (int j = off[static_cast<std::size_t>(n)]; j < off[static_cast<std::size_t>(n) + 1]; ++j) {
        float* o = out.data() + 3 * static_cast<std::size_t>(index[j]);
        o[0] += v * delta[3 * j];
        o[1] += v * delta[3 * j + 1];
        o[2] += v * delta[3 * j + 2];
      }
    }
  }

 private:
  std::vector<float> neutral_;
  std::array<std::vector<int>, 2> offsets_, index_;
  std::array<std::vector<float>, 2> delta_;
};

// FAE's frame against the naive kernel's, on the same head, rules and frames, timed in turn in
// the same run: the benchmark's time is FAE's; the counters give both and their ratio.
void BM_FrameVsNaive(benchmark::State& state) {
  const int vertices = static_cast<int>(state.range(0)), weighting = static_cast<int>(state.range(1));
  const FaceModel& m = head(vertices);
  const RuleSet& set = rules(vertices, weighting);
  const Animator animator(m.mesh, set);
  const NaiveKernel naive(m.mesh, set);
  std::vector<float> out(animator.vertex_count() * 3);
  const FapValues frames[2] = {all_faps(0), all_faps(1)};
  int f = 0, drawn = 0;
  double fae_s = 0, naive_s = 0;
  using clock = std::chrono::steady_clock;
  for (auto _ : state) {
    f ^= 1;
    const auto t0 = clock::now();
    naive.animate(frames[f], out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    const auto t1 = clock::now();
    drawn += animator.animate(frames[f], out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    const auto t2 = clock::now();
    naive_s += std::chrono::duration<double>(t1 - t0).count();
    const double fae = std::chrono::duration<double>(t2 - t1).count();
    fae_s += fae;
    state.SetIterationTime(fae);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["fae_ms"] = 1e3 * fae_s / n;
  state.counters["naive_ms"] = 1e3 * naive_s / n;
  state.counters["ratio"] = fae_s / naive_s;
  state.counters["drawn_back"] = static_cast<double>(drawn) / n;  // frames the fold guard drew back
  state.SetLabel(kWeightings[weighting]);
}

// A frame the fold guard draws back (every FAP at 20% of its default range): the rules posed
// once, then once per halving of its bisection.
void BM_GuardedFrame(benchmark::State& state) {
  const int vertices = static_cast<int>(state.range(0));
  const FaceModel& m = head(vertices);
  const Animator animator(m.mesh, rules(vertices, 0));
  std::vector<float> out(animator.vertex_count() * 3);
  const FapValues frames[2] = {all_faps(0, 0.2), all_faps(1, 0.2)};
  int f = 0, drawn = 0;
  for (auto _ : state) {
    drawn += animator.animate(frames[f ^= 1], out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["drawn_back"] = static_cast<double>(drawn) / static_cast<double>(state.iterations());
}

// The fold guard's test alone (every face it watches, the neighbour tests where faces tilt) on
// the posed 5% frame: what a frame the guard leaves as it is pays for it.
void BM_FoldGuardTest(benchmark::State& state) {
  const int vertices = static_cast<int>(state.range(0));
  const FaceModel& m = head(vertices);
  const Animator animator(m.mesh, rules(vertices, 0));
  std::vector<float> out(animator.vertex_count() * 3);
  animator.animate(all_faps(0), out);
  FapMask active;
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) active.set(static_cast<std::size_t>(n));
  for (auto _ : state) {
    FapMask moving;
    benchmark::DoNotOptimize(animator.fold_guard().turned(out, active, moving));
  }
  state.counters["faces"] = static_cast<double>(animator.fold_guard().face_count());
}

void BM_GenerateRules(benchmark::State& state) {
  const int vertices = static_cast<int>(state.range(0)), weighting = static_cast<int>(state.range(1));
  const FaceModel& m = head(vertices);
  RuleOptions o;
  o.weighting = kWeightings[weighting];
  for (auto _ : state) {
    Diagnostics diag;
    auto r = generate_rules(m, registry(), o, diag);
    benchmark::DoNotOptimize(r);
  }
  state.SetComplexityN(static_cast<benchmark::IterationCount>(m.mesh.V.rows()));
  state.SetLabel(kWeightings[weighting]);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int w = 0; w < 4; ++w)
    for (int v : {1000, 10000, 100000, 1000000}) b->Args({v, w});
}

BENCHMARK(BM_AnimateFrame)->Apply(sizes)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);
BENCHMARK(BM_FrameVsNaive)
    ->Args({10000, 0})
    ->Args({100000, 0})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GuardedFrame)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FoldGuardTest)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GenerateRules)
    ->Apply(sizes)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity(benchmark::oN);

}  // namespace

BENCHMARK_MAIN();
