// The training loop on a fake env and agent: bookkeeping, run folder, resume, guards, allocation.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "tests/counting_new.h"   // counts heap allocations (the loop must make none after warm-up)
#include "tests/golden_lines.h"
#include "tests/train/fakes.h"
#include "train/finite.h"
#include "train/run_setup.h"
#include "train/stop_signal.h"
#include "train/trainer.h"

namespace fs = std::filesystem;
using namespace usc;
using usc::testing_fakes::FakeAgent;
using usc::testing_fakes::FakeEnv;


namespace {

std::string fresh_dir(const std::string& name) {
  const std::string d = (fs::temp_directory_path() / ("usc_train_test_" + name + "_" + std::to_string(::getpid()))).string();
  fs::remove_all(d);
  fs::create_directories(d);  // the Trainer writes into a run folder its owner made
  return d;
}

RunConfig fake_config(int64_t steps) {
  RunConfig rc;
  rc.env_id = "Fake";
  rc.agent_name = "sc";
  rc.train.steps = steps;
  rc.train.seed = 3;
  rc.train.eval_every = 100;
  rc.train.eval_episodes = 2;
  rc.train.log_every = 50;
  rc.train.checkpoint_every = 100;
  rc.train.keep_checkpoints = 2;
  rc.train.progress = "none";
  rc.agent.obs_dim = 3;
  rc.agent.act_dim = 1;
  rc.agent.warmup_steps = 30;
  rc.agent.update_after = 20;
  rc.agent.batch = 8;
  rc.agent.updates_per_step = 1;
  return rc;
}

struct Rig {
  FakeEnv* env;
  FakeEnv* test_env;
  FakeAgent* agent;
  std::unique_ptr<Trainer> trainer;
  std::vector<std::string> warnings;
};

std::unique_ptr<Rig> make_rig(const std::string& dir, const RunConfig& rc, int ep_steps = 20) {
  auto rig = std::make_unique<Rig>();
  auto env = std::make_unique<FakeEnv>(ep_steps);
  auto test_env = std::make_unique<FakeEnv>(ep_steps);
  auto agent = std::make_unique<FakeAgent>(static_cast<uint64_t>(rc.train.seed));
  rig->env = env.get();
  rig->test_env = test_env.get();
  rig->agent = agent.get();
  TrainerOptions o;
  o.run_dir = dir;
  o.config = rc;
  Rig* r = rig.get();
  o.warn = [r](const std::string& m) { r->warnings.push_back(m); };
  rig->trainer = std::make_unique<Trainer>(o, std::move(env), std::move(test_env), std::move(agent));
  return rig;
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(Trainer, RunFolderIsCompleteAndFinite) {
  const std::string dir = fresh_dir("complete");
  auto rig = make_rig(dir, fake_config(250));
  const nlohmann::json f = rig->trainer->run();
  for (const char* e : {"progress.csv", "metrics.jsonl", "final.json", "agent.bin", "checkpoints"})
    EXPECT_TRUE(fs::exists(dir + "/" + e)) << e;
  const auto rows = lines_of(dir + "/progress.csv");
  ASSERT_GE(rows.size(), 6u);
  EXPECT_EQ(rows[0], progress_csv_header());
  EXPECT_EQ(rows.back().substr(0, 4), "250,");  // the last row is the end of the run
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].find("nan"), std::string::npos) << rows[i];
    EXPECT_EQ(rows[i].find("inf"), std::string::npos) << rows[i];
  }
  for (const auto& l : lines_of(dir + "/metrics.jsonl")) {
    const auto m = nlohmann::json::parse(l);
    EXPECT_TRUE(m.at("lambda").is_number());
    EXPECT_TRUE(m.at("steps_per_s").is_number());
    EXPECT_TRUE(m.contains("mean_u"));  // null: the fake agent has no uncertainty
  }
  const auto fj = nlohmann::json::parse(read_file(dir + "/final.json"));
  EXPECT_EQ(fj, f);
  EXPECT_EQ(fj["status"], "completed");
  EXPECT_EQ(fj["total_env_steps"], 250);
  EXPECT_TRUE(fj["final_test"]["return_mean"].is_number());
  EXPECT_EQ(fj["final_test_step"], 250);
  const double pct = fj["loop_overhead_percent"];
  EXPECT_GE(pct, 0.0);
  EXPECT_LE(pct, 100.0);
  EXPECT_EQ(fj["parameter_hash"].get<std::string>().size(), 16u);
  // Checkpoints at 100, 200 and the final one at 250; two kept.
  CheckpointStore store(dir);
  const auto cks = store.list();
  ASSERT_EQ(cks.size(), 2u);
  EXPECT_EQ(cks[0].step, 250);
  EXPECT_EQ(cks[1].step, 200);
  EXPECT_EQ(CheckpointStore::verify(cks[0]), "");
  fs::remove_all(dir);
}

