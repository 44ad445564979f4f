#pragma once
// A vector of envs stepped in parallel over a small thread pool, for any Env factory.
// Results equal running the envs one after another: env i is only ever touched by one thread per
// call, has its own RNG (seeded seed + i by reset(seed)) and writes only its own column, so the
// thread count and scheduling cannot change any number.
//
// Batches are column-major, one env per column (the agents' convention): actions act_dim x N,
// observations obs_dim x N.
//
// Autoreset modes (what step() does when env i's episode ends):
//   SameStep (default; Gymnasium <= 0.29 and Stable-Baselines3 style): env i is reset inside the
//       same step() call with seed nullopt (continuing its RNG stream). observations().col(i) is
//       the first observation of the new episode; final_observations().col(i) holds the last
//       observation of the finished one (valid only where terminated or truncated is set);
//       reset_infos()[i] is the new episode's reset info. rewards/costs/flags/infos are the
//       finished episode's last step.
//   NextStep (Gymnasium >= 1.0 style): the step that ends the episode returns its last
//       observation normally; the next step() call resets env i instead of stepping it, ignores
//       its action and reports reward 0, cost 0, no flags and a cleared info.
//   Disabled: nothing is reset; call reset_env(i) before stepping env i again (stepping a
//       finished env throws, as Env::step does).
#include <Eigen/Core>

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "testbed/core/env.h"

namespace usc {

enum class AutoReset { SameStep, NextStep, Disabled };

class VectorEnv {
 public:
  using Factory = std::function<std::unique_ptr<Env>(int index)>;

  // num_threads 0: min(num_envs, hardware threads). The calling thread works too, so
  // num_threads 1 runs everything inline. Throws UscError if the factory returns nullptr or the
  // envs disagree on observation or action size.
  VectorEnv(int num_envs, const Factory& factory, int num_threads = 0, AutoReset mode = AutoReset::SameStep);
  ~VectorEnv();
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int num_threads() const { return num_threads_; }
  AutoReset autoreset_mode() const { return mode_; }
  const EnvSpec& spec() const { return envs_[0]->spec(); }
  Env& env(int i) { return *envs_[i]; }

  // Resets every env: env i with seed + i, or all with nullopt (continue each stream).
  void reset(std::optional<uint64_t> seed = std::nullopt);
  // Resets one env (any mode); updates its observation column and reset info.
  void reset_env(int i, std::optional<uint64_t> seed = std::nullopt);
  // actions: act_dim x num_envs. Rethrows the exception of the lowest failing env index.
  void step(const Eigen::Ref<const Eigen::MatrixXd>& actions);

  const Eigen::MatrixXd& observations() const { return obs_; }
  const Eigen::MatrixXd& final_observations() const { return final_obs_; }
  const Eigen::VectorXd& rewards() const { return rewards_; }
  const Eigen::VectorXd& costs() const { return costs_; }
  const std::vector<uint8_t>& terminated() const { return terminated_; }
  const std::vector<uint8_t>& truncated() const { return truncated_; }
  const std::vector<Info>& infos() const { return infos_; }
  const std::vector<Info>& reset_infos() const { return reset_infos_; }

 private:
  enum class Job { None, Reset, Step, Stop };
  void run(Job job, int worker);             // every env with i % num_threads_ == worker
  void reset_one(int i, std::optional<uint64_t> seed);
  void step_one(int i);
  void dispatch(Job job);
  void worker_loop(int worker);

  std::vector<std::unique_ptr<Env>> envs_;
  AutoReset mode_;
  int num_threads_ = 1;
  Eigen::MatrixXd obs_, final_obs_;
  Eigen::VectorXd rewards_, costs_;
  std::vector<uint8_t> terminated_, truncated_, pending_reset_;
  std::vector<Info> infos_, reset_infos_;

  // The current job's inputs.
  const Eigen::Ref<const Eigen::MatrixXd>* actions_ = nullptr;
  std::optional<uint64_t> seed_;
  std::vector<std::exception_ptr> errors_;   // per env, set by the job that failed

  std::vector<std::thread> threads_;         // workers 1..num_threads_-1
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  Job job_ = Job::None;
  uint64_t generation_ = 0;
  int busy_ = 0;
};

}  // namespace usc
