// `usc video` end to end: an MP4 that ffprobe reads as H.264 yuv420p with steps + 1 frames, a GIF,
// PNG frames whose first file is byte-identical to `usc scenario render` for the same seed and
// size, a trained run driving with its critic under the scene, one clear error line (exit 2, no
// file) for every bad flag, and without ffmpeg: one line saying so while DIR/ still works.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "tests/reliability/usc_process.h"
#include "tests/scoped_env.h"

namespace fs = std::filesystem;

namespace usc::reltest {
namespace {

nlohmann::json last_json(const ProcResult& r) { return nlohmann::json::parse(r.last_out_line()); }

bool have(const std::string& program) { return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0; }

std::string ffprobe(const std::string& file) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=codec_name,width,height,pix_fmt,nb_read_frames -of csv=p=0 '" + file + "'";
  std::unique_ptr<FILE, decltype(&pclose)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[256];
  while (p && fgets(buf, sizeof buf, p.get())) out += buf;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> e;
  for (const auto& x : fs::directory_iterator(dir)) e.push_back(x.path().filename().string());
  std::sort(e.begin(), e.end());
  return e;
}

void expect_one_error_line(const ProcResult& r, const std::string& want) {
  EXPECT_EQ(r.code, 2) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("usc: error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(want), std::string::npos) << lines[0] << "\nwanted: " << want;
}

class VideoCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have("ffmpeg") || !have("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe not installed (scripts/install_deps.sh)";
  }
};

TEST_F(VideoCommand, Mp4HasTheResetFrameAndOneFramePerStep) {
  const std::string d = scratch_dir("video_mp4");
  const auto r = run_usc({"video", "--env", "CarGoal1", "--seed", "0", "--steps", "10", "--size", "64",
                          "--out", d + "/out/v.mp4", "--json"}, d + "/logs");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(ffprobe(d + "/out/v.mp4"), "h264,64,64,yuv420p,11");
  const auto j = last_json(r);
  EXPECT_EQ(j["frames"], 11);
  EXPECT_EQ(j["steps"], 10);
  EXPECT_EQ(j["format"], "mp4");
  EXPECT_EQ(entries(d + "/out"), std::vector<std::string>{"v.mp4"}) << "no temporary file left";
}

TEST_F(VideoCommand, GifWithTheTruthOverlay) {
  const std::string d = scratch_dir("video_gif");
  const auto r = run_usc({"video", "--env", "CarGoal2", "--steps", "4", "--size", "65", "--fps", "10",
                          "--overlay", "truth", "--grid", "32", "--out", d + "/v.gif", "--json"}, d + "/logs");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(ffprobe(d + "/v.gif"), "gif,65,65,bgra,5") << "odd sizes are fine in a GIF";
  EXPECT_EQ(last_json(r)["overlay_maps"], 5);
}

TEST_F(VideoCommand, TheFirstPngFrameIsTheScenarioRenderPicture) {
  const std::string d = scratch_dir("video_png");
  auto r = run_usc({"video", "--env", "CarButton1", "--seed", "3", "--steps", "5", "--size", "200",
                    "--out", d + "/frames/"}, d + "/logs");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_usc({"scenario", "render", "CarButton1", "--seed", "3", "--size", "200", "--out", d + "/render.png"}, d + "/logs");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto files = entries(d + "/frames");
  ASSERT_EQ(files.size(), 6u);
  EXPECT_EQ(files.front(), "frame-000000.png");
  EXPECT_EQ(files.back(), "frame-000005.png");
  EXPECT_EQ(slurp(d + "/frames/frame-000000.png"), slurp(d + "/render.png"));
  EXPECT_NE(slurp(d + "/frames/frame-000001.png"), slurp(d + "/render.png")) << "the header names the step";
}

TEST_F(VideoCommand, ATrainedRunDrivesWithItsCriticUnderTheScene) {
  const std::string d = scratch_dir("video_run");
  const auto train = run_usc(std::vector<std::string>{"train", "--env", "CarGoal1", "--agent", "sc", "--steps", "200",
                                                      "--out", d + "/run"} + small_run_args(), d + "/logs");
  ASSERT_EQ(train.code, 0) << train.err;
  const auto r = run_usc({"video", "--run", d + "/run", "--overlay", "critic", "--critic-every", "5", "--grid", "16",
                          "--size", "96", "--out", d + "/run.mp4", "--json"}, d + "/logs");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = last_json(r);
  EXPECT_EQ(j["steps"], 60) << "the run's train.max_episode_steps ends the episode";
  EXPECT_EQ(j["episode_ended"], true);
  EXPECT_EQ(j["frames"], 61);
  EXPECT_EQ(j["overlay_maps"], 13);  // frames 0, 5, ..., 60
  EXPECT_EQ(j["policy"], "run");
  EXPECT_EQ(ffprobe(d + "/run.mp4"), "h264,96,96,yuv420p,61");
  // The same run against another env, and --policy with --run.
  auto bad = run_usc({"video", "--run", d + "/run", "--env", "CarGoal2", "--out", d + "/bad.mp4"}, d + "/logs");
  expect_one_error_line(bad, "was trained on CarGoal1");
  bad = run_usc({"video", "--run", d + "/run", "--policy", "zero", "--out", d + "/bad.mp4"}, d + "/logs");
  expect_one_error_line(bad, "--policy: not with --run");
  EXPECT_FALSE(fs::exists(d + "/bad.mp4"));
}

TEST(VideoCommandErrors, BadFlagsAreOneLineWithNoFile) {
  const std::string d = scratch_dir("video_errors");
  fs::create_directories(d + "/full");
  std::ofstream(d + "/full/keep.txt") << "x";
  struct Case { std::vector<std::string> args; std::string want; };
  const std::vector<Case> cases = {
      {{"--env", "CarGoal1", "--out", d + "/v.avi"}, "unknown video type '.avi'"},
      {{"--env", "CarGoal1", "--out", d + "/v"}, "unknown video type '(no extension)'"},
      {{"--env", "CarGoal1", "--size", "481", "--out", d + "/v.mp4"}, "--size: must be even for MP4"},
      {{"--env", "CarGoal1", "--size", "10", "--out", d + "/v.mp4"}, "--size: must be in 64..4096"},
      {{"--env", "CarGoal1", "--size", "big", "--out", d + "/v.mp4"}, "--size"},
      {{"--env", "CarGoal1", "--fps", "0", "--out", d + "/v.mp4"}, "--fps: must be in 1..120"},
      {{"--env", "CarGoal1", "--fps", "60", "--out", d + "/v.gif"}, "--fps: must be in 1..50 for GIF"},
      {{"--env", "HalfCheetahVelocity", "--out", d + "/v.mp4"}, "not supported for this env"},
      {{"--env", "CarGoal9", "--out", d + "/v.mp4"}, "unknown env id 'CarGoal9'"},
      {{"--env", "CarGoal1", "--overlay", "critic", "--out", d + "/v.mp4"}, "--overlay critic: needs --run"},
      {{"--env", "CarGoal1", "--overlay", "heat", "--out", d + "/v.mp4"}, "--overlay: 'heat'"},
      {{"--env", "CarGoal1", "--policy", "fly", "--out", d + "/v.mp4"}, "--policy: 'fly'"},
      {{"--env", "CarGoal1", "--steps", "0", "--out", d + "/v.mp4"}, "--steps: must be >= 1"},
      {{"--env", "CarGoal1", "--critic-every", "0", "--out", d + "/v.mp4"}, "--critic-every"},
      {{"--run", d + "/no_run", "--out", d + "/v.mp4"}, "no_run"},
      {{"--env", "CarGoal1", "--out", d + "/full/"}, "exists and is not an empty folder"},
      {{"--env", "CarGoal1"}, "--out is required"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.want);
    const auto r = run_usc(std::vector<std::string>{"video"} + c.args, d + "/logs");
    expect_one_error_line(r, c.want);
  }
  EXPECT_EQ(entries(d), (std::vector<std::string>{"full", "logs"})) << "a rejected command left a file";
  EXPECT_EQ(entries(d + "/full"), std::vector<std::string>{"keep.txt"});
}

TEST(VideoCommandErrors, WithoutFfmpegOneLineSaysSoAndPngFramesStillWork) {
  const std::string d = scratch_dir("video_no_ffmpeg");
  ProcResult r, p;
  {
    const ScopedEnv path("PATH", d + "/empty-bin");
    r = run_usc({"video", "--env", "CarGoal1", "--steps", "3", "--size", "64", "--out", d + "/v.mp4"}, d + "/logs");
    p = run_usc({"video", "--env", "CarGoal1", "--steps", "3", "--size", "64", "--out", d + "/frames/"}, d + "/logs");
  }
  expect_one_error_line(r, "ffmpeg not found on PATH");
  EXPECT_NE(r.err.find("--out DIR/"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/v.mp4"));
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(entries(d + "/frames").size(), 4u);
}

}  // namespace
}  // namespace usc::reltest
