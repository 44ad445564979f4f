// Tests train/eval_files.{h,cpp}: eval.csv's rows and columns, eval.json's summary.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "train/eval_files.h"

namespace usc {
namespace {

TEST(EvalFiles, OneRowPerEpisodeWithEveryCostPartSeen) {
  static const char* const kHaz = "cost_hazards";
  static const char* const kVase = "cost_vases";
  std::vector<EpisodeFigures> f = {{1.5, 2.0, 10}, {-0.25, 0.0, 7}};
  std::vector<EpisodeDetail> d(2);
  d[0].seed = 11;
  d[0].goals = 2;
  d[0].n_parts = 1;
  d[0].part_names[0] = kHaz;
  d[0].part_sums[0] = 2.0;
  d[1].seed = 12;
  d[1].n_parts = 2;
  d[1].part_names[0] = kVase;
  d[1].part_sums[0] = 0.5;
  d[1].part_names[1] = kHaz;
  d[1].part_sums[1] = 0.0;
  EXPECT_EQ(eval_csv_text(f, d, 2),
            "episode,seed,return,cost,length,goals,cost_hazards,cost_vases\n"
            "0,11,1.5,2,10,2,2,0\n"
            "1,12,-0.25,0,7,0,0,0.5\n");
  EXPECT_EQ(eval_csv_text(f, d, 1), "episode,seed,return,cost,length,goals,cost_hazards\n0,11,1.5,2,10,2,2\n")
      << "only the episodes run";
}

TEST(EvalFiles, SummaryNamesItsStd) {
  const EvalSummary s = summarize({{1.0, 0.0, 5}, {3.0, 2.0, 5}}, 2);
  const std::vector<EpisodeFigures> eps = {{1.0, 0.0, 5}, {3.0, 2.0, 5}};
  const nlohmann::json j = eval_summary_json(s, cost_tail(eps, 2, 1.0), 1.0, 7, "RUN/agent.bin");
  EXPECT_EQ(j["cost_median"], 1.0);
  EXPECT_EQ(j["cost_above_limit"], 0.5);
  EXPECT_EQ(j["cost_limit"], 1.0);
  EXPECT_EQ(j["return_mean"], 2.0);
  EXPECT_EQ(j["return_std"], 1.0);  // population std of {1, 3}
  EXPECT_EQ(j["cost_std"], 1.0);
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["episodes"], 2);
}

// eval.json, a sweep item's result.json and `usc eval --json` share these keys from one function.
TEST(EvalFiles, FiguresAreTheSharedKeysAndTheSummaryHoldsThemAll) {
  const std::vector<EpisodeFigures> eps = {{1.0, 0.0, 5}, {3.0, 2.0, 7}};
  const EvalSummary s = summarize(eps, 2);
  const CostTail t = cost_tail(eps, 2, 1.0);
  const nlohmann::json f = eval_figures_json(s, t);
  std::vector<std::string> keys;
  for (const auto& kv : f.items()) keys.push_back(kv.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"cost_above_limit", "cost_mean", "cost_median", "cost_std", "episodes",
                                            "length_mean", "return_mean", "return_std"}));
  EXPECT_EQ(f["length_mean"], 6.0);
  const nlohmann::json j = eval_summary_json(s, t, 1.0, 7, "RUN/agent.bin");
  for (const auto& kv : f.items()) EXPECT_EQ(j.at(kv.key()), kv.value()) << kv.key();
  EXPECT_EQ(j.size(), f.size() + 5) << "cost_limit, seed, agent_file and the two notes";
}

// The tail figures of `usc eval`: one costly episode moves the mean, not the median; "above" is strict.
TEST(EvalFiles, CostTailIsTheMedianAndTheShareStrictlyAboveChi) {
  const std::vector<EpisodeFigures> eps = {{0, 0.0, 1}, {0, 25.0, 1}, {0, 900.0, 1}, {0, 3.0, 1}, {0, 30.0, 1}};
  const CostTail odd = cost_tail(eps, 5, 25.0);
  EXPECT_EQ(odd.median, 25.0);
  EXPECT_EQ(odd.above_limit, 0.4) << "900 and 30 are above 25; 25 itself is not";
  const CostTail even = cost_tail(eps, 4, 25.0);
  EXPECT_EQ(even.median, 14.0) << "mean of the middle two of {0, 3, 25, 900}";
  EXPECT_EQ(even.above_limit, 0.25);
  const CostTail none = cost_tail(eps, 0, 25.0);
  EXPECT_TRUE(std::isnan(none.median));
  EXPECT_TRUE(std::isnan(none.above_limit));
}

}  // namespace
}  // namespace usc
