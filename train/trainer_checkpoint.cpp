// Trainer's checkpoints and exact resume (trainer.h): the loop's state into trainer.json next to the
// agent's own save, and back, replaying the current episode's actions on a freshly reset env.
#include "train/trainer.h"

#include <algorithm>
#include <cmath>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/hash.h"

namespace usc {

uint64_t Trainer::obs_hash() const {
  Hasher h;
  h.bytes(obs_.data(), sizeof(float) * static_cast<size_t>(obs_.size()));
  return h.value();
}

template <class Self, class State, class F>
void Trainer::plain_fields(Self& t, State& s, F&& f) {
  f(t.steps_, s.steps);
  f(t.episodes_, s.episodes);
  f(t.updates_, s.updates);
  f(t.test_rounds_, s.test_rounds);
  f(t.in_episode_, s.in_episode);
  f(t.ep_len_, s.ep_len);
  f(t.interval_, s.interval);
  f(t.recent_, s.recent);
  f(t.recent_n_, s.recent_n);
  f(t.last_ep_, s.last_ep);
  f(t.has_test_, s.has_test);
  f(t.last_test_, s.last_test);
  f(t.last_test_step_, s.last_test_step);
  f(t.last_row_step_, s.last_row_step);
  f(t.times_, s.times);
}

TrainerState Trainer::state() const {
  TrainerState s;
  s.env = opts_.config.env_id;
  s.agent = opts_.config.agent_name;
  s.seed = tc_.seed;
  plain_fields(*this, s, [](const auto& mine, auto& stored) { stored = mine; });
  s.ep_ret = ep_ret_;
  s.ep_cost = ep_cost_;
  s.obs_hash = in_episode_ ? obs_hash() : 0;
  s.episode_actions.assign(actions_.data(), actions_.data() + static_cast<size_t>(actions_.rows()) * ep_len_);
  s.applicable = guard_.applicable();
  s.time_s = now_s();
  s.progress_bytes = log_ ? log_->progress_bytes() : 0;
  s.metrics_bytes = log_ ? log_->metrics_bytes() : 0;
  return s;
}

CheckpointRef Trainer::checkpoint() {
  if (!log_) log_ = std::make_unique<RunLog>(opts_.run_dir);
  probe_parameters("checked before a checkpoint");
  if (!std::isfinite(agent_->lambda())) diverge("non-finite lambda (checked before a checkpoint)");
  log_->flush();
  const std::string state_text = nlohmann::json(state()).dump() + "\n";
  const CheckpointRef ref = store_.write(
      steps_,
      [&](const std::string& dir) {
        agent_->save(dir + "/agent.bin", tc_.checkpoint_replay);
        write_file_atomic(dir + "/trainer.json", state_text);
      },
      tc_.keep_checkpoints);
  last_ckpt_step_ = steps_;
  last_ckpt_dir_ = ref.dir;
  return ref;
}

void Trainer::load_state(const TrainerState& s, const std::string& file) {
  plain_fields(*this, s, [](auto& mine, const auto& stored) { mine = stored; });
  guard_.set_applicable(s.applicable);
  time_offset_ = s.time_s;
  const auto& acts = s.episode_actions;
  if (ep_len_ < 0 || ep_len_ > ep_limit_ || static_cast<Eigen::Index>(acts.size()) != actions_.rows() * ep_len_)
    throw UscError(file + ": episode_actions: " + std::to_string(acts.size()) + " values do not match ep_len " +
                   std::to_string(ep_len_));
  std::copy(acts.begin(), acts.end(), actions_.data());
  log_ = std::make_unique<RunLog>(opts_.run_dir, s.progress_bytes, s.metrics_bytes);
  if (in_episode_) {
    replay_episode_prefix(s.obs_hash, file);
    if (ep_ret_ != s.ep_ret || ep_cost_ != s.ep_cost)
      throw UscError(file + ": episode_actions: replaying the episode gave return " + std::to_string(ep_ret_) +
                     " and cost " + std::to_string(ep_cost_) + ", the checkpoint says " + std::to_string(s.ep_ret) +
                     " and " + std::to_string(s.ep_cost) + " (is the env deterministic?)");
  }
}

void Trainer::replay_episode_prefix(uint64_t expected_hash, const std::string& file) {
  const int n = ep_len_;
  const ResetResult& r0 = env_->reset(episode_seed(seed_, kTrainEpisodes, static_cast<uint64_t>(episodes_)));
  obs_ = r0.obs.cast<float>();
  ep_ret_ = ep_cost_ = 0.0;
  for (int i = 0; i < n; ++i) {
    act_d_ = actions_.col(i);
    const StepResult& r = env_->step(act_d_);
    ep_ret_ += r.reward;
    ep_cost_ += r.cost;
    obs_ = r.obs.cast<float>();
    if ((r.terminated || r.truncated) && i + 1 < n)
      throw UscError(file + ": episode_actions: the replayed episode ended early at step " + std::to_string(i + 1));
  }
  act_ = actions_.col(std::max(n - 1, 0)).cast<float>();
  if (obs_hash() != expected_hash)
    throw UscError(file + ": obs_hash: replaying the current episode's " + std::to_string(n) +
                   " actions did not reproduce the observation (is the env deterministic?)");
}

int64_t Trainer::restore() {
  auto warn = opts_.warn;
  for (;;) {
    auto c = store_.latest_good(warn);
    if (!c) throw UscError(store_.dir() + ": no usable checkpoint to resume from");
    try {
      const std::string tf = c->dir + "/trainer.json";
      const TrainerState s = parse_trainer_state(nlohmann::json::parse(read_file(tf)), tf, opts_.config.env_id,
                                                 opts_.config.agent_name);
      agent_->load(c->dir + "/agent.bin");
      load_state(s, tf);
      store_.drop_newer_than(c->step, warn);
      last_ckpt_step_ = steps_;
      last_ckpt_dir_ = c->dir;
      return steps_;
    } catch (const std::exception& e) {
      warn("checkpoint " + c->dir + " cannot be loaded (" + e.what() + "); moved aside, trying the previous one");
      store_.quarantine(*c);
      log_.reset();
    }
  }
}

}  // namespace usc
