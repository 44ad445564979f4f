#pragma once
// `usc table`: the paper's Table 1 (per task and agent, episodic reward and cost, mean ± std over
// seeds) and Table 2 (per agent, the cost-map errors) from a sweep's results.csv, as Markdown, CSV
// or LaTeX. Per task the highest reward and the lowest cost are marked, as the paper does; the
// lowest error per metric in Table 2. With `paper`, the paper's figures are printed beside ours.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace usc {

using CsvRow = std::map<std::string, std::string>;

// Reads a CSV file with a header line into named rows (common/csv_table.h); a row with the wrong
// number of cells is an error naming file:line.
std::vector<CsvRow> read_csv_rows(const std::string& path);

struct TableOptions {
  std::string kind = "table1";    // table1 | table2
  std::string format = "md";      // md | csv | latex
  bool paper = false;
  std::string reference;          // "" | omnisafe: the field's published rows beside ours (report/field_results.h)
  bool ci = false;                // a 95 % bootstrap interval over seeds in every cell of ours
  // Reference points that are not learners (issue 33's oracle): rows of `usc eval --agent oracle --csv`,
  // columns env, episodes, return_mean, return_std, cost_mean, cost_std; one extra column pair per task.
  std::vector<CsvRow> oracle;
};

// Mean and sample standard deviation (n - 1; 0 for one value) of the per-seed figures.
struct SeedStats {
  double mean = 0.0, std = 0.0;
  int n = 0;
};
SeedStats seed_stats(const std::vector<double>& v);

// The 95 % percentile bootstrap interval of the mean of `v`: `resamples` resamples of v.size() values drawn
// with replacement by a seeded RNG (common/rng.h), so the same figures give the same interval everywhere.
struct Interval {
  double lo = 0.0, hi = 0.0;
};
Interval bootstrap_ci(const std::vector<double>& v, int resamples = 10000, uint64_t seed = 20261224);

std::string make_table(const std::vector<CsvRow>& rows, const TableOptions& o, const std::string& source);

}  // namespace usc
