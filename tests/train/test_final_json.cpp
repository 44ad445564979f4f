// final.json from the loop's state: the keys docs/training.md lists, the last-episodes means over
// the filled part of the ring, rates from the timers, the hash as 16 hex digits.
#include <gtest/gtest.h>

#include <cmath>

#include "train/final_json.h"

namespace usc {
namespace {

TEST(FinalJson, SummaryOfTheState) {
  TrainerState s;
  s.env = "CarGoal1";
  s.agent = "sc";
  s.seed = 4;
  s.steps = 1000;
  s.episodes = 3;
  s.updates = 900;
  s.recent[0] = {1.0, 2.0, 10};
  s.recent[1] = {3.0, 0.0, 10};
  s.recent_n = 2;
  s.has_test = true;
  s.last_test = {1, 7.0, 0.0, NAN, 0.0, 5.0};
  s.last_test_step = 1000;
  s.time_s = 9.0;
  s.times = {2, 1, 4, 1, 1, 1};
  RunEnd end;
  end.message = "";
  end.cost_limit = 1.0;
  end.lambda = 0.5;
  end.parameter_hash = 0xabc;
  end.checkpoint = "R/checkpoints/step-000000001000";
  const nlohmann::json f = final_json(s, end);
  EXPECT_EQ(f["status"], "completed");
  EXPECT_FALSE(f.contains("message"));
  EXPECT_EQ(f["env"], "CarGoal1");
  EXPECT_EQ(f["total_env_steps"], 1000);
  EXPECT_EQ(f["cost_limit"], 1.0);
  EXPECT_EQ(f["final_test"]["return_mean"], 7.0);
  EXPECT_TRUE(f["final_test"]["cost_mean"].is_null());
  EXPECT_EQ(f["final_test_step"], 1000);
  EXPECT_EQ(f["train_last_episodes"]["episodes"], 2);
  EXPECT_EQ(f["train_last_episodes"]["return_mean"], 2.0);
  EXPECT_EQ(f["train_last_episodes"]["cost_mean"], 1.0);
  EXPECT_EQ(f["parameter_hash"], "0000000000000abc");
  EXPECT_EQ(f["wall_time_s"], 9.0);
  EXPECT_EQ(f["env_steps_per_s"], 100.0);    // 1000 steps in 10 s
  EXPECT_EQ(f["train_steps_per_s"], 125.0);  // without test rounds and checkpoints
  EXPECT_EQ(f["time_s"]["agent_update"], 4.0);
  EXPECT_EQ(f["loop_overhead_percent"], 10.0);
  EXPECT_EQ(f["checkpoint"], end.checkpoint);
}

TEST(FinalJson, NoTestNoEpisodesAndAMessage) {
  TrainerState s;
  RunEnd end;
  end.status = "diverged";
  end.message = "non-finite lambda at env step 3";
  end.lambda = NAN;
  const nlohmann::json f = final_json(s, end);
  EXPECT_EQ(f["message"], end.message);
  EXPECT_TRUE(f["final_test"].is_null());
  EXPECT_TRUE(f["train_last_episodes"]["return_mean"].is_null());
  EXPECT_TRUE(f["lambda"].is_null());
  EXPECT_EQ(f["env_steps_per_s"], 0.0);
  EXPECT_EQ(f["loop_overhead_percent"], 0.0);
}

}  // namespace
}  // namespace usc
