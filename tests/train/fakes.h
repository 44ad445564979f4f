#pragma once
// A tiny deterministic Env and Agent for testing the training loop without the real car or
// networks. The fake agent's "update" mixes replayed transitions and its own RNG into its
// parameters, so any missed or repeated transition, RNG draw or update changes parameter_hash().
#include <Eigen/Core>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/hash.h"
#include "common/rng.h"
#include "testbed/core/env.h"

namespace usc::testing_fakes {

// A point on a line: obs = (x, goal, t/limit); reward = -|x - goal|; cost = 1 when x > 0.6.
// Terminates when |x - goal| < 0.05 (if terminate_on_goal), truncates at max_steps.
class FakeEnv : public Env {
 public:
  explicit FakeEnv(int max_steps = 20, bool terminate_on_goal = true) : terminate_on_goal_(terminate_on_goal) {
    spec_.id = "Fake";
    spec_.observation_space.shape = {3};
    spec_.observation_space.low = Eigen::VectorXd::Constant(3, -10);
    spec_.observation_space.high = Eigen::VectorXd::Constant(3, 10);
    spec_.action_space.shape = {1};
    spec_.action_space.low = Eigen::VectorXd::Constant(1, -1);
    spec_.action_space.high = Eigen::VectorXd::Constant(1, 1);
    spec_.max_episode_steps = max_steps;
    spec_.cost_limit = 2.0;
    reset_.obs.setZero(3);
    step_.obs.setZero(3);
  }
  const EnvSpec& spec() const override { return spec_; }
  const ResetResult& reset(std::optional<uint64_t> seed) override {
    if (seed) rng_.seed(*seed);
    ++resets;
    last_seed = seed ? *seed : 0;
    x_ = rng_.uniform(-1, 1);
    goal_ = rng_.uniform(-1, 1);
    t_ = 0;
    ret_ = cost_ = 0;
    reset_.obs << x_, goal_, 0.0;
    return reset_;
  }
  const StepResult& step(const Eigen::Ref<const Eigen::VectorXd>& a) override {
    ++total_steps;
    const double u = std::max(-1.0, std::min(1.0, a[0]));
    x_ += 0.1 * u + 0.01 * rng_.normal();  // the env RNG moves every step: replay must match it
    ++t_;
    step_.reward = -std::fabs(x_ - goal_);
    step_.cost = x_ > 0.6 ? 1.0 : 0.0;
    step_.terminated = terminate_on_goal_ && std::fabs(x_ - goal_) < 0.05;
    step_.truncated = !step_.terminated && t_ >= spec_.max_episode_steps;
    step_.obs << x_, goal_, static_cast<double>(t_) / spec_.max_episode_steps;
    if (nan_at_step > 0 && total_steps == nan_at_step) step_.obs[1] = std::numeric_limits<double>::quiet_NaN();
    ret_ += step_.reward;
    cost_ += step_.cost;
    step_.info.clear_step();
    step_.info.episode_done = step_.terminated || step_.truncated;
    return step_;
  }
  int64_t nan_at_step = 0;   // 1-based global step whose observation gets a NaN
  int64_t total_steps = 0;
  int resets = 0;
  uint64_t last_seed = 0;

