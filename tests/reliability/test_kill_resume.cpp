// A training process killed with SIGKILL at random moments (during a step, a log row or a
// checkpoint write; during the first run and during a resume) resumes with `usc resume` and ends
// bit for bit like a run never killed: same parameters, same progress.csv rows (minus the clock),
// same metrics.jsonl records. After every kill the newest checkpoint on disk is intact and at most
// checkpoint_every env steps behind the last logged step: nothing older than that is lost.
// The moments come from USC_KILL_SEED (default: the clock); the seed is printed for a rerun.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "common/atomic_file.h"
#include "common/rng.h"
#include "sweep/sweep_status.h"
#include "tests/reliability/run_logs.h"
#include "tests/reliability/usc_process.h"
#include "train/checkpoint_store.h"

namespace fs = std::filesystem;
using namespace usc::reltest;

namespace {

constexpr int kSteps = 3000, kCheckpointEvery = 250, kLogEvery = 50;

std::vector<std::string> train_args(const std::string& dir) {
  return split_args("train --env CarGoal2 --agent usc --seed 9 --steps " + std::to_string(kSteps) + " --out " + dir) +
         small_run_args() +
         split_args("--set train.checkpoint_every=" + std::to_string(kCheckpointEvery) +
                    " --set train.log_every=" + std::to_string(kLogEvery) + " --set train.eval_every=500");
}

// The env step of the last complete row of progress.csv (0 when none).
int64_t last_logged_step(const std::string& run) {
  return std::max<int64_t>(0, usc::last_logged_step(run + "/progress.csv"));
}

uint64_t kill_seed() {
  if (const char* s = std::getenv("USC_KILL_SEED")) return std::strtoull(s, nullptr, 10);
  return static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
}

}  // namespace

TEST(KillAndResume, SigkillAtRandomMomentsLosesOnlyTheStepsSinceTheLastCheckpoint) {
  const uint64_t seed = kill_seed();
  SCOPED_TRACE("rerun with USC_KILL_SEED=" + std::to_string(seed));
  std::printf("kill moments from USC_KILL_SEED=%llu\n", static_cast<unsigned long long>(seed));
  usc::Rng rng(seed);
  const std::string tmp = scratch_dir("kill");
  const std::string ref = tmp + "/ref", run = tmp + "/run";

  const ProcResult r0 = run_usc(train_args(ref) + split_args("--json"), tmp + "/logs");
  ASSERT_EQ(r0.code, 0) << r0.err;
  const auto ref_final = nlohmann::json::parse(r0.last_out_line());

  int kills = 0;
  bool completed = false;
  for (int round = 0; round < 4 && !completed; ++round) {
    const std::string log = tmp + "/round" + std::to_string(round);
    fs::create_directories(log);
    const auto args = round == 0 ? train_args(run) : split_args("resume --run " + run);
    UscProcess p(args, log);
    // Kill after a random logged step (later in every round), plus up to 20 ms of jitter so the
    // signal lands anywhere: inside a step, a log write, a test round or a checkpoint write.
    const int64_t lo = last_logged_step(run) + 1;
    const int64_t target = lo + static_cast<int64_t>(rng.below(static_cast<uint64_t>(std::max<int64_t>(1, kSteps - 300 - lo))));
    const auto jitter = std::chrono::microseconds(rng.below(20000));
    while (p.running() && last_logged_step(run) < target) std::this_thread::sleep_for(std::chrono::microseconds(300));
    std::this_thread::sleep_for(jitter);
    if (!p.running()) {
      const ProcResult r = p.wait();
      ASSERT_EQ(r.code, 0) << r.err;
      completed = true;
      break;
    }
    p.kill(SIGKILL);
    const ProcResult r = p.wait();
    if (r.signal == 0) {  // it finished between the last check and the signal
      ASSERT_EQ(r.code, 0) << r.err;
      completed = true;
      break;
    }
    ASSERT_EQ(r.signal, SIGKILL) << "exit " << r.code << " " << r.err;
    ++kills;

    // What is on disk now: the newest checkpoint must be intact and recent.
    const int64_t logged = last_logged_step(run);
    usc::CheckpointStore store(run);
    const auto all = store.list();
    ASSERT_FALSE(all.empty()) << "no checkpoint after a kill at logged step " << logged;
    EXPECT_EQ(usc::CheckpointStore::verify(all.front()), "") << all.front().dir;
    const int64_t ckpt = all.front().step;
    std::printf("round %d: killed after logged step %lld (target %lld); newest checkpoint at %lld\n", round,
                static_cast<long long>(logged), static_cast<long long>(target), static_cast<long long>(ckpt));
    EXPECT_LE(logged - ckpt, kCheckpointEvery) << "more than checkpoint_every steps since the newest checkpoint";
    EXPECT_GE(ckpt, 0);
  }
  EXPECT_GE(kills, 1) << "the run finished before any kill: the test did not test anything";
  if (!completed) {
    const ProcResult r = run_usc(split_args("resume --run " + run + " --json"), tmp + "/logs");
    ASSERT_EQ(r.code, 0) << r.err;
  }

  // The killed-and-resumed run is the uninterrupted one.
  const auto fin = nlohmann::json::parse(usc::read_file(run + "/final.json"));
  EXPECT_EQ(fin["status"], "completed");
  EXPECT_EQ(fin["total_env_steps"], kSteps);
  EXPECT_EQ(fin["parameter_hash"], ref_final["parameter_hash"]);
  EXPECT_EQ(fin["episodes"], ref_final["episodes"]);
  EXPECT_EQ(fin["updates"], ref_final["updates"]);
  EXPECT_EQ(fin["final_test"], ref_final["final_test"]);
  EXPECT_EQ(progress_without_clock(usc::read_file(run + "/progress.csv")),
            progress_without_clock(usc::read_file(ref + "/progress.csv")));
  EXPECT_EQ(metrics_without_timings(usc::read_file(run + "/metrics.jsonl")),
            metrics_without_timings(usc::read_file(ref + "/metrics.jsonl")));
  // The run folder is complete and holds nothing half-written.
  for (const char* e : {"config.json", "progress.csv", "metrics.jsonl", "final.json", "agent.bin", "checkpoints"})
    EXPECT_TRUE(fs::exists(run + "/" + e)) << e;
  // Every checkpoint folder is intact, and nothing temporary or half-pruned is left (a kill while an
  // old checkpoint was being pruned left part of it without a manifest: finding F8, covered
  // deterministically by CheckpointFaults.HalfDeletedOldCheckpointIsRemoved*).
  for (const auto& e : fs::directory_iterator(run + "/checkpoints")) {
    const std::string n = e.path().filename().string();
    EXPECT_EQ(n.rfind(".tmp-", 0), std::string::npos) << "left in checkpoints/: " << n;
    if (n.rfind("step-", 0) == 0 && fs::exists(e.path() / "MANIFEST.json")) {
      EXPECT_EQ(usc::CheckpointStore::verify({std::atoll(n.c_str() + 5), e.path().string()}), "") << n;
    } else {
      ADD_FAILURE() << "unexpected entry in checkpoints/: " << n;
    }
  }
  fs::remove_all(tmp);
}
