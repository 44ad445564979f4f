#pragma once
// Lagrange multiplier by projected ascent on the episodic violation (reference A4/B2, correct sign):
// at each episode end lambda <- clip(lambda + lr (Jbar_C - chi), 0, lambda_max), where Jbar_C is the
// mean cost of the last `window` episodes.
#include <vector>

namespace usc {

class Lagrange {
 public:
  void init(double lambda0, double lr, double lambda_max, double cost_limit, int window);
  void end_episode(double episode_cost);
  double lambda() const { return lambda_; }
  double mean_cost() const;        // Jbar_C; 0 before the first episode
  int episodes() const { return count_; }

  // State for checkpoints.
  double lambda_ = 0.0;
  std::vector<double> ring_;
  int count_ = 0, pos_ = 0;

 private:
  double lr_ = 0.0, max_ = 0.0, limit_ = 0.0;
};

}  // namespace usc
