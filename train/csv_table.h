#pragma once
// A small reader for the comma-separated files a run folder holds (progress.csv): a header line of
// column names, then one row per line. No quoting: our cells never contain commas. Blank lines and
// carriage returns are ignored.
#include <string>
#include <vector>

namespace usc {

struct CsvTable {
  std::string file;                               // for error messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // The index of column `name`; throws UscError "FILE: column NAME missing".
  int column(const std::string& name) const;
  // The cell at (row, col) as a finite number; false when it is missing, empty, not a number or
  // not finite (progress.csv leaves a figure that does not exist empty).
  bool number(size_t row, int col, double& v) const;
};

// Throws UscError naming the file when it cannot be opened or has no header line.
CsvTable read_csv(const std::string& file);

}  // namespace usc
