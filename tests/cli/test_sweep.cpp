// Tests the `usc sweep` and `usc table` commands end to end on tiny runs: the local pool, skip and
// resume, shards, a failing item, a SIGKILLed pool that ends with the same results as an
// uninterrupted one, a SIGTERMed pool that exits and resumes, and the Slurm array script.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/reliability/usc_process.h"

namespace usc::reltest {
namespace {

namespace fs = std::filesystem;

// Four small items: 2 agents x 2 seeds, a few hundred steps of tiny networks.
std::string write_grid(const std::string& dir, const std::string& envs = "[CarGoal1]", int steps = 400) {
  const std::string path = dir + "/grid.yaml";
  std::ofstream(path) << "name: tiny\nenvs: " << envs << "\nagents: [sc, usc]\nseeds: [0, 1]\nsteps: " << steps << "\n"
                      << "set:\n"
                         "  agent.actor_hidden: [8, 8]\n  agent.critic_hidden: [8, 8]\n  agent.batch: 16\n"
                         "  agent.warmup_steps: 40\n  agent.update_after: 40\n  agent.usc.refine_n: 4\n"
                         "  agent.usc.penalty_batch: 8\n  agent.usc.n_actions: 4\n  train.max_episode_steps: 60\n"
                         "  train.eval_every: 0\n  train.eval_episodes: 1\n  train.log_every: 50\n"
                         "  train.checkpoint_every: 100\n"
                         "eval: {episodes: 2}\n";
  return path;
}

nlohmann::json last_json(const ProcResult& r) { return nlohmann::json::parse(r.last_out_line()); }

// Every item's result without its wall-clock time.
std::map<std::string, nlohmann::json> results_of(const std::string& sweep) {
  std::map<std::string, nlohmann::json> out;
  for (const auto& e : fs::directory_iterator(sweep + "/runs")) {
    const std::string f = e.path().string() + "/result.json";
    if (!fs::exists(f)) continue;
    nlohmann::json j = nlohmann::json::parse(slurp(f));
    j.erase("wall_seconds");
    out[e.path().filename().string()] = j;
  }
  return out;
}

TEST(SweepCli, PlanRunSkipStatusCollectTable) {
  const std::string d = scratch_dir("sweep_basic");
  const std::string grid = write_grid(d);
  const std::string sw = d + "/sw";
  auto r = run_usc({"sweep", "plan", grid, "--out", sw, "--json"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(last_json(r)["runs"], 4);
  r = run_usc({"sweep", "run", sw, "--jobs", "2", "--json"}, d);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(last_json(r), nlohmann::json({{"completed", 4}, {"failed", 0}, {"skipped", 0}}));
  const auto first = results_of(sw);
  EXPECT_EQ(first.size(), 4u);
  r = run_usc({"sweep", "run", sw, "--jobs", "2", "--json"}, d);
  EXPECT_EQ(last_json(r), nlohmann::json({{"completed", 0}, {"failed", 0}, {"skipped", 4}})) << "finished items are skipped";
  r = run_usc({"sweep", "status", sw, "--json"}, d);
  EXPECT_EQ(last_json(r)["done"], 4);
  EXPECT_EQ(last_json(r)["unfinished"], "");
  EXPECT_EQ(last_json(r)["begun_items"], nlohmann::json::array()) << "a finished sweep has no item half-way";
  r = run_usc({"sweep", "collect", sw, "--json"}, d);
  EXPECT_EQ(last_json(r)["rows"], 4);
  const auto lines = lines_of(slurp(sw + "/results.csv"));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("id,index,env,agent,label,seed,steps,cost_limit,episodes,return_mean,return_std,cost_mean,", 0), 0u);
  r = run_usc({"table", sw, "--kind", "table1"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| CarGoal1 (1.00) | 2 |"), std::string::npos) << r.out;
  // The same item run by hand gives the same figures: the sweep adds nothing to a run.
  const nlohmann::json m = nlohmann::json::parse(slurp(sw + "/manifest.json"));
  const auto& it = m["items"][3];
  std::vector<std::string> args = {"train", "--env", "CarGoal1", "--agent", it["agent"], "--seed", "1", "--steps", "400",
                                   "--out", d + "/by_hand", "--set", "train.progress=none"};
  for (const auto& s : it["sets"]) args.insert(args.end(), {"--set", s.get<std::string>()});
  ASSERT_EQ(run_usc(args, d).code, 0);
  r = run_usc({"eval", "--run", d + "/by_hand", "--episodes", "2", "--json"}, d);
  const nlohmann::json by_hand = last_json(r);
  const nlohmann::json& swept = first.at(it["id"].get<std::string>());
  EXPECT_EQ(swept["eval"]["return_mean"], by_hand["return_mean"]);
  EXPECT_EQ(swept["eval"]["cost_mean"], by_hand["cost_mean"]);
}

TEST(SweepCli, ShardsCoverEveryItemOnceAndIndexRunsOne) {
  const std::string d = scratch_dir("sweep_shards");
  const std::string sw = d + "/sw";
  ASSERT_EQ(run_usc({"sweep", "plan", write_grid(d), "--out", sw}, d).code, 0);
  int completed = 0;
  for (const char* s : {"0/3", "1/3", "2/3"}) {
    const auto r = run_usc({"sweep", "run", sw, "--shard", s, "--json"}, d);
    ASSERT_EQ(r.code, 0) << r.err;
    completed += last_json(r)["completed"].get<int>();
    EXPECT_EQ(last_json(r)["skipped"], 0) << "no item belongs to two shards";
  }
  EXPECT_EQ(completed, 4);
  auto r = run_usc({"sweep", "run", sw, "--index", "2", "--json"}, d);
  EXPECT_EQ(last_json(r)["skipped"], 1);
  r = run_usc({"sweep", "run", sw, "--index", "4"}, d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--index: 4 is out of range (the sweep has 4 items: 0..3)"), std::string::npos) << r.err;
  r = run_usc({"sweep", "run", sw, "--shard", "3/3"}, d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--shard: '3/3' is not K/N with 0 <= K < N"), std::string::npos) << r.err;
}

TEST(SweepCli, AFailingItemIsRecordedAndDoesNotStopTheOthers) {
  const std::string d = scratch_dir("sweep_fail");
  fs::copy_file(std::string(USC_SOURCE_DIR) + "/scenarios/car_goal1.yaml", d + "/level.yaml");
  const std::string sw = d + "/sw";
  ASSERT_EQ(run_usc({"sweep", "plan", write_grid(d, "[level.yaml, CarGoal1]", 200), "--out", sw}, d).code, 0);
  std::ofstream(d + "/level.yaml") << "objects: [\n";  // broken after planning
  auto r = run_usc({"sweep", "run", sw, "--jobs", "2", "--json"}, d);
  EXPECT_EQ(r.code, 1) << "the exit code says some item failed";
  EXPECT_EQ(last_json(r), nlohmann::json({{"completed", 4}, {"failed", 4}, {"skipped", 0}}));
  EXPECT_NE(r.err.find("level.yaml"), std::string::npos) << r.err;
  r = run_usc({"sweep", "status", sw, "--json"}, d);
  EXPECT_EQ(last_json(r)["failed"], 4);
  EXPECT_EQ(last_json(r)["unfinished"], "0-3");
  r = run_usc({"sweep", "status", sw, "--pending-array"}, d);
  EXPECT_EQ(r.last_out_line(), "0-3");
}

// The interruption tests' prelude: two plans of one grid in d/a and d/b, d/a run uninterrupted (the reference).
void plan_two_and_run_the_first(const std::string& d, const std::string& jobs) {
  const std::string grid = write_grid(d, "[CarGoal1]", 4000);
  ASSERT_EQ(run_usc({"sweep", "plan", grid, "--out", d + "/a"}, d).code, 0);
  ASSERT_EQ(run_usc({"sweep", "plan", grid, "--out", d + "/b"}, d).code, 0);
  ASSERT_EQ(run_usc({"sweep", "run", d + "/a", "--jobs", jobs}, d).code, 0);
}

TEST(SweepCli, AKilledPoolEndsWithTheResultsOfAnUninterruptedOne) {
  const std::string d = scratch_dir("sweep_kill");
  ASSERT_NO_FATAL_FAILURE(plan_two_and_run_the_first(d, "2"));
  // SIGKILL the pool at a random moment while items run (its workers die with it), then run again.
  std::mt19937 rng(static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count()));
  const int wait_ms = 200 + static_cast<int>(rng() % 700);
  {
    fs::create_directories(d + "/kill");
    UscProcess p({"sweep", "run", d + "/b", "--jobs", "2"}, d + "/kill");
    std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
    p.kill(SIGKILL);
    p.wait();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the workers' PDEATHSIG
  const auto r = run_usc({"sweep", "run", d + "/b", "--jobs", "2", "--json"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(last_json(r)["completed"].get<int>(), 0) << "the kill interrupted the sweep";
  EXPECT_EQ(results_of(d + "/a"), results_of(d + "/b")) << "killed after " << wait_ms << " ms";
}

// SIGTERM to a pool with items still pending: the running item checkpoints, the pool exits (it used to
// wait forever for the pending ones) and says how to resume; running it again ends as an uninterrupted run.
TEST(SweepCli, AStoppedPoolExitsAndResumesToTheSameResults) {
  const std::string d = scratch_dir("sweep_stop");
  ASSERT_NO_FATAL_FAILURE(plan_two_and_run_the_first(d, "1"));
  fs::create_directories(d + "/stop");
  UscProcess p({"sweep", "run", d + "/b", "--jobs", "1"}, d + "/stop");
  auto item_started = [&] {
    if (!fs::exists(d + "/b/runs")) return false;
    for (const auto& e : fs::directory_iterator(d + "/b/runs"))
      if (fs::exists(e.path() / "run" / "progress.csv")) return true;
    return false;
  };
  for (int i = 0; i < 600 && p.running() && !item_started(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(p.running()) << "the first item finished before the stop could be sent";
  p.kill(SIGTERM);
  int waited_ms = 0;
  while (p.running() && waited_ms < 60000) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    waited_ms += 50;
  }
  ASSERT_FALSE(p.running()) << "the pool did not exit within 60 s of SIGTERM";
  const ProcResult stopped = p.wait();
  EXPECT_NE(stopped.code, 0);
  EXPECT_NE(stopped.err.find("sweep run: stopped; run the same command again to resume"), std::string::npos)
      << stopped.err;
  EXPECT_LT(results_of(d + "/b").size(), 4u) << "items were still pending when the stop came";
  // The status names the interrupted item, how far it got and the checkpoint a resume starts from.
  const auto status = run_usc({"sweep", "status", d + "/b", "--json"}, d);
  ASSERT_EQ(status.code, 0) << status.err;
  const auto begun = last_json(status)["begun_items"];
  EXPECT_LE(begun.size(), 1u) << "one worker: at most one item was cut short";
  for (const auto& b : begun) {
    EXPECT_EQ(b["state"], "pending");
    EXPECT_EQ(b["steps"], 4000);
    EXPECT_GE(b["checkpoint"].get<int64_t>(), 0) << "the stop writes a checkpoint";
    EXPECT_NE(status.out.find("pending [" + std::to_string(b["index"].get<int>()) + "]"), std::string::npos) << status.out;
  }
  const auto r = run_usc({"sweep", "run", d + "/b", "--jobs", "1", "--json"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(results_of(d + "/a"), results_of(d + "/b"));
}

TEST(SweepCli, SlurmScriptIsAnArrayOfSweepRunIndex) {
  const std::string d = scratch_dir("sweep_slurm");
  const std::string sw = d + "/sw";
  ASSERT_EQ(run_usc({"sweep", "plan", write_grid(d), "--out", sw}, d).code, 0);
  auto r = run_usc({"sweep", "slurm", sw, "--max-parallel", "2", "--time", "00:10:00", "--partition", "debug", "--json"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string s = slurp(last_json(r)["sbatch"].get<std::string>());
  EXPECT_NE(s.find("#SBATCH --array=0-3%2\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --time=00:10:00\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --partition=debug\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --requeue\n"), std::string::npos);
  EXPECT_NE(s.find(" sweep run '" + fs::absolute(sw).lexically_normal().string() + "' --index \"$SLURM_ARRAY_TASK_ID\""),
            std::string::npos) << s;
  EXPECT_NE(s.find("--pending-array"), std::string::npos) << "says how to resubmit the unfinished items";
  r = run_usc({"sweep", "slurm", sw, "--time", "soon"}, d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--time: 'soon' is not a Slurm time"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace usc::reltest
