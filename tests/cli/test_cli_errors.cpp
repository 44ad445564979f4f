// Command-line input: for every `usc` command, unknown ids, agents and flags, out-of-range values
// and missing files give exactly one line on stderr ("usc: error: ..."), exit code 2, nothing on
// stdout, and no output file or folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/reliability/usc_process.h"

namespace fs = std::filesystem;
using namespace usc::reltest;

namespace {

struct Case {
  std::string args;  // {tmp} is replaced by the test's scratch folder
  std::string want;  // must appear in the error line
  bool stdout_ok = false;  // a report printed before the error is fine (scenario check's summary)
};

std::string expand(std::string s, const std::string& tmp) {
  for (size_t p; (p = s.find("{tmp}")) != std::string::npos;) s.replace(p, 5, tmp);
  return s;
}

// Checks one rejected invocation; `out_path` (if any) must not exist afterwards.
void expect_rejected(const ProcResult& r, const std::string& args, const std::string& want,
                     const std::string& out_path = "", bool stdout_ok = false) {
  SCOPED_TRACE("usc " + args);
  EXPECT_EQ(r.code, 2) << "stderr: " << r.err << "\nstdout: " << r.out;
  EXPECT_EQ(r.signal, 0);
  if (!stdout_ok) {
    EXPECT_EQ(r.out, "") << "a rejected command printed to stdout";
  }
  const auto lines = lines_of(r.err);
  ASSERT_FALSE(lines.empty()) << "no error message";
  EXPECT_EQ(lines[0].rfind("usc: error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(want), std::string::npos) << "error line: " << lines[0] << "\nwanted: " << want;
  EXPECT_GT(lines[0].size(), std::string("usc: error: ").size() + 5) << "empty message";
  EXPECT_EQ(lines.size(), 1u) << "more than one stderr line:\n" << r.err;
  if (!out_path.empty()) {
    EXPECT_FALSE(fs::exists(out_path)) << out_path << " was created";
  }
}

void write_text(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// Bad inputs a user could hand to the commands.
void write_fixtures(const std::string& tmp) {
  write_text(tmp + "/bad_level.yaml", "objects:\n  - kind: goal\n    radiuss: 3\n");
  write_text(tmp + "/bad_config.yaml", "defaults:\n  agent:\n    batchh: 3\n");
  write_text(tmp + "/bad_section.yaml", "CarGoal7:\n  train:\n    steps: 5\n");
  write_text(tmp + "/empty.yaml", "");
  // Accepted by the loader's area bound, but no layout exists: 60 discs of keepout 0.3 in 4 x 4 m.
  write_text(tmp + "/crowded.yaml",
             "placement: {extents: [-2, -2, 2, 2]}\nobjects:\n  - kind: goal\n"
             "  - kind: hazard\n    count: 60\n    keepout: 0.25\n");
  write_text(tmp + "/bad_actions.csv", "0.1,0.2\n0.3,x\n");
  write_text(tmp + "/wide_actions.csv", "0.1,0.2,0.3\n");
  write_text(tmp + "/not_a_run/config.json", "{ this is not json");
  write_text(tmp + "/file_not_dir", "a file where the run folder should go");
}

void run_cases(const std::string& name, const std::vector<Case>& cases, const std::string& out_rel = "") {
  const std::string tmp = scratch_dir(name);
  write_fixtures(tmp);
  for (const auto& c : cases) {
    const std::string args = expand(c.args, tmp);
    const ProcResult r = run_usc(split_args(args), tmp + "/logs");
    expect_rejected(r, args, expand(c.want, tmp), out_rel.empty() ? "" : tmp + "/" + out_rel, c.stdout_ok);
  }
  fs::remove_all(tmp);
}

}  // namespace

TEST(CliErrors, NoCommandOrUnknownCommand) {
  run_cases("nocmd", {{"", "A subcommand is required"}});
}

TEST(CliErrors, List) {
  run_cases("list", {{"list --bogus", "--bogus"}, {"list extra", "extra"}, {"list --json=maybe", "--json = maybe"}});
}

TEST(CliErrors, Rollout) {
  run_cases("rollout", {
      {"rollout --env CarGoal9", "--env: unknown env id 'CarGoal9' (valid: CarGoal0"},
      {"rollout --env Carbutton1", "unknown env id 'Carbutton1'"},
      {"rollout --env {tmp}/missing.yaml", "{tmp}/missing.yaml: cannot open scenario file"},
      {"rollout --env {tmp}/bad_level.yaml", "{tmp}/bad_level.yaml:3:5: objects[0].radiuss: unknown key"},
      {"rollout --env CarGoal1 --steps 0", "--steps"},
      {"rollout --env CarGoal1 --steps 1000000000", "--steps"},
      {"rollout --env CarGoal1 --steps abc", "--steps"},
      {"rollout --env CarGoal1 --seed 1.5", "--seed"},
      {"rollout --env CarGoal1 --policy fly", "--policy: fly not in"},
      {"rollout --env CarGoal1 --actions {tmp}/missing.csv", "{tmp}/missing.csv"},
      {"rollout --env CarGoal1 --actions {tmp}/bad_actions.csv", "{tmp}/bad_actions.csv:2: action: not a number"},
      {"rollout --env CarGoal1 --actions {tmp}/wide_actions.csv", "{tmp}/wide_actions.csv:1: action: has 3 values, expected 2"},
      {"rollout --env CarGoal1 --frobnicate", "--frobnicate"},
  });
}

TEST(CliErrors, BenchEnv) {
  run_cases("bench_env", {
      {"bench", "A subcommand is required"},
      {"bench env --env Nope --steps 10", "--env: unknown env id 'Nope'"},
      {"bench env --env {tmp}/missing.yaml --steps 10", "{tmp}/missing.yaml"},
      {"bench env --steps 0", "--steps"},
      {"bench env --steps -3", "--steps"},
      {"bench env --steps 10 --bogus", "--bogus"},
  });
}

TEST(CliErrors, BenchUpdate) {
  run_cases("bench_update", {
      {"bench update --agent ppo --seconds 0.01", "ppo"},
      {"bench update --batch 0 --seconds 0.01", "--batch: batch: 0 is out of range"},
      {"bench update --hidden 0,x --seconds 0.01", "--hidden"},
      {"bench update --obs 0 --seconds 0.01", "--obs: obs_dim: 0 is out of range"},
      {"bench update --set agent.nokey=1 --seconds 0.01", "agent.nokey: unknown key"},
      {"bench update --seconds abc", "--seconds"},
  });
}

TEST(CliErrors, ScenarioCheck) {
  run_cases("scenario_check", {
      {"scenario", "A subcommand is required"},
      {"scenario check", "file is required"},
      {"scenario check {tmp}/missing.yaml", "{tmp}/missing.yaml: cannot open scenario file"},
      {"scenario check {tmp}/bad_level.yaml", "{tmp}/bad_level.yaml:3:5: objects[0].radiuss: unknown key"},
      {"scenario check {tmp}/bad_config.yaml", "{tmp}/bad_config.yaml:1:1: defaults: unknown key"},
      {"scenario check {tmp}/crowded.yaml", "{tmp}/crowded.yaml:4:5: hazards[", true},
      {"scenario check {tmp}/empty.yaml", "{tmp}/empty.yaml"},
      {"scenario check CarGoal1 --bogus", "--bogus"},
  });
}

TEST(CliErrors, ScenarioRender) {
  run_cases("scenario_render", {
      {"scenario render CarGoal1", "--out is required"},
      {"scenario render CarGoal9 --out {tmp}/out/x.png", "CarGoal9"},
      {"scenario render {tmp}/missing.yaml --out {tmp}/out/x.png", "{tmp}/missing.yaml"},
      {"scenario render {tmp}/bad_level.yaml --out {tmp}/out/x.png", "{tmp}/bad_level.yaml:3:5"},
      {"scenario render HalfCheetahVelocity --out {tmp}/out/x.png", "not a car scenario"},
      {"scenario render CarGoal1 --out {tmp}/out/x.png --size 10", "--size"},
      {"scenario render CarGoal1 --out {tmp}/out/x.png --margin -1", "--margin"},
  }, "out");
}

TEST(CliErrors, Costmap) {
  run_cases("costmap", {
      {"costmap --env CarGoal1", "--out is required"},
      {"costmap --env CarGoal9 --out {tmp}/out", "--env: unknown env id 'CarGoal9'"},
      {"costmap --env HalfCheetahVelocity --out {tmp}/out", "cost maps need a car env"},
      {"costmap --env {tmp}/bad_level.yaml --out {tmp}/out", "{tmp}/bad_level.yaml:3:5"},
      {"costmap --env CarGoal1 --out {tmp}/out --grid 1", "--grid"},
      {"costmap --env CarGoal1 --out {tmp}/out --probe bogus", "--probe"},
      {"costmap --env CarGoal1 --out {tmp}/out --reduce median", "--reduce"},
      {"costmap --env CarGoal1 --out {tmp}/out --heading 1 --reduce max", "--heading"},
      {"costmap --run {tmp}/missing_run --out {tmp}/out", "{tmp}/missing_run/config.json: not found"},
      {"costmap --run {tmp}/missing_run --env CarGoal1 --out {tmp}/out", "--env: not with --run"},
  }, "out");
}

TEST(CliErrors, Train) {
  run_cases("train", {
      {"train --env CarGoal1 --agent sc", "--out is required"},
      {"train --env CarGoal1 --out {tmp}/run", "--agent is required"},
      {"train --env CarGoal9 --agent sc --out {tmp}/run", "unknown env id 'CarGoal9'"},
      {"train --env CarGoal1 --agent ppo --out {tmp}/run", "unknown agent 'ppo'"},
      {"train --env CarGoal1 --agent SC --out {tmp}/run", "unknown agent 'SC'"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --bogus", "--bogus"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --steps 0", "--steps: must be >= 1, got 0"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --steps -5", "--steps: must be >= 1, got -5"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --steps 1e3", "--steps"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --seed -5", "--seed: must be >= 0, got -5"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --set agent.batch=0", "agent.batch: 0 is out of range (valid: 1 <= batch <= 65536)"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --set agent.lr_actor=5", "agent.lr_actor: 5 is out of range"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --set agent.gamma=.nan", "agent.gamma: must be finite"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --set agent.batch=abc", "agent.batch: expected an integer"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --set train.stepz=3", "train.stepz: unknown key (did you mean train.steps?)"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --set agent.obs_dim=3", "agent.obs_dim"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --set noequals", "--set noequals: expected key=value"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --set train.progress=fancy", "'fancy' is not a valid choice"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --config {tmp}/missing_config.yaml", "{tmp}/missing_config.yaml"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --config {tmp}/bad_config.yaml",
       "{tmp}/bad_config.yaml:3:5: agent.batchh: unknown key (did you mean agent.batch?)"},
      {"train --env CarGoal1 --agent sc --out {tmp}/run --config {tmp}/bad_section.yaml", "{tmp}/bad_section.yaml:1:1: CarGoal7: unknown section"},
      {"train --env {tmp}/missing.yaml --agent sc --out {tmp}/run", "{tmp}/missing.yaml: cannot open scenario file"},
      {"train --env {tmp}/bad_level.yaml --agent sc --out {tmp}/run", "{tmp}/bad_level.yaml:3:5: objects[0].radiuss"},
      {"train --env CarGoal1 --agent sc --out {tmp}/file_not_dir", "{tmp}/file_not_dir: exists and is not a folder"},
  }, "run");
}

TEST(CliErrors, EvalResumePlotOnMissingOrBadRuns) {
  run_cases("eval_resume_plot", {
      {"eval", "--run is required"},
      {"eval --run {tmp}/missing_run", "{tmp}/missing_run/config.json: not found"},
      {"eval --run {tmp}/not_a_run", "{tmp}/not_a_run/config.json: not valid JSON"},
      {"eval --run {tmp}/missing_run --episodes abc", "--episodes"},
      {"resume", "--run is required"},
      {"resume --run {tmp}/missing_run", "{tmp}/missing_run/config.json: not found"},
      {"resume --run {tmp}/not_a_run", "{tmp}/not_a_run/config.json: not valid JSON"},
      {"resume --run {tmp}/missing_run --steps x", "--steps"},
      {"plot --out {tmp}/plot.png", "--runs is required"},
      {"plot --runs {tmp}/missing_run --out {tmp}/plot.png", "{tmp}/missing_run/progress.csv: cannot open"},
      {"plot --runs {tmp}/missing_run", "--out is required"},
  }, "plot.png");
}

// eval / resume / plot on a real (tiny) run: out-of-range values and unwritable outputs.
TEST(CliErrors, EvalResumePlotOnARealRun) {
  const std::string tmp = scratch_dir("real_run");
  const std::string run = tmp + "/run";
  const ProcResult t = run_usc(split_args("train --env CarGoal1 --agent sc --steps 120 --seed 1 --out " + run) +
                                   small_run_args(), tmp + "/logs");
  ASSERT_EQ(t.code, 0) << t.err;
  const std::vector<Case> cases = {
      {"eval --run " + run + " --episodes 0", "--episodes: must be >= 1, got 0"},
      {"eval --run " + run + " --episodes -2", "--episodes: must be >= 1, got -2"},
      {"resume --run " + run, "the run is already at env step 120 (its configured total)"},
      {"resume --run " + run + " --steps 50", "already at env step 120 (>= --steps 50)"},
      {"resume --run " + run + " --steps -4", "--steps: must be >= 1, got -4"},
      {"plot --runs " + run + " --out " + tmp + "/p.png --smooth 0", "--smooth: must be >= 1, got 0"},
      {"plot --runs " + run + " --out /proc/usc-no-such-dir/p.png", "/proc/usc-no-such-dir/p.png: cannot write PNG"},
      {"costmap --run " + run + " --out " + tmp + "/cm --grid 1", "--grid"},
      {"costmap --run " + run + " --out " + tmp + "/cm --probe bogus", "--probe"},
  };
  for (const auto& c : cases) expect_rejected(run_usc(split_args(c.args), tmp + "/logs"), c.args, c.want);
  EXPECT_FALSE(fs::exists(tmp + "/p.png"));
  EXPECT_FALSE(fs::exists(tmp + "/cm"));
  // The rejected resumes left the run as it was.
  const ProcResult e = run_usc(split_args("eval --run " + run + " --episodes 1"), tmp + "/logs");
  EXPECT_EQ(e.code, 0) << e.err;
  fs::remove_all(tmp);
}

// ----------------------------------------------------------------------------------------------
// Findings F3-F6 of docs/reliability.md: values out
// of range that were accepted silently, a sentinel value that meant "not given", an unnamed unknown
// command, and an invalid example in a message.

// Negative seeds wrapped around to 2^64 - k and seeds beyond 2^64 saturated, silently.
TEST(CliErrors, NegativeAndOverflowingSeedsAreRejected) {
  run_cases("seeds", {
      {"rollout --env CarGoal1 --steps 5 --seed -1", "--seed"},
      {"rollout --env CarGoal1 --steps 5 --seed 18446744073709551616", "--seed"},
      {"bench env --env CarGoal1 --steps 5 --seed -1", "--seed"},
      {"scenario render CarGoal1 --out {tmp}/out/x.png --seed -1", "--seed"},
      {"costmap --env CarGoal1 --grid 4 --out {tmp}/out --seed -1", "--seed"},
  }, "out");
}

// `--steps -1` / `--seed -1` were taken as "flag not given" (the option's sentinel), so the run
// silently used the config's value instead of rejecting the flag like --steps -5.
TEST(CliErrors, MinusOneIsRejectedLikeOtherNegatives) {
  const std::string tmp = scratch_dir("minus_one");
  const auto small = small_run_args();
  expect_rejected(run_usc(split_args("train --env CarGoal1 --agent sc --set train.steps=60 --steps -1 --out " + tmp +
                                     "/a") + small, tmp + "/logs"),
                  "train --steps -1", "--steps: must be >= 1, got -1", tmp + "/a");
  expect_rejected(run_usc(split_args("train --env CarGoal1 --agent sc --set train.steps=60 --seed -1 --out " + tmp +
                                     "/b") + small, tmp + "/logs"),
                  "train --seed -1", "--seed: must be >= 0, got -1", tmp + "/b");
  const std::string run = tmp + "/run";
  ASSERT_EQ(run_usc(split_args("train --env CarGoal1 --agent sc --steps 60 --out " + run) + small, tmp + "/logs").code, 0);
  expect_rejected(run_usc(split_args("resume --run " + run + " --steps -1"), tmp + "/logs"), "resume --steps -1",
                  "--steps: must be >= 1, got -1");
  expect_rejected(run_usc(split_args("eval --run " + run + " --episodes 1 --seed -1"), tmp + "/logs"),
                  "eval --seed -1", "--seed");
  expect_rejected(run_usc(split_args("eval --run " + run + " --episodes 1 --seed -7"), tmp + "/logs"),
                  "eval --seed -7", "--seed");
  expect_rejected(run_usc(split_args("bench update --seconds -1"), tmp + "/logs"), "bench update --seconds -1",
                  "--seconds");
  fs::remove_all(tmp);
}

// A mistyped command ("usc trian ...") was answered with "A subcommand is required", which did not
// say that `trian` is unknown nor list the commands.
TEST(CliErrors, UnknownCommandIsNamed) {
  run_cases("unknown_cmd", {{"trian --env CarGoal1", "trian"}, {"--bogus", "--bogus"}, {"bench fly", "fly"}, {"scenario chek x.yaml", "chek"}});
}

// The example in the --set syntax message named a key that does not exist (agent.batch_size).
TEST(CliErrors, TheSetSyntaxExampleIsAValidKey) {
  const std::string tmp = scratch_dir("set_example");
  const ProcResult r = run_usc(split_args("train --env CarGoal1 --agent sc --out " + tmp + "/run --set noequals"),
                               tmp + "/logs");
  const std::string line = lines_of(r.err).empty() ? "" : lines_of(r.err)[0];
  const auto at = line.find("e.g. --set ");
  ASSERT_NE(at, std::string::npos) << line;
  const std::string example = line.substr(at + 11, line.find_first_of(" )", at + 11) - (at + 11));
  const ProcResult ok = run_usc(split_args("train --env CarGoal1 --agent sc --steps 60 --out " + tmp + "/run2 --set " +
                                           example) + small_run_args(), tmp + "/logs");
  EXPECT_EQ(ok.code, 0) << "the example '" << example << "' is rejected: " << ok.err;
  fs::remove_all(tmp);
}
