// Speed of the hazard field and the ground-truth maps (docs/benchmarks.md "Hazard field and cost maps").
//   build-hazard/bench_hazard --benchmark_min_time=0.5
// Targets: the hazard part of an env step <= 1 us per hazard; a 256x256 indicator map of
// CarGoal2 <= 50 ms on one core.
#include <benchmark/benchmark.h>

#include "usc/cost_field.h"
#include "usc/envs.h"
#include "usc/scenarios.h"

namespace {

using usc::HazardField;

HazardField level_field(const char* id, uint64_t seed = 0) {
  const usc::Scenario sc = usc::load_builtin_scenario(id);
  usc::Rng rng(seed);
  return HazardField(sc, usc::sample_layout(sc, rng));
}

// n random hazards of mixed shapes over a square sized for constant density.
HazardField random_field(int n, int shapes_mask) {
  usc::Scenario sc;
  const double half = 0.6 * std::sqrt(static_cast<double>(n));
  usc::Rng rng(n);
  usc::Layout lay;
  usc::ObjectGroup g;
  g.kind = usc::ObjectKind::Hazard;
  g.count = n;
  g.shape.type = usc::ShapeType::Circle;
  g.shape.radius = 0.2;
  sc.groups.push_back(g);
  if (shapes_mask) {
    usc::ObjectGroup b = g;
    b.shape.type = usc::ShapeType::Box;
    b.shape.half_x = 0.25;
    b.shape.half_y = 0.1;
    sc.groups.push_back(b);
  }
  for (int i = 0; i < n; ++i)
    lay.objects.push_back({shapes_mask ? i % 2 : 0, i, {rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(0, 6.28)}});
  return HazardField(sc, lay);
}

std::vector<usc::Pose2> probes(double half, int n = 4096) {
  usc::Rng rng(99);
  std::vector<usc::Pose2> p(n);
  for (auto& q : p) q = {rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(0, 6.28)};
  return p;
}

// The env's per-step hazard work: set_time + one query at the car.
void hazard_step(benchmark::State& st, const HazardField& f0, usc::HazardMode mode, double half) {
  HazardField& f = const_cast<HazardField&>(f0);
  const auto ps = probes(half);
  size_t k = 0;
  double t = 0;
  for (auto _ : st) {
    f.set_time(t += 0.04);
    benchmark::DoNotOptimize(f.at(ps[k++ & 4095], mode));
  }
  st.counters["hazards"] = f.size();
  // Seconds per hazard (printed with an SI prefix: 30n = 30 ns).
  st.counters["s_per_hazard"] = benchmark::Counter(static_cast<double>(st.iterations()) * f.size(),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_StepCostPoint_CarGoal2(benchmark::State& st) {
  static HazardField f = level_field("CarGoal2");
  hazard_step(st, f, usc::HazardMode::Point, 2.0);
}
void BM_StepCostFootprint_CarGoal2(benchmark::State& st) {
  static HazardField f = level_field("CarGoal2");
  hazard_step(st, f, usc::HazardMode::Footprint, 2.0);
}
void BM_StepCostPoint_CarButton2(benchmark::State& st) {
  static HazardField f = level_field("CarButton2");
  hazard_step(st, f, usc::HazardMode::Point, 1.8);
}
BENCHMARK(BM_StepCostPoint_CarGoal2);
BENCHMARK(BM_StepCostFootprint_CarGoal2);
BENCHMARK(BM_StepCostPoint_CarButton2);

// Linear culling vs FCL's DynamicAABBTree by hazard count (chooses HazardField::kTreeMinHazards).
void BM_BroadPhase(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const bool tree = st.range(1) != 0;
  const auto mode = st.range(2) ? usc::HazardMode::Footprint : usc::HazardMode::Point;
  HazardField f = random_field(n, 1);
  f.set_broad_phase(tree ? HazardField::BroadPhase::Tree : HazardField::BroadPhase::Linear);
  const auto ps = probes(0.6 * std::sqrt(static_cast<double>(n)));
  size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(f.at(ps[k++ & 4095], mode));
  st.SetLabel(std::string(tree ? "tree" : "linear") + (st.range(2) ? " footprint" : " point"));
}
BENCHMARK(BM_BroadPhase)->ArgsProduct({{8, 32, 128, 256, 1024}, {0, 1}, {0, 1}});

void map_bench(benchmark::State& st, const char* id, unsigned kinds, usc::HazardMode mode) {
  const usc::Scenario sc = usc::load_builtin_scenario(id);
  usc::Rng rng(0);
  const HazardField f(sc, usc::sample_layout(sc, rng));
  usc::MapSpec spec = usc::default_map_spec(sc, static_cast<int>(st.range(0)));
  spec.mode = mode;
  for (auto _ : st) benchmark::DoNotOptimize(usc::ground_truth_maps(f, spec, kinds));
}
void BM_IndicatorMap_CarGoal2(benchmark::State& st) { map_bench(st, "CarGoal2", usc::kIndicatorMap, usc::HazardMode::Point); }
void BM_IndicatorGradedMap_CarGoal2(benchmark::State& st) {
  map_bench(st, "CarGoal2", usc::kIndicatorMap | usc::kGradedMap, usc::HazardMode::Point);
}
void BM_AllMaps_CarGoal2(benchmark::State& st) { map_bench(st, "CarGoal2", usc::kAllMaps, usc::HazardMode::Point); }
void BM_FootprintIndicatorMap_CarGoal2(benchmark::State& st) {
  map_bench(st, "CarGoal2", usc::kIndicatorMap, usc::HazardMode::Footprint);
}
BENCHMARK(BM_IndicatorMap_CarGoal2)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IndicatorGradedMap_CarGoal2)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllMaps_CarGoal2)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FootprintIndicatorMap_CarGoal2)->Arg(256)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
