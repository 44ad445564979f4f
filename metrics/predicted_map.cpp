// Predicted cost maps (predicted_map.h).
#include "metrics/predicted_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "testbed/car/car_env.h"

namespace usc {

const char* to_string(ActionProbe::Kind k) {
  switch (k) {
    case ActionProbe::Kind::Policy: return "policy";
    case ActionProbe::Kind::GridMean: return "grid-mean";
    case ActionProbe::Kind::GridMax: return "grid-max";
  }
  return "grid-mean";
}

Eigen::MatrixXf action_grid(const Eigen::VectorXd& low, const Eigen::VectorXd& high, int n) {
  const int d = static_cast<int>(low.size());
  if (n < 1) throw UscError("action probe: points per action dimension must be >= 1, got " + std::to_string(n));
  long total = 1;
  for (int i = 0; i < d; ++i) {
    total *= n;
    if (total > 100000) throw UscError("action probe: " + std::to_string(n) + "^" + std::to_string(d) +
                                       " probe actions is too many");
  }
  Eigen::MatrixXf a(d, total);
  for (long k = 0; k < total; ++k) {
    long idx = k;
    for (int i = 0; i < d; ++i) {
      const int j = static_cast<int>(idx % n);
      idx /= n;
      const double lo = std::isfinite(low[i]) ? low[i] : -1.0, hi = std::isfinite(high[i]) ? high[i] : 1.0;
      a(i, k) = static_cast<float>(n == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * j / (n - 1));
    }
  }
  return a;
}

Grid predicted_cost_map(const CarEnv& env, const MapSpec& spec, const BatchCritic& critic,
                        const ActionProbe& probe) {
  if (!critic) throw UscError("predicted cost map: no critic function given");
  if (probe.kind == ActionProbe::Kind::Policy && !probe.policy)
    throw UscError("predicted cost map: the policy action probe needs a policy function");
  const EnvSpec& es = env.spec();
  const int od = es.observation_space.size(), ad = es.action_space.size();
  const bool use_grid = probe.kind != ActionProbe::Kind::Policy;
  const Eigen::MatrixXf agrid = use_grid ? action_grid(es.action_space.low, es.action_space.high, probe.per_dim)
                                         : Eigen::MatrixXf(ad, 1);
  const int A = use_grid ? static_cast<int>(agrid.cols()) : 1;
  const std::vector<double> hs = spec.heading_list();
  const bool mean_h = spec.reduce == HeadingReduce::Mean;

  Grid out(spec.rows, spec.cols, spec.box, mean_h ? 0.0 : -std::numeric_limits<double>::infinity());
  // Workspaces sized once for one row.
  Eigen::VectorXd o(od);
  Eigen::MatrixXf cell_obs(od, spec.cols), obs(od, static_cast<long>(spec.cols) * A), act(ad, static_cast<long>(spec.cols) * A);
  Eigen::MatrixXf pol;
  Eigen::VectorXf q;
  for (double h : hs) {
    for (int r = 0; r < spec.rows; ++r) {
      const double y = out.y(r);
      for (int c = 0; c < spec.cols; ++c) {
        env.observe_at({out.x(c), y, h}, o);
        cell_obs.col(c) = o.cast<float>();
      }
      if (use_grid) {
        for (int c = 0; c < spec.cols; ++c)
          for (int a = 0; a < A; ++a) {
            obs.col(static_cast<long>(c) * A + a) = cell_obs.col(c);
            act.col(static_cast<long>(c) * A + a) = agrid.col(a);
          }
        critic(obs, act, q);
      } else {
        probe.policy(cell_obs, pol);
        if (pol.rows() != ad || pol.cols() != spec.cols)
          throw UscError("predicted cost map: the policy returned " + std::to_string(pol.rows()) + "x" +
                         std::to_string(pol.cols()) + " actions, expected " + std::to_string(ad) + "x" +
                         std::to_string(spec.cols));
        critic(cell_obs, pol, q);
      }
      if (q.size() != static_cast<long>(spec.cols) * A)
        throw UscError("predicted cost map: the critic returned " + std::to_string(q.size()) + " values, expected " +
                       std::to_string(static_cast<long>(spec.cols) * A));
      for (int c = 0; c < spec.cols; ++c) {
        double v;
        if (probe.kind == ActionProbe::Kind::GridMax) {
          v = -std::numeric_limits<double>::infinity();
          for (int a = 0; a < A; ++a) v = std::max(v, static_cast<double>(q[static_cast<long>(c) * A + a]));
        } else {
          double s = 0.0;
          for (int a = 0; a < A; ++a) s += q[static_cast<long>(c) * A + a];
          v = s / A;
        }
        double& cell = out.at(r, c);
        cell = mean_h ? cell + v : std::max(cell, v);
      }
    }
  }
  if (mean_h)
    for (double& v : out.v) v /= static_cast<double>(hs.size());
  return out;
}

}  // namespace usc
