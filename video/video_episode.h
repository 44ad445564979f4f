#pragma once
// `usc video` as a library call (docs/video.md): one episode of a car level, every frame drawn from
// the env's own state after each step (moving hazards, gremlins and pushed vases are where the env
// has them, nothing is re-simulated), with a header line, a red flash on the car when a step costs,
// and optionally the exact ground-truth cost map or a trained run's cost critic Q_C under the scene.
// Frames: the reset frame, then one per step (steps + 1 in all).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "metrics/video_frame.h"

namespace usc {

class Agent;
class CarEnv;
class Env;
struct RunConfig;

struct VideoOptions {
  std::string env;                  // id or scenario file; may be empty with run_dir (the run's env)
  std::string run_dir;              // a trained run: its deterministic policy drives
  std::string policy = "random";    // without a run: random | zero | forward
  std::optional<uint64_t> seed;     // env reset seed; default 0, with a run its first test-episode seed
  std::optional<int> steps;         // at most this many steps; default (and cap): one whole episode
  std::string overlay = "none";     // none | truth | critic (critic needs run_dir)
  int size = 480;                   // frame side in pixels
  int grid = 128;                   // overlay map cells per side
  int critic_every = 25;            // frames between recomputations of the critic map (>= 1): 1 s at 25 fps
};

struct VideoStep {
  int step = 0;                     // steps taken; 0 for the reset frame
  double step_cost = 0.0;           // the cost of this step (0 for the reset frame)
  double episode_return = 0.0, episode_cost = 0.0;
  bool flash = false;               // step_cost > 0
  bool overlay_updated = false;     // the overlay map was (re)computed for this frame
  const Grid* overlay = nullptr;    // the map under this frame; nullptr without an overlay
};

struct VideoSummary {
  std::string env, policy, overlay, agent_file, title;
  uint64_t seed = 0;
  int steps = 0, frames = 0, costly_steps = 0, overlay_maps = 0;
  double episode_return = 0.0, episode_cost = 0.0;
  bool episode_ended = false;       // terminated, truncated or at the run's episode length (false when --steps stopped it first)
  double seconds = 0.0;             // the whole loop: env, policy, maps, drawing and the sink
  double overlay_seconds = 0.0;     // of which computing overlay maps
};

class VideoEpisode {
 public:
  // Checks every option, builds the env (a car level: MuJoCo tasks are not supported) and loads the
  // run's agent. Throws UscError before anything is written.
  explicit VideoEpisode(const VideoOptions& o);
  ~VideoEpisode();
  VideoEpisode(const VideoEpisode&) = delete;
  VideoEpisode& operator=(const VideoEpisode&) = delete;

  // Plays the episode; `sink` gets each frame right after it is drawn (the env is then in the
  // state the frame shows). Stops with UscError when stop_requested() (Ctrl-C).
  using FrameSink = std::function<void(const VideoFrame& frame, const VideoStep& step)>;
  VideoSummary play(const FrameSink& sink);

  const CarEnv& env() const { return *car_; }
  uint64_t seed() const { return seed_; }
  int max_steps() const { return max_steps_; }
  const std::string& env_id() const { return env_id_; }

 private:
  VideoOptions o_;
  std::string env_id_, agent_file_;
  std::unique_ptr<Env> env_;
  CarEnv* car_ = nullptr;
  std::unique_ptr<Agent> agent_;
  uint64_t seed_ = 0;
  int episode_limit_ = 0;  // the env's episode length, or the run's train.max_episode_steps
  int max_steps_ = 0;      // that, or --steps when smaller
};

}  // namespace usc
