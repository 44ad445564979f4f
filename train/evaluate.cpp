#include "train/evaluate.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "common/rng.h"
#include "train/finite.h"

namespace usc {

uint64_t episode_seed(uint64_t master, uint64_t stream, uint64_t episode) {
  uint64_t x = master * 0x9E3779B97F4A7C15ull ^ (stream + 1) * 0xC2B2AE3D27D4EB4Full;
  splitmix64(x);
  x ^= episode * 0x165667B19E3779F9ull;
  return splitmix64(x) >> 1;  // 63 bits: printable and safe for any consumer
}

Evaluator::Evaluator(int obs_dim, int act_dim, int max_episodes)
    : obs_(obs_dim),
      act_(act_dim),
      act_d_(act_dim),
      figures_(static_cast<size_t>(std::max(max_episodes, 0))),
      details_(figures_.size()) {}

EvalSummary Evaluator::run(Env& env, Agent& agent, uint64_t master_seed, uint64_t stream, int episodes,
                           int max_steps) {
  if (static_cast<int>(figures_.size()) < episodes) {
    figures_.resize(static_cast<size_t>(episodes));
    details_.resize(figures_.size());
  }
  const int limit = max_steps > 0 ? max_steps : env.spec().max_episode_steps;
  for (int j = 0; j < episodes; ++j) {
    EpisodeDetail& d = details_[static_cast<size_t>(j)];
    d = EpisodeDetail{};
    d.seed = episode_seed(master_seed, stream, static_cast<uint64_t>(j));
    const ResetResult& r0 = env.reset(d.seed);
    obs_ = r0.obs.cast<float>();
    if (!all_finite(obs_)) check_finite(obs_, "test-episode observation", "test episode " + std::to_string(j) + ", reset");
    EpisodeFigures f;
    for (;;) {
      agent.act(obs_.data(), /*explore=*/false, act_.data());
      if (!all_finite(act_)) check_finite(act_, "test-episode action", "test episode " + std::to_string(j) +
                                          ", step " + std::to_string(f.length));
      act_d_ = act_.cast<double>();
      const StepResult& r = env.step(act_d_);
      ++env_steps_;
      f.ret += r.reward;
      f.cost += r.cost;
      ++f.length;
      d.goals += r.info.goal_met ? 1 : 0;
      for (int k = 0; k < r.info.n_parts; ++k) {
        int slot = 0;
        while (slot < d.n_parts && d.part_names[slot] != r.info.part_names[k]) ++slot;
        if (slot == d.n_parts && d.n_parts < Info::kMaxParts) d.part_names[d.n_parts++] = r.info.part_names[k];
        if (slot < d.n_parts) d.part_sums[slot] += r.info.part_values[k];
      }
      obs_ = r.obs.cast<float>();
      if (!all_finite(obs_) || !std::isfinite(r.reward) || !std::isfinite(r.cost)) {
        const std::string when = "test episode " + std::to_string(j) + ", step " + std::to_string(f.length);
        check_finite(obs_, "test-episode observation", when);
        check_finite_scalar(r.reward, "test-episode reward", when);
        check_finite_scalar(r.cost, "test-episode cost", when);
      }
      if (r.terminated || r.truncated || (limit > 0 && f.length >= limit)) break;
    }
    figures_[static_cast<size_t>(j)] = f;
  }
  return summarize(figures_, episodes);
}

EvalSummary summarize(const std::vector<EpisodeFigures>& eps, int n) {
  EvalSummary s;
  s.episodes = n;
  if (n <= 0) {
    s.return_mean = s.return_std = s.cost_mean = s.cost_std = s.length_mean = std::nan("");
    return s;
  }
  for (int i = 0; i < n; ++i) { s.return_mean += eps[i].ret; s.cost_mean += eps[i].cost; s.length_mean += eps[i].length; }
  s.return_mean /= n; s.cost_mean /= n; s.length_mean /= n;
  double vr = 0.0, vc = 0.0;
  for (int i = 0; i < n; ++i) {
    vr += (eps[i].ret - s.return_mean) * (eps[i].ret - s.return_mean);
    vc += (eps[i].cost - s.cost_mean) * (eps[i].cost - s.cost_mean);
  }
  s.return_std = std::sqrt(vr / n);
  s.cost_std = std::sqrt(vc / n);
  return s;
}

}  // namespace usc

namespace usc {

CostTail cost_tail(const std::vector<EpisodeFigures>& eps, int n, double cost_limit) {
  CostTail t;
  if (n <= 0) return {std::nan(""), std::nan("")};
  std::vector<double> c(static_cast<size_t>(n));
  int above = 0;
  for (int i = 0; i < n; ++i) {
    c[static_cast<size_t>(i)] = eps[static_cast<size_t>(i)].cost;
    above += eps[static_cast<size_t>(i)].cost > cost_limit ? 1 : 0;
  }
  std::sort(c.begin(), c.end());
  const size_t h = static_cast<size_t>(n) / 2;
  t.median = n % 2 ? c[h] : 0.5 * (c[h - 1] + c[h]);
  t.above_limit = static_cast<double>(above) / n;
  return t;
}

}  // namespace usc
