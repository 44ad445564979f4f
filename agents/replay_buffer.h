#pragma once
// Uniform replay buffer (FIFO overwrite), one transition per column. Storage is reserved once at
// construction; the OS commits the pages only as the buffer fills.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "common/rng.h"

namespace usc {

// A sampled minibatch (columns = samples). Sized once by ReplayBuffer::prepare_batch.
struct Batch {
  Eigen::MatrixXf obs, act, next_obs;
  Eigen::RowVectorXf rew, cost, done;
  int size() const { return static_cast<int>(obs.cols()); }
};

class ReplayBuffer {
 public:
  void init(int obs_dim, int act_dim, int capacity);
  void add(const float* obs, const float* act, float reward, float cost, const float* next_obs, bool terminal);
  int size() const { return size_; }
  int capacity() const { return capacity_; }
  int head() const { return head_; }
  void prepare_batch(Batch& b, int n) const;
  // n indices uniformly with replacement (the batch must be prepared for n).
  void sample(Rng& rng, Batch& b) const;
  // Gathers given indices (refinement's reference sample, tests).
  void gather(const int* idx, int n, Batch& b) const;
  // The index sample() drew for each column of the last batch, in order (agent.cost_nstep reads it).
  const std::vector<int>& last_indices() const { return last_idx_; }

  // agent.cost_nstep: the discounted cost of up to n stored steps from column i along its episode,
  // sum_{k<m} gamma^k cost(i + k). The run stops after a terminal, at the last stored step of an episode
  // (its next_obs is not the next column's obs: a time-limit cut) or at the newest transition. Returns the
  // run's last column j; *discount = gamma^m (1 - done(j)), the weight of the bootstrap at next_obs(j).
  int cost_run(int i, int n, float gamma, float* sum, float* discount) const;
  // Whether column j's episode goes on in column j + 1 (see cost_run).
  bool continues(int j) const { return cont_[static_cast<size_t>(j)] != 0; }

  // Raw storage for checkpoints: the first size() columns are valid.
  Eigen::MatrixXf obs, act, next_obs;
  Eigen::RowVectorXf rew, cost, done;
  // After the raw storage is filled from a checkpoint: the continuation flags are rebuilt from it, so
  // the checkpoint format does not carry them.
  void restore(int size, int head);

 private:
  int capacity_ = 0, size_ = 0, head_ = 0;
  std::vector<uint8_t> cont_;    // cont_[j]: column j + 1 continues column j's episode
  mutable std::vector<int> last_idx_;
  void link_previous();          // sets the flag of the column before head_ against the column at head_
  bool links(int j, int next) const;   // column `next` continues column j's episode
};

}  // namespace usc
