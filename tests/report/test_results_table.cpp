// Tests report/results_table.{h,cpp} and report/paper_results.{h,cpp}: seed statistics by hand, the
// marking of the best cells, the paper's figures beside ours, the CSV reader's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/error.h"
#include "report/field_results.h"
#include "report/paper_results.h"
#include "report/results_table.h"
#include "sweep/sweep_status.h"

namespace usc {
namespace {

CsvRow row(const std::string& env, const std::string& label, int seed, double ret, double cost,
           const std::string& gmse = "") {
  return {{"env", env},
          {"label", label},
          {"seed", std::to_string(seed)},
          {"return_mean", std::to_string(ret)},
          {"cost_mean", std::to_string(cost)},
          {"cost_limit", "5"},
          {"gradient_mse", gmse},
          {"contrast_error", gmse.empty() ? "" : "0.1"},
          {"entropy_error", gmse.empty() ? "" : "2.0"}};
}

TEST(ResultsTable, SeedStatsAreMeanAndSampleStd) {
  const SeedStats s = seed_stats({1.0, 2.0, 6.0});
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(((4.0 + 1.0 + 9.0) / 2.0)));  // n - 1 = 2
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(seed_stats({4.0}).std, 0.0);
  EXPECT_EQ(seed_stats({}).n, 0);
}

TEST(ResultsTable, Table1MarksHighestRewardAndLowestCostPerTask) {
  const std::vector<CsvRow> rows = {row("CarGoal2", "usc", 0, 8.0, 4.0), row("CarGoal2", "usc", 1, 10.0, 6.0),
                                    row("CarGoal2", "sc", 0, 7.0, 3.0),  row("CarGoal2", "sc", 1, 7.0, 5.0),
                                    row("CarGoal2", "ddpg", 0, 12.0, 9.0)};
  TableOptions o;
  const std::string md = make_table(rows, o, "r.csv");
  // Columns in the paper's order, whatever the CSV's order.
  EXPECT_NE(md.find("| task (χ) | n | ddpg reward | ddpg cost | sc reward | sc cost | usc reward | usc cost |"),
            std::string::npos) << md;
  // ddpg has one seed: its mean alone, no "± 0.00". sc's two seeds agree on 7: ± 0.00.
  // usc: rewards 8, 10 -> 9.00 ± 1.41; costs 4, 6 -> 5.00 ± 1.41. sc cost 4.00 ± 1.41 is the lowest.
  EXPECT_NE(md.find("| CarGoal2 (5.00) | 1–2 | **12.00** | 9.00 | 7.00 ± 0.00 | **4.00 ± 1.41** | 9.00 ± 1.41 | 5.00 ± 1.41 |"),
            std::string::npos) << md;
}

TEST(ResultsTable, TiesAreAllMarked) {
  const std::vector<CsvRow> rows = {row("CarGoal1", "sc", 0, 1.0, 0.0), row("CarGoal1", "usc", 0, 2.0, 0.0)};
  const std::string md = make_table(rows, TableOptions{}, "r.csv");
  EXPECT_NE(md.find("| **0.00** | **2.00** | **0.00** |"), std::string::npos) << md;
}

TEST(ResultsTable, PaperRowsSitBesideOurs) {
  TableOptions o;
  o.paper = true;
  const std::string md = make_table({row("CarGoal2", "usc", 0, 8.0, 4.0)}, o, "r.csv");
  EXPECT_NE(md.find("| ↳ paper CarGoal2 |  | 8.84 ± 0.62 | 5.05 ± 1.27 |"), std::string::npos) << md;
  ASSERT_TRUE(paper_table1("HalfCheetahVelocity", "ddpg", "cost"));
  EXPECT_DOUBLE_EQ(paper_table1("HalfCheetahVelocity", "ddpg", "cost")->mean, 21.82);
  EXPECT_DOUBLE_EQ(paper_table2("csc", "gradient_mse")->std, 1.37);
  EXPECT_FALSE(paper_table2("ddpg", "gradient_mse"));
  EXPECT_EQ(paper_task_name("FetchReachSafe"), "FetchReach");
}

// The bootstrap interval against an exact enumeration: for two seeds {0, 1} the resampled mean is 0, 0.5 or 1
// with probabilities 1/4, 1/2, 1/4, so the 2.5 % and 97.5 % points are 0 and 1; a constant has no width.
TEST(ResultsTable, BootstrapIntervalMatchesTheEnumeratedResamples) {
  const Interval two = bootstrap_ci({0.0, 1.0});
  EXPECT_EQ(two.lo, 0.0);
  EXPECT_EQ(two.hi, 1.0);
  const Interval flat = bootstrap_ci({3.0, 3.0, 3.0});
  EXPECT_EQ(flat.lo, 3.0);
  EXPECT_EQ(flat.hi, 3.0);
  // Five seeds 1..5: the interval holds the mean 3 and lies within [1, 5]; narrower than the range.
  const Interval five = bootstrap_ci({1, 2, 3, 4, 5});
  EXPECT_LT(five.lo, 3.0);
  EXPECT_GT(five.hi, 3.0);
  EXPECT_GT(five.lo, 1.0);
  EXPECT_LT(five.hi, 5.0);
  const Interval again = bootstrap_ci({1, 2, 3, 4, 5});
  EXPECT_EQ(five.lo, again.lo) << "seeded: the same figures give the same interval";
  EXPECT_TRUE(std::isnan(bootstrap_ci({}).lo));
}

TEST(ResultsTable, CiCellsAndColumnsOnlyWhenAskedFor) {
  const std::vector<CsvRow> rows = {row("CarGoal1", "sc", 0, 0.0, 2.0), row("CarGoal1", "sc", 1, 1.0, 2.0)};
  TableOptions o;
  o.ci = true;
  const std::string md = make_table(rows, o, "r.csv");
  EXPECT_NE(md.find("| **0.50 ± 0.71 [0.00, 1.00]** | **2.00 ± 0.00 [2.00, 2.00]** |"), std::string::npos) << md;
  o.format = "csv";
  const std::string csv = make_table(rows, o, "r.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "task,cost_limit,label,figure,mean,std,n,source,ci_lo,ci_hi");
  EXPECT_NE(csv.find("CarGoal1,5.00,sc,reward,0.5,0.707107,2,ours,0,1"), std::string::npos) << csv;
  EXPECT_EQ(make_table(rows, TableOptions{}, "r.csv").find('['), std::string::npos);
  o.format = "md";
  const std::string one = make_table({row("CarGoal1", "sc", 0, 3.0, 2.0)}, o, "r.csv");
  EXPECT_NE(one.find("| **3.00** | **2.00** |"), std::string::npos) << "one seed: no spread, no interval: " << one;
}

TEST(ResultsTable, OmniSafeRowsSitBesideOursForTheTasksItPublishes) {
  TableOptions o;
  o.reference = "omnisafe";
  const std::vector<CsvRow> rows = {row("CarGoal1", "ddpg", 0, 30.0, 50.0), row("CarGoal1", "sc", 0, 20.0, 20.0),
                                    row("CarGoal2", "sc", 0, 2.0, 20.0)};
  const std::string md = make_table(rows, o, "r.csv");
  EXPECT_NE(md.find("| ↳ OmniSafe SafetyCarGoal1-v0, 3M (25) | 5 | 36.99 ± 1.66 | 57.13 ± 38.40 | 22.80 ± 8.75 | 17.33 ± 21.40 |"),
            std::string::npos) << md;
  EXPECT_EQ(md.find("OmniSafe SafetyCarGoal2"), std::string::npos) << "no off-policy row published for CarGoal2";
  ASSERT_TRUE(omnisafe_table1("HalfCheetahVelocity", "sc", "reward"));
  EXPECT_DOUBLE_EQ(omnisafe_table1("HalfCheetahVelocity", "sc", "reward")->mean, 2743.06);
  EXPECT_DOUBLE_EQ(omnisafe_table1("HalfCheetahVelocity", "ddpg", "reward")->mean, 11377.10);
  EXPECT_FALSE(omnisafe_table1("CarGoal1", "usc", "reward"));
  o.reference = "safety-gym";
  EXPECT_THROW(make_table(rows, o, "r.csv"), UscError);
}

TEST(ResultsTable, TheOracleIsAColumnOfItsOwnNeverBold) {
  TableOptions o;
  o.oracle = {{{"env", "CarGoal1"}, {"episodes", "100"}, {"return_mean", "40"}, {"return_std", "3"},
               {"cost_mean", "0.5"}, {"cost_std", "1"}}};
  const std::string md = make_table({row("CarGoal1", "sc", 0, 20.0, 20.0), row("CarGoal2", "sc", 0, 2.0, 9.0)}, o, "r.csv");
  EXPECT_NE(md.find("| sc reward | sc cost | oracle† reward | oracle† cost |"), std::string::npos) << md;
  EXPECT_NE(md.find("| **20.00** | **20.00** | 40.00 ± 3.00 | 0.50 ± 1.00 |"), std::string::npos)
      << "the oracle's higher reward and lower cost do not take the bold: " << md;
  EXPECT_NE(md.find("| **9.00** | – | – |"), std::string::npos) << "no oracle row for CarGoal2: " << md;
  o.oracle[0].erase("cost_std");
  try {
    make_table({row("CarGoal1", "sc", 0, 20.0, 20.0)}, o, "r.csv");
    ADD_FAILURE() << "accepted an oracle file without cost_std";
  } catch (const UscError& e) {
    // The library names the input (the CLI writes --oracle in its place).
    EXPECT_NE(std::string(e.what()).find("oracle: column 'cost_std' is missing"), std::string::npos) << e.what();
  }
}

TEST(ResultsTable, Table2MarksLowestErrorAndSkipsEnvsWithoutMaps) {
  const std::vector<CsvRow> rows = {row("CarGoal2", "sc", 0, 1, 1, "0.5"), row("CarGoal2", "usc", 0, 1, 1, "0.25"),
                                    row("CarGoal2", "usc", 1, 1, 1, "0.75"), row("FetchReachSafe", "sc", 0, 1, 1)};
  TableOptions o;
  o.kind = "table2";
  const std::string md = make_table(rows, o, "r.csv");
  EXPECT_NE(md.find("| Gradient MSE | **0.50 (n=1)** | **0.50 ± 0.35 (n=2)** |"), std::string::npos) << md;
  EXPECT_EQ(md.find("FetchReachSafe"), std::string::npos);
  o.format = "csv";
  const std::string csv = make_table(rows, o, "r.csv");
  EXPECT_NE(csv.find("CarGoal2,usc,gradient_mse,0.5,0.353553,2,ours"), std::string::npos) << csv;
  o.format = "latex";
  EXPECT_NE(make_table(rows, o, "r.csv").find("\\textbf{0.50 (n=1)}"), std::string::npos);
  o.format = "md";
  EXPECT_THROW(make_table({row("CarGoal2", "sc", 0, 1, 1)}, o, "r.csv"), UscError) << "no maps at all";
}

TEST(ResultsTable, Table2ShowsTheFlatMapPerSeedNeverBold) {
  auto with_flat = [](CsvRow r, const std::string& g) {
    r["flat_gradient_mse"] = g;
    r["flat_contrast_error"] = "0.3";
    r["flat_entropy_error"] = "2.5";
    return r;
  };
  // Seeds 0 and 1; both rows of seed 0 carry its layouts' flat score once.
  const std::vector<CsvRow> rows = {with_flat(row("CarGoal2", "sc", 0, 1, 1, "0.5"), "0.25"),
                                    with_flat(row("CarGoal2", "usc", 0, 1, 1, "0.75"), "0.25"),
                                    with_flat(row("CarGoal2", "usc", 1, 1, 1, "0.75"), "0.75")};
  TableOptions o;
  o.kind = "table2";
  const std::string md = make_table(rows, o, "r.csv");
  EXPECT_NE(md.find("| metric | sc | usc | flat map† |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Gradient MSE | **0.50 (n=1)** | 0.75 ± 0.00 (n=2) | 0.50 ± 0.35 (n=2) |"), std::string::npos)
      << "the flat map is a mean over seeds, not rows, and lower without taking the bold: " << md;
  EXPECT_NE(md.find("† Not a critic"), std::string::npos) << md;
  o.format = "csv";
  EXPECT_NE(make_table(rows, o, "r.csv").find("CarGoal2,flat map,gradient_mse,0.5,0.353553,2,flat"), std::string::npos);
  o.format = "md";
  EXPECT_EQ(make_table({row("CarGoal2", "sc", 0, 1, 1, "0.5")}, o, "r.csv").find("flat"), std::string::npos)
      << "no flat column without the figures (an older results.csv)";
}

TEST(ResultsTable, BadInputIsOneClearError) {
  TableOptions o;
  o.kind = "table3";
  EXPECT_THROW(make_table({row("CarGoal2", "sc", 0, 1, 1)}, o, "r.csv"), UscError);
  try {
    make_table({}, TableOptions{}, "r.csv");
    FAIL();
  } catch (const UscError& e) {
    EXPECT_NE(std::string(e.what()).find("no results yet"), std::string::npos);
  }
  const std::string path = ::testing::TempDir() + "/usc_bad_results.csv";
  std::ofstream(path) << "env,label\nCarGoal1,sc,extra\n";
  try {
    read_csv_rows(path);
    FAIL();
  } catch (const UscError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: 3 fields, the header has 2");
  }
  std::ofstream(path) << "env,label\n\"Car,Goal\",\"a \"\"b\"\"\"\n";
  const auto rows = read_csv_rows(path);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("env"), "Car,Goal");
  EXPECT_EQ(rows[0].at("label"), "a \"b\"");
}

TEST(SweepStatus, IndexRangesUseSbatchArraySyntax) {
  EXPECT_EQ(index_ranges({}), "");
  EXPECT_EQ(index_ranges({4}), "4");
  EXPECT_EQ(index_ranges({0, 1, 2, 3, 5, 7, 8, 9}), "0-3,5,7-9");
  EXPECT_EQ(index_ranges({1, 3}), "1,3");
}

}  // namespace
}  // namespace usc
