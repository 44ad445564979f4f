#pragma once
// CSC execution-time rejection sampling (reference A3, DDPG version): candidate 0 is the ordinary
// exploratory action; if Q_C(s, a_0) > eps, candidates a_k = clip(pi(s) + sigma_c xi) are scored in
// chunks, sigma_c = sigma_0 growth^c for chunk c, up to max_candidates in all. The first candidate with
// Q_C <= eps is executed; when none passes, the lowest-Q_C candidate seen (fallback).
#include <Eigen/Core>

#include "agents/nn/mlp.h"
#include "common/rng.h"

namespace usc {

struct FilterResult {
  bool activated = false;   // candidate 0 was rejected
  bool fallback = false;    // no candidate passed: argmin returned
  float q_cost = 0.0f;      // Q_C of the executed action
};

class RejectionFilter {
 public:
  void prepare(const Mlp& qc, int obs_dim, int act_dim, int chunk);
  // obs: the state; pi: the deterministic action; first: candidate 0 (already noisy, clipped).
  FilterResult choose(const Mlp& qc, const float* obs, const float* pi, const float* first, double sigma0,
                      double growth, int max_candidates, double eps, Rng& rng, float* out);

 private:
  int obs_dim_ = 0, act_dim_ = 0, chunk_ = 10;
  MlpWork one_, many_;
  Eigen::VectorXf best_;
};

}  // namespace usc
