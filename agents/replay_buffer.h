#pragma once
// Uniform replay buffer (FIFO overwrite), one transition per column. Storage is reserved once at
// construction; the OS commits the pages only as the buffer fills.
#include <Eigen/Core>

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

  // Raw storage for checkpoints: the first size() columns are valid.
  Eigen::MatrixXf obs, act, next_obs;
  Eigen::RowVectorXf rew, cost, done;
  void restore(int size, int head) { size_ = size; head_ = head; }

 private:
  int capacity_ = 0, size_ = 0, head_ = 0;
};

}  // namespace usc
