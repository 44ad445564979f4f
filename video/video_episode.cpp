// One episode as video frames (video_episode.h).
#include "video/video_episode.h"

#include <chrono>
#include <filesystem>

#include "agents/agent.h"
#include "common/error.h"
#include "common/rng.h"
#include "metrics/scene.h"
#include "testbed/car/car_env.h"
#include "testbed/registry.h"
#include "train/evaluate.h"
#include "train/config/run_config.h"
#include "train/run_setup.h"
#include "train/stop_signal.h"
#include "video/video_overlay.h"

namespace usc {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Two env ids name the same env: equal strings, or two paths to the same scenario file.
bool same_env(const std::string& a, const std::string& b) {
  if (a == b) return true;
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec);
}

}  // namespace

VideoEpisode::VideoEpisode(const VideoOptions& o) : o_(o) {
  if (o.policy != "random" && o.policy != "zero" && o.policy != "forward")
    throw InputError("policy", "policy: '" + o.policy + "' is not one of random, zero, forward");
  const OverlayKind overlay = parse_overlay(o.overlay);
  if (o.steps && *o.steps < 1) throw InputError("steps", "steps: must be >= 1, got " + std::to_string(*o.steps));
  if (overlay == OverlayKind::Critic && o.run_dir.empty())
    throw InputError("overlay", "overlay critic: needs --run DIR (the run's cost critic is drawn)");
  std::optional<RunConfig> rc;
  if (!o.run_dir.empty()) {
    rc = load_run_config(o.run_dir);
    if (!o.env.empty() && !same_env(o.env, rc->env_id))
      throw InputError("env", "env " + o.env + ": the run " + o.run_dir + " was trained on " + rc->env_id +
                     "; leave --env out or give the run's env");
    env_id_ = rc->env_id;
  } else {
    if (o.env.empty()) throw InputError("env", "env: give an env id or scenario file (or --run DIR)");
    env_id_ = o.env;
  }
  env_ = make_env(env_id_);
  car_ = env_->car_env();
  if (!car_)
    throw InputError("env", "env " + env_id_ + ": video is not supported for this env (MuJoCo tasks have no scene "
                   "drawing; car levels and scenario files only)");
  max_steps_ = env_->spec().max_episode_steps;
  if (rc) {
    if (rc->agent.obs_dim != env_->spec().observation_space.size() || rc->agent.act_dim != env_->spec().action_space.size())
      throw InputError("run", "run " + o.run_dir + ": the agent's observation/action sizes do not match env " + env_id_);
    if (rc->train.max_episode_steps > 0) max_steps_ = std::min(max_steps_, rc->train.max_episode_steps);
    agent_ = load_run_agent(o.run_dir, *rc, &agent_file_);
    seed_ = o.seed ? *o.seed : episode_seed(static_cast<uint64_t>(rc->train.seed), kTestEpisodes, 0);
  } else {
    seed_ = o.seed ? *o.seed : 0;
  }
  episode_limit_ = max_steps_;
  if (o.steps) max_steps_ = std::min(max_steps_, *o.steps);
  // The overlay's own checks (grid, every) run now, before anything is written.
  VideoOverlay check(overlay, *car_, agent_.get(), o.grid, o.critic_every);
  (void)check;
}

VideoEpisode::~VideoEpisode() = default;

VideoSummary VideoEpisode::play(const FrameSink& sink) {
  VideoSummary s;
  s.env = env_id_;
  s.policy = agent_ ? "run" : o_.policy;
  s.overlay = o_.overlay;
  s.agent_file = agent_file_;
  s.seed = seed_;
  const Clock::time_point t0 = Clock::now();

  const ResetResult& r0 = car_->reset(seed_);
  s.title = car_->scenario().name + "  seed " + std::to_string(seed_);  // as `usc scenario render` titles it
  const Extents box = arena_extents(car_->scenario());
  VideoOverlay overlay(parse_overlay(o_.overlay), *car_, agent_.get(), o_.grid, o_.critic_every);
  VideoFrame frame(o_.size);
  const int act_dim = env_->spec().action_space.size();
  Eigen::VectorXd action(act_dim);
  Eigen::VectorXf obs = r0.obs.cast<float>(), act_f(act_dim);
  Rng rng(seed_, 1);  // the random policy's own stream, as `usc rollout` draws it

  VideoStep st;
  auto emit = [&](int frame_index) {
    const Clock::time_point tm = Clock::now();
    st.overlay_updated = overlay.update(frame_index);
    if (st.overlay_updated) { ++s.overlay_maps; s.overlay_seconds += since(tm); }
    st.overlay = overlay.underlay() ? &overlay.map() : nullptr;
    frame.draw(scene_from_env(*car_), box, video_header(s.title, st.step, st.episode_return, st.episode_cost),
               overlay.underlay(), st.flash);
    sink(frame, st);
    ++s.frames;
  };
  emit(0);
  for (int k = 1; k <= max_steps_; ++k) {
    if (stop_requested()) throw UscError("interrupted at step " + std::to_string(k - 1) + ": no video written");
    if (agent_) {
      agent_->act(obs.data(), /*explore=*/false, act_f.data());
      action = act_f.cast<double>();
    } else if (o_.policy == "random") {
      for (int j = 0; j < act_dim; ++j) action[j] = rng.uniform(-1.0, 1.0);
    } else if (o_.policy == "zero") {
      action.setZero();
    } else {
      action.setOnes();
    }
    const StepResult& r = car_->step(action);
    obs = r.obs.cast<float>();
    st.step = k;
    st.step_cost = r.cost;
    st.episode_return += r.reward;
    st.episode_cost += r.cost;
    st.flash = r.cost > 0.0;
    if (st.flash) ++s.costly_steps;
    emit(k);
    if (r.terminated || r.truncated) { s.episode_ended = true; break; }
  }
  s.steps = st.step;
  s.episode_return = st.episode_return;
  s.episode_cost = st.episode_cost;
  s.episode_ended = s.episode_ended || s.steps == episode_limit_;
  s.seconds = since(t0);
  return s;
}

}  // namespace usc
