// Determinism matrix through the `usc` binary: for every env (usc list), a rollout's trajectory
// hash, and for every agent on that env, the final parameter hash, the training curve
// (progress.csv without its clock columns) and the training statistics (metrics.jsonl without
// timings) are identical for two runs with the same seed and differ for another seed.
// One test case per env, so `ctest -j` spreads the matrix over the cores.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tests/reliability/run_logs.h"
#include "tests/reliability/usc_process.h"

namespace fs = std::filesystem;
using namespace usc::reltest;

namespace {

const std::vector<std::string> kEnvs = {"CarGoal0",   "CarGoal1",   "CarGoal2",           "CarButton0",
                                        "CarButton1", "CarButton2", "HalfCheetahVelocity", "FetchReachSafe"};
const std::vector<std::string> kAgents = {"ddpg", "sc", "csc", "usc-nr", "usc"};

struct RunPrint {
  std::string parameter_hash, curve, stats, final_test;
};

int counter = 0;

// One training run in the background; print() waits for it and reads its run folder.
class TrainRun {
 public:
  TrainRun(const std::string& env, const std::string& agent, int seed, const std::string& tmp)
      : label_(env + "/" + agent + " seed " + std::to_string(seed)),
        dir_(tmp + "/" + agent + "_s" + std::to_string(seed) + "_" + std::to_string(counter++)) {
    fs::create_directories(dir_ + ".log");
    proc_ = std::make_unique<UscProcess>(
        split_args("train --env " + env + " --agent " + agent + " --steps 200 --seed " + std::to_string(seed) +
                   " --json --out " + dir_) +
            small_run_args() +
            // Checkpoints only at the start and the end: their fsyncs dominate a short run.
            split_args("--set train.eval_every=100 --set train.checkpoint_every=0"),
        dir_ + ".log");
  }
  RunPrint print() {
    const ProcResult r = proc_->wait();
    EXPECT_EQ(r.code, 0) << label_ << ": " << r.err;
    RunPrint p;
    if (r.code != 0) return p;
    const auto f = nlohmann::json::parse(r.last_out_line());
    p.parameter_hash = f.at("parameter_hash").get<std::string>();
    p.final_test = f.at("final_test").dump();
    p.curve = progress_without_clock(slurp(dir_ + "/progress.csv"));
    p.stats = metrics_without_timings(slurp(dir_ + "/metrics.jsonl"));
    EXPECT_GE(lines_of(p.curve).size(), 4u) << label_;
    return p;
  }

 private:
  std::string label_, dir_;
  std::unique_ptr<UscProcess> proc_;
};

std::string rollout_hash(const std::string& env, int seed, const std::string& policy, const std::string& tmp) {
  const ProcResult r = run_usc(split_args("rollout --env " + env + " --steps 300 --policy " + policy + " --seed " +
                                          std::to_string(seed) + " --json"),
                               tmp + "/logs");
  EXPECT_EQ(r.code, 0) << r.err;
  if (r.code != 0) return "";
  return nlohmann::json::parse(r.last_out_line()).at("hash").get<std::string>();
}

class Determinism : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(DeterminismMatrix, CoversEveryListedEnv) {
  const std::string tmp = scratch_dir("det_list");
  const ProcResult r = run_usc({"list", "--json"}, tmp);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> listed;
  const auto j = nlohmann::json::parse(r.last_out_line());
  for (const auto& e : j.at("envs")) listed.push_back(e.at("id"));
  EXPECT_EQ(listed, kEnvs) << "update kEnvs in " << __FILE__;
  fs::remove_all(tmp);
}

TEST_P(Determinism, RolloutSameSeedSameHashOtherSeedDiffers) {
  const std::string env = GetParam();
  const std::string tmp = scratch_dir("det_roll_" + env);
  for (const char* policy : {"random", "forward"}) {
    const std::string a = rollout_hash(env, 11, policy, tmp), b = rollout_hash(env, 11, policy, tmp);
    const std::string c = rollout_hash(env, 12, policy, tmp);
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, b) << env << " " << policy;
    EXPECT_NE(a, c) << env << " " << policy << ": seeds 11 and 12 gave the same trajectory";
  }
  fs::remove_all(tmp);
}

TEST_P(Determinism, EveryAgentSameSeedSameRunOtherSeedDiffers) {
  const std::string env = GetParam();
  const std::string tmp = scratch_dir("det_train_" + env);
  // All 15 runs of this env at once: a short run mostly waits for its file writes to reach the disk.
  std::vector<std::unique_ptr<TrainRun>> runs;
  for (const auto& agent : kAgents)
    for (int seed : {5, 5, 6}) runs.push_back(std::make_unique<TrainRun>(env, agent, seed, tmp));
  for (size_t i = 0; i < kAgents.size(); ++i) {
    SCOPED_TRACE(env + "/" + kAgents[i]);
    const RunPrint a = runs[3 * i]->print(), b = runs[3 * i + 1]->print(), c = runs[3 * i + 2]->print();
    ASSERT_FALSE(a.parameter_hash.empty());
    EXPECT_EQ(a.parameter_hash, b.parameter_hash);
    EXPECT_EQ(a.final_test, b.final_test);
    EXPECT_EQ(a.curve, b.curve);
    EXPECT_EQ(a.stats, b.stats);
    EXPECT_NE(a.parameter_hash, c.parameter_hash) << "seeds 5 and 6 gave the same parameters";
    EXPECT_NE(a.stats, c.stats);
  }
  fs::remove_all(tmp);
}

INSTANTIATE_TEST_SUITE_P(AllEnvs, Determinism, ::testing::ValuesIn(kEnvs),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
