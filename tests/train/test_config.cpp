// Config files, --set and config.json: precedence, per-env sections, and every kind of rejection.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "train/config/run_config.h"
#include "train/run_setup.h"

namespace fs = std::filesystem;
using namespace usc;

namespace {

const std::vector<std::string> kEnvs = {"CarGoal0", "CarGoal1", "CarGoal2", "CarButton0", "CarButton1",
                                        "CarButton2", "HalfCheetahVelocity", "FetchReachSafe"};

std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string p = (fs::temp_directory_path() / ("usc_cfg_" + std::to_string(::getpid()) + "_" + name)).string();
  write_file_atomic(p, text);
  return p;
}

ConfigRequest request(const std::string& env = "CarGoal1", const std::string& agent = "usc") {
  ConfigRequest r;
  r.env_id = env;
  r.agent_name = agent;
  r.valid_env_ids = kEnvs;
  return r;
}

// The message of the UscError thrown by resolve_config (fails the test when none is thrown).
std::string error_of(const ConfigRequest& r) {
  try {
    resolve_config(r);
  } catch (const UscError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

std::string file_error(const std::string& yaml, const std::string& env = "CarGoal1") {
  auto r = request(env);
  r.config_file = write_tmp("bad.yaml", yaml);
  const std::string m = error_of(r);
  fs::remove(r.config_file);
  // Messages name the file by the path given; return them relative to that path.
  const auto p = m.find("bad.yaml");
  return p == std::string::npos ? m : m.substr(p);
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(DefaultConfig, EmbeddedMatchesFile) {
  EXPECT_EQ(embedded_default_config(), read_file(std::string(USC_SOURCE_DIR) + "/configs/default.yaml"))
      << "run scripts/gen_default_config.sh";
}

TEST(DefaultConfig, ResolvesForEveryEnvAndAgent) {
  for (const auto& env : kEnvs)
    for (const char* a : {"ddpg", "sc", "csc", "usc-nr", "usc"}) {
      const RunConfig rc = resolve_config(request(env, a));
      EXPECT_EQ(rc.env_id, env);
      EXPECT_EQ(rc.agent_name, a);
      EXPECT_EQ(rc.cost_limit_source, "env");
    }
}

TEST(CostLimit, NewRunsTakeTheEnvSpecsValue) {
  // resolve_new_run builds the env and reads chi from its spec: the paper's Table 1 for every built-in.
  const std::pair<const char*, double> chi[] = {
      {"CarGoal0", 1.0},   {"CarGoal1", 1.0},   {"CarGoal2", 5.0},          {"CarButton0", 5.0},
      {"CarButton1", 5.0}, {"CarButton2", 5.0}, {"FetchReachSafe", 5.0},    {"HalfCheetahVelocity", 0.1}};
  for (const auto& [env, limit] : chi) {
    const RunConfig rc = resolve_new_run(request(env));
    EXPECT_EQ(rc.agent.cost_limit, limit) << env;
    EXPECT_EQ(rc.cost_limit_source, "env") << env;
  }
  // A scenario file's own value, and the loader's default without the key.
  const std::string level = write_tmp("chi_level.yaml", "cost_limit: 3\nobjects:\n  - kind: goal\n");
  EXPECT_EQ(resolve_new_run(request(level)).agent.cost_limit, 3.0);
  write_file_atomic(level, "objects:\n  - kind: goal\n");
  EXPECT_EQ(resolve_new_run(request(level)).agent.cost_limit, 5.0);
  fs::remove(level);
}

TEST(CostLimit, ConfigWinsOverTheEnv) {
  auto r = request("my/level.yaml");
  r.env_cost_limit = 3.0;
  RunConfig rc = resolve_config(r);
  EXPECT_EQ(rc.agent.cost_limit, 3.0);
  EXPECT_EQ(rc.cost_limit_source, "env");
  r.env_cost_limit = 0.0;  // a zero budget is a budget, not "unknown"
  rc = resolve_config(r);
  EXPECT_EQ(rc.agent.cost_limit, 0.0);
  EXPECT_EQ(rc.cost_limit_source, "env");
  r = request("CarGoal1");
  r.sets = {"agent.cost_limit=2.5"};
  rc = resolve_new_run(r);
  EXPECT_EQ(rc.agent.cost_limit, 2.5);
  EXPECT_EQ(rc.cost_limit_source, "config");
  r = request("CarGoal2");
  r.config_file = write_tmp("chi.yaml", "CarGoal2:\n  agent: {cost_limit: 7}\n");
  rc = resolve_new_run(r);
  fs::remove(r.config_file);
  EXPECT_EQ(rc.agent.cost_limit, 7.0);
  EXPECT_EQ(rc.cost_limit_source, "config");
}

TEST(CostLimit, OldRunFoldersWithTableOrFallbackSourceStillLoad) {
  // Run folders of older builds say "table" or "fallback"; eval and resume read the
  // recorded agent.cost_limit, whatever the source says.
  for (const char* source : {"table", "fallback"}) {
    RunConfig rc = resolve_config(request("CarGoal1"));
    rc.agent.cost_limit = 1.0;
    rc.agent.obs_dim = 72;
    rc.agent.act_dim = 2;
    auto j = run_config_to_json(rc);
    j["cost_limit_source"] = source;
    const std::string dir = (fs::temp_directory_path() / ("usc_cfg_old_" + std::to_string(::getpid()))).string();
    fs::create_directories(dir);
    write_file_atomic(dir + "/config.json", j.dump(2));
    const RunConfig back = load_run_config(dir);
    fs::remove_all(dir);
    EXPECT_EQ(back.cost_limit_source, source);
    EXPECT_EQ(back.agent.cost_limit, 1.0);
    EXPECT_EQ(back.env_id, "CarGoal1");
  }
}

TEST(Config, PrecedenceDefaultsEnvSectionSetFlags) {
  auto r = request("CarGoal2");
  r.config_file = write_tmp("prec.yaml",
                            "defaults:\n  train: {steps: 5000, eval_episodes: 3}\n  agent: {batch: 64}\n"
                            "CarGoal2:\n  train:\n    steps: 7000\n  agent:\n    lambda:\n      lr: 0.05\n"
                            "CarGoal1:\n  train: {steps: 9}\n");
  r.sets = {"batch=32", "train.eval_episodes=4"};
  RunConfig rc = resolve_config(r);
  EXPECT_EQ(rc.train.steps, 7000);           // env section over defaults
  EXPECT_EQ(rc.train.eval_episodes, 4);      // --set over the file
  EXPECT_EQ(rc.agent.batch, 32);             // bare name accepted when unique
  EXPECT_DOUBLE_EQ(rc.agent.lambda_lr, 0.05);  // nested dotted key
  r.steps = 123;
  r.seed = 9;
  rc = resolve_config(r);
  EXPECT_EQ(rc.train.steps, 123);            // --steps over everything
  EXPECT_EQ(rc.train.seed, 9);
  ASSERT_GE(rc.sources.size(), 4u);
  EXPECT_EQ(rc.sources[0], "<embedded default config>");
  fs::remove(r.config_file);
}

TEST(Config, IntegerLiteralsAndLists) {
  auto r = request();
  r.sets = {"train.steps=1e6", "agent.actor_hidden=[32, 16]", "agent.critic_hidden=8", "train.checkpoint_replay=False"};
  const RunConfig rc = resolve_config(r);
  EXPECT_EQ(rc.train.steps, 1000000);
  EXPECT_EQ(rc.agent.actor_hidden, (std::vector<int>{32, 16}));
  EXPECT_EQ(rc.agent.critic_hidden, (std::vector<int>{8}));
  EXPECT_FALSE(rc.train.checkpoint_replay);
}

// Booleans follow YAML 1.2 (common/scalars.h), as in scenario files and the agent's own keys: YAML 1.1's
// yes/no/on/off and the numbers 1/0 are rejected, so a typo cannot silently flip a flag.
TEST(ConfigErrors, BooleansAreTrueOrFalse) {
  for (const char* v : {"true", "True", "TRUE"}) {
    auto r = request();
    r.sets = {"train.checkpoint_replay=false", std::string("train.checkpoint_replay=") + v};
    EXPECT_TRUE(resolve_config(r).train.checkpoint_replay) << v;
  }
  for (const char* v : {"yes", "no", "on", "off", "1", "0"}) {
    auto r = request();
    r.sets = {std::string("train.checkpoint_replay=") + v};
    const std::string m = error_of(r);
    EXPECT_TRUE(has(m, std::string("train.checkpoint_replay: expected true or false, got '") + v +
                           "' (valid: true, false)")) << m;
  }
  const std::string m = file_error("defaults:\n  agent:\n    usc.log_mean_exp: on\n");
  EXPECT_TRUE(has(m, "bad.yaml:3:23: agent.usc.log_mean_exp: expected true or false, got 'on'")) << m;
}

TEST(ConfigErrors, UnknownKeyNamesFileLineColumnAndSuggests) {
  const std::string m = file_error("defaults:\n  train:\n    stepz: 10\n");
  EXPECT_TRUE(has(m, "bad.yaml:3:5: train.stepz: unknown key (did you mean train.steps?) (valid: train.steps,")) << m;
}

TEST(ConfigErrors, BadValuesNameTheProblemAndTheValidValues) {
  std::string m = file_error("defaults:\n  agent:\n    batch: abc\n");
  EXPECT_TRUE(has(m, "bad.yaml:3:12: agent.batch: expected an integer, got 'abc' (valid: 1 <= batch <= 65536)")) << m;
  m = file_error("defaults:\n  train:\n    eval_episodes: -1\n");
  EXPECT_TRUE(has(m, "bad.yaml:3:20: train.eval_episodes: -1 is out of range (valid: 0 <= eval_episodes <= 100000)")) << m;
  m = file_error("defaults:\n  train:\n    progress: fancy\n");
  EXPECT_TRUE(has(m, "train.progress: 'fancy' is not a valid choice (valid: auto, bar, lines, none)")) << m;
  m = file_error("defaults:\n  agent:\n    tau: 1.5\n");
  EXPECT_TRUE(has(m, "bad.yaml:3:10: agent.tau: 1.5 is out of range (valid: 0 <= tau <= 1)")) << m;
  m = file_error("defaults:\n  agent:\n    actor_hidden: [64, x]\n");
  EXPECT_TRUE(has(m, "agent.actor_hidden: expected an integer, got 'x'")) << m;
  m = file_error("defaults:\n  train:\n    steps: 1.5\n");
  EXPECT_TRUE(has(m, "train.steps: expected an integer, got '1.5'")) << m;
  m = file_error("defaults:\n  train:\n    checkpoint_replay: maybe\n");
  EXPECT_TRUE(has(m, "expected true or false")) << m;
  m = file_error("defaults:\n  agent:\n    lr_actor: .nan\n");
  EXPECT_TRUE(has(m, "agent.lr_actor: must be finite")) << m;
}

TEST(ConfigErrors, StructureProblems) {
  std::string m = file_error("CarGoal7:\n  train: {steps: 3}\n");
  EXPECT_TRUE(has(m, "bad.yaml:1:1: CarGoal7: unknown section: not `defaults` nor an env id (valid: defaults, CarGoal0")) << m;
  m = file_error("defaults:\n  trian:\n    steps: 3\n");
  EXPECT_TRUE(has(m, "bad.yaml:2:3: defaults.trian: unknown group (valid: train, agent)")) << m;
  m = file_error("defaults:\n  train:\n    steps: 3\n    steps: 4\n");
  EXPECT_TRUE(has(m, "bad.yaml:4:5: train.steps: duplicate key")) << m;
  m = file_error("defaults:\n  train: [1, 2\n");
  EXPECT_TRUE(has(m, "YAML syntax error")) << m;
  EXPECT_TRUE(has(m, "bad.yaml:")) << m;
  m = file_error("- 1\n- 2\n");
  EXPECT_TRUE(has(m, "expected a map")) << m;
  m = file_error("defaults:\n  agent:\n    obs_dim: 3\n");
  EXPECT_TRUE(has(m, "agent.obs_dim: set by --agent and the env, not by a config")) << m;
}

// A section named by a path applies to the scenario file it names, written relative to the config file's folder
// or as an absolute path; one naming no file is an error (it used to be ignored, and chi fell back silently).
TEST(ConfigSections, APathSectionAppliesToTheScenarioFileItNames) {
  const fs::path dir = fs::temp_directory_path() / ("usc_cfg_sections_" + std::to_string(::getpid()));
  fs::create_directories(dir / "levels");
  const std::string level = (dir / "levels" / "level.yaml").string();
  const std::string other = (dir / "levels" / "other.yaml").string();
  write_file_atomic(level, "cost_limit: 3\nobjects:\n  - kind: goal\n");
  write_file_atomic(other, "cost_limit: 4\nobjects:\n  - kind: goal\n");
  const std::string cfg = (dir / "cfg.yaml").string();
  write_file_atomic(cfg, "levels/level.yaml: {agent: {cost_limit: 7}}\n" + other + ": {agent: {cost_limit: 9}}\n");
  auto r = request(level);
  r.config_file = cfg;
  EXPECT_EQ(resolve_new_run(r).agent.cost_limit, 7.0) << "relative to the config file's folder";
  r.env_id = other;
  EXPECT_EQ(resolve_new_run(r).agent.cost_limit, 9.0) << "an absolute path";
  write_file_atomic(cfg, "levels/level.yaml: {agent: {cost_limit: 7}}\n");
  EXPECT_EQ(resolve_new_run(r).agent.cost_limit, 4.0) << "another file's section does not apply";
  write_file_atomic(cfg, "levels/levle.yaml: {agent: {cost_limit: 7}}\n");
  r.env_id = level;
  const std::string m = error_of(r);
  EXPECT_TRUE(has(m, cfg + ":1:1: levels/levle.yaml: names no scenario file (looked for " +
                         (dir / "levels" / "levle.yaml").string() +
                         " and levels/levle.yaml from the working directory)")) << m;
  fs::remove_all(dir);
}

TEST(ConfigErrors, OtherEnvSectionsAreCheckedToo) {
  // Training CarGoal1, but the typo sits in the CarGoal2 section: still rejected.
  const std::string m = file_error("CarGoal2:\n  agent:\n    batchsize: 3\n", "CarGoal1");
  EXPECT_TRUE(has(m, "bad.yaml:3:5: agent.batchsize: unknown key (did you mean agent.batch?)")) << m;
}

TEST(ConfigErrors, AllProblemsCountedFirstReported) {
  const std::string m = file_error("defaults:\n  train:\n    steps: x\n    seed: y\n    foo: 1\n");
  EXPECT_TRUE(has(m, "bad.yaml:3:12: train.steps:")) << m;
  EXPECT_TRUE(has(m, "(and 2 more problems)")) << m;
}

TEST(ConfigErrors, SetProblems) {
  auto r = request();
  r.sets = {"agent.batch=abc"};
  std::string m = error_of(r);
  EXPECT_TRUE(has(m, "--set agent.batch=abc: agent.batch: expected an integer, got 'abc'")) << m;
  r.sets = {"nokey"};
  m = error_of(r);
  EXPECT_TRUE(has(m, "--set nokey: expected key=value")) << m;
  r.sets = {"train.stepss=3"};
  m = error_of(r);
  EXPECT_TRUE(has(m, "train.stepss: unknown key (did you mean train.steps?)")) << m;
  r.sets = {"sigma=0.2"};  // noise.sigma and csc.ood_sigma? (no: last parts differ) -> unknown
  m = error_of(r);
  EXPECT_TRUE(has(m, "sigma: unknown key")) << m;
  r.sets = {"agent.act_dim=4"};
  m = error_of(r);
  EXPECT_TRUE(has(m, "agent.act_dim: set by --agent and the env")) << m;
}

TEST(ConfigErrors, BadAgentAndCrossFieldChecks) {
  auto r = request("CarGoal1", "ppo");
  std::string m = error_of(r);
  EXPECT_TRUE(has(m, "unknown agent 'ppo'")) << m;
  r = request();
  r.sets = {"agent.batch=512", "agent.replay_capacity=100"};
  m = error_of(r);
  EXPECT_TRUE(has(m, "agent.batch: larger than replay_capacity")) << m;
  // lambda.signal: test needs test rounds while training (the loop's cross-field check).
  for (const char* off : {"train.eval_every=0", "train.eval_episodes=0"}) {
    r = request("CarGoal1", "sc");
    r.sets = {"agent.lambda.signal=test", off};
    m = error_of(r);
    EXPECT_TRUE(has(m, "config: agent.lambda.signal: 'test' reads the test rounds during training, which need "
                       "train.eval_every > 0 and train.eval_episodes > 0 (got ")) << off << ": " << m;
  }
  r = request("CarGoal1", "sc");
  r.sets = {"agent.lambda.signal=test"};
  EXPECT_EQ(resolve_config(r).agent.lambda_signal, "test");
  r.sets = {"agent.lambda.signal=eval"};
  m = error_of(r);
  EXPECT_TRUE(has(m, "agent.lambda.signal") && has(m, "train") && has(m, "test")) << m;
  r = request();
  r.config_file = "/nonexistent/cfg.yaml";
  m = error_of(r);
  EXPECT_TRUE(has(m, "/nonexistent/cfg.yaml")) << m;
}

// Below the command line an error names the thing, not the flag: resolve_config says "steps: ...", as an
// InputError of kind "steps" that begins with its name, and the CLI writes "--steps: ..." in its place
// (cli/main.cpp; tests/cli/test_cli_errors.cpp checks that line).
TEST(ConfigErrors, StepsAndSeedAreNamedNotFlagged) {
  auto r = request();
  r.steps = 0;
  try {
    resolve_config(r);
    ADD_FAILURE() << "accepted steps 0";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "steps: must be >= 1, got 0");
    EXPECT_EQ(e.kind(), "steps");
  }
  r = request();
  r.seed = -2;
  EXPECT_EQ(error_of(r), "seed: must be >= 0, got -2");
}

TEST(Config, AnAgentTheCallerParsedIsUsedAsParsed) {
  // train_new_run parses --agent first (before the level is read) and hands the result on: one parse.
  auto r = request("CarGoal1", "sc");
  EXPECT_EQ(resolve_config(r).agent.algo, Algo::SC);
  r.algo = Algo::USC;
  EXPECT_EQ(resolve_config(r).agent.algo, Algo::USC);
}

TEST(ConfigJson, RoundTripsExactly) {
  auto r = request("CarButton1", "csc");
  r.sets = {"agent.lr_actor=0.000123456789", "agent.actor_hidden=[7,9]", "train.progress=lines"};
  RunConfig rc = resolve_config(r);
  rc.agent.obs_dim = 40;
  rc.agent.act_dim = 2;
  const auto j = run_config_to_json(rc);
  const RunConfig back = run_config_from_json(j, "config.json");
  EXPECT_EQ(run_config_to_json(back), j);
  EXPECT_EQ(back.agent.lr_actor, 0.000123456789);
  EXPECT_EQ(back.agent.obs_dim, 40);
  EXPECT_EQ(back.agent.algo, Algo::CSC);
  // A hand-edited config.json with a bad value is rejected with the key.
  auto bad = j;
  bad["config"]["train"]["steps"] = "many";
  try {
    run_config_from_json(bad, "run/config.json");
    FAIL();
  } catch (const UscError& e) {
    EXPECT_TRUE(has(e.what(), "run/config.json: train.steps: expected an integer")) << e.what();
  }
}
