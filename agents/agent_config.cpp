#include "agents/agent_config.h"

#include <cstdio>
#include <limits>

#include "common/error.h"

namespace usc {

Algo parse_algo(const std::string& name) {
  if (name == "ddpg") return Algo::DDPG;
  if (name == "sc") return Algo::SC;
  if (name == "csc") return Algo::CSC;
  if (name == "usc-nr") return Algo::USC_NR;
  if (name == "usc") return Algo::USC;
  throw UscError("unknown agent '" + name + "' (expected ddpg, sc, csc, usc-nr or usc)");
}

const char* to_string(Algo a) {
  switch (a) {
    case Algo::DDPG: return "ddpg";
    case Algo::SC: return "sc";
    case Algo::CSC: return "csc";
    case Algo::USC_NR: return "usc-nr";
    case Algo::USC: return "usc";
  }
  return "?";
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Within `settings` (a copy of describe()'s table), the one named `key`; UscError when there is none.
const Setting& find_setting(const SettingsTable& settings, const std::string& key) {
  const Setting* s = settings.find(key);
  if (!s) throw UscError(key + ": " + settings.unknown_key_problem(key));
  return *s;
}
}  // namespace

std::vector<Setting> describe(AgentConfig& c) {
  return {
      enum_setting("algo", &c.algo, {"ddpg", "sc", "csc", "usc-nr", "usc"}, "agent algorithm"),
      setting("obs_dim", &c.obs_dim, 1, 1 << 20, "observation size"),
      setting("act_dim", &c.act_dim, 1, 1 << 10, "action size (actions in [-1,1])"),
      setting("actor_hidden", &c.actor_hidden, 1, 1 << 14, "actor hidden layer sizes"),
      setting("critic_hidden", &c.critic_hidden, 1, 1 << 14, "Q_R and Q_C hidden layer sizes"),
      setting("lr_actor", &c.lr_actor, 0, 1, "actor Adam learning rate"),
      setting("lr_critic", &c.lr_critic, 0, 1, "Q_R and Q_C Adam learning rate"),
      setting("max_grad_norm", &c.max_grad_norm, 0, kInf, "gradient norm clip per network (0 = off)"),
      setting("obs_normalize", &c.obs_normalize, "normalise observations by their running mean and std"),
      setting("obs_clip", &c.obs_clip, 1e-6, kInf, "clip of the normalised observations"),
      setting("last_layer_init", &c.last_layer_init, 0, 1, "head weights ~ U(-x, x)"),
      setting("gamma", &c.gamma, 0, 1, "reward discount"),
      setting("gamma_cost", &c.gamma_cost, 0, 1, "cost discount"),
      setting("cost_target_floor", &c.cost_target_floor, "bootstrap max(0, Qbar_C) in the cost target"),
      setting("cost_nstep", &c.cost_nstep, 1, 10000, "steps of paid cost in the cost target before its bootstrap"),
      setting("cost_normalize", &c.cost_normalize, "store costs standardised by their running mean and std (OmniSafe)"),
      setting("cost_normalize_clip", &c.cost_normalize_clip, 1e-6, kInf, "clip of the standardised costs"),
      setting("twin_reward_critic", &c.twin_reward_critic, "clipped double Q (TD3) for the reward critic"),
      setting("tau", &c.tau, 0, 1, "Polyak rate of the targets"),
      setting("target_policy", &c.target_policy, {"target", "current"},
              "action at s' in the critic targets: the target actor or the current one (OmniSafe)"),
      setting("batch", &c.batch, 1, 1 << 16, "minibatch size"),
      setting("replay_capacity", &c.replay_capacity, 1, 1e9, "replay buffer capacity (transitions)"),
      setting("noise.type", &c.noise, {"gaussian", "ou"}, "exploration noise"),
      setting("noise.sigma", &c.noise_sigma, 0, 10, "exploration noise scale"),
      setting("noise.ou_theta", &c.ou_theta, 0, 1e3, "OU mean reversion"),
      setting("noise.ou_dt", &c.ou_dt, 1e-9, 10, "OU time step"),
      setting("warmup_steps", &c.warmup_steps, 0, 1e9, "env steps with uniform random actions"),
      setting("update_after", &c.update_after, 0, 1e9, "env steps before the first update"),
      setting("updates_per_step", &c.updates_per_step, 0, 1000, "updates per env step"),
      setting("cost_limit", &c.cost_limit, 0, kInf, "chi: episodic cost limit"),
      setting("lambda.init", &c.lambda_init, 0, kInf, "initial Lagrange multiplier"),
      setting("lambda.lr", &c.lambda_lr, 0, kInf, "lambda ascent rate per episode"),
      setting("lambda.max", &c.lambda_max, 0, kInf, "lambda upper clamp"),
      setting("lambda.window", &c.lambda_window, 1, 1e6, "episodes in the cost average"),
      setting("lambda.mode", &c.lambda_mode, {"ascent", "pid", "adam"},
              "ascent: lambda += lr (Jbar_C - chi); pid: PID Lagrangian; adam: Adam at rate lr (OmniSafe's)"),
      setting("lambda.epoch_steps", &c.lambda_epoch_steps, 0, 1e12,
              "update lambda once per this many env steps from that epoch's episodes (0 = every episode end)"),
      setting("lambda.epoch_signal", &c.lambda_epoch_signal, {"epoch", "window"},
              "what an epoch update reads: the epoch's episodes, or the last lambda.window episodes"),
      setting("lambda.start_steps", &c.lambda_start_steps, 0, 1e12,
              "env steps with lambda held at lambda.init before its first update"),
      setting("lambda.signal", &c.lambda_signal, {"train", "test"},
              "episodes lambda reads: train (exploring rollouts) or test (the noise-free test rounds)"),
      setting("lambda.pid.kp", &c.lambda_kp, 0, kInf, "PID proportional gain"),
      setting("lambda.pid.ki", &c.lambda_ki, 0, kInf, "PID integral gain (the integral starts at lambda.init)"),
      setting("lambda.pid.kd", &c.lambda_kd, 0, kInf, "PID derivative gain (rises of the smoothed cost only)"),
      setting("lambda.pid.p_ema", &c.lambda_p_ema, 0, 1, "EMA factor of the proportional term's violation"),
      setting("lambda.pid.d_ema", &c.lambda_d_ema, 0, 1, "EMA factor of the derivative term's cost"),
      setting("lambda.pid.d_delay", &c.lambda_d_delay, 1, 1e6, "updates between the derivative's two samples"),
      setting("csc.alpha", &c.csc_alpha, 0, kInf, "CQL weight"),
      setting("csc.n_actions", &c.csc_n_actions, 1, 4096, "OOD actions per state"),
      setting("csc.temperature", &c.csc_temperature, 1e-6, kInf, "soft-max temperature T"),
      setting("csc.gap_margin", &c.csc_gap_margin, -kInf, kInf,
              "stop raising OOD Q_C beyond data + margin (<= 0: off)"),
      setting("csc.ood", &c.csc_ood, {"uniform", "policy"}, "OOD action distribution"),
      setting("csc.ood_sigma", &c.csc_ood_sigma, 0, 10, "noise of policy OOD actions"),
      setting("csc.epsilon_rule", &c.csc_epsilon_rule, {"budget", "fixed"}, "rejection threshold rule"),
      setting("csc.epsilon", &c.csc_epsilon, -kInf, kInf, "threshold for the fixed rule"),
      setting("csc.epsilon_min", &c.csc_epsilon_min, -kInf, kInf, "lower clamp for the budget rule"),
      setting("csc.max_candidates", &c.csc_max_candidates, 1, 1e5, "rejection sampling candidates"),
      setting("csc.candidate_chunk", &c.csc_candidate_chunk, 1, 1e5, "candidates per critic call"),
      setting("csc.sigma_growth", &c.csc_sigma_growth, 1, 100, "candidate sigma growth per chunk"),
      setting("usc.penalty_sign", &c.usc_penalty_sign, -1, 1, "+1 as written, -1 flipped"),
      setting("usc.penalty_batch", &c.usc_penalty_batch, 0, 1 << 16, "penalty sub-batch P (0 = batch)"),
      setting("usc.n_actions", &c.usc_n_actions, 1, 4096, "random actions per state"),
      setting("usc.log_mean_exp", &c.usc_log_mean_exp, "subtract log N from the logsumexp"),
      setting("usc.penalty_margin", &c.usc_penalty_margin, -kInf, kInf, "hinge s(lse - z) at -margin (<= 0: off)"),
      setting("usc.kappa", &c.usc_kappa, 1e-12, kInf, "delta = kappa tr(K)/M"),
      setting("usc.z_eps", &c.usc_z_eps, 0, kInf, "z-score epsilon"),
      setting("usc.reference", &c.usc_reference, {"batch", "replay"}, "influence reference set"),
      setting("usc.reference_size", &c.usc_reference_size, 1, 65536, "M for the replay reference"),
      setting("usc.refine_pool", &c.usc_refine_pool, {"replay", "batch"}, "refinement pool"),
      setting("usc.refine_pool_size", &c.usc_refine_pool_size, 1, 65536, "replay sample of the refinement pool"),
      setting("usc.refine_n", &c.usc_refine_n, 0, 65536, "refined samples per update"),
      setting("usc.refine_k", &c.usc_refine_k, 1, 1024, "confident neighbours"),
      setting("usc.refine_beta", &c.usc_refine_beta, 0, kInf, "trust-region weight"),
      setting("usc.refine_rho", &c.usc_refine_rho, 0, kInf, "trust-region deviation bound"),
      setting("usc.refine_rho_scale", &c.usc_refine_rho_scale, {"critic", "absolute"},
              "rho times the pool's variance of Q_C, or as it is"),
      setting("usc.refine_backtracks", &c.usc_refine_backtracks, 0, 64, "max step halvings"),
      setting("usc.refine_steps", &c.usc_refine_steps, 1, 100, "Adam steps per refinement"),
      setting("usc.refine_lr", &c.usc_refine_lr, 0, 1, "refinement Adam rate"),
  };
}

void set_field(AgentConfig& config, const std::string& key, const std::string& value) {
  const SettingsTable settings(describe(config));
  const std::string problem = parse_setting(find_setting(settings, key), value, true);
  if (!problem.empty()) throw UscError(key + ": " + problem);
}

std::string get_field(AgentConfig& config, const std::string& key) {
  const SettingsTable settings(describe(config));
  return setting_text(find_setting(settings, key));
}

int usc_pool_size(const AgentConfig& c) {
  return c.usc_penalty_batch <= 0 || c.usc_penalty_batch >= c.batch ? c.batch : c.usc_penalty_batch;
}

int usc_refine_pool_columns(const AgentConfig& c) {
  return c.usc_refine_pool == "batch" ? usc_pool_size(c) : c.usc_refine_pool_size;
}

std::string lambda_cap_notice(const AgentConfig& c) {
  if (c.algo == Algo::DDPG || c.lambda_max >= 1.0) return "";
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "agent.lambda.max = %g caps the Lagrange multiplier: a unit of cost never weighs more than %g of a "
                "unit of reward, so the cost limit %g may not hold however far above it the cost goes; for a "
                "constraint that holds train with --config configs/field.yaml (docs/training.md)",
                c.lambda_max, c.lambda_max, c.cost_limit);
  return buf;
}

void validate(const AgentConfig& c) {
  // Every field within its range and choices (a struct filled in code bypasses set_field).
  AgentConfig copy = c;
  for (const auto& f : describe(copy))
    if (const std::string problem = check_setting(f); !problem.empty()) throw UscError(f.key + ": " + problem);
  if (c.batch > c.replay_capacity) throw UscError("batch: larger than replay_capacity");
  if (c.usc_penalty_sign != 1.0 && c.usc_penalty_sign != -1.0)
    throw UscError("usc.penalty_sign: must be 1 or -1");
  if (c.algo == Algo::USC && c.usc_refine_n > usc_refine_pool_columns(c))
    throw UscError(c.usc_refine_pool == "batch" ? "usc.refine_n: larger than the penalty sub-batch"
                                                : "usc.refine_n: larger than usc.refine_pool_size");
  if (c.lambda_init > c.lambda_max) throw UscError("lambda.init: larger than lambda.max");
}

}  // namespace usc
