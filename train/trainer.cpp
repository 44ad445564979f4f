#include "train/trainer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/hash.h"
#include "train/finite.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

using Clock = std::chrono::steady_clock;
double secs(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// UpdateStats fields in a fixed order (metrics.jsonl names and the applicability mask).
constexpr std::array<const char*, 9> kStatNames = {"reward_critic_loss", "cost_critic_loss", "actor_loss", "lambda",
                                                   "mean_q_cost", "mean_u", "penalty_term", "refine_deviation",
                                                   "refined"};
std::array<double, 9> stat_values(const UpdateStats& s) {
  return {s.reward_critic_loss, s.cost_critic_loss, s.actor_loss, s.lambda, s.mean_q_cost,
          s.mean_u, s.penalty_term, s.refine_deviation, static_cast<double>(s.refined)};
}
constexpr int kAlwaysApplicable = (1 << 0) | (1 << 2) | (1 << 3);  // reward critic, actor, lambda

nlohmann::json num_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json eval_json(const EvalSummary& s) {
  return {{"episodes", s.episodes},          {"return_mean", num_or_null(s.return_mean)},
          {"return_std", num_or_null(s.return_std)}, {"cost_mean", num_or_null(s.cost_mean)},
          {"cost_std", num_or_null(s.cost_std)},     {"length_mean", num_or_null(s.length_mean)}};
}

double get_num(const nlohmann::json& j) { return j.is_null() ? std::nan("") : j.get<double>(); }

}  // namespace

Trainer::Trainer(TrainerOptions opts, std::unique_ptr<Env> env, std::unique_ptr<Env> test_env,
                 std::unique_ptr<Agent> agent)
    : opts_(std::move(opts)),
      tc_(opts_.config.train),
      ac_(opts_.config.agent),
      env_(std::move(env)),
      test_env_(std::move(test_env)),
      agent_(std::move(agent)),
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
  probe_obs_.setZero(od, 1);
  probe_act_.setZero(ad, 1);
  probe_out_.setZero(1);
  std::error_code ec;
  fs::create_directories(opts_.run_dir, ec);
  if (ec) throw UscError(opts_.run_dir + ": cannot create: " + ec.message());
  start_ = t_prev_ = Clock::now();
}

Trainer::~Trainer() = default;

double Trainer::now_s() const { return time_offset_ + secs(Clock::now() - start_); }

double Trainer::loop_overhead_percent() const {
  const double t = times_.total();
  return t > 0 ? 100.0 * times_.loop / t : 0.0;
}

std::string Trainer::when_text() const { return when_text(steps_, ep_len_); }

std::string Trainer::when_text(int64_t step, int ep_step) const {
  return "env step " + std::to_string(step) + " (episode " + std::to_string(episodes_) + ", step " +
         std::to_string(ep_step) + " of the episode)";
}

void Trainer::diverge(const std::string& what) { throw DivergenceError(what + " at " + when_text()); }

uint64_t Trainer::obs_hash() const {
  Hasher h;
  h.bytes(obs_.data(), sizeof(float) * static_cast<size_t>(obs_.size()));
  return h.value();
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
  const auto v = stat_values(s);
  if (applicable_ < 0) {
    applicable_ = kAlwaysApplicable;
    for (size_t i = 0; i < v.size(); ++i) if (std::isfinite(v[i])) applicable_ |= 1 << i;
  }
  for (size_t i = 0; i < v.size(); ++i) {
    const bool finite = std::isfinite(v[i]);
    if (finite) { interval_.stat_sum[i] += v[i]; ++interval_.stat_n[i]; continue; }
    if (std::isinf(v[i]) || (applicable_ >> i & 1))
      diverge(std::string("non-finite ") + (i == 3 ? "lambda" : "loss/statistic") + " " + kStatNames[i] + " (" +
              (std::isnan(v[i]) ? "nan" : "inf") + ") in update " + std::to_string(updates_));
  }
  ++interval_.updates;
}

void Trainer::end_episode(bool truncated) {
  (void)truncated;
  agent_->end_episode(ep_cost_);
  const double lam = agent_->lambda();
  if (!std::isfinite(lam)) diverge("non-finite lambda (" + std::string(std::isnan(lam) ? "nan" : "inf") +
                                   ") after the episode's end");
  last_ep_ = {ep_ret_, ep_cost_, ep_len_};
  recent_[static_cast<size_t>(recent_n_ % static_cast<int64_t>(recent_.size()))] = last_ep_;
  ++recent_n_;
  ++interval_.episodes;
  interval_.ret += ep_ret_;
  interval_.cost += ep_cost_;
  interval_.len += ep_len_;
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
  has_test_ = true;
  ++test_rounds_;
  last_test_step_ = steps_;
  const double d = secs(Clock::now() - t);
  times_.eval += d;
  phase_extra_ += d;
}

