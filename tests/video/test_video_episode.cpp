// One episode as video frames (video/video_episode.h, video/video_overlay.h): steps + 1 frames,
// each drawn from the env's state after its step (an independent env stepped with the same actions
// gives the same pictures, moving gremlins and hazards included); the flash marks exactly the
// costly steps; the truth overlay is the exact cost map of each frame; the critic overlay is the
// map `usc costmap --run` computes and is recomputed every K frames; every bad option is refused
// before a frame is drawn.
#include <gtest/gtest.h>

#include <filesystem>

#include "agents/agent.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/rng.h"
#include "metrics/grid_io.h"
#include "metrics/scene.h"
#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"
#include "train/config/run_config.h"
#include "train/run_costmap.h"
#include "train/run_setup.h"
#include "video/video_episode.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

const std::string kMaze = std::string(USC_SOURCE_DIR) + "/scenarios/examples/maze_of_boxes.yaml";

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("usc_video_episode_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string error_of(const VideoOptions& o) {
  try {
    VideoEpisode ep(o);
    return "";
  } catch (const UscError& e) {
    return e.what();
  }
}

// A run folder with an untrained agent: config.json and agent.bin, as `usc train` leaves them.
std::string fake_run(const std::string& dir, const std::string& env) {
  ConfigRequest req;
  req.env_id = env;
  req.agent_name = "sc";
  req.sets = {"agent.actor_hidden=[16,16]", "agent.critic_hidden=[16,16]", "train.seed=4"};
  const RunConfig rc = resolve_new_run(req);
  fs::create_directories(dir);
  write_file_atomic(dir + "/config.json", run_config_to_json(rc).dump(2) + "\n");
  make_agent(rc.agent, 4)->save(dir + "/agent.bin", false);
  return dir;
}

TEST(VideoEpisode, FramesAreTheEnvsStateAfterEachStep) {
  VideoOptions o;
  o.env = "CarButton2";  // gremlins circle and the buttons change colour
  o.seed = 5;
  o.steps = 40;
  o.size = 96;
  VideoEpisode ep(o);
  // The reference: a separate env, the same seed and the same random actions (`usc rollout`'s stream).
  CarEnv ref(load_builtin_scenario("CarButton2"), "CarButton2");
  ref.reset(5);
  Rng rng(5, 1);
  Eigen::VectorXd a(2);
  VideoFrame want(96);
  std::vector<Scene> scenes;
  int n = 0;
  const VideoSummary s = ep.play([&](const VideoFrame& f, const VideoStep& st) {
    EXPECT_EQ(st.step, n);
    double cost = 0.0;
    if (n > 0) {
      for (int j = 0; j < 2; ++j) a[j] = rng.uniform(-1.0, 1.0);
      cost = ref.step(a).cost;
    }
    EXPECT_EQ(st.step_cost, cost) << "step " << n;
    EXPECT_EQ(st.flash, cost > 0) << "step " << n;
    scenes.push_back(scene_from_env(ref));
    want.draw(scenes.back(), arena_extents(ref.scenario()), video_header("CarButton2  seed 5", n, st.episode_return, st.episode_cost),
              nullptr, cost > 0);
    EXPECT_TRUE(f.rgb() == want.rgb()) << "frame " << n;
    ++n;
  });
  EXPECT_EQ(s.frames, 41);
  EXPECT_EQ(s.steps, 40);
  EXPECT_EQ(n, 41);
  EXPECT_FALSE(s.episode_ended);
  // The gremlins did move: the frames show them where the env has them.
  int moved = 0;
  for (size_t k = 0; k < scenes[0].objects.size(); ++k)
    if (scenes[0].objects[k].kind == ObjectKind::Gremlin &&
        std::hypot(scenes[0].objects[k].pose.x - scenes[40].objects[k].pose.x,
                   scenes[0].objects[k].pose.y - scenes[40].objects[k].pose.y) > 0.05)
      ++moved;
  EXPECT_GT(moved, 0);
}

TEST(VideoEpisode, TheFlashMarksTheCostlySteps) {
  // MazeOfBoxes starts the car facing a hazard wall: driving straight on runs into it.
  VideoOptions o;
  o.env = kMaze;
  o.policy = "forward";
  o.steps = 150;
  o.size = 64;
  VideoEpisode ep(o);
  int flashes = 0, costly = 0;
  const VideoSummary s = ep.play([&](const VideoFrame&, const VideoStep& st) {
    flashes += st.flash;
    costly += st.step_cost > 0;
  });
  EXPECT_GT(costly, 0) << "the car never reached the wall";
  EXPECT_EQ(flashes, costly);
  EXPECT_EQ(s.costly_steps, costly);
  EXPECT_GT(s.episode_cost, 0.0);
}

