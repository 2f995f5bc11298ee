// Foreign heads (docs/benchmarks.md, "Foreign heads"): what `fae semantics` costs on a head of
// another tool — the built-in head without eyeballs, teeth and tongue, at 0.01 of its size, with
// 40 feature points given — estimation included (the 2000-vertex reference head built, the far
// points screened, the reference calibrated onto the points, the missing points placed), then the
// derivation of every FAP's domain; and calibrating such a head to an FDP in other units.
//   build/bench/foreign_head_bench
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>

#include "fae/calibration/calibration.hpp"
#include "fae/calibration/calibration_targets.hpp"
#include "fae/calibration/feature_point_estimation.hpp"
#include "fae/core/builtin_plugins.hpp"
#include "fae/model/head.hpp"
#include "fae/model/semantics.hpp"

namespace {

[[noreturn]] void die(const fae::Error& e) {
  std::fprintf(stderr, "%s\n", e.message.c_str());
  std::abort();
}

fae::FaceModel built(int vertices) {
  fae::HeadOptions o;
  o.vertices = vertices;
  auto h = fae::build_head(o);
  if (!h) die(h.error());
  return std::move(*h);
}

// The foreign head: its mesh and 40 of its feature points, nothing else.
const fae::FaceModel& foreign(int vertices) {
  static std::map<int, fae::FaceModel> cache;
  if (auto it = cache.find(vertices); it != cache.end()) return it->second;
  const fae::FaceModel head = built(vertices);
  std::vector<int> map;
  fae::FaceModel f;
  f.mesh = fae::without_parts(
      head.mesh,
      {"eye_l", "iris_l", "pupil_l", "eye_r", "iris_r", "pupil_r", "teeth_upper", "teeth_lower", "tongue"},
      &map);
  f.mesh.V *= 0.01;
  for (const char* s : {"2.1",  "2.2",  "2.3", "2.4", "2.5", "2.6",  "2.7",  "2.8",  "2.9",  "2.10",
                        "2.11", "2.12", "3.1", "3.2", "3.3", "3.4",  "3.7",  "3.8",  "3.11", "3.12",
                        "4.1",  "4.2",  "4.3", "4.4", "4.5", "4.6",  "5.3",  "5.4",  "8.1",  "8.2",
                        "8.3",  "8.4",  "9.1", "9.2", "9.3", "9.15", "10.7", "10.8", "11.1", "11.2"}) {
    const fae::FeaturePointId id = *fae::parse_feature_point(s);
    f.feature_vertex[static_cast<std::size_t>(fae::feature_point_slot(id))] =
        map[static_cast<std::size_t>(head.vertex_of(id))];
  }
  return cache[vertices] = std::move(f);
}

fae::EstimationOptions estimation() {
  fae::EstimationOptions o;
  if (auto r =
          fae::use_kernels(o.calibration, fae::build_plugins(), std::vector<std::string>{"wu_c4", "wu_c2"});
      !r)
    die(r.error());
  return o;
}

// `fae semantics` without the files: reference head, estimation, derivation.
void BM_SemanticsOfAForeignHead(benchmark::State& state) {
  const fae::FaceModel& given = foreign(static_cast<int>(state.range(0)));
  const fae::EstimationOptions o = estimation();
  int derived = 0, estimated = 0;
  for (auto _ : state) {
    fae::FaceModel m = given;
    const fae::FaceModel reference = built(2000);
    auto e = fae::estimate_feature_points(m, reference, o);
    if (!e) die(e.error());
    auto d = fae::derive_semantics(m);
    if (!d) die(d.error());
    estimated = static_cast<int>(e->estimated.size());
    derived = static_cast<int>(d->derived.size());
  }
  state.counters["vertices"] = double(given.mesh.V.rows());
  state.counters["estimated"] = estimated;
  state.counters["derived"] = derived;
}
BENCHMARK(BM_SemanticsOfAForeignHead)->Arg(10000)->Unit(benchmark::kMillisecond);

// The estimation alone (the reference head made outside the loop).
void BM_EstimateFeaturePoints(benchmark::State& state) {
  const fae::FaceModel& given = foreign(static_cast<int>(state.range(0)));
  const fae::FaceModel reference = built(2000);
  const fae::EstimationOptions o = estimation();
  for (auto _ : state) {
    fae::FaceModel m = given;
    auto e = fae::estimate_feature_points(m, reference, o);
    if (!e) die(e.error());
    benchmark::DoNotOptimize(m.feature_vertex.data());
  }
}
BENCHMARK(BM_EstimateFeaturePoints)->Arg(10000)->Unit(benchmark::kMillisecond);

// Calibrating the foreign head (its semantics derived) to a built-in target at 40 times its size.
void BM_CalibrateAForeignHead(benchmark::State& state) {
  fae::FaceModel m = foreign(static_cast<int>(state.range(0)));
  const fae::FaceModel reference = built(2000);
  const fae::EstimationOptions o = estimation();
  if (auto e = fae::estimate_feature_points(m, reference, o); !e) die(e.error());
  if (auto d = fae::derive_semantics(m); !d) die(d.error());
  auto t = fae::builtin_calibration_target("broad");
  if (!t) die(t.error());
  fae::Fdp fdp = t->fdp;
  std::erase_if(fdp.points, [&](const fae::FdpPoint& p) { return m.vertex_of(p.id) < 0; });
  for (auto& p : fdp.points) p.position *= 40;
  fdp.texture_coordinates.clear();
  for (auto _ : state) {
    auto r = fae::calibrate(m, fdp, o.calibration);
    if (!r) die(r.error());
    benchmark::DoNotOptimize(r->model.mesh.V.data());
  }
  state.counters["points"] = double(fdp.points.size());
}
BENCHMARK(BM_CalibrateAForeignHead)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
