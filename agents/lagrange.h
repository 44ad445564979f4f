#pragma once
// The Lagrange multiplier of the constrained agents, from the episodic violation Jbar_C - chi.
// Two update rules (agent.lambda.mode):
//   ascent: projected gradient ascent (reference A4/B2, correct sign):
//           lambda <- clip(lambda + lr (Jbar_C - chi), 0, lambda_max);
//   pid:    the PID Lagrangian of Stooke, Achiam & Abbeel (2020), in OmniSafe's form: with
//           delta = Jbar_C - chi, I <- max(0, I + ki delta), P an EMA of delta, D the rise of an EMA
//           of Jbar_C over `d_delay` updates (only rises count),
//           lambda = clip(kp P + I + kd max(0, D), 0, lambda_max).
//           The integral alone is plain ascent; P reacts at once and damps the overshoot that makes
//           plain ascent oscillate, D brakes on a rising cost before the violation builds up.
//   adam:   OmniSafe's default (omnisafe/common/lagrange.py): torch's Adam (beta 0.9 / 0.999, eps 1e-8)
//           at rate lr on the loss -lambda (Jbar_C - chi), then lambda clipped to [0, lambda_max]. Its
//           step is about lr whatever the size of the violation, where ascent's and PID's scale with it.
// When the update runs (agent.lambda.epoch_steps): 0 = at every episode end, with Jbar_C the mean of
// the last `window` episodes; N > 0 = once per N env steps, with Jbar_C the mean of the episodes that
// ended in those N steps (no update when none did), as on-policy safe-RL libraries do per epoch; with
// epoch_window (agent.lambda.epoch_signal: window) Jbar_C is instead the mean of the last `window` episodes
// (no update before the first episode), which with N = 1 is OmniSafe's off-policy rule: one Adam step per
// update on Metrics/EpCost, the mean of the last 50 training episodes.
// agent.lambda.start_steps = N > 0 holds lambda at lambda.init for the first N env steps: no update and
// no integral runs (episodes still enter the window, which CSC's epsilon reads), so the reward critic and
// the actor learn to reach goals before the multiplier can make standing still the best action.
#include <cstdint>
#include <string>
#include <vector>

namespace usc {

struct LagrangeConfig {
  std::string mode = "ascent";   // ascent | pid
  double lambda0 = 0.0, lr = 0.01, lambda_max = 100.0, cost_limit = 25.0;
  int window = 10;
  int64_t epoch_steps = 0;
  double kp = 0.0, ki = 0.01, kd = 0.0;   // pid gains (ki plays lr's part)
  double p_ema = 0.95, d_ema = 0.95;      // EMA factors of the P and D inputs
  int d_delay = 10;                       // updates between the D term's two cost samples
  int64_t start_steps = 0;                // env steps before the first update (0 = from the start)
  bool epoch_window = false;              // epoch updates read the last `window` episodes, not the epoch's
};

class Lagrange {
 public:
  void init(const LagrangeConfig& c);
  // Old signature: plain ascent at every episode end.
  void init(double lambda0, double lr, double lambda_max, double cost_limit, int window);
  void end_episode(double episode_cost);
  // Called once per env step; in epoch mode it runs the update every epoch_steps steps.
  void env_step();
  double lambda() const { return lambda_; }
  double mean_cost() const;        // Jbar_C of the last `window` episodes; 0 before the first episode
  int episodes() const { return count_; }
  bool pid() const { return pid_; }
  bool adam() const { return adam_; }   // checkpoints then store the moments (block lambda_adam)
  bool per_epoch() const { return cfg_.epoch_steps > 0; }
  // True when the state has more than the plain per-episode ascent's (checkpoints store it then).
  bool has_extended_state() const { return pid_ || per_epoch(); }
  // True while lambda is held at lambda.init (fewer than start_steps env steps seen).
  bool held() const { return held_steps_ < cfg_.start_steps; }
  bool delayed() const { return cfg_.start_steps > 0; }   // checkpoints then store held_steps_

  // State for checkpoints.
  double lambda_ = 0.0;
  std::vector<double> ring_;
  int count_ = 0, pos_ = 0;
  // PID and epoch state.
  double integral_ = 0.0, p_avg_ = 0.0, d_avg_ = 0.0;
  std::vector<double> d_ring_;       // the last d_delay values of d_avg_ (a ring)
  int d_count_ = 0, d_pos_ = 0;      // values held, next slot
  int64_t epoch_seen_ = 0;           // env steps in the current epoch
  double epoch_cost_ = 0.0;          // sum of the costs of the episodes ended in it
  int epoch_episodes_ = 0;
  int64_t held_steps_ = 0;           // env steps seen while held (stops counting at start_steps)
  double adam_m_ = 0.0, adam_v_ = 0.0;   // Adam's moments of the gradient -(Jbar_C - chi)
  int64_t adam_t_ = 0;                   // Adam steps taken

 private:
  void update(double jbar);
  LagrangeConfig cfg_;
  bool pid_ = false, adam_ = false;
};

}  // namespace usc
