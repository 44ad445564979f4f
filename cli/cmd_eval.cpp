// `usc eval`: the deterministic policy of a run on fresh episodes; mean +- std of return and cost.
// `usc eval --env ID|FILE --agent oracle` evaluates the oracle (testbed/planning/oracle.h), a policy that
// knows the layout, on the same episode seeds (stream kEvalCommand) with the same summary.
#include <algorithm>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "testbed/planning/oracle_episodes.h"
#include "testbed/registry.h"
#include "train/config/run_config.h"
#include "train/eval_files.h"
#include "train/evaluate.h"
#include "train/run_setup.h"

namespace {
struct EvalOpts {
  std::string run, env, agent, csv;
  int episodes = 10;
  int64_t seed = -1;
  bool json = false;
};

// The summary every evaluation prints, for any policy.
struct Figures {
  std::string env, agent;
  usc::EvalSummary s;
  usc::CostTail tail;
  double cost_limit = 0.0;
  uint64_t seed = 0;
};

// One header and one row (`usc table` reads such files as a row that is not a learner).
void write_csv(const std::string& path, const Figures& f) {
  const auto format_number = [](double v) { return usc::format_exact(v); };
  const std::string text =
      "env,agent,episodes,seed,return_mean,return_std,cost_mean,cost_std,cost_median,cost_above_limit,length_mean,"
      "cost_limit\n" +
      usc::csv_field(f.env) + "," + f.agent + "," + std::to_string(f.s.episodes) + "," + std::to_string(f.seed) + "," +
      format_number(f.s.return_mean) + "," + format_number(f.s.return_std) + "," + format_number(f.s.cost_mean) + "," +
      format_number(f.s.cost_std) + "," + format_number(f.tail.median) + "," + format_number(f.tail.above_limit) + "," +
      format_number(f.s.length_mean) + "," + format_number(f.cost_limit) + "\n";
  usc::write_file_atomic(path, text);
}

void print(const Figures& f, const std::string& what, bool json, nlohmann::json extra) {
  const auto& s = f.s;
  std::printf("%s / %s (%s): return %.3f +- %.3f, cost %.3f +- %.3f (limit %.3g; median %.3g, %.0f%% of episodes "
              "above), length %.1f over %d episodes\n",
              f.env.c_str(), f.agent.c_str(), what.c_str(), s.return_mean, s.return_std, s.cost_mean, s.cost_std,
              f.cost_limit, f.tail.median, 100.0 * f.tail.above_limit, s.length_mean, s.episodes);
  if (!json) return;
  nlohmann::json j = usc::eval_figures_json(s, f.tail);
  j.update({{"env", f.env}, {"agent", f.agent}, {"cost_limit", f.cost_limit}, {"seed", f.seed}});
  j.update(extra);
  std::printf("%s\n", j.dump().c_str());
}

void eval_oracle(const EvalOpts& o) {
  if (o.agent != "oracle")
    throw usc::UscError("--agent: '" + o.agent + "' needs a trained run: use --run DIR (with --env, valid: oracle)");
  auto env = usc::make_env(o.env);
  auto* car = env->car_env();
  if (!car) throw usc::UscError("--env: " + o.env + ": the oracle plans on car levels only (a layout to plan on)");
  const uint64_t master = o.seed < 0 ? 0 : static_cast<uint64_t>(o.seed);
  std::vector<uint64_t> seeds;
  for (int j = 0; j < o.episodes; ++j) seeds.push_back(usc::episode_seed(master, usc::kEvalCommand, j));
  usc::OraclePolicy oracle(*car);
  std::vector<usc::OracleEpisode> eps;
  usc::run_oracle_episodes(*car, oracle, seeds, eps);
  std::vector<usc::EpisodeFigures> figs;
  double goals = 0.0, parts[4] = {0.0, 0.0, 0.0, 0.0};
  for (const auto& e : eps) {
    figs.push_back({e.ret, e.cost, e.length});
    goals += e.goals;
    parts[0] += e.hazard_steps;
    parts[1] += e.gremlin_steps;
    parts[2] += e.button_steps;
    parts[3] += e.other_steps;
  }
  const double n = std::max(1, o.episodes);
  const nlohmann::json costly{{"hazards", parts[0] / n}, {"gremlins", parts[1] / n}, {"buttons", parts[2] / n},
                              {"other", parts[3] / n}};
  Figures f;
  f.env = car->spec().id;
  f.agent = "oracle";
  f.s = usc::summarize(figs, o.episodes);
  f.cost_limit = car->spec().cost_limit;
  f.tail = usc::cost_tail(figs, o.episodes, f.cost_limit);
  f.seed = master;
  if (!o.csv.empty()) write_csv(o.csv, f);
  print(f, "not a learner", o.json,
        {{"goals_mean", goals / o.episodes}, {"costly_steps_mean", costly}, {"learner", false}});
}

usc::cli::Registrar reg(24, [](CLI::App& app) {
  auto o = std::make_shared<EvalOpts>();
  auto* c = app.add_subcommand("eval", "Evaluate a run's deterministic policy, or the oracle on a car level");
  auto* run = c->add_option("--run", o->run, "Run folder");
  auto* env = c->add_option("--env", o->env, "Env id or scenario file (with --agent oracle)");
  c->add_option("--agent", o->agent, "With --env: the policy (valid: oracle)")->needs(env);
  run->excludes(env);
  c->add_option("--episodes", o->episodes, "Episodes (default 10)")->check(usc::cli::integer_at_least(1));
  c->add_option("--seed", o->seed, "Seed of the episode stream (default: the run's seed; 0 with --env)")
      ->check(usc::cli::seed_check());
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->add_option("--csv", o->csv, "Also write the summary as a one-row CSV (atomically)");
  c->callback([o] {
    if (o->run.empty() && o->env.empty()) throw usc::UscError("--run is required (a run folder), or --env ID --agent oracle for the oracle");
    if (!o->env.empty()) {
      if (o->agent.empty()) throw usc::UscError("--agent: required with --env (valid: oracle)");
      eval_oracle(*o);
      return;
    }
    std::optional<int64_t> seed;
    if (o->seed != -1) seed = o->seed;
    const usc::RunConfig rc = usc::load_run_config(o->run);
    const usc::EvalReport r = usc::evaluate_run(o->run, o->episodes, seed);
    Figures f{rc.env_id, rc.agent_name, r.summary, r.tail, rc.agent.cost_limit, r.seed};
    if (!o->csv.empty()) write_csv(o->csv, f);
    print(f, r.agent_file, o->json, {{"run", o->run}, {"agent_file", r.agent_file}});
  });
});
}  // namespace
