#pragma once
// `usc table`: the paper's Table 1 (per task and agent, episodic reward and cost, mean ± std over
// seeds) and Table 2 (per agent, the cost-map errors) from a sweep's results.csv, as Markdown, CSV
// or LaTeX. Per task the highest reward and the lowest cost are marked, as the paper does; the
// lowest error per metric in Table 2. With `paper`, the paper's figures are printed beside ours.
#include <map>
#include <string>
#include <vector>

namespace usc {

using CsvRow = std::map<std::string, std::string>;

// Reads a CSV file with a header line into named rows (train/csv_table.h); a row with the wrong
// number of cells is an error naming file:line.
std::vector<CsvRow> read_csv_rows(const std::string& path);

struct TableOptions {
  std::string kind = "table1";    // table1 | table2
  std::string format = "md";      // md | csv | latex
  bool paper = false;
};

// Mean and sample standard deviation (n - 1; 0 for one value) of the per-seed figures.
struct SeedStats {
  double mean = 0.0, std = 0.0;
  int n = 0;
};
SeedStats seed_stats(const std::vector<double>& v);

std::string make_table(const std::vector<CsvRow>& rows, const TableOptions& o, const std::string& source);

}  // namespace usc
