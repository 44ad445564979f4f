#include "testbed/rollout.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/hash.h"
#include "common/rng.h"
#include "testbed/car/car_env.h"

namespace usc {

std::vector<Eigen::VectorXd> read_actions_csv(const std::string& path, int act_dim) {
  std::ifstream in(path);
  if (!in) throw UscError(path + ": cannot open actions file");
  std::vector<Eigen::VectorXd> out;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> vals;
    bool numeric = true;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str()) { numeric = false; break; }
      vals.push_back(v);
    }
    if (!numeric) {
      if (lineno == 1) continue;  // header row
      throw UscError(located(path, lineno, 0, "action", "not a number in '" + line + "'"));
    }
    if (static_cast<int>(vals.size()) != act_dim)
      throw UscError(located(path, lineno, 0, "action", "has " + std::to_string(vals.size()) +
                                                         " values, expected " + std::to_string(act_dim)));
    for (double v : vals)
      if (!std::isfinite(v)) throw UscError(located(path, lineno, 0, "action", "is not finite"));
    out.emplace_back(Eigen::Map<Eigen::VectorXd>(vals.data(), act_dim));
  }
  return out;
}

RolloutSummary run_rollout(Env& env, const RolloutOptions& opt) {
  RolloutSummary s;
  Hasher h;
  Rng rng(opt.seed, 1);  // the policy's own stream, independent of the env's
  const int m = env.spec().action_space.size();
  Eigen::VectorXd a(m);
  auto* car = env.car_env();
  std::FILE* trace = nullptr;
  if (!opt.trace_csv.empty()) {
    trace = std::fopen((opt.trace_csv + ".tmp").c_str(), "w");  // renamed when complete
    if (!trace) throw UscError(opt.trace_csv + ": cannot write trace");
    std::fprintf(trace, "step,time,x,y,yaw,forward_speed,yaw_rate,reward,cost\n");
  }
  const ResetResult& r0 = env.reset(opt.seed);
  h.range_f64(r0.obs.data(), r0.obs.data() + r0.obs.size());
  s.episodes = 1;
  double t = 0.0;
  for (int i = 0; i < opt.steps; ++i) {
    if (i < static_cast<int>(opt.actions.size())) a = opt.actions[i];
    else if (opt.policy == RolloutPolicy::Random) for (int j = 0; j < m; ++j) a[j] = rng.uniform(-1.0, 1.0);
    else if (opt.policy == RolloutPolicy::Zero) a.setZero();
    else a.setOnes();
    const StepResult& r = env.step(a);
    t += env.spec().dt;
    h.range_f64(r.obs.data(), r.obs.data() + r.obs.size());
    h.f64(r.reward);
    h.f64(r.cost);
    h.u64((r.terminated ? 1u : 0u) | (r.truncated ? 2u : 0u));
    s.total_return += r.reward;
    s.total_cost += r.cost;
    s.goals += r.info.goal_met ? 1 : 0;
    ++s.steps;
    if (trace) {
      if (car) {
        const Pose2 p = car->car_pose();
        std::fprintf(trace, "%d,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", i + 1, t, p.x, p.y, p.yaw,
                     car->forward_speed(), car->yaw_rate(), r.reward, r.cost);
      } else {
        std::fprintf(trace, "%d,%.4f,,,,,,%.6f,%.6f\n", i + 1, t, r.reward, r.cost);
      }
    }
    if ((r.terminated || r.truncated) && i + 1 < opt.steps) {
      const ResetResult& rr = env.reset();
      h.range_f64(rr.obs.data(), rr.obs.data() + rr.obs.size());
      ++s.episodes;
    }
  }
  if (trace) {
    std::fclose(trace);
    if (std::rename((opt.trace_csv + ".tmp").c_str(), opt.trace_csv.c_str()) != 0)
      throw UscError(opt.trace_csv + ": cannot write trace");
  }
  s.hash = h.hex();
  return s;
}

}  // namespace usc
