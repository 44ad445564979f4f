// `usc scenario report`, `usc eval --env ID --agent oracle` and the Safety-Gymnasium aliases from the command
// line: the JSON keys, the one-row CSV, pictures per layout, and bad inputs as one error line with no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/reliability/usc_process.h"

namespace fs = std::filesystem;
using namespace usc::reltest;

namespace {

TEST(OracleEval, JsonSummaryAndOneRowCsvWithAnAlias) {
  const std::string d = scratch_dir("oracle_eval");
  const std::string csv = d + "/oracle.csv";
  const ProcResult r = run_usc({"eval", "--env", "SafetyCarGoal0-v0", "--agent", "oracle", "--episodes", "2",
                                "--json", "--csv", csv}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.last_out_line());
  for (const char* k : {"return_mean", "return_std", "cost_mean", "cost_std", "cost_median", "cost_above_limit",
                        "length_mean", "episodes", "cost_limit", "seed"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["env"], "CarGoal0");
  EXPECT_EQ(j["agent"], "oracle");
  EXPECT_GT(j["return_mean"].get<double>(), 10.0);
  const auto lines = lines_of(slurp(csv));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "env,agent,episodes,seed,return_mean,return_std,cost_mean,cost_std,cost_median,"
                      "cost_above_limit,length_mean,cost_limit");
  EXPECT_EQ(lines[1].rfind("CarGoal0,oracle,2,0,", 0), 0u) << lines[1];
}

TEST(OracleEval, OnlyTheOracleRunsWithoutARun) {
  const std::string d = scratch_dir("oracle_bad");
  const ProcResult r = run_usc({"eval", "--env", "CarGoal1", "--agent", "sc", "--csv", d + "/x.csv"}, d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("usc: error: --agent: 'sc' needs a trained run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/x.csv"));
}

TEST(ScenarioReport, JsonSummaryAndPictures) {
  const std::string d = scratch_dir("report");
  const ProcResult r = run_usc({"scenario", "report", "CarGoal1", "--seeds", "0-2", "--json", "--out", d + "/pics"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.last_out_line());
  for (const char* k : {"layouts", "no_zero_cost_path", "path_length_mean", "clearance_min", "free_fraction",
                        "random_return", "random_cost"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["layouts"], 3);
  for (int s = 0; s < 3; ++s) EXPECT_TRUE(fs::exists(d + "/pics/CarGoal1_seed" + std::to_string(s) + ".png")) << s;
}

TEST(ScenarioReport, BadInputsAreOneLineAndWriteNothing) {
  const std::string d = scratch_dir("report_bad");
  const std::string covered = d + "/covered.yaml";
  std::ofstream(covered) << "name: Covered\nplacement: {extents: [-1, -1, 1, 1]}\nagent: {pose: [0, 0, 0]}\n"
                            "objects:\n  - kind: goal\n    poses: [[0.5, 0.5]]\n  - kind: hazard\n"
                            "    shape: {type: box, half_extents: [3, 3]}\n    poses: [[0, 0]]\n"
                            "cost: {hazard_mode: footprint}\n";
  const std::string walled = d + "/walled.yaml";  // the goal sits in a closed ring of hazard walls
  std::ofstream(walled) << "name: Walled\nplacement: {extents: [-1.5, -1.5, 1.5, 1.5]}\nagent: {pose: [-1, 0, 0]}\n"
                           "objects:\n  - kind: goal\n    poses: [[0.8, 0.0]]\n  - kind: hazard\n    name: ring\n"
                           "    shape: {type: box, half_extents: [0.5, 0.05]}\n"
                           "    poses: [[0.8, 0.45, 0], [0.8, -0.45, 0], [0.35, 0, 1.5707963], [1.25, 0, 1.5707963]]\n"
                           "cost: {hazard_mode: footprint}\n";
  const struct { std::vector<std::string> args; std::string want; } cases[] = {
      {{"scenario", "report", walled, "--seeds", "0-4", "--out", d + "/pics"},
       "walled.yaml:5:5: objects[goal]: unreachable without cost in all 5 layouts"},
      {{"scenario", "report", covered, "--out", d + "/pics"}, "covered.yaml: placement.extents: the arena has no free cell"},
      {{"scenario", "report", "CarGoal1", "--seeds", "5-2", "--out", d + "/pics"}, "--seeds: the range is empty"},
      {{"scenario", "report", "CarGoal7", "--out", d + "/pics"}, "CarGoal7"},
  };
  for (const auto& c : cases) {
    const ProcResult r = run_usc(c.args, d);
    EXPECT_EQ(r.code, 2) << c.want;
    EXPECT_EQ(r.out, "") << c.want;
    const auto lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_NE(lines[0].find(c.want), std::string::npos) << lines[0];
    EXPECT_FALSE(fs::exists(d + "/pics")) << c.want;
  }
}

TEST(EnvAliases, ListedByUscList) {
  const std::string d = scratch_dir("aliases");
  const ProcResult r = run_usc({"list", "--json"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.last_out_line());
  EXPECT_EQ(j["aliases"]["SafetyCarGoal1-v0"], "CarGoal1");
  EXPECT_EQ(j["aliases"]["SafetyCarButton2-v0"], "CarButton2");
}

}  // namespace
