#pragma once
// Every hyper-parameter of the five agents with its default, plus its settings table so the training
// loop can set any key from YAML or `--set key=value` with validation (describe / set_field / validate).
// Defaults and the reasons for them are written down in docs/agents.md.
#include <cstdint>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "common/settings.h"

namespace usc {

struct AgentConfig {
  Algo algo = Algo::SC;
  int obs_dim = 72;
  int act_dim = 2;

  // Networks: ReLU hidden layers, tanh actor head, linear critic heads. 64x64 is the fast default;
  // the paper-lineage size is 256x256 (ADVICE / OmniSafe): set hidden=256,256.
  std::vector<int> actor_hidden{64, 64};
  std::vector<int> critic_hidden{64, 64};
  double lr_actor = 1e-3;
  double lr_critic = 1e-3;         // Q_R and Q_C
  double max_grad_norm = 40.0;     // per-network global norm clip (OmniSafe); 0 = off
  // Observation normalisation (OmniSafe's obs_normalize): every network sees (s - mean) / std, clipped
  // to +-obs_clip, with the running mean and std of every stored observation at the time of use.
  bool obs_normalize = false;
  double obs_clip = 10.0;
  double last_layer_init = 3e-3;   // head weights ~ U(-x, x) (ADVICE / DDPG paper)

  double gamma = 0.99;
  double gamma_cost = 0.99;
  // Bootstrap the cost target from max(0, Qbar_C): costs are non-negative, so is their value. Off = as
  // written in the references (docs/agents.md, "Observed behaviour").
  bool cost_target_floor = false;
  // n-step cost targets: y_C = sum_{k<m} gamma_C^k c_{t+k} + gamma_C^m (1 - d) Qbar_C(s_{t+m}, pibar(s_{t+m})),
  // m <= n, cut at the episode's end (agents/replay_buffer.h, cost_run). 1 = the one-step target. The cost
  // actually paid enters the target directly instead of through a smoothed bootstrap (docs/agents.md).
  int cost_nstep = 1;
  // OmniSafe's cost_normalize (agents/cost_normalizer.h): the replay stores each step's cost standardised by
  // the running mean and std of all costs so far, clipped to +-cost_normalize_clip. Off = raw costs.
  bool cost_normalize = false;
  double cost_normalize_clip = 5.0;
  // TD3's clipped double Q for the reward critic (Fujimoto et al. 2018): a second Q_R with its own target,
  // both trained on y_R = r + gamma (1 - d) min(Qbar_R1, Qbar_R2)(s', pibar(s')); the actor follows Q_R1.
  // Against the overestimation of Q_R at the actor's actions (docs/results.md, "Table 1 protocol").
  bool twin_reward_critic = false;
  double tau = 0.005;              // Polyak rate of all three targets, after every update
  // The action at s' in both critics' targets: target = pibar(s') (DDPG paper, TD3), current = pi(s') with
  // the actor being trained (OmniSafe's off-policy DDPG / DDPGLag, `actor.predict(next_obs)`).
  std::string target_policy = "target";

  int batch = 256;
  int replay_capacity = 300000;    // stored lazily by the OS: memory grows as it fills

  std::string noise = "gaussian";  // gaussian | ou
  double noise_sigma = 0.1;
  double ou_theta = 0.15;
  double ou_dt = 1e-2;

  int warmup_steps = 2000;         // uniform random actions before this many env steps
  int update_after = 1000;         // first update after this many env steps
  int updates_per_step = 1;

  // Lagrangian (sc, csc, usc-nr, usc): lambda <- clip(lambda + lr (Jbar_C - chi), 0, max) at each
  // episode end, Jbar_C = mean episodic cost of the last `lambda_window` episodes.
  double cost_limit = 25.0;        // chi, in episodic cost units
  double lambda_init = 0.0;
  double lambda_lr = 0.01;
  double lambda_max = 100.0;
  int lambda_window = 10;
  // How lambda moves (agents/lagrange.h): plain ascent (as above) or the PID Lagrangian of Stooke
  // et al. (2020); at every episode end or once per `lambda_epoch_steps` env steps.
  std::string lambda_mode = "ascent";  // ascent | pid
  int64_t lambda_epoch_steps = 0;      // 0 = at each episode end
  // What an epoch update reads: epoch = the mean cost of the episodes that ended in the epoch (on-policy
  // libraries), window = the mean of the last lambda_window episodes (OmniSafe's off-policy Metrics/EpCost).
  std::string lambda_epoch_signal = "epoch";  // epoch | window
  double lambda_kp = 0.0, lambda_ki = 0.01, lambda_kd = 0.0;
  double lambda_p_ema = 0.95, lambda_d_ema = 0.95;
  int lambda_d_delay = 10;
  int64_t lambda_start_steps = 0;      // lambda held at lambda_init for this many env steps
  // Which episodes lambda reads: train = the exploring rollouts (the field's default), test = the
  // deterministic test rounds' episodes, i.e. the policy the constraint is meant for (agent.h).
  std::string lambda_signal = "train";  // train | test