TEST(Trainer, WarmupUpdatesTruncationAndEpisodeEnds) {
  const std::string dir = fresh_dir("bookkeeping");
  RunConfig rc = fake_config(200);
  rc.train.eval_every = 0;
  rc.train.eval_episodes = 0;
  rc.agent.updates_per_step = 2;
  auto rig = make_rig(dir, rc);
  rig->trainer->run();
  EXPECT_EQ(rig->agent->random_actions, 30);            // warm-up
  EXPECT_EQ(rig->agent->acts, 170);                     // explore actions after it
  EXPECT_EQ(rig->agent->updates, 2 * (200 - 20 + 1));   // from step 20 on, 2 per step
  EXPECT_EQ(rig->env->total_steps, 200);
  EXPECT_EQ(static_cast<int64_t>(rig->agent->episode_costs.size()), rig->trainer->episodes());
  EXPECT_GE(rig->agent->begins, rig->trainer->episodes());      // one per episode started
  EXPECT_LE(rig->agent->begins, rig->trainer->episodes() + 1);  // (the last may still be running)
  // Every transition stored as terminal came from a real termination, never from the time limit.
  EXPECT_LE(rig->agent->terminals, rig->trainer->episodes());
  fs::remove_all(dir);
}

TEST(Trainer, TruncationIsNotTerminal) {
  const std::string dir = fresh_dir("trunc");
  RunConfig rc = fake_config(100);
  rc.train.eval_episodes = 0;
  auto rig = std::make_unique<Rig>();
  auto env = std::make_unique<FakeEnv>(10, /*terminate_on_goal=*/false);
  auto agent = std::make_unique<FakeAgent>(1);
  FakeAgent* a = agent.get();
  TrainerOptions o;
  o.run_dir = dir;
  o.config = rc;
  Trainer t(o, std::move(env), std::make_unique<FakeEnv>(10, false), std::move(agent));
  t.run();
  EXPECT_EQ(t.episodes(), 10);
  EXPECT_EQ(a->terminals, 0);  // all ten episodes ended by the time limit: all bootstrap
  // A shorter limit from the config truncates earlier.
  const std::string dir2 = fresh_dir("trunc2");
  rc.train.max_episode_steps = 5;
  o.run_dir = dir2;
  o.config = rc;
  Trainer t2(o, std::make_unique<FakeEnv>(10, false), std::make_unique<FakeEnv>(10, false), std::make_unique<FakeAgent>(1));
  t2.run();
  EXPECT_EQ(t2.episodes(), 20);
  fs::remove_all(dir);
  fs::remove_all(dir2);
}

TEST(Trainer, TestRoundsUseTheirOwnEnvAndFixedSeeds) {
  const std::string dir = fresh_dir("testenv");
  auto rig = make_rig(dir, fake_config(200));
  const uint64_t train_seeds_before = rig->env->resets;
  rig->trainer->run();
  EXPECT_GT(rig->env->resets, static_cast<int>(train_seeds_before));
  // Rounds at 100 and 200, 2 episodes each; the final round coincides with step 200.
  EXPECT_EQ(rig->test_env->resets, 4);
  EXPECT_EQ(rig->test_env->last_seed, episode_seed(3, kTestEpisodes, 1));
  fs::remove_all(dir);
}