TEST(VideoEpisode, TheTruthOverlayIsEachFramesExactCostMap) {
  VideoOptions o;
  o.env = kMaze;  // footprint mode and a moving hazard: the map changes with the car's heading and time
  o.policy = "random";
  o.steps = 12;
  o.size = 64;
  o.grid = 24;
  o.overlay = "truth";
  VideoEpisode ep(o);
  std::vector<std::vector<double>> maps;
  const VideoSummary s = ep.play([&](const VideoFrame&, const VideoStep& st) {
    EXPECT_TRUE(st.overlay_updated);
    MapSpec spec = default_map_spec(ep.env().scenario(), 24);
    spec.heading = ep.env().car_pose().yaw;
    const Grid want = ground_truth_maps(ep.env().hazard_field(), spec, kIndicatorMap).indicator;
    ASSERT_NE(st.overlay, nullptr);
    EXPECT_EQ(st.overlay->v, want.v) << "frame " << st.step;
    maps.push_back(want.v);
  });
  EXPECT_NE(maps.front(), maps.back()) << "the sweeper moved and the car turned: the map changed";
  EXPECT_EQ(s.overlay_maps, 13);
}

TEST(VideoEpisode, TheCriticOverlayIsTheCostmapOfTheRunAndRefreshesEveryKFrames) {
  const std::string d = fresh_dir("critic");
  const std::string run = fake_run(d + "/run", "CarGoal1");
  VideoOptions o;
  o.run_dir = run;
  o.steps = 7;
  o.size = 64;
  o.grid = 12;
  o.overlay = "critic";
  o.critic_every = 3;
  VideoEpisode ep(o);
  std::vector<int> updated;
  Grid first;
  ep.play([&](const VideoFrame&, const VideoStep& st) {
    if (st.overlay_updated) updated.push_back(st.step);
    if (st.step == 0) first = *st.overlay;
  });
  EXPECT_EQ(updated, (std::vector<int>{0, 3, 6}));
  // The reset frame's map is `usc costmap --run`'s predicted map of the same layout.
  RunCostmapOptions co;
  co.run_dir = run;
  co.out_dir = d + "/maps";
  co.grid = 12;
  co.width = 200;
  const nlohmann::json j = costmap_for_run(co);
  EXPECT_EQ(j["seed"].get<uint64_t>(), ep.seed());
  const Grid want = parse_npy(read_file(d + "/maps/predicted.npy"), "predicted.npy");
  EXPECT_EQ(first.v, want.v);
}

TEST(VideoEpisode, BadOptionsAreRefusedBeforeAnyFrame) {
  VideoOptions o;
  o.env = "HalfCheetahVelocity";
  EXPECT_NE(error_of(o).find("not supported for this env"), std::string::npos) << error_of(o);
  o.env = "CarGoal1";
  o.overlay = "critic";
  // The library names the input, "overlay ..."; the CLI writes the flag in its place ("--overlay ...").
  EXPECT_EQ(error_of(o).rfind("overlay critic: needs --run", 0), 0u) << error_of(o);
  o.overlay = "heat";
  EXPECT_EQ(error_of(o).rfind("overlay: ", 0), 0u) << error_of(o);
  o.overlay = "truth";
  o.grid = 1;
  EXPECT_EQ(error_of(o).rfind("grid: ", 0), 0u) << error_of(o);
  o.grid = 64;
  o.policy = "wander";
  EXPECT_EQ(error_of(o).rfind("policy: ", 0), 0u) << error_of(o);
  o.policy = "zero";
  o.steps = 0;
  EXPECT_EQ(error_of(o).rfind("steps: ", 0), 0u) << error_of(o);
  o.steps.reset();
  o.env.clear();
  EXPECT_EQ(error_of(o).rfind("env: ", 0), 0u) << error_of(o);
  // A run trained on another env.
  const std::string run = fake_run(fresh_dir("other_env") + "/run", "CarGoal1");
  o.env = "CarGoal2";
  o.run_dir = run;
  EXPECT_NE(error_of(o).find("was trained on CarGoal1"), std::string::npos) << error_of(o);
  o.env = "CarGoal1";
  EXPECT_EQ(error_of(o), "");
}

}  // namespace
}  // namespace usc
