#pragma once
// The agent interface the training loop (train/) programs against. Eigen only: no env headers.
// Observations and actions are float32 vectors; batches are column-major (one sample per column).
// This header is the contract between agents/ and train/: extend it, but do not change the
// meaning of what is here without updating train/.
#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace usc {

enum class Algo { DDPG, SC, CSC, USC_NR, USC };
Algo parse_algo(const std::string& name);   // "ddpg" | "sc" | "csc" | "usc-nr" | "usc"; UscError otherwise
const char* to_string(Algo a);

struct AgentConfig;   // agents/agent_config.h: every hyper-parameter with its default

// Figures of one update, for metrics.jsonl. NaN where a figure does not apply to the algorithm.
struct UpdateStats {
  double reward_critic_loss = 0.0;
  double cost_critic_loss = 0.0;
  double actor_loss = 0.0;
  double lambda = 0.0;
  double mean_q_cost = 0.0;
  double mean_u = 0.0;                 // usc, usc-nr: mean per-sample uncertainty
  double penalty_term = 0.0;           // csc/usc: the conservative (CQL / logsumexp) term
  double refine_deviation = 0.0;       // usc: trust-region deviation after refinement
  int refined = 0;                     // usc: samples refined in this update
  double refine_gap_before = 0.0;      // usc: mean |target - Q_C| over the refined samples, before
  double refine_gap_after = 0.0;       //      and after the refinement step
  double refine_halvings = 0.0;        // usc: trust-region halvings of the step (0 = the whole step kept)
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual Algo algo() const = 0;
  virtual int obs_dim() const = 0;
  virtual int act_dim() const = 0;

  // Action in [-1,1]^act_dim. explore = training rollout (adds exploration noise; CSC also filters).
  virtual void act(const float* obs, bool explore, float* action) = 0;
  // Uniform random action from the agent's RNG (warm-up steps).
  virtual void random_action(float* action) = 0;
  // Stores one transition in the replay buffer. `terminal` = MDP terminal (not time-limit truncation).
  virtual void store(const float* obs, const float* action, float reward, float cost,
                     const float* next_obs, bool terminal) = 0;
  virtual int replay_size() const = 0;
  // One gradient update (critics, actor, targets; lambda per its own schedule). Needs replay_size() >= batch.
  virtual UpdateStats update() = 0;
  // Called by the training loop at every episode end with the episode's cost (lambda's window).
  virtual void end_episode(double episode_cost) = 0;
  // Called by the training loop after each test round with every test episode's cost, in order (the
  // policy without exploration noise). Agents whose lambda reads the test rounds (agent.lambda.signal:
  // test) feed these to it instead of the training episodes; the others ignore them.
  virtual void end_test_episode(double episode_cost) { (void)episode_cost; }
  // Called at every episode start (resets OU noise).
  virtual void begin_episode() = 0;
  virtual double lambda() const = 0;
  // CSC: number of filter activations (rejections) and fallbacks since construction.
  virtual int64_t filter_activations() const { return 0; }
  virtual int64_t filter_fallbacks() const { return 0; }

  // Critic values for a batch (obs: obs_dim x N, act: act_dim x N) into out (N).
  virtual void cost_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out) = 0;
  virtual void reward_values(const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out) = 0;
  // Deterministic policy actions for a batch (act: act_dim x N).
  virtual void policy_actions(const Eigen::MatrixXf& obs, Eigen::MatrixXf& act) = 0;

  // Whole agent state (networks, optimisers, lambda, RNG, counters; replay when with_replay),
  // written atomically. load() throws UscError naming the file on a shape mismatch or corruption.
  virtual void save(const std::string& path, bool with_replay) const = 0;
  virtual void load(const std::string& path) = 0;
  // Hash of all network parameters (determinism tests).
  virtual uint64_t parameter_hash() const = 0;
};

std::unique_ptr<Agent> make_agent(const AgentConfig& config, uint64_t seed);

}  // namespace usc
