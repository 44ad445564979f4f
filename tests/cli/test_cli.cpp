// The `usc train / eval / resume / plot` commands on the real envs and agents, through the binary.
// Includes the fast CI matrix: every agent on every env for a few hundred steps (small networks,
// batch 32, short episodes), each run folder complete and finite.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string out;
  std::string last_line() const {
    std::istringstream in(out);
    std::string l, last;
    while (std::getline(in, l)) if (!l.empty()) last = l;
    return last;
  }
};

Result run(const std::string& args) {
  const std::string cmd = std::string(USC_BINARY_DIR) + "/usc " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string tmp_dir(const std::string& name) {
  const std::string d = (fs::temp_directory_path() / ("usc_cli_" + std::to_string(::getpid()) + "_" + name)).string();
  fs::remove_all(d);
  return d;
}

// Small and fast: the CI settings of docs/training.md.
const char* kSmall =
    " --set agent.actor_hidden=[16,16] --set agent.critic_hidden=[16,16] --set agent.batch=32"
    " --set agent.warmup_steps=50 --set agent.update_after=50 --set agent.usc.refine_n=8"
    " --set train.max_episode_steps=100 --set train.eval_every=150 --set train.eval_episodes=1"
    " --set train.log_every=50 --set train.checkpoint_every=100 --set train.progress=lines";

bool finite_json(const nlohmann::json& j) {
  if (j.is_number()) return std::isfinite(j.get<double>());
  if (j.is_object() || j.is_array()) {
    for (const auto& v : j) if (!finite_json(v)) return false;
  }
  return true;
}

void expect_complete_run(const std::string& dir, int steps, const std::string& label) {
  for (const char* e : {"config.json", "progress.csv", "metrics.jsonl", "final.json", "agent.bin", "checkpoints"})
    ASSERT_TRUE(fs::exists(dir + "/" + e)) << label << ": " << e;
  const auto f = nlohmann::json::parse(usc::read_file(dir + "/final.json"));
  EXPECT_EQ(f["status"], "completed") << label;
  EXPECT_EQ(f["total_env_steps"], steps) << label;
  EXPECT_TRUE(finite_json(f)) << label << ": " << f.dump();
  EXPECT_TRUE(f["final_test"]["return_mean"].is_number()) << label;
  std::ifstream csv(dir + "/progress.csv");
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << label << ": " << line;
    EXPECT_EQ(line.find("inf"), std::string::npos) << label << ": " << line;
  }
  EXPECT_GE(rows, steps / 50) << label;
  std::ifstream jl(dir + "/metrics.jsonl");
  int records = 0;
  while (std::getline(jl, line)) {
    const auto m = nlohmann::json::parse(line);
    ++records;
    EXPECT_TRUE(finite_json(m)) << label << ": " << line;
    EXPECT_TRUE(m.contains("lambda") && m.contains("mean_u") && m.contains("filter_activations")) << label;
  }
  EXPECT_EQ(records, rows) << label;
}

}  // namespace

TEST(CliTrain, EveryAgentOnEveryEnvMakesACompleteFiniteRunFolder) {
  const Result list = run("list --json");
  ASSERT_EQ(list.code, 0) << list.out;
  const auto envs = nlohmann::json::parse(list.last_line())["envs"];
  ASSERT_GE(envs.size(), 8u);
  for (const auto& e : envs) {
    for (const char* agent : {"ddpg", "sc", "csc", "usc-nr", "usc"}) {
      const std::string id = e["id"], label = id + "/" + agent;
      const std::string dir = tmp_dir("matrix");
      const Result r = run("train --env " + id + " --agent " + agent + " --steps 200 --seed 1 --out " + dir + kSmall);
      ASSERT_EQ(r.code, 0) << label << "\n" << r.out;
      expect_complete_run(dir, 200, label);
      fs::remove_all(dir);
    }
  }
}

