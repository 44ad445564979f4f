// Where the time of a `usc video` frame goes (docs/benchmarks.md "Episode videos"): the env step
// with the random policy, the scene, the 128 x 128 truth map and the frame's drawing and RGB
// conversion, without ffmpeg. The command's own figure (frames/s with encoding) is measured with
// `usc video`; this program splits it.
//   build/bench_video --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include "usc/cost_field.h"
#include "usc/envs.h"
#include "usc/scenarios.h"
#include "usc/video.h"

namespace {

// One episode's frames with the overlay given by range(0): 0 none, 1 truth; frame side range(1).
void BM_VideoEpisodeFrames(benchmark::State& state) {
  usc::VideoOptions o;
  o.env = "CarGoal2";
  o.steps = 200;
  o.size = static_cast<int>(state.range(1));
  o.overlay = state.range(0) ? "truth" : "none";
  usc::VideoEpisode ep(o);
  int64_t frames = 0;
  for (auto _ : state) {
    const usc::VideoSummary s = ep.play([](const usc::VideoFrame& f, const usc::VideoStep&) {
      benchmark::DoNotOptimize(f.rgb().data());
    });
    frames += s.frames;
  }
  state.SetItemsProcessed(frames);  // items_per_second = frames/s
}
BENCHMARK(BM_VideoEpisodeFrames)->Args({0, 480})->Args({1, 480})->Unit(benchmark::kMillisecond);

// The truth map alone (CarGoal2, 128 x 128, indicator).
void BM_TruthOverlayMap(benchmark::State& state) {
  usc::CarEnv env(usc::load_builtin_scenario("CarGoal2"), "CarGoal2");
  env.reset(0);
  usc::VideoOverlay ov(usc::OverlayKind::Truth, env, nullptr, 128, 1);
  int k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ov.update(k++));
}
BENCHMARK(BM_TruthOverlayMap)->Unit(benchmark::kMicrosecond);

// Drawing one 480 px frame of a fixed scene (no env step, no map).
void BM_DrawFrame(benchmark::State& state) {
  usc::CarEnv env(usc::load_builtin_scenario("CarGoal2"), "CarGoal2");
  env.reset(0);
  const usc::Scene scene = usc::scene_from_env(env);
  const usc::Extents box = usc::arena_extents(env.scenario());
  usc::VideoFrame f(480);
  for (auto _ : state) f.draw(scene, box, "CarGoal2  seed 0  step 123  return 1.23  cost 4", nullptr, false);
}
BENCHMARK(BM_DrawFrame)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
