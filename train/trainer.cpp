#include "train/trainer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "train/finite.h"
#include "train/final_json.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

using Clock = std::chrono::steady_clock;
double secs(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

Trainer::Trainer(TrainerOptions opts, std::unique_ptr<Env> env, std::unique_ptr<Env> test_env,
                 std::unique_ptr<Agent> agent)
    : opts_(std::move(opts)),
      tc_(opts_.config.train),
      ac_(opts_.config.agent),
      env_(std::move(env)),
      test_env_(std::move(test_env)),
      agent_(std::move(agent)),
      guard_(agent_->obs_dim(), agent_->act_dim()),
      store_(opts_.run_dir),
      progress_(opts_.config.train.progress, opts_.progress_out),
      evaluator_(opts_.config.agent.obs_dim, opts_.config.agent.act_dim, opts_.config.train.eval_episodes),
      seed_(static_cast<uint64_t>(opts_.config.train.seed)) {
  if (!opts_.warn) opts_.warn = [](const std::string& m) { std::cerr << "usc: warning: " << m << "\n"; };
  const EnvSpec& spec = env_->spec();
  const int od = spec.observation_space.size(), ad = spec.action_space.size();
  if (od != agent_->obs_dim() || ad != agent_->act_dim())
    throw UscError("env " + spec.id + " has obs " + std::to_string(od) + " / act " + std::to_string(ad) +
                   " but the agent expects " + std::to_string(agent_->obs_dim()) + " / " +
                   std::to_string(agent_->act_dim()));
  ep_limit_ = spec.max_episode_steps > 0 ? spec.max_episode_steps : 1000;
  if (tc_.max_episode_steps > 0) ep_limit_ = std::min(ep_limit_, tc_.max_episode_steps);
  obs_.setZero(od);
  next_obs_.setZero(od);
  act_.setZero(ad);
  act_d_.setZero(ad);
  actions_.setZero(ad, ep_limit_);
  // The run folder is made by its owner (prepare_new_run_dir, or the folder a resume continues), not here.
  std::error_code ec;
  if (!fs::is_directory(opts_.run_dir, ec))
    throw UscError(opts_.run_dir + ": no such run folder (train_new_run or prepare_new_run_dir makes it)");
  start_ = t_prev_ = Clock::now();
}

Trainer::~Trainer() = default;

double Trainer::now_s() const { return time_offset_ + secs(Clock::now() - start_); }

std::string Trainer::when_text() const { return when_text(steps_, ep_len_); }

std::string Trainer::when_text(int64_t step, int ep_step) const {
  return "env step " + std::to_string(step) + " (episode " + std::to_string(episodes_) + ", step " +
         std::to_string(ep_step) + " of the episode)";
}

void Trainer::diverge(const std::string& what) { throw DivergenceError(what + " at " + when_text()); }

void Trainer::check_lambda(const char* when) {
  const double lam = agent_->lambda();
  if (!std::isfinite(lam))
    diverge("non-finite lambda (" + std::string(std::isnan(lam) ? "nan" : "inf") + ") " + when);
}

// ---------------------------------------------------------------- the loop

void Trainer::start_episode() {
  const ResetResult& r = env_->reset(episode_seed(seed_, kTrainEpisodes, static_cast<uint64_t>(episodes_)));
  obs_ = r.obs.cast<float>();
  if (!all_finite(obs_)) check_finite(obs_, "observation", "reset, " + when_text());
  agent_->begin_episode();
  in_episode_ = true;
  ep_len_ = 0;
  ep_ret_ = ep_cost_ = 0.0;
}

void Trainer::step_once() {
  const auto t0 = Clock::now();
  if (!in_episode_) start_episode();
  const auto t1 = Clock::now();
  if (steps_ < ac_.warmup_steps) agent_->random_action(act_.data());
  else agent_->act(obs_.data(), /*explore=*/true, act_.data());
  const auto t2 = Clock::now();
  if (!all_finite(act_)) check_finite(act_, "action", when_text(steps_ + 1, ep_len_ + 1));
  act_d_ = act_.cast<double>();
  actions_.col(ep_len_) = act_d_;
  const auto t3 = Clock::now();
  const StepResult& r = env_->step(act_d_);
  const auto t4 = Clock::now();
  next_obs_ = r.obs.cast<float>();
  if (!all_finite(next_obs_) || !std::isfinite(r.reward) || !std::isfinite(r.cost)) {
    const std::string when = when_text(steps_ + 1, ep_len_ + 1);
    check_finite(next_obs_, "observation", when);
    check_finite_scalar(r.reward, "reward", when);
    check_finite_scalar(r.cost, "cost", when);
  }
  ++steps_;
  ++ep_len_;
  ep_ret_ += r.reward;
  ep_cost_ += r.cost;
  const bool terminal = r.terminated;
  const bool truncated = !terminal && (r.truncated || ep_len_ >= ep_limit_);
  const auto t5 = Clock::now();
  // Only a true MDP terminal stops bootstrapping; a time-limit cut does not.
  agent_->store(obs_.data(), act_.data(), static_cast<float>(r.reward), static_cast<float>(r.cost),
                next_obs_.data(), terminal);
  if (steps_ >= ac_.update_after && agent_->replay_size() >= ac_.batch) {
    for (int k = 0; k < ac_.updates_per_step; ++k) {
      const UpdateStats s = agent_->update();
      ++updates_;
      check_update(s);
    }
  }
  const auto t6 = Clock::now();
  obs_.swap(next_obs_);
  if (terminal || truncated) end_episode(truncated);
  phase_extra_ = 0.0;
  after_step();
  const auto t7 = Clock::now();
  times_.env += secs((t1 - t0) + (t4 - t3));
  times_.agent_act += secs(t2 - t1);
  times_.agent_update += secs(t6 - t5);
  const double step_total = secs(t7 - t_prev_) - phase_extra_;
  times_.loop += step_total - secs((t1 - t0) + (t4 - t3) + (t2 - t1) + (t6 - t5));
  t_prev_ = t7;
}

void Trainer::check_update(const UpdateStats& s) {
  const UpdateStatValues v = update_stat_values(s);
  const int bad = guard_.first_bad_stat(v);
  if (bad >= 0) diverge(DivergenceGuard::bad_stat_text(bad, v[static_cast<size_t>(bad)], updates_));
  interval_.add_update(v);
}

void Trainer::end_episode(bool truncated) {
  (void)truncated;
  agent_->end_episode(ep_cost_);
  check_lambda("after the episode's end");
  last_ep_ = {ep_ret_, ep_cost_, ep_len_};
  recent_[static_cast<size_t>(recent_n_ % static_cast<int64_t>(recent_.size()))] = last_ep_;
  ++recent_n_;
  interval_.add_episode(last_ep_);
  ++episodes_;
  in_episode_ = false;
}

void Trainer::after_step() {
  if (stop_requested()) return;
  const bool eval_due = tc_.eval_every > 0 && tc_.eval_episodes > 0 && steps_ % tc_.eval_every == 0;
  const bool log_due = steps_ % tc_.log_every == 0;
  const bool ckpt_due = tc_.checkpoint_every > 0 && steps_ % tc_.checkpoint_every == 0;
  if (eval_due) test_round();
  if (log_due || eval_due) write_row(eval_due);
  if (ckpt_due) {
    const auto t = Clock::now();
    checkpoint();
    const double d = secs(Clock::now() - t);
    times_.checkpoint += d;
    phase_extra_ += d;
  }
  if ((steps_ & 63) == 0 && progress_.mode() == ProgressDisplay::Mode::Bar) draw_bar(false);
}

void Trainer::draw_bar(bool force) {
  const double now = now_s();
  if (rate_time_ < 0) { rate_time_ = now; rate_steps_ = steps_; }
  const double window = now - rate_time_;
  if (window >= 2.0) {  // steps/s over the last window of about two seconds
    rate_ = (steps_ - rate_steps_) / window;
    rate_time_ = now;
    rate_steps_ = steps_;
  } else if (rate_ == 0.0 && window > 0.05) {
    rate_ = (steps_ - rate_steps_) / window;  // first estimate before a full window
  }
  ProgressInfo p;
  p.steps = steps_; p.total = tc_.steps; p.episodes = episodes_; p.steps_per_s = rate_;
  p.has_episode = episodes_ > 0; p.last_ret = last_ep_.ret; p.last_cost = last_ep_.cost;
  p.lambda = agent_->lambda();
  progress_.tick(p, now, force);
}

void Trainer::test_round() {
  const auto t = Clock::now();
  last_test_ = evaluator_.run(*test_env_, *agent_, seed_, kTestEpisodes, tc_.eval_episodes, ep_limit_);
  for (int j = 0; j < tc_.eval_episodes; ++j) agent_->end_test_episode(evaluator_.episodes()[static_cast<size_t>(j)].cost);
  check_lambda("after a test round");
  has_test_ = true;
  ++test_rounds_;
  last_test_step_ = steps_;
  const double d = secs(Clock::now() - t);
  times_.eval += d;
  phase_extra_ += d;
}

void Trainer::probe_parameters(const char* when) {
  if (const char* bad = guard_.probe_parameters(*agent_, obs_, act_))
    diverge(std::string("non-finite parameters (") + bad + " is not finite, " + when + ")");
}

void Trainer::write_row(bool with_test) {
  const double now = now_s();
  probe_parameters("checked at a log row");
  const double lam = agent_->lambda();
  if (!std::isfinite(lam)) diverge("non-finite lambda");
  IntervalEnd end;
  end.steps = steps_;
  end.episodes = episodes_;
  end.updates = updates_;
  end.now = now;
  end.lambda = lam;
  end.test = with_test ? &last_test_ : nullptr;
  end.filter_activations = agent_->filter_activations();
  end.filter_fallbacks = agent_->filter_fallbacks();
  end.replay_size = agent_->replay_size();
  end.times = times_;
  const ProgressRow row = progress_row(interval_, end);
  log_->progress(row);
  log_->metrics(metrics_record(interval_, end));
  log_->flush();
  last_row_step_ = steps_;

  ProgressInfo p;
  p.steps = steps_; p.total = tc_.steps; p.episodes = episodes_;
  p.steps_per_s = row.fps; p.has_episode = episodes_ > 0; p.last_ret = last_ep_.ret; p.last_cost = last_ep_.cost;
  p.lambda = lam; p.has_test = has_test_; p.test_ret = last_test_.return_mean; p.test_cost = last_test_.cost_mean;
  progress_.interval(p);

  interval_ = LogInterval{};
  interval_.start_step = steps_;
  interval_.start_time = now;
}

void Trainer::run_until(int64_t target) {
  if (!log_) log_ = std::make_unique<RunLog>(opts_.run_dir);
  if (interval_.start_step == 0 && steps_ == 0) interval_.start_time = now_s();
  t_prev_ = Clock::now();
  rate_time_ = -1.0;
  rate_ = 0.0;
  while (steps_ < target && !stop_requested()) step_once();
}

// ---------------------------------------------------------------- the whole run

nlohmann::json Trainer::finish(const std::string& status, const std::string& message) {
  if (!log_) log_ = std::make_unique<RunLog>(opts_.run_dir);
  const bool completed = status == "completed";
  if (completed) {
    if (tc_.eval_episodes > 0 && last_test_step_ != steps_) test_round();
    if (last_row_step_ != steps_) write_row(last_test_step_ == steps_);
  }
  if (status != "diverged" && last_ckpt_step_ != steps_) {
    const auto t = Clock::now();
    checkpoint();
    times_.checkpoint += secs(Clock::now() - t);
  }
  if (completed) agent_->save(opts_.run_dir + "/agent.bin", /*with_replay=*/false);
  if (progress_.mode() == ProgressDisplay::Mode::Bar) draw_bar(true);
  progress_.finish("");

  RunEnd end;
  end.status = status;
  end.message = message;
  end.cost_limit = ac_.cost_limit;
  end.lambda = agent_->lambda();
  end.filter_activations = agent_->filter_activations();
  end.filter_fallbacks = agent_->filter_fallbacks();
  end.parameter_hash = agent_->parameter_hash();
  end.checkpoint = last_ckpt_dir_;
  const nlohmann::json f = final_json(state(), end);
  write_file_atomic(opts_.run_dir + "/final.json", f.dump(2) + "\n");
  return f;
}

nlohmann::json Trainer::run() {
  try {
    // A checkpoint at step 0: a run killed before its first periodic checkpoint can still resume.
    if (steps_ == 0 && last_ckpt_step_ < 0) {
      if (!log_) log_ = std::make_unique<RunLog>(opts_.run_dir);
      const auto t = Clock::now();
      checkpoint();
      times_.checkpoint += secs(Clock::now() - t);
    }
    run_until(tc_.steps);
    if (stop_requested()) {
      const auto c = checkpoint();
      finish("interrupted", "stopped at env step " + std::to_string(steps_));
      throw UscError("interrupted at env step " + std::to_string(steps_) + "; checkpoint " + c.dir +
                     " written; continue with: usc resume --run " + opts_.run_dir);
    }
    return finish();
  } catch (const DivergenceError& e) {
    const std::string kept = last_ckpt_dir_.empty()
                                 ? std::string("no checkpoint was written before it")
                                 : "last good checkpoint kept: " + last_ckpt_dir_ + " (env step " +
                                       std::to_string(last_ckpt_step_) + ")";
    const std::string msg = std::string(e.what()) + "; run stopped; " + kept;
    try { finish("diverged", msg); } catch (...) {}
    throw DivergenceError(msg);
  }
}

}  // namespace usc