TEST(Trainer, EveryTestEpisodesCostReachesTheAgentInOrder) {
  // What agent.lambda.signal: test feeds lambda: each round's episodes, the ones its test row averages.
  const std::string dir = fresh_dir("testcosts");
  RunConfig rc = fake_config(250);
  rc.train.eval_episodes = 3;
  auto rig = make_rig(dir, rc);
  rig->trainer->run();
  const std::vector<double>& got = rig->agent->test_episode_costs;
  ASSERT_EQ(got.size(), 9u) << "rounds at 100, 200 and the end (250), 3 episodes each";
  // The same episodes again on a fresh env (test rounds reset with fixed seeds, so only the policy differs
  // between rounds): the last round's costs are the final policy's.
  FakeEnv env(20);
  Evaluator ev(3, 1, 3);
  ev.run(env, *rig->agent, 3, kTestEpisodes, 3, 0);
  for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(got[static_cast<size_t>(6 + j)], ev.episodes()[static_cast<size_t>(j)].cost) << j;
  const auto fj = nlohmann::json::parse(read_file(dir + "/final.json"));
  EXPECT_DOUBLE_EQ(fj["final_test"]["cost_mean"].get<double>(), (got[6] + got[7] + got[8]) / 3.0);
  EXPECT_EQ(rig->agent->episode_costs.size(), fj["episodes"].get<size_t>()) << "training episodes go to end_episode";
  fs::remove_all(dir);
}

TEST(Trainer, ResumeEqualsUninterrupted) {
  const std::string a = fresh_dir("resume_a"), b = fresh_dir("resume_b");
  // Uninterrupted.
  auto ra = make_rig(a, fake_config(330));
  ra->trainer->run();
  const uint64_t want = ra->agent->parameter_hash();
  // Stopped at 137 (mid-episode: the final checkpoint stores the episode's actions so far) ...
  {
    RunConfig rc = fake_config(137);
    auto rb = make_rig(b, rc);
    rb->trainer->run();
    EXPECT_NE(rb->agent->parameter_hash(), want);
  }
  // ... then resumed by a fresh trainer to 330.
  RunConfig rc = fake_config(330);
  auto rc2 = make_rig(b, rc);
  EXPECT_EQ(rc2->trainer->restore(), 137);
  rc2->trainer->run();
  EXPECT_EQ(rc2->agent->parameter_hash(), want);
  EXPECT_EQ(rc2->trainer->episodes(), ra->trainer->episodes());
  // The logs were cut back to the checkpoint: no step appears twice.
  std::set<std::string> steps;
  for (const auto& l : lines_of(b + "/progress.csv")) EXPECT_TRUE(steps.insert(l.substr(0, l.find(','))).second) << l;
  fs::remove_all(a);
  fs::remove_all(b);
}

// True if tests/golden/hashes.txt holds lines of this CPU ("<flavour>/<arch> ..."): its tuning was measured to
// give other floats than the flavour's generic lines, which the old-build fixture below was written with.
static bool cpu_has_own_golden_lines(const std::string& arch) {
  if (arch.empty()) return false;
  const std::string tail = "/" + arch;
  for (const GoldenEntry& e : golden_entries(read_file(golden_file()))) {
    const std::string& f = e.flavour;
    if (e.parsed && f.size() > tail.size() && f.compare(f.size() - tail.size(), tail.size(), tail) == 0) return true;
  }
  return false;
}

