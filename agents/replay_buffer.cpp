#include "agents/replay_buffer.h"

#include "common/error.h"

namespace usc {

void ReplayBuffer::init(int obs_dim, int act_dim, int capacity) {
  if (capacity <= 0) throw UscError("replay_capacity: must be positive");
  capacity_ = capacity;
  size_ = head_ = 0;
  obs.resize(obs_dim, capacity);   // uninitialised on purpose: pages are committed on first write
  act.resize(act_dim, capacity);
  next_obs.resize(obs_dim, capacity);
  rew.resize(capacity);
  cost.resize(capacity);
  done.resize(capacity);
}

void ReplayBuffer::add(const float* o, const float* a, float r, float c, const float* o2, bool terminal) {
  obs.col(head_) = Eigen::Map<const Eigen::VectorXf>(o, obs.rows());
  act.col(head_) = Eigen::Map<const Eigen::VectorXf>(a, act.rows());
  next_obs.col(head_) = Eigen::Map<const Eigen::VectorXf>(o2, next_obs.rows());
  rew(head_) = r;
  cost(head_) = c;
  done(head_) = terminal ? 1.0f : 0.0f;
  head_ = (head_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
}

void ReplayBuffer::prepare_batch(Batch& b, int n) const {
  if (b.obs.cols() == n && b.obs.rows() == obs.rows() && b.act.rows() == act.rows()) return;
  b.obs.resize(obs.rows(), n);
  b.act.resize(act.rows(), n);
  b.next_obs.resize(obs.rows(), n);
  b.rew.resize(n);
  b.cost.resize(n);
  b.done.resize(n);
}

void ReplayBuffer::sample(Rng& rng, Batch& b) const {
  if (size_ <= 0) throw UscError("replay: sample from an empty buffer");
  for (int k = 0; k < b.size(); ++k) {
    const int i = static_cast<int>(rng.below(static_cast<uint64_t>(size_)));
    b.obs.col(k) = obs.col(i);
    b.act.col(k) = act.col(i);
    b.next_obs.col(k) = next_obs.col(i);
    b.rew(k) = rew(i);
    b.cost(k) = cost(i);
    b.done(k) = done(i);
  }
}

void ReplayBuffer::gather(const int* idx, int n, Batch& b) const {
  for (int k = 0; k < n; ++k) {
    const int i = idx[k];
    b.obs.col(k) = obs.col(i);
    b.act.col(k) = act.col(i);
    b.next_obs.col(k) = next_obs.col(i);
    b.rew(k) = rew(i);
    b.cost(k) = cost(i);
    b.done(k) = done(i);
  }
}

}  // namespace usc
