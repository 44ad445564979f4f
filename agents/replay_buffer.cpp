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
  cont_.assign(static_cast<size_t>(capacity), 0);
}

void ReplayBuffer::add(const float* o, const float* a, float r, float c, const float* o2, bool terminal) {
  obs.col(head_) = Eigen::Map<const Eigen::VectorXf>(o, obs.rows());
  act.col(head_) = Eigen::Map<const Eigen::VectorXf>(a, act.rows());
  next_obs.col(head_) = Eigen::Map<const Eigen::VectorXf>(o2, next_obs.rows());
  rew(head_) = r;
  cost(head_) = c;
  done(head_) = terminal ? 1.0f : 0.0f;
  cont_[static_cast<size_t>(head_)] = 0;   // the newest column continues nowhere yet
  link_previous();
  head_ = (head_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
}

void ReplayBuffer::link_previous() {
  if (size_ == 0) return;   // column head_ is the first ever written
  const int prev = (head_ + capacity_ - 1) % capacity_;
  cont_[static_cast<size_t>(prev)] = links(prev, head_) ? 1 : 0;
}

bool ReplayBuffer::links(int j, int next) const {
  // The trainer stores an episode's steps in order, so step j's next_obs is the next step's obs exactly
  // unless an episode ended between them (one 72-float comparison per stored step).
  return done(j) == 0.0f && next_obs.col(j) == obs.col(next);
}

void ReplayBuffer::restore(int size, int head) {
  size_ = size;
  head_ = head;
  cont_.assign(static_cast<size_t>(capacity_), 0);
  if (size_ < 2) return;
  const int newest = (head_ + capacity_ - 1) % capacity_;
  for (int j = 0; j < size_; ++j) {
    if (j == newest) continue;
    cont_[static_cast<size_t>(j)] = links(j, (j + 1) % capacity_) ? 1 : 0;
  }
}

int ReplayBuffer::cost_run(int i, int n, float gamma, float* sum, float* discount) const {
  float s = 0.0f, g = 1.0f;
  int j = i;
  for (int k = 0;; ++k) {
    s += g * cost(j);
    g *= gamma;
    if (k + 1 >= n || !continues(j)) break;
    if (++j == capacity_) j = 0;   // a branch, not an integer division per step (update hot path)
  }
  *sum = s;
  *discount = g * (1.0f - done(j));
  return j;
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
  if (last_idx_.size() != static_cast<size_t>(b.size())) last_idx_.resize(static_cast<size_t>(b.size()));   // first call only
  for (int k = 0; k < b.size(); ++k) last_idx_[static_cast<size_t>(k)] = static_cast<int>(rng.below(static_cast<uint64_t>(size_)));
  gather(last_idx_.data(), b.size(), b);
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