// A run folder written by the build before the trainer state became a struct (tests/train/data/README.md),
// killed after its step-60 checkpoint (mid-episode), resumed to 150: the parameters and the log rows
// of the old build's uninterrupted run.
TEST(Trainer, OldBuildCheckpointResumesExactly) {
  // The fixture was written by a gcc Release build with AVX-512 (-O3 -march=native). Resuming replays the
  // current episode's actions and checks the observation's hash, which other float code (a portable or
  // a sanitized -O2 build) does not reproduce bit for bit: there the check would test the compiler.
#if defined(__SANITIZE_ADDRESS__) || !defined(__AVX512F__) || !defined(NDEBUG) || defined(__clang__)
  GTEST_SKIP() << "the fixture's floats come from a gcc AVX-512 Release build";
#endif
#if defined(USC_NATIVE_ARCH)
  // Nor does every AVX-512 CPU: on rocketlake- and icelake-server-tuned builds (GCC's -march=native names) the
  // second episode's return differs in the 8th digit (0.03118035461 vs the fixture's 0.03118034644). A CPU whose
  // float code differs from the generic avx512 flavour has golden lines of its own (tests/golden/hashes.txt).
  if (cpu_has_own_golden_lines(USC_NATIVE_ARCH)) GTEST_SKIP() << "the fixture's floats come from another CPU's tuning";
#endif
  const std::string dir = fresh_dir("old_build");
  const std::string data = std::string(USC_SOURCE_DIR) + "/tests/train/data";
  fs::copy(data + "/old_build_run", dir, fs::copy_options::recursive);
  const nlohmann::json f = resume_run(dir, 150);
  EXPECT_EQ(f["status"], "completed");
  EXPECT_EQ(f["total_env_steps"], 150);
  EXPECT_EQ(f["parameter_hash"], "ab9387a4dacf3895");
  std::vector<std::string> rows;
  for (const auto& l : lines_of(dir + "/progress.csv")) {  // without the wall-clock columns Time, Time/FPS
    size_t cut = l.size();
    for (int k = 0; k < 2; ++k) cut = l.rfind(',', cut - 1);
    rows.push_back(l.substr(0, cut));
  }
  EXPECT_EQ(rows, lines_of(data + "/old_build_uninterrupted_150.csv"));
  fs::remove_all(dir);
}