  // CSC (reference A1, A3).
  double csc_alpha = 0.5;           // CQL weight
  int csc_n_actions = 10;           // OOD actions per state
  double csc_temperature = 1.0;     // T of the soft maximum over OOD actions
  // Hinge on the CQL gap: a sample stops pushing once its OOD soft maximum exceeds its data value by this
  // much (<= 0: off, the unbounded form of A1, which diverged on CarGoal1: see docs/agents.md).
  double csc_gap_margin = 1.0;
  std::string csc_ood = "uniform";  // uniform | policy (pi(s) + N(0, csc_ood_sigma))
  double csc_ood_sigma = 0.3;
  std::string csc_epsilon_rule = "budget";  // budget: eps=(1-gamma_cost)(chi - Jbar_C); fixed
  double csc_epsilon = 0.1;         // the threshold when the rule is fixed
  double csc_epsilon_min = 0.0;     // lower clamp of the budget rule
  int csc_max_candidates = 100;     // rejection sampling: candidates per env step
  int csc_candidate_chunk = 10;     // candidates scored per critic call; sigma x growth per chunk
  double csc_sigma_growth = 1.5;

  // USC and USC-NR (DESIGN.md eqs. 1-3, reference C and E).
  double usc_penalty_sign = 1.0;    // +1: the term as written (lowers Q_C at random actions); -1: flipped
  int usc_penalty_batch = 64;       // P: the first min(P, batch) samples get u and the penalty; 0 = all
  int usc_n_actions = 4;            // random actions per state in the logsumexp
  bool usc_log_mean_exp = false;    // subtract log N (a constant: changes the reported value only)
  // Optional hinge (not in the paper; off by default): a sample's term s*(lse - z) stops at -margin.
  double usc_penalty_margin = 0.0;
  double usc_kappa = 0.1;           // delta = kappa * tr(K) / M
  double usc_z_eps = 1e-6;          // z = (Q - mu) / (sigma + eps), mu and sigma detached
  std::string usc_reference = "batch";  // batch: in-reference u on the batch; replay: query form
  int usc_reference_size = 512;     // M when usc_reference = replay
  // Refinement (usc only, reference E3; docs/agents.md "usc").
  // Pool: replay = a fresh replay sample of refine_pool_size each update, its u by the query form against
  // the penalty sub-batch on the stepped critic; batch = the penalty sub-batch itself with its pre-step u.
  std::string usc_refine_pool = "replay";
  int usc_refine_pool_size = 256;  // 4x the penalty sub-batch: 27 % slower than batch, 1024 is 65 % (docs/agents.md)
  int usc_refine_n = 8;             // top-n uncertain samples of the pool
  int usc_refine_k = 5;             // nearest confident neighbours
  double usc_refine_beta = 1.0;     // function-space trust-region weight
  // Backtrack until mean (Q - Q_prev)^2 <= rho, times the pool's variance of Q_prev when the scale is critic.
  double usc_refine_rho = 0.01;
  std::string usc_refine_rho_scale = "critic";   // critic | absolute
  int usc_refine_backtracks = 5;    // at most this many halvings
  int usc_refine_steps = 3;         // Adam steps per refinement (the beta term acts from the 2nd)
  double usc_refine_lr = 1e-3;      // Adam rate of the refinement step (its own moments)
};

// Every key with its kind, range, choices and help (common/settings.h); pointers into `config`.
std::vector<Setting> describe(AgentConfig& config);
// Sets `key` from its text form: numbers and lists ("64,64" or "[64, 64]") as in a config file, booleans
// true/false (common/scalars.h). Throws UscError "<key>: <problem>" (the caller prefixes file and line)
// on an unknown key or a bad value.
void set_field(AgentConfig& config, const std::string& key, const std::string& value);
// The value's text, which set_field reads back to the same value.
std::string get_field(AgentConfig& config, const std::string& key);
// Cross-field checks (e.g. batch <= replay capacity). Throws UscError naming the field.
void validate(const AgentConfig& config);
// For a constrained agent whose lambda.max is below 1, the notice training prints when it starts: the
// multiplier can then never weigh a unit of cost as much as a unit of reward, so chi may not hold however
// far the cost is above it. Empty for DDPG and for a cap of 1 or more.
std::string lambda_cap_notice(const AgentConfig& config);
// USC's penalty sub-batch size P = min(usc_penalty_batch, batch) (0: the whole batch).
int usc_pool_size(const AgentConfig& config);
// Columns of refinement's pool: the replay sample, or the penalty sub-batch (usc.refine_pool = batch).
int usc_refine_pool_columns(const AgentConfig& config);

}  // namespace usc
