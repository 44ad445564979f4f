#include "testbed/core/vector_env.h"

#include <algorithm>

#include "common/error.h"

namespace usc {

VectorEnv::VectorEnv(int num_envs, const Factory& factory, int num_threads, AutoReset mode) : mode_(mode) {
  if (num_envs < 1) throw UscError("VectorEnv: num_envs: must be >= 1");
  if (num_threads < 0) throw UscError("VectorEnv: num_threads: must be >= 0");
  for (int i = 0; i < num_envs; ++i) {
    envs_.push_back(factory(i));
    if (!envs_.back()) throw UscError("VectorEnv: the env factory returned no env for index " + std::to_string(i));
    const EnvSpec& s = envs_.back()->spec();
    if (s.observation_space.size() != spec().observation_space.size() ||
        s.action_space.size() != spec().action_space.size())
      throw UscError("VectorEnv: env " + std::to_string(i) + " (" + s.id + ") has other observation or action sizes than env 0 (" +
                     spec().id + ")");
  }
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  num_threads_ = std::min(num_envs, num_threads == 0 ? hw : num_threads);

  const int obs_dim = spec().observation_space.size();
  obs_.setZero(obs_dim, num_envs);
  final_obs_.setZero(obs_dim, num_envs);
  rewards_.setZero(num_envs);
  costs_.setZero(num_envs);
  terminated_.assign(num_envs, 0);
  truncated_.assign(num_envs, 0);
  pending_reset_.assign(num_envs, 0);
  infos_.assign(num_envs, Info{});
  reset_infos_.assign(num_envs, Info{});
  errors_.assign(num_envs, nullptr);

  for (int w = 1; w < num_threads_; ++w) threads_.emplace_back([this, w] { worker_loop(w); });
}

VectorEnv::~VectorEnv() {
  if (!threads_.empty()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = Job::Stop;
      ++generation_;
    }
    start_cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
}

void VectorEnv::worker_loop(int worker) {
  uint64_t seen = 0;
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return generation_ != seen; });
      seen = generation_;
      job = job_;
    }
    if (job == Job::Stop) return;
    run(job, worker);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--busy_ == 0) done_cv_.notify_one();
    }
  }
}

void VectorEnv::dispatch(Job job) {
  if (!threads_.empty()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = job;
      busy_ = num_threads_ - 1;
      ++generation_;
    }
    start_cv_.notify_all();
  }
  run(job, 0);
  if (!threads_.empty()) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_cv_.wait(lock, [&] { return busy_ == 0; });
  }
  for (auto& e : errors_) {
    if (e) {
      std::exception_ptr first = e;
      for (auto& x : errors_) x = nullptr;
      std::rethrow_exception(first);
    }
  }
}

void VectorEnv::run(Job job, int worker) {
  for (int i = worker; i < num_envs(); i += num_threads_) {
    try {
      if (job == Job::Reset) reset_one(i, seed_ ? std::optional<uint64_t>(*seed_ + i) : std::nullopt);
      else if (job == Job::Step) step_one(i);
    } catch (...) {
      errors_[i] = std::current_exception();
    }
  }
}

void VectorEnv::reset_one(int i, std::optional<uint64_t> seed) {
  const ResetResult& r = envs_[i]->reset(seed);
  obs_.col(i) = r.obs;
  reset_infos_[i] = r.info;
  pending_reset_[i] = 0;
}

void VectorEnv::step_one(int i) {
  if (pending_reset_[i]) {   // NextStep mode: this call only resets env i
    reset_one(i, std::nullopt);
    rewards_[i] = 0.0;
    costs_[i] = 0.0;
    terminated_[i] = truncated_[i] = 0;
    infos_[i] = Info{};
    return;
  }
  const StepResult& r = envs_[i]->step(actions_->col(i));
  obs_.col(i) = r.obs;
  rewards_[i] = r.reward;
  costs_[i] = r.cost;
  terminated_[i] = r.terminated;
  truncated_[i] = r.truncated;
  infos_[i] = r.info;
  if (!(r.terminated || r.truncated)) return;
  if (mode_ == AutoReset::SameStep) {
    final_obs_.col(i) = r.obs;
    reset_one(i, std::nullopt);
  } else if (mode_ == AutoReset::NextStep) {
    pending_reset_[i] = 1;
  }
}

void VectorEnv::reset(std::optional<uint64_t> seed) {
  seed_ = seed;
  dispatch(Job::Reset);
}

void VectorEnv::reset_env(int i, std::optional<uint64_t> seed) {
  if (i < 0 || i >= num_envs()) throw UscError("VectorEnv: reset_env: index " + std::to_string(i) + " out of range");
  reset_one(i, seed);
}

void VectorEnv::step(const Eigen::Ref<const Eigen::MatrixXd>& actions) {
  if (actions.rows() != spec().action_space.size() || actions.cols() != num_envs())
    throw UscError("VectorEnv: step: actions must be " + std::to_string(spec().action_space.size()) + " x " +
                   std::to_string(num_envs()) + ", got " + std::to_string(actions.rows()) + " x " +
                   std::to_string(actions.cols()));
  actions_ = &actions;
  dispatch(Job::Step);
  actions_ = nullptr;
}

}  // namespace usc
