// Whole-agent checkpoints: networks, optimisers, lambda and its window, RNG, noise state, counters,
// observation statistics and (optionally) the replay buffer. Written atomically; every field is tagged
// so that a foreign or corrupt file is rejected with the file and field named.
#include <cmath>
#include <sstream>

#include "agents/actor_critic_agent.h"
#include "agents/binary_io.h"
#include "common/atomic_file.h"

namespace usc {

namespace {
constexpr char kMagic[] = "USC-AGENT-CHECKPOINT";
// Version 2 adds the PID / per-epoch multiplier state; a plain-ascent agent still writes version 1,
// byte for byte as before, and both load.
constexpr int64_t kVersion = 1;
constexpr int64_t kVersionExtendedLambda = 2;

std::string list(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s;
}

void write_net(BinWriter& w, const char* name, const Mlp& n) {
  w.tag(name);
  w.vec(n.params());
}
void read_net(BinReader& r, const char* name, Mlp& n) {
  r.tag(name);
  r.vec(n.params(), name);
}
void write_adam(BinWriter& w, const char* name, const Adam& a) {
  w.tag(name);
  w.i64(a.t);
  w.vec(a.m);
  w.vec(a.v);
}
// An optional block (written only when the config uses it): a checkpoint and a config that disagree about it are
// one error naming the block; when both have it, its tag is consumed. Returns whether its fields follow.
bool optional_block(BinReader& r, const char* tag, bool wanted, const std::string& what,
                    const std::string& config_if_wanted, const std::string& config_if_not) {
  if (wanted != r.next_is(tag))
    r.fail(tag, "the checkpoint " + std::string(wanted ? "lacks " : "holds ") + what + ", " +
                    (wanted ? config_if_wanted : config_if_not));
  if (wanted) r.tag(tag);
  return wanted;
}
void read_adam(BinReader& r, const char* name, Adam& a) {
  r.tag(name);
  a.t = r.i64(name);
  r.vec(a.m, name);
  r.vec(a.v, name);
}
}  // namespace

void ActorCriticAgent::save(const std::string& path, bool with_replay) const {
  BinWriter w;
  w.str(kMagic);
  w.i64(lagrange_.has_extended_state() ? kVersionExtendedLambda : kVersion);
  w.tag("shape");
  w.str(to_string(cfg_.algo));
  w.i64(cfg_.obs_dim);
  w.i64(cfg_.act_dim);
  w.str(list(cfg_.actor_hidden));
  w.str(list(cfg_.critic_hidden));
  write_net(w, "actor", actor_);
  write_net(w, "actor_target", actor_targ_);
  write_net(w, "reward_critic", qr_);
  write_net(w, "reward_critic_target", qr_targ_);
  write_net(w, "cost_critic", qc_);
  write_net(w, "cost_critic_target", qc_targ_);
  write_adam(w, "actor_adam", actor_opt_);
  write_adam(w, "reward_critic_adam", qr_opt_);
  write_adam(w, "cost_critic_adam", qc_opt_);
  write_adam(w, "refine_adam", refine_opt_);
  if (cfg_.twin_reward_critic) {   // only then: other agents' files stay byte for byte as before
    write_net(w, "reward_critic_2", qr2_);
    write_net(w, "reward_critic_2_target", qr2_targ_);
    write_adam(w, "reward_critic_2_adam", qr2_opt_);
  }
  w.tag("lambda");
  w.f64(lagrange_.lambda_);
  w.i64(lagrange_.count_);
  w.i64(lagrange_.pos_);
  w.doubles(lagrange_.ring_.data(), static_cast<int64_t>(lagrange_.ring_.size()));
  if (lagrange_.has_extended_state()) {
    w.tag("lambda_pid");
    w.f64(lagrange_.integral_);
    w.f64(lagrange_.p_avg_);
    w.f64(lagrange_.d_avg_);
    w.i64(lagrange_.d_count_);
    w.i64(lagrange_.d_pos_);
    w.doubles(lagrange_.d_ring_.data(), static_cast<int64_t>(lagrange_.d_ring_.size()));
    w.i64(lagrange_.epoch_seen_);
    w.f64(lagrange_.epoch_cost_);
    w.i64(lagrange_.epoch_episodes_);
  }
  if (lagrange_.delayed()) {   // only then: other agents' files stay byte for byte as before
    w.tag("lambda_start");
    w.i64(lagrange_.held_steps_);
  }
  if (lagrange_.adam()) {
    w.tag("lambda_adam");
    w.f64(lagrange_.adam_m_);
    w.f64(lagrange_.adam_v_);
    w.i64(lagrange_.adam_t_);
  }
  w.tag("rng");
  const Rng::State rs = rng_.state();
  for (uint64_t v : rs.s) w.u64(v);
  w.u64(rs.has_spare);
  w.f64(rs.spare);
  w.tag("noise");
  w.vec(noise_.state());
  w.tag("counters");
  w.i64(updates_);
  w.i64(activations_);
  w.i64(fallbacks_);
  w.tag("obs_stats");
  w.i64(obs_stats_.n);
  w.doubles(obs_stats_.mean.data(), obs_stats_.mean.size());
  w.doubles(obs_stats_.m2.data(), obs_stats_.m2.size());
  if (cfg_.cost_normalize) {   // only then: other agents' files stay byte for byte as before
    w.tag("cost_normalize");
    w.i64(cost_norm_.n);
    w.f64(cost_norm_.mean);
    w.f64(cost_norm_.m2);
  }
  w.tag("replay");
  const int n = with_replay ? replay_.size() : 0;
  w.i64(n);
  w.i64(with_replay ? replay_.head() : 0);
  if (n > 0) {
    w.floats(replay_.obs.data(), static_cast<int64_t>(n) * cfg_.obs_dim);
    w.floats(replay_.act.data(), static_cast<int64_t>(n) * cfg_.act_dim);
    w.floats(replay_.next_obs.data(), static_cast<int64_t>(n) * cfg_.obs_dim);
    w.floats(replay_.rew.data(), n);
    w.floats(replay_.cost.data(), n);
    w.floats(replay_.done.data(), n);
  }
  w.tag("end");
  write_file_atomic(path, w.data());
}

void ActorCriticAgent::load(const std::string& path) {
  const std::string data = read_file(path);
  BinReader r(data, path);
  if (r.str("magic") != kMagic) r.fail("magic", "not an agent checkpoint");
  const int64_t version = r.i64("version");
  if (version != kVersion && version != kVersionExtendedLambda) r.fail("version", "unsupported checkpoint version");
  if ((version == kVersionExtendedLambda) != lagrange_.has_extended_state())
    r.fail("version", std::string("the checkpoint's multiplier state ") +
                          (version == kVersionExtendedLambda ? "has" : "lacks") +
                          " PID/epoch terms, the config's lambda.mode/lambda.epoch_steps " +
                          (version == kVersionExtendedLambda ? "do not use them" : "need them"));
  r.tag("shape");
  auto expect = [&](const char* field, const std::string& file, const std::string& mine) {
    if (file != mine)
      r.fail(field, "checkpoint shape mismatch: '" + file + "' in the checkpoint but '" + mine + "' in the config");
  };
  expect("algo", r.str("algo"), to_string(cfg_.algo));
  expect("obs_dim", std::to_string(r.i64("obs_dim")), std::to_string(cfg_.obs_dim));
  expect("act_dim", std::to_string(r.i64("act_dim")), std::to_string(cfg_.act_dim));
  expect("actor_hidden", r.str("actor_hidden"), list(cfg_.actor_hidden));
  expect("critic_hidden", r.str("critic_hidden"), list(cfg_.critic_hidden));
  // Read into a copy so that a corrupt tail leaves this agent untouched.
  ActorCriticAgent next(cfg_, 0);
  read_net(r, "actor", next.actor_);
  read_net(r, "actor_target", next.actor_targ_);
  read_net(r, "reward_critic", next.qr_);
  read_net(r, "reward_critic_target", next.qr_targ_);
  read_net(r, "cost_critic", next.qc_);
  read_net(r, "cost_critic_target", next.qc_targ_);
  read_adam(r, "actor_adam", next.actor_opt_);
  read_adam(r, "reward_critic_adam", next.qr_opt_);
  read_adam(r, "cost_critic_adam", next.qc_opt_);
  read_adam(r, "refine_adam", next.refine_opt_);
  if (optional_block(r, "reward_critic_2", cfg_.twin_reward_critic, "a second reward critic",
                     "the config's twin_reward_critic needs it", "the config's twin_reward_critic is off")) {
    r.vec(next.qr2_.params(), "reward_critic_2");   // its tag was consumed by optional_block
    read_net(r, "reward_critic_2_target", next.qr2_targ_);
    read_adam(r, "reward_critic_2_adam", next.qr2_opt_);
  }
  r.tag("lambda");
  next.lagrange_.lambda_ = r.f64("lambda");
  next.lagrange_.count_ = static_cast<int>(r.i64("lambda"));
  next.lagrange_.pos_ = static_cast<int>(r.i64("lambda"));
  r.doubles(next.lagrange_.ring_.data(), static_cast<int64_t>(next.lagrange_.ring_.size()), "lambda.window");
  // Range checks: a corrupt counter must be an error here, not an out-of-bounds write later.
  const int window = static_cast<int>(next.lagrange_.ring_.size());
  if (!(next.lagrange_.lambda_ >= 0.0) || next.lagrange_.count_ < 0 || next.lagrange_.pos_ < 0 ||
      next.lagrange_.pos_ >= window)
    r.fail("lambda", "corrupt multiplier state (lambda " + std::to_string(next.lagrange_.lambda_) + ", position " +
                         std::to_string(next.lagrange_.pos_) + " of window " + std::to_string(window) + ")");
  if (version == kVersionExtendedLambda) {
    r.tag("lambda_pid");
    Lagrange& l = next.lagrange_;
    l.integral_ = r.f64("lambda_pid");
    l.p_avg_ = r.f64("lambda_pid");
    l.d_avg_ = r.f64("lambda_pid");
    l.d_count_ = static_cast<int>(r.i64("lambda_pid"));
    l.d_pos_ = static_cast<int>(r.i64("lambda_pid"));
    r.doubles(l.d_ring_.data(), static_cast<int64_t>(l.d_ring_.size()), "lambda.pid.d_delay");
    l.epoch_seen_ = r.i64("lambda_pid");
    l.epoch_cost_ = r.f64("lambda_pid");
    l.epoch_episodes_ = static_cast<int>(r.i64("lambda_pid"));
    const int dn = static_cast<int>(l.d_ring_.size());
    if (!(l.integral_ >= 0.0) || l.d_count_ < 1 || l.d_count_ > dn || l.d_pos_ < 0 || l.d_pos_ >= dn ||
        l.epoch_seen_ < 0 || l.epoch_episodes_ < 0)
      r.fail("lambda_pid", "corrupt PID/epoch multiplier state");
  }
  if (optional_block(r, "lambda_start", next.lagrange_.delayed(), "the held-lambda step count",
                     "the config's lambda.start_steps needs it", "the config's lambda.start_steps is 0")) {
    next.lagrange_.held_steps_ = r.i64("lambda_start");
    if (next.lagrange_.held_steps_ < 0) r.fail("lambda_start", "negative held step count");
  }
  if (optional_block(r, "lambda_adam", next.lagrange_.adam(), "Adam's multiplier moments",
                     "the config's lambda.mode is adam", "the config's lambda.mode is not adam")) {
    next.lagrange_.adam_m_ = r.f64("lambda_adam");
    next.lagrange_.adam_v_ = r.f64("lambda_adam");
    next.lagrange_.adam_t_ = r.i64("lambda_adam");
    if (!(next.lagrange_.adam_v_ >= 0.0) || next.lagrange_.adam_t_ < 0 || !std::isfinite(next.lagrange_.adam_m_))
      r.fail("lambda_adam", "corrupt Adam multiplier state");
  }
  r.tag("rng");
  Rng::State rs;
  for (auto& v : rs.s) v = r.u64("rng");
  rs.has_spare = r.u64("rng") != 0;
  rs.spare = r.f64("rng");
  next.rng_.set_state(rs);
  r.tag("noise");
  r.vec(next.noise_.state(), "noise");
  r.tag("counters");
  next.updates_ = r.i64("counters");
  next.activations_ = r.i64("counters");
  next.fallbacks_ = r.i64("counters");
  if (next.updates_ < 0 || next.activations_ < 0 || next.fallbacks_ < 0) r.fail("counters", "negative counter");
  for (const Adam* a : {&next.actor_opt_, &next.qr_opt_, &next.qc_opt_, &next.refine_opt_})
    if (a->t < 0) r.fail("adam", "negative step count");
  r.tag("obs_stats");
  next.obs_stats_.n = r.i64("obs_stats");
  if (next.obs_stats_.n < 0) r.fail("obs_stats", "negative sample count");
  r.doubles(next.obs_stats_.mean.data(), next.obs_stats_.mean.size(), "obs_stats");
  r.doubles(next.obs_stats_.m2.data(), next.obs_stats_.m2.size(), "obs_stats");
  if (optional_block(r, "cost_normalize", cfg_.cost_normalize, "the cost normaliser's statistics",
                     "the config's cost_normalize needs them", "the config's cost_normalize is off")) {
    next.cost_norm_.n = r.i64("cost_normalize");
    next.cost_norm_.mean = r.f64("cost_normalize");
    next.cost_norm_.m2 = r.f64("cost_normalize");
    if (next.cost_norm_.n < 0 || !(next.cost_norm_.m2 >= 0.0) || !std::isfinite(next.cost_norm_.mean))
      r.fail("cost_normalize", "corrupt cost normaliser state");
  }
  r.tag("replay");
  const int64_t n = r.i64("replay");
  const int64_t head = r.i64("replay");
  if (n < 0 || n > cfg_.replay_capacity || head < 0 || head >= cfg_.replay_capacity)
    r.fail("replay", "stored replay does not fit replay_capacity " + std::to_string(cfg_.replay_capacity));
  if (n > 0) {
    r.floats(next.replay_.obs.data(), n * cfg_.obs_dim, "replay.obs");
    r.floats(next.replay_.act.data(), n * cfg_.act_dim, "replay.act");
    r.floats(next.replay_.next_obs.data(), n * cfg_.obs_dim, "replay.next_obs");
    r.floats(next.replay_.rew.data(), n, "replay.reward");
    r.floats(next.replay_.cost.data(), n, "replay.cost");
    r.floats(next.replay_.done.data(), n, "replay.done");
  }
  next.replay_.restore(static_cast<int>(n), n > 0 ? static_cast<int>(head) : 0);
  r.tag("end");
  if (!r.at_end()) r.fail("end", "trailing bytes after the checkpoint");

  actor_ = next.actor_;
  actor_targ_ = next.actor_targ_;
  qr_ = next.qr_;
  qr_targ_ = next.qr_targ_;
  qc_ = next.qc_;
  qc_targ_ = next.qc_targ_;
  actor_opt_ = next.actor_opt_;
  qr_opt_ = next.qr_opt_;
  qc_opt_ = next.qc_opt_;
  refine_opt_ = next.refine_opt_;
  qr2_ = next.qr2_;
  qr2_targ_ = next.qr2_targ_;
  qr2_opt_ = next.qr2_opt_;
  lagrange_ = next.lagrange_;
  rng_ = next.rng_;
  noise_ = next.noise_;
  updates_ = next.updates_;
  activations_ = next.activations_;
  fallbacks_ = next.fallbacks_;
  obs_stats_ = next.obs_stats_;
  cost_norm_ = next.cost_norm_;
  std::swap(replay_, next.replay_);
}

}  // namespace usc
