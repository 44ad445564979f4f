#pragma once
// The training loop: joins one Env and one Agent through plain float vectors. Warm-up random
// actions, `updates_per_step` updates per env step, bootstrapping on truncation (only `terminated`
// is stored as terminal), deterministic test rounds on a second env instance, periodic logs and
// checkpoints, divergence guards, and exact resume.
//
// Exact resume without an env save API: training episode e always starts with
// env.reset(episode_seed(seed, kTrainEpisodes, e)), and a checkpoint stores the actions taken so far
// in the current episode; restoring re-runs them on a freshly reset env (checked against a hash of
// the observation), which rebuilds the env state bit for bit. Test rounds always reset their env.
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "agents/agent.h"
#include "testbed/core/env.h"
#include "train/checkpoint_store.h"
#include "train/config/run_config.h"
#include "train/divergence_guard.h"
#include "train/evaluate.h"
#include "train/log_interval.h"
#include "train/progress_display.h"
#include "train/run_log.h"
#include "train/stop_signal.h"  // run() ends early on a stop request
#include "train/time_split.h"
#include "train/trainer_state.h"

namespace usc {

struct TrainerOptions {
  std::string run_dir;
  RunConfig config;                                  // resolved; agent.obs_dim/act_dim set
  std::function<void(const std::string&)> warn;      // one-line warnings (stderr by default)
  std::FILE* progress_out = stdout;
};

class Trainer {
 public:
  Trainer(TrainerOptions opts, std::unique_ptr<Env> env, std::unique_ptr<Env> test_env, std::unique_ptr<Agent> agent);
  ~Trainer();

  // Loads the newest good checkpoint (falling back past damaged ones) and cuts the logs back to
  // it. Returns the step it resumes from. Throws UscError when there is no usable checkpoint.
  int64_t restore();

  // The whole run: train to config.train.steps, then finish(). Returns final.json's content.
  // Divergence: final.json gets status "diverged" and a DivergenceError names what, when, and the
  // checkpoint kept. A stop request: a checkpoint at the current step, then UscError.
  nlohmann::json run();

  // Pieces of run(), for tests: train until `target` total env steps (or a stop request).
  void run_until(int64_t target);
  // Final test round, final row, final checkpoint, RUN/agent.bin (no replay) and final.json.
  nlohmann::json finish(const std::string& status = "completed", const std::string& message = "");
  // Writes a checkpoint now (at the current step).
  CheckpointRef checkpoint();

  Agent& agent() { return *agent_; }
  int64_t steps() const { return steps_; }
  int64_t episodes() const { return episodes_; }
  const TimeSplit& times() const { return times_; }
  // Share of the training time spent in the loop itself (not env, agent, test rounds, checkpoints), in %.
  double loop_overhead_percent() const { return times_.loop_overhead_percent(); }

 private:
  void step_once();
  void start_episode();
  void end_episode(bool truncated);
  void after_step();
  void test_round();
  void draw_bar(bool force);
  void write_row(bool with_test);
  void check_update(const UpdateStats& s);
  void probe_parameters(const char* when);
  [[noreturn]] void diverge(const std::string& what_and_detail);
  // Diverges with "non-finite lambda (nan|inf) <when>" unless the agent's lambda is finite.
  void check_lambda(const char* when);
  std::string when_text() const;
  std::string when_text(int64_t step, int ep_step) const;
  double now_s() const;
  // Checkpoints and resume (trainer_checkpoint.cpp).
  TrainerState state() const;
  void load_state(const TrainerState& s, const std::string& file);
  // The members a checkpoint stores as they are, named once for both directions: f(member, state field).
  template <class Self, class State, class F>
  static void plain_fields(Self& self, State& s, F&& f);
  void replay_episode_prefix(uint64_t expected_hash, const std::string& file);
  uint64_t obs_hash() const;

  TrainerOptions opts_;
  const TrainConfig& tc_;
  const AgentConfig& ac_;
  std::unique_ptr<Env> env_, test_env_;
  std::unique_ptr<Agent> agent_;
  DivergenceGuard guard_;
  CheckpointStore store_;
  std::unique_ptr<RunLog> log_;
  ProgressDisplay progress_;
  Evaluator evaluator_;
  uint64_t seed_;
  int ep_limit_ = 0;

  // Loop state (all saved in checkpoints, with guard_'s mask: TrainerState).
  int64_t steps_ = 0, episodes_ = 0, updates_ = 0, test_rounds_ = 0;
  bool in_episode_ = false;
  int ep_len_ = 0;
  double ep_ret_ = 0.0, ep_cost_ = 0.0;
  LogInterval interval_;
  std::array<EpisodeFigures, kRecentEpisodes> recent_{};  // last training episodes (ring)
  int64_t recent_n_ = 0;
  EpisodeFigures last_ep_{};
  EvalSummary last_test_{};
  bool has_test_ = false;
  double time_offset_ = 0.0;                  // wall seconds of earlier processes of this run
  TimeSplit times_;
  int64_t last_row_step_ = -1, last_ckpt_step_ = -1, last_test_step_ = -1;
  std::string last_ckpt_dir_;

  // Buffers sized once.
  Eigen::VectorXf obs_, next_obs_, act_;
  Eigen::VectorXd act_d_;
  Eigen::MatrixXd actions_;                   // act_dim x ep_limit_: actions of the current episode

  std::chrono::steady_clock::time_point start_, t_prev_;
  double phase_extra_ = 0.0;                  // eval/checkpoint seconds inside the current step
  double rate_ = 0.0, rate_time_ = -1.0;      // recent steps/s for the display
  int64_t rate_steps_ = 0;
};

}  // namespace usc
