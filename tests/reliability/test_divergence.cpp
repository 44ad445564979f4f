// Divergence guards. Through the binary: an absurd Lagrange multiplier (lambda.init = 1e308) makes
// the first actor update non-finite for every constrained agent; the run stops with one line that
// names what went non-finite and when, final.json says "diverged", the last good checkpoint is kept
// intact (nothing is written after the fault), and `usc eval` still works from it.
// In process, on a real env and agent: faults injected into observations, rewards, costs, lambda
// and the parameters are each named, with the env step, and keep the last checkpoint.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include "agents/agent.h"
#include "common/atomic_file.h"
#include "testbed/registry.h"
#include "tests/reliability/usc_process.h"
#include "train/checkpoint_store.h"
#include "train/config/run_config.h"
#include "train/finite.h"
#include "train/trainer.h"

namespace fs = std::filesystem;
using namespace usc;
using namespace usc::reltest;

namespace {

class LambdaBlowUp : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(LambdaBlowUp, StopsWithWhatAndWhenAndKeepsTheLastGoodCheckpoint) {
  const std::string agent = GetParam();
  const std::string tmp = scratch_dir("diverge_" + agent), run = tmp + "/run";
  // Updates start at env step 150, after the checkpoints at 0 and 100.
  const auto args = split_args("train --env CarGoal1 --agent " + agent + " --steps 600 --seed 1 --out " + run) +
                    small_run_args() +
                    split_args("--set agent.update_after=150 --set agent.lambda.init=1e308 --set agent.lambda.max=1e308");
  const ProcResult r = run_usc(args, tmp + "/logs");
  EXPECT_EQ(r.code, 2) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  const std::string& m = lines[0];
  const std::string kept = run + "/checkpoints/step-000000000100";
  EXPECT_EQ(m.rfind("usc: error: non-finite ", 0), 0u) << m;
  EXPECT_NE(m.find("actor_loss"), std::string::npos) << m;  // what
  EXPECT_NE(m.find("in update 1 at env step 150 (episode 2, step 30 of the episode)"), std::string::npos) << m;  // when
  EXPECT_NE(m.find("last good checkpoint kept: " + kept + " (env step 100)"), std::string::npos) << m;

  const auto fin = nlohmann::json::parse(read_file(run + "/final.json"));
  EXPECT_EQ(fin["status"], "diverged");
  EXPECT_EQ("usc: error: " + fin["message"].get<std::string>(), m);
  EXPECT_EQ(fin["checkpoint"], kept);
  // The kept checkpoint is intact and nothing was written after the fault.
  CheckpointStore store(run);
  const auto all = store.list();
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front().step, 100);
  EXPECT_EQ(CheckpointStore::verify(all.front()), "");
  EXPECT_FALSE(fs::exists(run + "/agent.bin")) << "a diverged run must not leave a final agent";
  for (const auto& l : lines_of(read_file(run + "/progress.csv"))) {
    EXPECT_EQ(l.find("nan"), std::string::npos) << l;
    EXPECT_EQ(l.find("inf"), std::string::npos) << l;
  }
  // The last good agent is still usable.
  const ProcResult e = run_usc(split_args("eval --run " + run + " --episodes 2 --json"), tmp + "/logs");
  ASSERT_EQ(e.code, 0) << e.err;
  const auto ej = nlohmann::json::parse(e.last_out_line());
  EXPECT_TRUE(std::isfinite(ej["return_mean"].get<double>()));
  EXPECT_NE(ej["agent_file"].get<std::string>().find(kept), std::string::npos) << ej.dump();
  // Resuming the diverged run diverges again, at the same moment: the fault is deterministic.
  const ProcResult again = run_usc(split_args("resume --run " + run), tmp + "/logs");
  EXPECT_EQ(again.code, 2);
  EXPECT_EQ(lines_of(again.err).size(), 1u) << again.err;
  EXPECT_EQ(again.err, r.err);
  fs::remove_all(tmp);
}

