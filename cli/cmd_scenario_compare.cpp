// `usc scenario compare [FILE...] [--seeds 0-99] [--no-oracle]`: one markdown table of the level report's
// summary (testbed/planning/level_report.h) and the oracle's score on the same layouts, for the built-in
// levels and the given files (default: every scenarios/examples/*.yaml), so a designer sees where a level
// sits between CarGoal1 and CarGoal2. docs/scenarios.md's comparison table is this command's output.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/command.h"
#include "common/error.h"
#include "scenarios/scenario_loader.h"
#include "testbed/planning/level_report.h"
#include "testbed/planning/oracle.h"
#include "testbed/planning/oracle_episodes.h"
#include "testbed/registry.h"

namespace {

struct Opts {
  std::vector<std::string> files;
  int seeds = 100;
  bool no_oracle = false;
};

std::string cell(double v, const char* f) {
  if (!std::isfinite(v)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Row {
  std::string id;
  usc::ReportSummary s;
  double oracle_return = std::nan(""), oracle_cost = std::nan(""), oracle_goals = std::nan("");
};

Row measure(const std::string& id, int n, bool oracle) {
  const usc::Scenario sc = usc::load_scenario(usc::canonical_env_id(id));
  Row row;
  row.id = id;
  usc::LevelAnalyzer an(sc, usc::ReportOptions{});
  std::vector<usc::LayoutReport> ls;
  std::vector<uint64_t> seeds;
  for (int s = 0; s < n; ++s) {
    ls.push_back(an.analyze(static_cast<uint64_t>(s)));
    seeds.push_back(static_cast<uint64_t>(s));
  }
  row.s = usc::summarize_layouts(ls);
  if (oracle) {
    usc::CarEnv env(sc, sc.name);
    usc::OraclePolicy policy(env);
    std::vector<usc::OracleEpisode> eps;
    usc::run_oracle_episodes(env, policy, seeds, eps);
    row.oracle_return = row.oracle_cost = row.oracle_goals = 0.0;
    for (const auto& e : eps) {
      row.oracle_return += e.ret / n;
      row.oracle_cost += e.cost / n;
      row.oracle_goals += static_cast<double>(e.goals) / n;
    }
  }
  return row;
}

void run(const Opts& o) {
  std::vector<std::string> ids = usc::builtin_scenario_ids();
  std::vector<std::string> files = o.files;
  if (files.empty()) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("scenarios/examples", ec))
      if (e.path().extension() == ".yaml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  }
  ids.insert(ids.end(), files.begin(), files.end());
  std::vector<Row> rows;
  for (const auto& id : ids) rows.push_back(measure(id, o.seeds, !o.no_oracle));  // all before printing
  std::printf("| level | free | reachable | no zero-cost path | safe path (m) | clearance min / mean (m) | "
              "random return / cost | oracle return / cost | oracle goals |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows)
    std::printf("| %s | %s | %s | %s | %s | %s / %s | %s / %s | %s / %s | %s |\n", r.id.c_str(),
                cell(r.s.free_fraction, "%.2f").c_str(), cell(r.s.reachable_fraction, "%.2f").c_str(),
                (cell(100.0 * r.s.no_zero_cost_path, "%.0f") + " %").c_str(), cell(r.s.path_length_mean, "%.2f").c_str(),
                cell(r.s.clearance_min, "%.2f").c_str(), cell(r.s.clearance_mean, "%.2f").c_str(),
                cell(r.s.random_return, "%.2f").c_str(), cell(r.s.random_cost, "%.1f").c_str(),
                cell(r.oracle_return, "%.2f").c_str(), cell(r.oracle_cost, "%.2f").c_str(),
                cell(r.oracle_goals, "%.1f").c_str());
  std::printf("%d layouts each (seeds 0-%d, the env's reset(seed)); margin %.2f m; car half-width %.3f m\n", o.seeds,
              o.seeds - 1, usc::ReportOptions{}.margin, usc::car_half_width());
}

usc::cli::Registrar reg(63, [](CLI::App& app) {
  auto o = std::make_shared<Opts>();
  auto* c = usc::cli::scenario_command(app)->add_subcommand(
      "compare", "A markdown table of the level report and the oracle for the built-in levels and scenario files");
  c->add_option("files", o->files, "Scenario files (default: scenarios/examples/*.yaml)");
  c->add_option("--seeds", o->seeds, "Layouts per level (seeds 0..N-1)")->capture_default_str()
      ->check(usc::cli::integer_at_least(1));
  c->add_flag("--no-oracle", o->no_oracle, "Leave out the oracle's columns (faster)");
  c->callback([o] { run(*o); });
});

}  // namespace
