#include "agents/actor_critic_agent.h"

#include "agents/actor_loss.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/hash.h"

namespace usc {

namespace {
std::vector<int> layer_sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> s{in};
  s.insert(s.end(), hidden.begin(), hidden.end());
  s.push_back(out);
  return s;
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

ActorCriticAgent::ActorCriticAgent(const AgentConfig& config, uint64_t seed) : cfg_(config), rng_(seed, 0) {
  validate(cfg_);
  const int O = cfg_.obs_dim, M = cfg_.act_dim, B = cfg_.batch;
  actor_ = Mlp(layer_sizes(O, cfg_.actor_hidden, M), Head::Tanh);
  qr_ = Mlp(layer_sizes(O + M, cfg_.critic_hidden, 1), Head::Linear);
  qc_ = Mlp(layer_sizes(O + M, cfg_.critic_hidden, 1), Head::Linear);
  // Each network gets its own stream of the agent seed, so adding a network keeps the others.
  Rng init_rng(seed, 1);
  actor_.init(init_rng, static_cast<float>(cfg_.last_layer_init));
  qr_.init(init_rng, static_cast<float>(cfg_.last_layer_init));
  qc_.init(init_rng, static_cast<float>(cfg_.last_layer_init));
  actor_targ_ = actor_;
  qr_targ_ = qr_;
  qc_targ_ = qc_;
  if (cfg_.twin_reward_critic) {
    qr2_ = Mlp(layer_sizes(O + M, cfg_.critic_hidden, 1), Head::Linear);
    Rng init2_rng(seed, 2);   // its own stream: the other networks start as without it
    qr2_.init(init2_rng, static_cast<float>(cfg_.last_layer_init));
    qr2_targ_ = qr2_;
    qr2_opt_.init(qr2_.num_params(), static_cast<float>(cfg_.lr_critic));
    qr_next_.setZero(B);
  }
  actor_opt_.init(actor_.num_params(), static_cast<float>(cfg_.lr_actor));
  qr_opt_.init(qr_.num_params(), static_cast<float>(cfg_.lr_critic));
  qc_opt_.init(qc_.num_params(), static_cast<float>(cfg_.lr_critic));
  refine_opt_.init(qc_.num_params(), static_cast<float>(cfg_.usc_refine_lr));
  replay_.init(O, M, cfg_.replay_capacity);
  noise_.init(cfg_.noise, M, cfg_.noise_sigma, cfg_.ou_theta, cfg_.ou_dt);
  LagrangeConfig lc;
  lc.mode = cfg_.lambda_mode;
  lc.lambda0 = cfg_.lambda_init;
  lc.lr = cfg_.lambda_lr;
  lc.lambda_max = cfg_.lambda_max;
  lc.cost_limit = cfg_.cost_limit;
  lc.window = cfg_.lambda_window;
  lc.epoch_steps = cfg_.lambda_epoch_steps;
  lc.kp = cfg_.lambda_kp;
  lc.ki = cfg_.lambda_ki;
  lc.kd = cfg_.lambda_kd;
  lc.p_ema = cfg_.lambda_p_ema;
  lc.d_ema = cfg_.lambda_d_ema;
  lc.d_delay = cfg_.lambda_d_delay;
  lc.start_steps = cfg_.lambda_start_steps;
  lc.epoch_window = cfg_.lambda_epoch_signal == "window";
  lagrange_.init(lc);
  cost_norm_ = CostNormalizer{};
  cost_norm_.clip = cfg_.cost_normalize_clip;
  obs_stats_.init(O);
  unit_stats_.init(O);
  obs_mean_.setZero(O);
  obs_inv_std_.setOnes(O);
  obs_clip_ = static_cast<float>(cfg_.obs_clip);

  replay_.prepare_batch(batch_, B);
  actor_.prepare(actor_w_, B);
  actor_.prepare(actor_targ_w_, B);
  qr_.prepare(qr_w_, B);
  qc_.prepare(qc_w_, B);
  qr_.prepare(targ_w_, B);
  qr_.prepare(pi_q_w_, B);
  y_r_.setZero(B);
  y_c_.setZero(B);
  if (cfg_.cost_nstep > 1) {
    run_cost_.setZero(B);
    run_discount_.setZero(B);
    run_next_obs_.setZero(O, B);
  }
  if (cfg_.algo == Algo::CSC) csc_.prepare(qc_, cfg_, B);
  if (cfg_.algo == Algo::USC || cfg_.algo == Algo::USC_NR) {
    usc_.prepare(qc_, cfg_, B);
    if (cfg_.usc_reference == "replay") {
      replay_.prepare_batch(ref_batch_, cfg_.usc_reference_size);
      ref_inputs_.setZero(O + M, cfg_.usc_reference_size);
      ref_idx_.resize(cfg_.usc_reference_size);
    }
  }
  if (cfg_.algo == Algo::USC) {
    refiner_.prepare(qc_, cfg_, usc_refine_pool_columns(cfg_));
    if (cfg_.usc_refine_pool == "replay") {
      replay_.prepare_batch(refine_batch_, cfg_.usc_refine_pool_size);
      refine_inputs_.setZero(O + M, cfg_.usc_refine_pool_size);
      refine_idx_.resize(cfg_.usc_refine_pool_size);
    }
  }
  actor_.prepare(act_w_, 1);
  filter_.prepare(qc_, O, M, cfg_.csc_candidate_chunk);
  pi_.setZero(M);
  first_.setZero(M);
}

void ActorCriticAgent::refresh_obs_scale() {
  if (!cfg_.obs_normalize) return;
  for (int r = 0; r < cfg_.obs_dim; ++r) {
    obs_mean_(r) = static_cast<float>(obs_stats_.n > 0 ? obs_stats_.mean(r) : 0.0);
    obs_inv_std_(r) = static_cast<float>(1.0 / obs_stats_.std(r));
  }
}

void ActorCriticAgent::normalise_obs(Eigen::Ref<Eigen::MatrixXf> obs) const {
  if (!cfg_.obs_normalize) return;
  obs = ((obs.colwise() - obs_mean_).array().colwise() * obs_inv_std_.array())
            .max(-obs_clip_)
            .min(obs_clip_)
            .matrix();
}

void ActorCriticAgent::act(const float* obs, bool explore, float* action) {
  const int M = cfg_.act_dim;
  act_w_.input().col(0) = Eigen::Map<const Eigen::VectorXf>(obs, cfg_.obs_dim);
  refresh_obs_scale();
  normalise_obs(act_w_.input().col(0));
  obs = act_w_.input().col(0).data();   // what the networks see, also for CSC's filter
  actor_.forward(act_w_);
  pi_ = act_w_.output().col(0);
  if (!explore) {
    std::copy(pi_.data(), pi_.data() + M, action);
    return;
  }
  first_ = pi_;
  noise_.add(rng_, first_.data());
  first_ = first_.cwiseMax(-1.0f).cwiseMin(1.0f);
  if (cfg_.algo != Algo::CSC) {
    std::copy(first_.data(), first_.data() + M, action);
    return;
  }
  const FilterResult r = filter_.choose(qc_, obs, pi_.data(), first_.data(), cfg_.noise_sigma, cfg_.csc_sigma_growth,
                                        cfg_.csc_max_candidates, csc_epsilon(), rng_, action);
  activations_ += r.activated;
  fallbacks_ += r.fallback;
}

double ActorCriticAgent::csc_epsilon() const {
  // eps = (1 - gamma_C)(chi - Jbar_C): the per-step share of the remaining budget (reference A3); or fixed.
  const double eps = cfg_.csc_epsilon_rule == "fixed"
                         ? cfg_.csc_epsilon
                         : std::max(cfg_.csc_epsilon_min, (1.0 - cfg_.gamma_cost) * (cfg_.cost_limit - lagrange_.mean_cost()));
  // With agent.cost_normalize Q_C learns sum_k gamma^k (c_k - mean) / std: the threshold, stated in raw cost
  // units, goes to the critic's units the same way (a constant cost c has Q = c / (1 - gamma)).
  if (!cfg_.cost_normalize || cost_norm_.n < 2 || cfg_.gamma_cost >= 1.0) return eps;
  const double sd = std::max(std::sqrt(cost_norm_.m2 / static_cast<double>(cost_norm_.n - 1)), 1e-2);
  return (eps - cost_norm_.mean / (1.0 - cfg_.gamma_cost)) / sd;
}

void ActorCriticAgent::random_action(float* action) {
  for (int i = 0; i < cfg_.act_dim; ++i) action[i] = static_cast<float>(rng_.uniform(-1.0, 1.0));
}

void ActorCriticAgent::store(const float* obs, const float* action, float reward, float cost,
                             const float* next_obs, bool terminal) {
  replay_.add(obs, action, reward, cfg_.cost_normalize ? cost_norm_.normalize(cost) : cost, next_obs, terminal);
  obs_stats_.add(obs);
  lagrange_.env_step();
}

void ActorCriticAgent::sample_critic_inputs(std::vector<int>& idx, Batch& /*batch*/, Eigen::MatrixXf& inputs) {
  for (auto& i : idx) i = static_cast<int>(rng_.below(static_cast<uint64_t>(replay_.size())));
  // Only [s; a], straight from the replay's columns (a Batch gather would copy next_obs, reward, cost too).
  for (size_t k = 0; k < idx.size(); ++k) {
    inputs.col(static_cast<Eigen::Index>(k)).head(cfg_.obs_dim) = replay_.obs.col(idx[k]);
    inputs.col(static_cast<Eigen::Index>(k)).tail(cfg_.act_dim) = replay_.act.col(idx[k]);
  }
  normalise_obs(inputs.topRows(cfg_.obs_dim));
}

void ActorCriticAgent::critic_input(MlpWork& w, const Eigen::MatrixXf& S, const Eigen::MatrixXf& A) {
  w.input().topRows(cfg_.obs_dim) = S;
  w.input().bottomRows(cfg_.act_dim) = A;
}

void ActorCriticAgent::prepare_cost_runs() {
  const std::vector<int>& idx = replay_.last_indices();
  const float gc = static_cast<float>(cfg_.gamma_cost);
  for (int k = 0; k < cfg_.batch; ++k) {
    const int j = replay_.cost_run(idx[static_cast<size_t>(k)], cfg_.cost_nstep, gc, &run_cost_(k), &run_discount_(k));
    run_next_obs_.col(k) = replay_.next_obs.col(j);
  }
  normalise_obs(run_next_obs_);
  actor_targ_w_.input() = run_next_obs_;
  next_policy().forward(actor_targ_w_);
  critic_input(targ_w_, run_next_obs_, actor_targ_w_.output());
}

UpdateStats ActorCriticAgent::update() {
  const int B = cfg_.batch;
  if (replay_.size() < B) throw UscError("agent update: replay holds fewer transitions than one batch");
  UpdateStats st;
  st.mean_u = st.penalty_term = st.refine_deviation = st.refine_gap_before = st.refine_gap_after = st.refine_halvings = kNaN;
  replay_.sample(rng_, batch_);
  refresh_obs_scale();
  normalise_obs(batch_.obs);
  normalise_obs(batch_.next_obs);
  const RunningStats& joint_stats = cfg_.obs_normalize ? unit_stats_ : obs_stats_;
  const float lam = static_cast<float>(lambda());
  const float clip = static_cast<float>(cfg_.max_grad_norm);

  // Targets: y = r + gamma (1 - d) Qbar(s', pibar(s')), same for the cost with gamma_C (pi(s') with
  // agent.target_policy: current).
  actor_targ_w_.input() = batch_.next_obs;
  next_policy().forward(actor_targ_w_);
  critic_input(targ_w_, batch_.next_obs, actor_targ_w_.output());
  qr_targ_.forward(targ_w_);
  if (cfg_.twin_reward_critic) {
    qr_next_ = targ_w_.output().row(0);
    qr2_targ_.forward(targ_w_);
    qr_next_ = qr_next_.cwiseMin(targ_w_.output().row(0));
    y_r_ = batch_.rew + static_cast<float>(cfg_.gamma) * (1.0f - batch_.done.array()).matrix().cwiseProduct(qr_next_);
  } else {
    y_r_ = batch_.rew + static_cast<float>(cfg_.gamma) * (1.0f - batch_.done.array()).matrix().cwiseProduct(targ_w_.output().row(0));
  }
  if (cfg_.cost_nstep > 1) prepare_cost_runs();
  qc_targ_.forward(targ_w_);
  if (cfg_.cost_target_floor) targ_w_.a.back() = targ_w_.a.back().cwiseMax(0.0f);
  if (cfg_.cost_nstep > 1)
    y_c_ = run_cost_ + run_discount_.cwiseProduct(targ_w_.output().row(0));
  else
    y_c_ = batch_.cost + static_cast<float>(cfg_.gamma_cost) * (1.0f - batch_.done.array()).matrix().cwiseProduct(targ_w_.output().row(0));

  // pi(s) with the current actor: CSC's policy OOD actions and the actor step below.
  actor_w_.input() = batch_.obs;
  actor_.forward(actor_w_);

  // Reward critic.
  critic_input(qr_w_, batch_.obs, batch_.act);
  qr_.zero_grads();
  st.reward_critic_loss = td_loss(qr_, qr_w_, y_r_, true);
  clip_grad_norm(qr_, clip);
  qr_opt_.step(qr_.params(), qr_.grads());
  if (cfg_.twin_reward_critic) {   // same inputs and targets; qr_w_ is not read after this
    qr2_.zero_grads();
    td_loss(qr2_, qr_w_, y_r_, true);
    clip_grad_norm(qr2_, clip);
    qr2_opt_.step(qr2_.params(), qr2_.grads());
  }

  // Cost critic: the algorithm's loss.
  critic_input(qc_w_, batch_.obs, batch_.act);
  qc_.zero_grads();
  switch (cfg_.algo) {
    case Algo::DDPG:
    case Algo::SC:
      st.cost_critic_loss = td_loss(qc_, qc_w_, y_c_, true);
      st.mean_q_cost = static_cast<double>(qc_w_.output().mean());
      break;
    case Algo::CSC:
      csc_.draw_actions(rng_, &actor_w_.output());
      st.cost_critic_loss = csc_.evaluate(qc_, qc_w_, batch_.obs, y_c_, true, st);
      break;
    case Algo::USC_NR:
    case Algo::USC: {
      const Eigen::MatrixXf* ref = nullptr;
      if (cfg_.usc_reference == "replay") {
        sample_critic_inputs(ref_idx_, ref_batch_, ref_inputs_);
        ref = &ref_inputs_;
      }
      usc_.draw_actions(rng_);
      st.cost_critic_loss = usc_.evaluate(qc_, qc_w_, batch_.obs, y_c_, true, st, ref);
      break;
    }
  }
  clip_grad_norm(qc_, clip);
  qc_opt_.step(qc_.params(), qc_.grads());
  if (cfg_.algo == Algo::USC) {
    if (cfg_.usc_refine_pool == "replay") {
      sample_critic_inputs(refine_idx_, refine_batch_, refine_inputs_);
      refiner_.run_replay(qc_, refine_opt_, qc_w_.input().leftCols(usc_.pool()), refine_inputs_, joint_stats, st);
    } else {
      refiner_.run(qc_, refine_opt_, qc_w_.input().leftCols(usc_.pool()), usc_.detached().u, joint_stats, st);
    }
  }

  // Actor (the critics after their steps; pi(S) from the forward above, actor unchanged since).
  actor_.zero_grads();
  st.actor_loss = actor_loss(actor_, actor_w_, qr_, qc_, pi_q_w_, batch_.obs, lam, uses_lambda(), true);
  clip_grad_norm(actor_, clip);
  actor_opt_.step(actor_.params(), actor_.grads());

  const float tau = static_cast<float>(cfg_.tau);
  polyak(actor_targ_, actor_, tau);
  polyak(qr_targ_, qr_, tau);
  polyak(qc_targ_, qc_, tau);
  if (cfg_.twin_reward_critic) polyak(qr2_targ_, qr2_, tau);
  ++updates_;
  st.lambda = lambda();
  return st;
}

void ActorCriticAgent::evaluate_critic(const Mlp& q, const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act,
                                       Eigen::VectorXf& out) {
  if (obs.rows() != cfg_.obs_dim || act.rows() != cfg_.act_dim || obs.cols() != act.cols())
    throw UscError("critic values: obs must be obs_dim x N and act act_dim x N");
  MlpWork w;
  q.prepare(w, static_cast<int>(obs.cols()));
  critic_input(w, obs, act);
  refresh_obs_scale();
  normalise_obs(w.input().topRows(cfg_.obs_dim));
  q.forward(w);
  out = w.output().row(0).transpose();
}

void ActorCriticAgent::cost_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out) {
  evaluate_critic(qc_, obs, act, out);
}

void ActorCriticAgent::reward_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out) {
  evaluate_critic(qr_, obs, act, out);
}

void ActorCriticAgent::policy_actions(const Eigen::MatrixXf& obs, Eigen::MatrixXf& act) {
  if (obs.rows() != cfg_.obs_dim) throw UscError("policy actions: obs must be obs_dim x N");
  MlpWork w;
  actor_.prepare(w, static_cast<int>(obs.cols()));
  w.input() = obs;
  refresh_obs_scale();
  normalise_obs(w.input());
  actor_.forward(w);
  act = w.output();
}

uint64_t ActorCriticAgent::parameter_hash() const {
  Hasher h;
  for (const Mlp* n : {&actor_, &actor_targ_, &qr_, &qr_targ_, &qc_, &qc_targ_})
    h.bytes(n->params().data(), sizeof(float) * static_cast<size_t>(n->num_params()));
  if (cfg_.twin_reward_critic)
    for (const Mlp* n : {&qr2_, &qr2_targ_})
      h.bytes(n->params().data(), sizeof(float) * static_cast<size_t>(n->num_params()));
  return h.value();
}

std::unique_ptr<Agent> make_agent(const AgentConfig& config, uint64_t seed) {
  return std::make_unique<ActorCriticAgent>(config, seed);
}

}  // namespace usc
