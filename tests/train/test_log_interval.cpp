// One log interval: its sums, and the progress.csv row and metrics.jsonl record it becomes (means
// over episodes and finite update statistics, empty test cells without a test round, rates).
#include <gtest/gtest.h>

#include <cmath>

#include "train/log_interval.h"

namespace usc {
namespace {

LogInterval two_episodes_three_updates() {
  LogInterval iv;
  iv.start_step = 100;
  iv.start_time = 10.0;
  iv.add_episode({1.0, 4.0, 20});
  iv.add_episode({3.0, 0.0, 30});
  iv.add_update({1, 2, 3, 0.5, 4, NAN, 0, 0, 2});
  iv.add_update({3, 2, 3, 0.5, 4, NAN, 0, 0, 5});
  iv.add_update({2, INFINITY, 3, 0.5, 4, NAN, 0, 0, 0});
  return iv;
}

IntervalEnd end_at(int64_t steps, double now, const EvalSummary* test) {
  IntervalEnd e;
  e.steps = steps;
  e.episodes = 12;
  e.updates = 300;
  e.now = now;
  e.lambda = 0.25;
  e.test = test;
  e.replay_size = 150;
  e.times = {1, 1, 1, 1, 0, 0};
  return e;
}

TEST(LogInterval, SumsSkipNonFiniteValues) {
  const LogInterval iv = two_episodes_three_updates();
  EXPECT_EQ(iv.episodes, 2);
  EXPECT_EQ(iv.len, 50.0);
  EXPECT_EQ(iv.updates, 3);
  EXPECT_EQ(iv.stat_n[0], 3);
  EXPECT_EQ(iv.stat_n[1], 2);  // the infinity is left out
  EXPECT_EQ(iv.stat_n[5], 0);
  EXPECT_EQ(iv.stat_sum[kRefinedStat], 7.0);
}

TEST(LogInterval, ProgressRowWithAndWithoutATestRound) {
  const LogInterval iv = two_episodes_three_updates();
  const ProgressRow r = progress_row(iv, end_at(150, 12.0, nullptr));
  EXPECT_EQ(r.total_env_steps, 150);
  EXPECT_EQ(r.episodes, 12);
  EXPECT_EQ(r.ep_ret, 2.0);
  EXPECT_EQ(r.ep_cost, 2.0);
  EXPECT_EQ(r.ep_len, 25.0);
  EXPECT_TRUE(std::isnan(r.test_ret));
  EXPECT_TRUE(std::isnan(r.test_cost_std));
  EXPECT_EQ(r.lambda, 0.25);
  EXPECT_EQ(r.time_s, 12.0);
  EXPECT_EQ(r.fps, 25.0);  // 50 steps in 2 s
  const EvalSummary t{2, 5.0, 0.5, 1.0, 0.1, 40.0};
  const ProgressRow w = progress_row(LogInterval{}, end_at(150, 0.0, &t));
  EXPECT_EQ(w.test_ret, 5.0);
  EXPECT_EQ(w.test_len, 40.0);
  EXPECT_EQ(w.test_cost_std, 0.1);
  EXPECT_TRUE(std::isnan(w.ep_ret));  // no episode ended in the interval
  EXPECT_TRUE(std::isnan(w.fps));     // an interval of no time
}

TEST(LogInterval, MetricsRecord) {
  const EvalSummary t{2, 5.0, 0.5, 1.0, 0.1, 40.0};
  const nlohmann::json m = metrics_record(two_episodes_three_updates(), end_at(150, 12.0, &t));
  EXPECT_EQ(m["step"], 150);
  EXPECT_EQ(m["lambda"], 0.25);           // the agent's, not the updates' mean
  EXPECT_EQ(m["reward_critic_loss"], 2.0); // a mean
  EXPECT_EQ(m["cost_critic_loss"], 2.0);   // over the finite values
  EXPECT_TRUE(m["mean_u"].is_null());
  EXPECT_EQ(m["refined"], 7.0);            // a sum
  EXPECT_EQ(m["updates_in_interval"], 3);
  EXPECT_EQ(m["steps_per_s"], 25.0);
  EXPECT_EQ(m["updates_per_s"], 1.5);
  EXPECT_EQ(m["replay_size"], 150);
  EXPECT_EQ(m["time_fraction"]["loop"], 0.25);
  EXPECT_EQ(m["loop_overhead_percent"], 25.0);
  EXPECT_EQ(m["test"]["return_mean"], 5.0);
  EXPECT_FALSE(metrics_record(LogInterval{}, end_at(0, 0.0, nullptr)).contains("test"));
  EXPECT_TRUE(metrics_record(LogInterval{}, end_at(0, 0.0, nullptr))["steps_per_s"].is_null());
}

TEST(LogInterval, TrainerJsonKeys) {
  const nlohmann::json j = two_episodes_three_updates();
  for (const char* k : {"start_step", "start_time", "episodes", "ret", "cost", "len", "stat_sum", "stat_n", "updates"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j.size(), 9u);
  EXPECT_EQ(j["stat_n"].size(), static_cast<size_t>(kUpdateStatCount));
}

}  // namespace
}  // namespace usc
