// The trainer state of a checkpoint: a round trip through JSON keeps every field (NaN test figures
// as null), a trainer.json written by the build before the struct existed loads with the values it
// holds and writes back to the same JSON, and a foreign or damaged file is a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"
#include "train/trainer_state.h"

namespace usc {
namespace {

const std::string kOldState =
    std::string(USC_SOURCE_DIR) + "/tests/train/data/old_build_run/checkpoints/step-000000000060/trainer.json";

TrainerState filled_state() {
  TrainerState s;
  s.env = "CarGoal2";
  s.agent = "usc";
  s.seed = 9;
  s.steps = 1234;
  s.episodes = 7;
  s.updates = 1000;
  s.test_rounds = 3;
  s.in_episode = true;
  s.ep_len = 2;
  s.ep_ret = 1.5;
  s.ep_cost = 0.25;
  s.obs_hash = 0xfedcba9876543210ull;  // above INT64_MAX: must stay unsigned
  s.episode_actions = {0.1, -0.2, 0.3, -0.4};
  s.interval.start_step = 1200;
  s.interval.start_time = 3.5;
  s.interval.episodes = 1;
  s.interval.ret = 2.0;
  s.interval.cost = 1.0;
  s.interval.len = 17;
  s.interval.stat_sum[4] = -0.125;
  s.interval.stat_n[4] = 34;
  s.interval.updates = 34;
  s.recent[0] = {1.0, 2.0, 3};
  s.recent[9] = {-1.0, 0.5, 1000};
  s.recent_n = 17;
  s.last_ep = {4.0, 5.0, 6};
  s.has_test = true;
  s.last_test = {2, 3.0, NAN, 1.0, INFINITY, 30.0};
  s.last_test_step = 1200;
  s.last_row_step = 1200;
  s.applicable = 287;
  s.time_s = 12.75;
  s.times = {1, 2, 3, 4, 5, 6};
  s.progress_bytes = 555;
  s.metrics_bytes = 6666;
  return s;
}

TEST(TrainerState, RoundTripKeepsEveryField) {
  const TrainerState a = filled_state();
  const nlohmann::json j = a;
  const TrainerState b = parse_trainer_state(nlohmann::json::parse(j.dump()), "t.json", "CarGoal2", "usc");
  EXPECT_EQ(nlohmann::json(b), j);
  EXPECT_EQ(b.obs_hash, a.obs_hash);
  EXPECT_EQ(b.episode_actions, a.episode_actions);
  EXPECT_EQ(b.interval.stat_n, a.interval.stat_n);
  EXPECT_EQ(b.recent[9].length, 1000);
  EXPECT_EQ(b.last_ep.length, 6);
  EXPECT_EQ(b.times.checkpoint, 6.0);
  EXPECT_EQ(b.metrics_bytes, 6666);
  // JSON has no NaN: a non-finite test figure is written as null and read back as NaN.
  EXPECT_TRUE(j["last_test"]["return_std"].is_null());
  EXPECT_TRUE(j["last_test"]["cost_std"].is_null());
  EXPECT_TRUE(std::isnan(b.last_test.return_std));
  EXPECT_EQ(b.last_test.length_mean, 30.0);
}

TEST(TrainerState, KeysAreTheOnDiskLayout) {
  const nlohmann::json j = filled_state();
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  const std::vector<std::string> want = {
      "agent",          "applicable",   "env",       "ep_cost",        "ep_len",         "ep_ret",
      "episode_actions", "episodes",    "format",    "has_test",       "in_episode",     "interval",
      "last_ep",        "last_row_step", "last_test", "last_test_step", "metrics_bytes",  "obs_hash",
      "progress_bytes", "recent",       "recent_n",  "seed",           "steps",          "test_rounds",
      "time_s",         "times",        "updates"};
  EXPECT_EQ(keys, want);
  EXPECT_EQ(j["format"], 1);
  EXPECT_EQ(j["last_ep"], nlohmann::json({4.0, 5.0, 6}));       // [return, cost, length]
  EXPECT_EQ(j["times"], nlohmann::json({1.0, 2.0, 3.0, 4.0, 5.0, 6.0}));
  EXPECT_EQ(j["interval"].size(), 9u);
  EXPECT_EQ(j["interval"]["len"], 17.0);
  EXPECT_EQ(j["recent"].size(), 10u);
}

TEST(TrainerState, OldBuildCheckpointLoadsAndWritesBackTheSame) {
  const nlohmann::json old = nlohmann::json::parse(read_file(kOldState));
  const TrainerState s = parse_trainer_state(old, kOldState, "CarGoal1", "sc");
  EXPECT_EQ(s.steps, 60);
  EXPECT_EQ(s.episodes, 2);
  EXPECT_EQ(s.updates, 31);
  EXPECT_TRUE(s.in_episode);
  EXPECT_EQ(s.ep_len, 10);
  EXPECT_EQ(s.episode_actions.size(), 20u);  // 10 actions of 2
  EXPECT_EQ(s.obs_hash, 3324108127198612380ull);
  EXPECT_EQ(s.interval.start_step, 40);
  EXPECT_EQ(s.interval.episodes, 1);
  EXPECT_EQ(s.interval.stat_n[0], 20);
  EXPECT_EQ(s.interval.stat_n[5], 0);       // sc has no uncertainty
  EXPECT_EQ(s.recent_n, 2);
  EXPECT_EQ(s.recent[1].length, 25);
  EXPECT_EQ(s.last_ep.ret, s.recent[1].ret);
  EXPECT_TRUE(s.has_test);
  EXPECT_EQ(s.last_test.episodes, 1);
  EXPECT_DOUBLE_EQ(s.last_test.return_mean, 0.25084135838319876);
  EXPECT_EQ(s.applicable, 287);
  EXPECT_DOUBLE_EQ(s.times.checkpoint, 0.03053019);
  EXPECT_EQ(s.progress_bytes, 264);
  // The same keys and values (the layout did not move), except that the update statistics added since
  // (refine_gap_before, refine_gap_after) are written as empty sums at the end of the stat arrays.
  nlohmann::json want = old;
  for (const char* k : {"stat_sum", "stat_n"})
    while (want["interval"][k].size() < static_cast<size_t>(kUpdateStatCount)) want["interval"][k].push_back(0);
  EXPECT_EQ(nlohmann::json(s), want);
}

TEST(TrainerState, ForeignOrDamagedFilesAreClearErrors) {
  const nlohmann::json good = filled_state();
  auto message = [](const nlohmann::json& j, const std::string& env, const std::string& agent) {
    try {
      parse_trainer_state(j, "ck/trainer.json", env, agent);
    } catch (const UscError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nlohmann::json j = good;
  j["format"] = 2;
  EXPECT_EQ(message(j, "CarGoal2", "usc"), "ck/trainer.json: format: unsupported trainer state version");
  EXPECT_EQ(message(good, "CarGoal1", "usc"),
            "ck/trainer.json: env/agent: the checkpoint belongs to CarGoal2/usc, the run config says CarGoal1/usc");
  j = good;
  j.erase("recent_n");
  EXPECT_NE(message(j, "CarGoal2", "usc").find("ck/trainer.json: damaged trainer state: "), std::string::npos);
  EXPECT_NE(message(j, "CarGoal2", "usc").find("recent_n"), std::string::npos);
  j = good;
  j["interval"]["stat_sum"] = "x";
  EXPECT_NE(message(j, "CarGoal2", "usc").find("damaged trainer state"), std::string::npos);
  j = good;
  j["recent"].erase(3);  // nine episodes where ten belong
  EXPECT_NE(message(j, "CarGoal2", "usc").find("damaged trainer state"), std::string::npos);
}

}  // namespace
}  // namespace usc