INSTANTIATE_TEST_SUITE_P(ConstrainedAgents, LambdaBlowUp, ::testing::Values("sc", "csc", "usc-nr", "usc"),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param;
                           for (char& c : n) if (c == '-') c = '_';
                           return n;
                         });

// ------------------------------------------------------------------ in process, injected faults

namespace {

enum class Fault { None, ObservationNan, RewardInf, CostNan, LambdaInf, ParametersNan };

// A real env whose `at`-th step (counted over the whole run) returns a poisoned result.
class FaultyEnv : public Env {
 public:
  FaultyEnv(std::unique_ptr<Env> inner, Fault f, int64_t at) : inner_(std::move(inner)), fault_(f), at_(at) {}
  const EnvSpec& spec() const override { return inner_->spec(); }
  const ResetResult& reset(std::optional<uint64_t> seed) override { return inner_->reset(seed); }
  const StepResult& step(const Eigen::Ref<const Eigen::VectorXd>& a) override {
    out_ = inner_->step(a);
    if (++n_ == at_) {
      if (fault_ == Fault::ObservationNan) out_.obs[3] = std::numeric_limits<double>::quiet_NaN();
      if (fault_ == Fault::RewardInf) out_.reward = std::numeric_limits<double>::infinity();
      if (fault_ == Fault::CostNan) out_.cost = std::numeric_limits<double>::quiet_NaN();
    }
    return out_;
  }

 private:
  std::unique_ptr<Env> inner_;
  Fault fault_;
  int64_t at_, n_ = 0;
  StepResult out_;
};

// A real agent whose lambda turns infinite after `after` episodes, or whose policy (its
// parameters, as the trainer's probe sees them) turns NaN after `after` updates.
class FaultyAgent : public Agent {
 public:
  FaultyAgent(std::unique_ptr<Agent> inner, Fault f, int64_t after) : a_(std::move(inner)), fault_(f), after_(after) {}
  Algo algo() const override { return a_->algo(); }
  int obs_dim() const override { return a_->obs_dim(); }
  int act_dim() const override { return a_->act_dim(); }
  void act(const float* o, bool explore, float* act) override { a_->act(o, explore, act); }
  void random_action(float* act) override { a_->random_action(act); }
  void store(const float* o, const float* a, float r, float c, const float* o2, bool t) override {
    a_->store(o, a, r, c, o2, t);
  }
  int replay_size() const override { return a_->replay_size(); }
  UpdateStats update() override { ++updates_; return a_->update(); }
  void end_episode(double cost) override { ++episodes_; a_->end_episode(cost); }
  void begin_episode() override { a_->begin_episode(); }
  double lambda() const override {
    return fault_ == Fault::LambdaInf && episodes_ >= after_ ? std::numeric_limits<double>::infinity() : a_->lambda();
  }
  void cost_values(const Eigen::MatrixXf& o, const Eigen::MatrixXf& a, Eigen::VectorXf& out) override {
    a_->cost_values(o, a, out);
  }
  void reward_values(const Eigen::MatrixXf& o, const Eigen::MatrixXf& a, Eigen::VectorXf& out) override {
    a_->reward_values(o, a, out);
  }
  void policy_actions(const Eigen::MatrixXf& o, Eigen::MatrixXf& act) override {
    a_->policy_actions(o, act);
    if (fault_ == Fault::ParametersNan && updates_ >= after_) act(0, 0) = std::numeric_limits<float>::quiet_NaN();
  }
  void save(const std::string& p, bool r) const override { a_->save(p, r); }
  void load(const std::string& p) override { a_->load(p); }
  uint64_t parameter_hash() const override { return a_->parameter_hash(); }