TEST(CliTrain, ProgressLinesWhenNotATerminal) {
  const std::string dir = tmp_dir("lines");
  const Result r = run("train --env CarGoal1 --agent sc --steps 100 --out " + dir + kSmall);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("step 50/100 (50%)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\r'), std::string::npos);  // no bar redraws into a pipe
  EXPECT_NE(r.out.find("run " + dir), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(CliTrain, ExistingFolderIsNeverOverwrittenSilently) {
  const std::string dir = tmp_dir("exists");
  fs::create_directories(dir);
  usc::write_file_atomic(dir + "/notes.txt", "mine");
  Result r = run("train --env CarGoal1 --agent sc --steps 100 --out " + dir + kSmall);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("exists and is not empty; use --force"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/config.json"));
  r = run("train --env CarGoal1 --agent sc --steps 100 --force --out " + dir + kSmall);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir + "/final.json"));
  EXPECT_EQ(usc::read_file(dir + "/notes.txt"), "mine");  // --force removes only run files
  fs::remove_all(dir);
}

TEST(CliTrain, BadInputIsOneLineAndNothingIsWritten) {
  const std::string dir = tmp_dir("bad");
  struct Case { std::string args, want; };
  const std::vector<Case> cases = {
      {"--env CarGoal9 --agent sc", "unknown env id 'CarGoal9'"},
      {"--env CarGoal1 --agent ppo", "unknown agent 'ppo'"},
      {"--env CarGoal1 --agent sc --set agent.batch=abc", "agent.batch: expected an integer"},
      {"--env CarGoal1 --agent sc --set train.stepz=3", "train.stepz: unknown key (did you mean train.steps?)"},
      {"--env CarGoal1 --agent sc --config /nonexistent.yaml", "/nonexistent.yaml"},
      {"--env CarGoal1 --agent sc --steps 0", "--steps: must be >= 1"},
  };
  for (const auto& c : cases) {
    const Result r = run("train " + c.args + " --out " + dir);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.want), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_EQ(r.out.find("usc: error: "), 0u) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(fs::exists(dir)) << c.args;
  }
}

// Mid-episode stops on the MuJoCo tasks too (the episode prefix is replayed on a fresh env).
TEST(CliResume, MidEpisodeResumeIsExactOnMujocoTasks) {
  for (const auto& [env, agent] : {std::pair<const char*, const char*>{"FetchReachSafe", "csc"},
                                   std::pair<const char*, const char*>{"HalfCheetahVelocity", "usc-nr"}}) {
    const std::string a = tmp_dir("mres_a"), b = tmp_dir("mres_b");
    const std::string common = std::string(" --env ") + env + " --agent " + agent + " --seed 3" + kSmall;
    ASSERT_EQ(run("train --steps 330" + common + " --out " + a).code, 0);
    ASSERT_EQ(run("train --steps 170" + common + " --out " + b).code, 0);
    const Result r = run("resume --run " + b + " --steps 330 --json");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(nlohmann::json::parse(r.last_line())["parameter_hash"],
              nlohmann::json::parse(usc::read_file(a + "/final.json"))["parameter_hash"]) << env << "/" << agent;
    fs::remove_all(a);
    fs::remove_all(b);
  }
}

TEST(CliResume, StoppedAndResumedEqualsUninterrupted) {
  const std::string a = tmp_dir("res_a"), b = tmp_dir("res_b");
  const std::string common = " --env CarGoal1 --agent usc --seed 4" + std::string(kSmall);
  Result r = run("train --steps 330" + common + " --out " + a);
  ASSERT_EQ(r.code, 0) << r.out;
  r = run("train --steps 170" + common + " --out " + b);  // stops mid-episode (episodes of 100)
  ASSERT_EQ(r.code, 0) << r.out;
  r = run("resume --run " + b + " --steps 330 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto fb = nlohmann::json::parse(r.last_line());
  const auto fa = nlohmann::json::parse(usc::read_file(a + "/final.json"));
  EXPECT_EQ(fb["parameter_hash"], fa["parameter_hash"]);
  EXPECT_EQ(fb["episodes"], fa["episodes"]);
  EXPECT_EQ(fb["lambda"], fa["lambda"]);
  EXPECT_EQ(fb["final_test"], fa["final_test"]);
  // Resuming a run that is already there is a clear error.
  r = run("resume --run " + b + " --steps 200");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("already at env step 330"), std::string::npos) << r.out;
  r = run("resume --run /nonexistent/run");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("/nonexistent/run/config.json: not found"), std::string::npos) << r.out;
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(CliEval, JsonHasMeanAndStdOfReturnAndCost) {
  const std::string dir = tmp_dir("eval");
  Result r = run("train --env CarGoal2 --agent csc --steps 120 --out " + dir + kSmall);
  ASSERT_EQ(r.code, 0) << r.out;
  r = run("eval --run " + dir + " --episodes 3 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.last_line());
  for (const char* k : {"return_mean", "return_std", "cost_mean", "cost_std"}) {
    ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_TRUE(std::isfinite(j[k].get<double>())) << k;
  }
  EXPECT_EQ(j["episodes"], 3);
  EXPECT_GE(j["return_std"].get<double>(), 0.0);
  // Deterministic: the same command gives the same figures.
  const Result again = run("eval --run " + dir + " --episodes 3 --json");
  EXPECT_EQ(again.last_line(), r.last_line());
  r = run("eval --run " + dir + " --episodes 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--episodes: must be >= 1"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(CliPlot, TwoSeedsOnePngWithBands) {
  const std::string a = tmp_dir("plot_a"), b = tmp_dir("plot_b"), png = tmp_dir("plot") + ".png";
  ASSERT_EQ(run("train --env CarGoal1 --agent sc --steps 150 --seed 0 --out " + a + kSmall).code, 0);
  ASSERT_EQ(run("train --env CarGoal1 --agent sc --steps 150 --seed 1 --out " + b + kSmall).code, 0);
  const Result r = run("plot --runs " + a + " " + b + " --out " + png);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("1 curve from 2 runs (test episodes)"), std::string::npos) << r.out;
  const std::string bytes = usc::read_file(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const Result bad = run("plot --runs /nonexistent --out " + png);
  EXPECT_EQ(bad.code, 2);
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove(png);
}

TEST(CliCostmap, TrainedCarRunGetsPredictedAndTrueMapsWithMetrics) {
  const std::string dir = tmp_dir("cmap"), out = tmp_dir("cmap_out");
  ASSERT_EQ(run("train --env CarGoal2 --agent usc --steps 120 --out " + dir + kSmall).code, 0);
  const Result r = run("costmap --run " + dir + " --out " + out + " --grid 24 --headings 4 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.last_line());
  for (const char* k : {"gradient_mse", "contrast_error", "entropy_error"})
    EXPECT_TRUE(std::isfinite(j["prediction"][k].get<double>())) << k;
  for (const char* f : {"metrics.json", "predicted.png", "indicator.png", "comparison.png"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  fs::remove_all(dir);
  fs::remove_all(out);
}

namespace {
// Starts `usc train ...` as a child process (output to `log`); returns its pid.
pid_t spawn_train(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::freopen(log.c_str(), "w", stdout);
    (void)f;
    dup2(fileno(stdout), 2);
    std::vector<char*> argv;
    const std::string bin = std::string(USC_BINARY_DIR) + "/usc";
    argv.push_back(const_cast<char*>(bin.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

std::vector<std::string> split_args(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Waits until the run has a checkpoint beyond step 0 (or 30 s pass).
bool wait_for_checkpoint(const std::string& dir) {
  for (int i = 0; i < 3000; ++i) {
    std::error_code ec;
    if (fs::is_directory(dir + "/checkpoints", ec))
      for (const auto& e : fs::directory_iterator(dir + "/checkpoints", ec))
        if (e.path().filename().string().rfind("step-", 0) == 0 && e.path().filename() != "step-000000000000")
          return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}
}  // namespace

// Killed with SIGKILL at some moment after its first periodic checkpoint, a run resumes and ends
// with exactly the parameters of a run never killed (nothing lost beyond the steps since the checkpoint).
TEST(CliResume, SigkillThenResumeEqualsUninterrupted) {
  const std::string a = tmp_dir("kill_a"), b = tmp_dir("kill_b");
  const std::string common = "train --env CarGoal1 --agent sc --steps 1500 --seed 2" + std::string(kSmall);
  Result r = run(common + " --out " + a);
  ASSERT_EQ(r.code, 0) << r.out;
  const pid_t pid = spawn_train(split_args(common + " --out " + b), b + ".log");
  ASSERT_GT(pid, 0);
  const bool ckpt = wait_for_checkpoint(b);
  kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(ckpt) << usc::read_file(b + ".log");
  r = run("resume --run " + b + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto fb = nlohmann::json::parse(r.last_line());
  const auto fa = nlohmann::json::parse(usc::read_file(a + "/final.json"));
  EXPECT_EQ(fb["total_env_steps"], 1500);
  EXPECT_EQ(fb["parameter_hash"], fa["parameter_hash"]);
  EXPECT_EQ(fb["episodes"], fa["episodes"]);
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove(b + ".log");
}

TEST(CliResume, SigintStopsWithACheckpointAndAResumeHint) {
  const std::string b = tmp_dir("int_b");
  const std::string common = "train --env CarGoal1 --agent sc --steps 1000000 --seed 2" + std::string(kSmall);
  const pid_t pid = spawn_train(split_args(common + " --out " + b), b + ".log");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_checkpoint(b));
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 2);
  const std::string log = usc::read_file(b + ".log");
  EXPECT_NE(log.find("usc: error: interrupted at env step "), std::string::npos) << log;
  EXPECT_NE(log.find("continue with: usc resume --run " + b), std::string::npos) << log;
  const auto f = nlohmann::json::parse(usc::read_file(b + "/final.json"));
  EXPECT_EQ(f["status"], "interrupted");
  const std::string ck = f["checkpoint"];
  EXPECT_NE(ck.find("step-"), std::string::npos);
  EXPECT_TRUE(fs::exists(ck + "/MANIFEST.json"));
  fs::remove_all(b);
  fs::remove(b + ".log");
}

TEST(CliTrain, SameSeedSameParametersDifferentSeedDifferent) {
  for (const char* env : {"CarButton1", "HalfCheetahVelocity"})
    for (const char* agent : {"csc", "usc"}) {
      std::vector<std::string> hashes;
      for (int seed : {5, 5, 6}) {
        const std::string dir = tmp_dir("det");
        const Result r = run(std::string("train --env ") + env + " --agent " + agent + " --steps 150 --seed " +
                             std::to_string(seed) + " --json --out " + dir + kSmall);
        ASSERT_EQ(r.code, 0) << r.out;
        hashes.push_back(nlohmann::json::parse(r.last_line())["parameter_hash"]);
        fs::remove_all(dir);
      }
      EXPECT_EQ(hashes[0], hashes[1]) << env << "/" << agent;
      EXPECT_NE(hashes[0], hashes[2]) << env << "/" << agent;
    }
}