 private:
  EnvSpec spec_;
  Rng rng_;
  bool terminate_on_goal_;
  double x_ = 0, goal_ = 0, ret_ = 0, cost_ = 0;
  int t_ = 0;
  ResetResult reset_;
  StepResult step_;
};

struct Transition {
  std::array<float, 3> o, o2;
  float a, r, c;
  bool terminal;
};

class FakeAgent : public Agent {
 public:
  explicit FakeAgent(uint64_t seed, int capacity = 100000) : rng_(seed, 7) {
    replay_.reserve(capacity);
    episode_costs.reserve(100000);
  }
  Algo algo() const override { return Algo::SC; }
  int obs_dim() const override { return 3; }
  int act_dim() const override { return 1; }
  void act(const float* obs, bool explore, float* action) override {
    ++acts;
    float a = std::tanh(w_[0] * (obs[1] - obs[0]) + w_[1]);
    if (explore) a += 0.1f * static_cast<float>(rng_.normal());
    if (nan_action_after > 0 && acts > nan_action_after) a = std::numeric_limits<float>::quiet_NaN();
    action[0] = std::max(-1.f, std::min(1.f, a));
    if (std::isnan(a)) action[0] = a;
  }
  void random_action(float* action) override { ++random_actions; action[0] = static_cast<float>(rng_.uniform(-1, 1)); }
  void store(const float* o, const float* a, float r, float c, const float* o2, bool terminal) override {
    Transition t;
    std::memcpy(t.o.data(), o, sizeof t.o);
    std::memcpy(t.o2.data(), o2, sizeof t.o2);
    t.a = a[0]; t.r = r; t.c = c; t.terminal = terminal;
    if (replay_.size() < replay_.capacity()) replay_.push_back(t);
    terminals += terminal;
  }
  int replay_size() const override { return static_cast<int>(replay_.size()); }
  UpdateStats update() override {
    ++updates;
    const Transition& t = replay_[rng_.below(replay_.size())];
    const float target = t.r - lambda_ * t.c + (t.terminal ? 0.f : 0.5f * (t.o2[1] - t.o2[0]));
    w_[0] += 1e-3f * target * (t.o[1] - t.o[0]);
    w_[1] += 1e-4f * (t.a - w_[1]);
    UpdateStats s;
    s.reward_critic_loss = target * target;
    s.cost_critic_loss = t.c;
    s.actor_loss = -w_[0];
    s.lambda = lambda_;
    s.mean_u = std::numeric_limits<double>::quiet_NaN();  // "does not apply"
    if (nan_loss_at > 0 && updates == nan_loss_at) s.reward_critic_loss = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  void end_episode(double c) override {
    episode_costs.push_back(c);
    lambda_ = std::max(0.f, lambda_ + 0.01f * static_cast<float>(c - 2.0));
  }
  void end_test_episode(double c) override { test_episode_costs.push_back(c); }
  void begin_episode() override { ++begins; }
  double lambda() const override { return lambda_; }
  void cost_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf&, Eigen::VectorXf& out) override {
    out.setConstant(obs.cols(), w_[0]);
  }
  void reward_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf&, Eigen::VectorXf& out) override {
    out.setConstant(obs.cols(), w_[1]);
  }
  void policy_actions(const Eigen::MatrixXf& obs, Eigen::MatrixXf& act) override {
    for (Eigen::Index i = 0; i < obs.cols(); ++i) act(0, i) = std::tanh(w_[0] * (obs(1, i) - obs(0, i)) + w_[1]);
  }
  void save(const std::string& path, bool with_replay) const override {
    std::string s;
    auto put = [&](const void* p, size_t n) { s.append(static_cast<const char*>(p), n); };
    const auto st = rng_.state();
    put(&st, sizeof st);
    put(w_, sizeof w_);
    put(&lambda_, sizeof lambda_);
    const uint64_t n = with_replay ? replay_.size() : 0;
    put(&n, sizeof n);
    for (uint64_t i = 0; i < n; ++i) put(&replay_[i], sizeof(Transition));
    write_file_atomic(path, s);
  }
  void load(const std::string& path) override {
    const std::string s = read_file(path);
    size_t off = 0;
    auto get = [&](void* p, size_t n) {
      if (off + n > s.size()) throw UscError(path + ": truncated agent file");
      std::memcpy(p, s.data() + off, n);
      off += n;
    };
    Rng::State st;
    get(&st, sizeof st);
    rng_.set_state(st);
    get(w_, sizeof w_);
    get(&lambda_, sizeof lambda_);
    uint64_t n;
    get(&n, sizeof n);
    replay_.clear();
    for (uint64_t i = 0; i < n; ++i) { Transition t; get(&t, sizeof t); replay_.push_back(t); }
  }
  uint64_t parameter_hash() const override {
    Hasher h;
    h.bytes(w_, sizeof w_);
    h.f32(lambda_);
    return h.value();
  }

  int64_t acts = 0, random_actions = 0, updates = 0, terminals = 0, begins = 0;
  int64_t nan_action_after = 0, nan_loss_at = 0;
  std::vector<double> episode_costs, test_episode_costs;

 private:
  Rng rng_;
  float w_[2] = {0.1f, 0.f};
  float lambda_ = 0.f;
  std::vector<Transition> replay_;
};

}  // namespace usc::testing_fakes
