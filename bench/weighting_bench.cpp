// Weighting plugins: one compute() call (one FAP) for a disc domain of N vertices in a flat grid
// mesh of 1000 x 1000 vertices (2 million triangles), and for FAPs of the built-in head.
// Figures: docs/weighting.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "fae/core/fap_table.hpp"
#include "fae/mesh/mesh_topology.hpp"
#include "fae/model/head.hpp"
#include "fae/rules/weighting.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_fae_bounds();
const PluginDescriptor& builtin_descriptor_raised_cosine();
const PluginDescriptor& builtin_descriptor_geodesic();
const PluginDescriptor& builtin_descriptor_biharmonic();
}  // namespace fae

namespace {

using namespace fae;

const PluginDescriptor& descriptor(int k) {
  return k == 0   ? builtin_descriptor_fae_bounds()
         : k == 1 ? builtin_descriptor_raised_cosine()
         : k == 2 ? builtin_descriptor_geodesic()
                  : builtin_descriptor_biharmonic();
}

struct Grid {
  static constexpr int n = 1000;
  Mesh mesh;
  VertexAdjacency adjacency;
  Grid() {
    mesh.V.resize(n * n, 3);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) mesh.V.row(j * n + i) << i * 0.1, j * 0.1, 0.01 * std::sin(0.05 * i * j);
    mesh.F.resize(2 * (n - 1) * (n - 1), 3);
    Eigen::Index f = 0;
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
        mesh.F.row(f++) << a, b, c;
        mesh.F.row(f++) << a, c, d;
      }
    adjacency = vertex_adjacency(mesh);
  }
};

const Grid& grid() {
  static const Grid g;
  return g;
}

// Arguments: plugin (0 fae_bounds, 1 raised_cosine, 2 geodesic, 3 biharmonic), domain size.
void BM_GridDisc(benchmark::State& state) {
  const Grid& g = grid();
  const auto plugin =
      std::unique_ptr<Weighting>(static_cast<Weighting*>(descriptor(int(state.range(0))).create()));
  const double radius = std::sqrt(double(state.range(1)) / std::numbers::pi);  // in grid steps
  const int centre = (Grid::n / 2) * Grid::n + Grid::n / 2;
  std::vector<int> domain;
  for (int j = 0; j < Grid::n; ++j)
    for (int i = 0; i < Grid::n; ++i)
      if (std::hypot(i - Grid::n / 2, j - Grid::n / 2) <= radius) domain.push_back(j * Grid::n + i);
  const std::vector<int> bounds{centre - int(radius * 0.8), centre + int(radius * 0.7),
                                centre + Grid::n * int(radius * 0.6)};
  const Params params;
  std::vector<float> w(domain.size());
  for (auto _ : state) {
    auto r = plugin->compute(WeightingInput{g.mesh, g.adjacency, 4, centre, domain, bounds, params}, w);
    if (!r) state.SkipWithError(r.error().message.c_str());
    benchmark::DoNotOptimize(w.data());
  }
  state.counters["domain"] = double(domain.size());
  state.SetLabel(descriptor(int(state.range(0))).id);
}
BENCHMARK(BM_GridDisc)->ArgsProduct({{0, 1, 2, 3}, {10000, 100000, 300000}})->Unit(benchmark::kMillisecond);

// Every FAP of the built-in head at state.range(1) vertices, one plugin: the cost of weighting a model.
void BM_HeadAllFaps(benchmark::State& state) {
  static std::unique_ptr<FaceModel> model;
  static VertexAdjacency adjacency;
  static long built = 0;
  if (built != state.range(1)) {
    auto m = build_head(HeadOptions{int(state.range(1)), {}});
    if (!m) {
      state.SkipWithError(m.error().message.c_str());
      return;
    }
    model = std::make_unique<FaceModel>(std::move(*m));
    adjacency = vertex_adjacency(model->mesh);
    built = state.range(1);
  }
  const auto plugin =
      std::unique_ptr<Weighting>(static_cast<Weighting*>(descriptor(int(state.range(0))).create()));
  std::vector<float> w;
  for (auto _ : state) {
    for (int fap = kFirstLowLevelFap; fap <= kFapCount; ++fap) {
      const FapSemantics& s = model->fap[std::size_t(fap)];
      w.resize(s.domain.size());
      auto r = plugin->compute(
          WeightingInput{model->mesh, adjacency, fap, model->vertex_of(fap_info(fap).feature_point), s.domain,
                         s.bounds, s.params},
          w);
      if (!r) state.SkipWithError(r.error().message.c_str());
    }
    benchmark::DoNotOptimize(w.data());
  }
  state.SetLabel(descriptor(int(state.range(0))).id);
}
BENCHMARK(BM_HeadAllFaps)->ArgsProduct({{0, 1, 2, 3}, {10000, 100000}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