TEST(Trainer, DamagedCheckpointFallsBackToThePreviousOne) {
  const std::string dir = fresh_dir("damaged");
  auto rig = make_rig(dir, fake_config(200));
  rig->trainer->run();
  CheckpointStore store(dir);
  auto cks = store.list();
  ASSERT_EQ(cks.size(), 2u);
  {  // flip a byte of the newest agent file
    std::fstream f(cks[0].dir + "/agent.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(20);
    f.put('\x7f');
  }
  auto r2 = make_rig(dir, fake_config(300));
  EXPECT_EQ(r2->trainer->restore(), 100);
  ASSERT_EQ(r2->warnings.size(), 1u);
  EXPECT_NE(r2->warnings[0].find("checksum mismatch"), std::string::npos) << r2->warnings[0];
  EXPECT_TRUE(fs::exists(dir + "/checkpoints/corrupt-step-000000000200"));
  fs::remove_all(dir);
}

TEST(Trainer, TruncatedCheckpointFallsBackToo) {
  const std::string dir = fresh_dir("truncated");
  auto rig = make_rig(dir, fake_config(200));
  rig->trainer->run();
  CheckpointStore store(dir);
  const auto cks = store.list();
  ASSERT_EQ(cks.size(), 2u);
  fs::resize_file(cks[0].dir + "/trainer.json", 10);  // a write cut short
  auto r2 = make_rig(dir, fake_config(300));
  EXPECT_EQ(r2->trainer->restore(), 100);
  ASSERT_EQ(r2->warnings.size(), 1u);
  EXPECT_NE(r2->warnings[0].find("trainer.json has 10 bytes, manifest says"), std::string::npos) << r2->warnings[0];
  r2->trainer->run();  // and the run completes from there
  EXPECT_EQ(r2->trainer->steps(), 300);
  fs::remove_all(dir);
}

TEST(Trainer, NoUsableCheckpointIsAClearError) {
  const std::string dir = fresh_dir("nockpt");
  auto rig = make_rig(dir, fake_config(100));
  try {
    rig->trainer->restore();
    FAIL();
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("no usable checkpoint"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Trainer, AMissingRunFolderIsAClearErrorAndIsNotCreated) {
  // One place makes a run folder (prepare_new_run_dir); a Trainer pointed elsewhere says so.
  const std::string dir = fresh_dir("missing") + "/not_made";
  try {
    make_rig(dir, fake_config(100));
    FAIL() << "a Trainer on a missing folder";
  } catch (const UscError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": no such run folder (train_new_run or prepare_new_run_dir makes it)");
  }
  EXPECT_FALSE(fs::exists(dir));
  fs::remove_all(fs::path(dir).parent_path());
}

TEST(Trainer, NonFiniteObservationStopsTheRunAndKeepsTheCheckpoint) {
  const std::string dir = fresh_dir("nan_obs");
  auto rig = make_rig(dir, fake_config(400));
  rig->env->nan_at_step = 234;
  try {
    rig->trainer->run();
    FAIL() << "no divergence reported";
  } catch (const DivergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("non-finite observation (element 1 = nan)"), std::string::npos) << m;
    EXPECT_NE(m.find("env step 234"), std::string::npos) << m;
    EXPECT_NE(m.find("last good checkpoint kept"), std::string::npos) << m;
    EXPECT_NE(m.find("step-000000000200"), std::string::npos) << m;
  }
  const auto fj = nlohmann::json::parse(read_file(dir + "/final.json"));
  EXPECT_EQ(fj["status"], "diverged");
  CheckpointStore store(dir);
  ASSERT_FALSE(store.list().empty());
  EXPECT_EQ(store.list()[0].step, 200);
  EXPECT_EQ(CheckpointStore::verify(store.list()[0]), "");
  fs::remove_all(dir);
}

TEST(Trainer, NonFiniteActionAndLossAreNamed) {
  {
    const std::string dir = fresh_dir("nan_act");
    auto rig = make_rig(dir, fake_config(300));
    rig->agent->nan_action_after = 50;
    try { rig->trainer->run(); FAIL(); } catch (const DivergenceError& e) {
      EXPECT_NE(std::string(e.what()).find("non-finite action"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("env step 81"), std::string::npos) << e.what();  // 30 warm-up + 51st act
    }
    fs::remove_all(dir);
  }
  {
    const std::string dir = fresh_dir("nan_loss");
    auto rig = make_rig(dir, fake_config(300));
    rig->agent->nan_loss_at = 17;
    try { rig->trainer->run(); FAIL(); } catch (const DivergenceError& e) {
      EXPECT_NE(std::string(e.what()).find("reward_critic_loss (nan) in update 17"), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
  }
}

TEST(Trainer, StopRequestWritesACheckpoint) {
  const std::string dir = fresh_dir("stop");
  auto rig = make_rig(dir, fake_config(300));
  rig->trainer->run_until(77);
  request_stop();
  try { rig->trainer->run(); FAIL(); } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("interrupted at env step 77"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("usc resume --run"), std::string::npos) << e.what();
  }
  clear_stop_request();
  CheckpointStore store(dir);
  ASSERT_FALSE(store.list().empty());
  EXPECT_EQ(store.list()[0].step, 77);
  fs::remove_all(dir);
}

TEST(Trainer, LoopAllocatesNothingAfterWarmup) {
  const std::string dir = fresh_dir("alloc");
  RunConfig rc = fake_config(100000);
  rc.train.log_every = 1000000;
  rc.train.eval_every = 0;
  rc.train.checkpoint_every = 0;
  auto rig = make_rig(dir, rc);
  rig->trainer->run_until(200);
  {
    test::AllocCount c;
    rig->trainer->run_until(2200);  // 100 episodes, 2000 updates
    EXPECT_EQ(c.count(), 0);
  }
  EXPECT_GT(rig->trainer->times().env, 0.0);
  EXPECT_GT(rig->trainer->times().loop, 0.0);
  fs::remove_all(dir);
}
