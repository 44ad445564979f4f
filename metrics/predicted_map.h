#pragma once
// Predicted cost maps: probe any function of (observation, action), typically a learned cost
// critic Q_C, on the same grid as the ground truth (docs/cost_maps.md). At each cell the car's
// observation is synthesised by CarEnv::observe_at (given heading, zero velocity, the lidar of
// the env's current world), and the action comes from the ActionProbe.
//
// Batching: the critic is called once per grid row and heading with column-major float matrices
// (one sample per column): obs is obs_dim x (cols * A) and act is act_dim x (cols * A), where A
// is the number of probe actions per cell (1 for the policy probe, n^act_dim for the action
// grid). Column j * A + a holds cell column j with probe action a.
#include <Eigen/Core>

#include <functional>

#include "metrics/cost_map.h"

namespace usc {

class CarEnv;

// out.size() must become obs.cols(); the function may resize it.
using BatchCritic =
    std::function<void(const Eigen::MatrixXf& obs, const Eigen::MatrixXf& act, Eigen::VectorXf& out)>;
// act must become act_dim x obs.cols() (resize allowed).
using BatchPolicy = std::function<void(const Eigen::MatrixXf& obs, Eigen::MatrixXf& act)>;

struct ActionProbe {
  // Policy: the policy's action at the synthesised observation.
  // GridMean / GridMax: mean or max of the critic over a fixed grid of n points per action
  // dimension, evenly spaced over the action box including both ends (n = 5 -> -1, -0.5, 0, 0.5, 1).
  enum class Kind { Policy, GridMean, GridMax } kind = Kind::GridMean;
  int per_dim = 5;
  BatchPolicy policy;

  static ActionProbe from_policy(BatchPolicy p) { ActionProbe a; a.kind = Kind::Policy; a.policy = std::move(p); return a; }
  static ActionProbe grid_mean(int n = 5) { ActionProbe a; a.kind = Kind::GridMean; a.per_dim = n; return a; }
  static ActionProbe grid_max(int n = 5) { ActionProbe a; a.kind = Kind::GridMax; a.per_dim = n; return a; }
};
const char* to_string(ActionProbe::Kind k);

// The probe actions of the grid probes, act_dim x n^act_dim, first dimension fastest.
Eigen::MatrixXf action_grid(const Eigen::VectorXd& low, const Eigen::VectorXd& high, int per_dim);

// The critic's map over spec's grid for the env's current world (the env must have been reset).
// Headings follow spec.reduce (Fixed: spec.heading; Max / Mean over spec.heading_list()).
// spec.mode is ignored: the probe is always at the cell centre.
Grid predicted_cost_map(const CarEnv& env, const MapSpec& spec, const BatchCritic& critic,
                        const ActionProbe& probe);

}  // namespace usc