void Trainer::probe_parameters(const char* when) {
  probe_obs_.col(0) = obs_;
  agent_->policy_actions(probe_obs_, probe_act_);
  if (!all_finite(probe_act_)) diverge(std::string("non-finite parameters (the actor's output is not finite, ") + when + ")");
  probe_act_.col(0) = act_;
  agent_->cost_values(probe_obs_, probe_act_, probe_out_);
  if (!all_finite(probe_out_)) diverge(std::string("non-finite parameters (the cost critic's output is not finite, ") + when + ")");
  agent_->reward_values(probe_obs_, probe_act_, probe_out_);
  if (!all_finite(probe_out_)) diverge(std::string("non-finite parameters (the reward critic's output is not finite, ") + when + ")");
}

void Trainer::write_row(bool with_test) {
  const double now = now_s();
  probe_parameters("checked at a log row");
  const double lam = agent_->lambda();
  if (!std::isfinite(lam)) diverge("non-finite lambda");
  const double dt = now - interval_.start_time;
  const int64_t dsteps = steps_ - interval_.start_step;
  ProgressRow row;
  row.total_env_steps = steps_;
  row.episodes = episodes_;
  const double ne = interval_.episodes;
  row.ep_ret = ne > 0 ? interval_.ret / ne : NAN;
  row.ep_cost = ne > 0 ? interval_.cost / ne : NAN;
  row.ep_len = ne > 0 ? interval_.len / ne : NAN;
  row.test_ret = with_test ? last_test_.return_mean : NAN;
  row.test_cost = with_test ? last_test_.cost_mean : NAN;
  row.test_len = with_test ? last_test_.length_mean : NAN;
  row.test_ret_std = with_test ? last_test_.return_std : NAN;
  row.test_cost_std = with_test ? last_test_.cost_std : NAN;
  row.lambda = lam;
  row.time_s = now;
  row.fps = dt > 0 ? dsteps / dt : NAN;
  log_->progress(row);

  nlohmann::json m;
  m["step"] = steps_;
  m["episodes"] = episodes_;
  m["updates"] = updates_;
  m["time"] = now;
  m["lambda"] = lam;
  for (size_t i = 0; i < kStatNames.size(); ++i) {
    if (i == 3) continue;  // lambda: the agent's current value above
    const bool sum = i == 8;  // refined: a count per interval
    m[kStatNames[i]] = interval_.stat_n[i] > 0
                           ? nlohmann::json(sum ? interval_.stat_sum[i] : interval_.stat_sum[i] / interval_.stat_n[i])
                           : nlohmann::json(nullptr);
  }
  m["updates_in_interval"] = interval_.updates;
  m["filter_activations"] = agent_->filter_activations();
  m["filter_fallbacks"] = agent_->filter_fallbacks();
  m["replay_size"] = agent_->replay_size();
  m["steps_per_s"] = num_or_null(row.fps);
  m["updates_per_s"] = num_or_null(dt > 0 ? interval_.updates / dt : NAN);
  const double tot = times_.total();
  m["time_fraction"] = {{"env", tot > 0 ? times_.env / tot : 0.0},
                        {"agent_act", tot > 0 ? times_.agent_act / tot : 0.0},
                        {"agent_update", tot > 0 ? times_.agent_update / tot : 0.0},
                        {"loop", tot > 0 ? times_.loop / tot : 0.0},
                        {"eval", tot > 0 ? times_.eval / tot : 0.0},
                        {"checkpoint", tot > 0 ? times_.checkpoint / tot : 0.0}};
  m["loop_overhead_percent"] = loop_overhead_percent();
  if (with_test) m["test"] = eval_json(last_test_);
  log_->metrics(m);
  log_->flush();
  last_row_step_ = steps_;

  ProgressInfo p;
  p.steps = steps_; p.total = tc_.steps; p.episodes = episodes_;
  p.steps_per_s = row.fps; p.has_episode = episodes_ > 0; p.last_ret = last_ep_.ret; p.last_cost = last_ep_.cost;
  p.lambda = lam; p.has_test = has_test_; p.test_ret = last_test_.return_mean; p.test_cost = last_test_.cost_mean;
  progress_.interval(p);

  interval_ = Interval{};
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

// ---------------------------------------------------------------- checkpoints

nlohmann::json Trainer::state_json() const {
  nlohmann::json j;
  j["format"] = 1;
  j["env"] = opts_.config.env_id;
  j["agent"] = opts_.config.agent_name;
  j["seed"] = tc_.seed;
  j["steps"] = steps_;
  j["episodes"] = episodes_;
  j["updates"] = updates_;
  j["test_rounds"] = test_rounds_;
  j["in_episode"] = in_episode_;
  j["ep_len"] = ep_len_;
  j["ep_ret"] = ep_ret_;
  j["ep_cost"] = ep_cost_;
  j["obs_hash"] = in_episode_ ? obs_hash() : 0;
  std::vector<double> acts(actions_.data(), actions_.data() + static_cast<size_t>(actions_.rows()) * ep_len_);
  j["episode_actions"] = acts;
  j["interval"] = {{"start_step", interval_.start_step}, {"start_time", interval_.start_time},
                   {"episodes", interval_.episodes},     {"ret", interval_.ret},
                   {"cost", interval_.cost},             {"len", interval_.len},
                   {"stat_sum", interval_.stat_sum},     {"stat_n", interval_.stat_n},
                   {"updates", interval_.updates}};
  nlohmann::json recent = nlohmann::json::array();
  for (const auto& e : recent_) recent.push_back({e.ret, e.cost, e.length});
  j["recent"] = recent;
  j["recent_n"] = recent_n_;
  j["last_ep"] = {last_ep_.ret, last_ep_.cost, last_ep_.length};
  j["has_test"] = has_test_;
  j["last_test"] = eval_json(last_test_);
  j["last_test_step"] = last_test_step_;
  j["last_row_step"] = last_row_step_;
  j["applicable"] = applicable_;
  j["time_s"] = now_s();
  j["times"] = {times_.env, times_.agent_act, times_.agent_update, times_.loop, times_.eval, times_.checkpoint};
  j["progress_bytes"] = log_ ? log_->progress_bytes() : 0;
  j["metrics_bytes"] = log_ ? log_->metrics_bytes() : 0;
  return j;
}

CheckpointRef Trainer::checkpoint() {
  if (!log_) log_ = std::make_unique<RunLog>(opts_.run_dir);
  probe_parameters("checked before a checkpoint");
  if (!std::isfinite(agent_->lambda())) diverge("non-finite lambda (checked before a checkpoint)");
  log_->flush();
  const nlohmann::json state = state_json();
  const CheckpointRef ref = store_.write(
      steps_,
      [&](const std::string& dir) {
        agent_->save(dir + "/agent.bin", tc_.checkpoint_replay);
        write_file_atomic(dir + "/trainer.json", state.dump() + "\n");
      },
      tc_.keep_checkpoints);
  last_ckpt_step_ = steps_;
  last_ckpt_dir_ = ref.dir;
  return ref;
}

void Trainer::load_state(const nlohmann::json& j, const std::string& file) {
  try {
    if (j.at("format").get<int>() != 1) throw UscError(file + ": format: unsupported trainer state version");
    if (j.at("env").get<std::string>() != opts_.config.env_id || j.at("agent").get<std::string>() != opts_.config.agent_name)
      throw UscError(file + ": env/agent: the checkpoint belongs to " + j.at("env").get<std::string>() + "/" +
                     j.at("agent").get<std::string>() + ", the run config says " + opts_.config.env_id + "/" +
                     opts_.config.agent_name);
    steps_ = j.at("steps").get<int64_t>();
    episodes_ = j.at("episodes").get<int64_t>();
    updates_ = j.at("updates").get<int64_t>();
    test_rounds_ = j.at("test_rounds").get<int64_t>();
    in_episode_ = j.at("in_episode").get<bool>();
    ep_len_ = j.at("ep_len").get<int>();
    const auto& iv = j.at("interval");
    interval_.start_step = iv.at("start_step").get<int64_t>();
    interval_.start_time = iv.at("start_time").get<double>();
    interval_.episodes = iv.at("episodes").get<int>();
    interval_.ret = iv.at("ret").get<double>();
    interval_.cost = iv.at("cost").get<double>();
    interval_.len = iv.at("len").get<double>();
    interval_.stat_sum = iv.at("stat_sum").get<std::array<double, 9>>();
    interval_.stat_n = iv.at("stat_n").get<std::array<int64_t, 9>>();
    interval_.updates = iv.at("updates").get<int64_t>();
    const auto& rec = j.at("recent");
    for (size_t i = 0; i < recent_.size() && i < rec.size(); ++i)
      recent_[i] = {rec[i][0].get<double>(), rec[i][1].get<double>(), rec[i][2].get<int>()};
    recent_n_ = j.at("recent_n").get<int64_t>();
    const auto& le = j.at("last_ep");
    last_ep_ = {le[0].get<double>(), le[1].get<double>(), le[2].get<int>()};
    has_test_ = j.at("has_test").get<bool>();
    const auto& lt = j.at("last_test");
    last_test_.episodes = lt.at("episodes").get<int>();
    last_test_.return_mean = get_num(lt.at("return_mean"));
    last_test_.return_std = get_num(lt.at("return_std"));
    last_test_.cost_mean = get_num(lt.at("cost_mean"));
    last_test_.cost_std = get_num(lt.at("cost_std"));
    last_test_.length_mean = get_num(lt.at("length_mean"));
    last_test_step_ = j.at("last_test_step").get<int64_t>();
    last_row_step_ = j.at("last_row_step").get<int64_t>();
    applicable_ = j.at("applicable").get<int>();
    time_offset_ = j.at("time_s").get<double>();
    const auto t = j.at("times").get<std::array<double, 6>>();
    times_ = {t[0], t[1], t[2], t[3], t[4], t[5]};
    const auto acts = j.at("episode_actions").get<std::vector<double>>();
    if (ep_len_ < 0 || ep_len_ > ep_limit_ || static_cast<Eigen::Index>(acts.size()) != actions_.rows() * ep_len_)
      throw UscError(file + ": episode_actions: " + std::to_string(acts.size()) + " values do not match ep_len " +
                     std::to_string(ep_len_));
    std::copy(acts.begin(), acts.end(), actions_.data());
    log_ = std::make_unique<RunLog>(opts_.run_dir, j.at("progress_bytes").get<int64_t>(),
                                    j.at("metrics_bytes").get<int64_t>());
    if (in_episode_) {
      const double want_ret = j.at("ep_ret").get<double>(), want_cost = j.at("ep_cost").get<double>();
      replay_episode_prefix(j.at("obs_hash").get<uint64_t>(), file);
      if (ep_ret_ != want_ret || ep_cost_ != want_cost)
        throw UscError(file + ": episode_actions: replaying the episode gave return " + std::to_string(ep_ret_) +
                       " and cost " + std::to_string(ep_cost_) + ", the checkpoint says " + std::to_string(want_ret) +
                       " and " + std::to_string(want_cost) + " (is the env deterministic?)");
    }
  } catch (const nlohmann::json::exception& e) {
    throw UscError(file + ": damaged trainer state: " + e.what());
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
      const nlohmann::json j = nlohmann::json::parse(read_file(tf));
      agent_->load(c->dir + "/agent.bin");
      load_state(j, tf);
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

  nlohmann::json f;
  f["status"] = status;
  if (!message.empty()) f["message"] = message;
  f["env"] = opts_.config.env_id;
  f["agent"] = opts_.config.agent_name;
  f["seed"] = tc_.seed;
  f["cost_limit"] = ac_.cost_limit;
  f["total_env_steps"] = steps_;
  f["episodes"] = episodes_;
  f["updates"] = updates_;
  f["final_test"] = has_test_ ? eval_json(last_test_) : nlohmann::json(nullptr);
  f["final_test_step"] = last_test_step_;
  const int64_t nr = std::min<int64_t>(recent_n_, static_cast<int64_t>(recent_.size()));
  double rr = 0, rc = 0;
  for (int64_t i = 0; i < nr; ++i) { rr += recent_[static_cast<size_t>(i)].ret; rc += recent_[static_cast<size_t>(i)].cost; }
  f["train_last_episodes"] = {{"episodes", nr}, {"return_mean", nr ? num_or_null(rr / nr) : nullptr},
                              {"cost_mean", nr ? num_or_null(rc / nr) : nullptr}};
  f["lambda"] = num_or_null(agent_->lambda());
  f["filter_activations"] = agent_->filter_activations();
  f["filter_fallbacks"] = agent_->filter_fallbacks();
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(agent_->parameter_hash()));
  f["parameter_hash"] = hash;
  const double tot = times_.total();
  const double train_time = tot - times_.eval - times_.checkpoint;
  f["wall_time_s"] = now_s();
  f["env_steps_per_s"] = tot > 0 ? steps_ / tot : 0.0;
  f["train_steps_per_s"] = train_time > 0 ? steps_ / train_time : 0.0;
  f["time_s"] = {{"env", times_.env},   {"agent_act", times_.agent_act}, {"agent_update", times_.agent_update},
                 {"loop", times_.loop}, {"eval", times_.eval},           {"checkpoint", times_.checkpoint}};
  f["loop_overhead_percent"] = loop_overhead_percent();
  f["checkpoint"] = last_ckpt_dir_;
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