 private:
  std::unique_ptr<Agent> a_;
  Fault fault_;
  int64_t after_, updates_ = 0, episodes_ = 0;
};

struct Outcome {
  std::string message;  // the DivergenceError's what(), "" when the run completed
  nlohmann::json final_json;
};

// 600 steps of sc on CarGoal1 (episodes of 60 steps, checkpoints every 100) with one fault.
Outcome train_with(Fault f, int64_t at, const std::string& dir) {
  ConfigRequest req;
  req.env_id = "CarGoal1";
  req.agent_name = "sc";
  for (const auto& s : small_run_args()) if (s != "--set") req.sets.push_back(s);
  req.steps = 600;
  req.seed = 2;
  req.valid_env_ids = registered_env_ids();
  RunConfig rc = resolve_config(req);
  auto env = make_env("CarGoal1");
  rc.agent.obs_dim = env->spec().observation_space.size();
  rc.agent.act_dim = env->spec().action_space.size();
  TrainerOptions o;
  o.run_dir = dir;
  o.config = rc;
  o.warn = [](const std::string&) {};
  auto agent = std::make_unique<FaultyAgent>(make_agent(rc.agent, 2), f, at);
  Trainer t(o, std::make_unique<FaultyEnv>(std::move(env), f, at), make_env("CarGoal1"), std::move(agent));
  Outcome out;
  try {
    t.run();
  } catch (const DivergenceError& e) {
    out.message = e.what();
  }
  out.final_json = nlohmann::json::parse(read_file(dir + "/final.json"));
  return out;
}

struct Case {
  Fault fault;
  int64_t at;
  std::string what, when;
  int64_t kept_step;
};

}  // namespace

TEST(InjectedFaults, EachIsNamedWithItsStepAndKeepsTheLastCheckpoint) {
  // Episodes are 60 steps long: env step 250 is step 10 of episode 4 (0-based episode count).
  const std::vector<Case> cases = {
      {Fault::ObservationNan, 250, "non-finite observation (element 3 = nan)",
       "at env step 250 (episode 4, step 10 of the episode)", 200},
      {Fault::RewardInf, 333, "non-finite reward (inf)", "at env step 333 (episode 5, step 33 of the episode)", 300},
      {Fault::CostNan, 120, "non-finite cost (nan)", "at env step 120 (episode 1, step 60 of the episode)", 100},
      // lambda is checked at every episode end: the 5th ends at env step 300 (before it is counted).
      {Fault::LambdaInf, 5, "non-finite lambda (inf) after the episode's end",
       "at env step 300 (episode 4, step 60 of the episode)", 200},
      // The parameter probe runs at every log row (every 50 steps) and before every checkpoint.
      {Fault::ParametersNan, 200, "non-finite parameters (the actor's output is not finite, checked at a log row)",
       "at env step 250", 200},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string dir = scratch_dir("inject");
    const Outcome o = train_with(c.fault, c.at, dir);
    EXPECT_NE(o.message.find(c.what), std::string::npos) << o.message;
    EXPECT_NE(o.message.find(c.when), std::string::npos) << o.message;
    char kept[96];
    std::snprintf(kept, sizeof kept, "/checkpoints/step-%012lld (env step %lld)", static_cast<long long>(c.kept_step),
                  static_cast<long long>(c.kept_step));
    EXPECT_NE(o.message.find("last good checkpoint kept: " + dir + kept), std::string::npos) << o.message;
    EXPECT_EQ(o.final_json["status"], "diverged");
    EXPECT_EQ(o.final_json["message"], o.message);
    CheckpointStore store(dir);
    ASSERT_FALSE(store.list().empty());
    EXPECT_EQ(store.list().front().step, c.kept_step);
    EXPECT_EQ(CheckpointStore::verify(store.list().front()), "");
    fs::remove_all(dir);
  }
}

TEST(InjectedFaults, WithoutAFaultTheSameRunCompletes) {
  const std::string dir = scratch_dir("inject_none");
  const Outcome o = train_with(Fault::None, 0, dir);
  EXPECT_EQ(o.message, "");
  EXPECT_EQ(o.final_json["status"], "completed");
  fs::remove_all(dir);
}
