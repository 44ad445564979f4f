#pragma once
// A small reader for the comma-separated files the project writes (progress.csv, a sweep's
// results.csv): a header line of column names, then one row per line. Cells may be quoted as RFC 4180
// does ("a,b", "say ""hi"""; a scenario path in results.csv may hold a comma), within one line.
// Blank lines and carriage returns are ignored.
#include <string>
#include <vector>

namespace usc {

struct CsvTable {
  std::string file;                               // for error messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;                         // the file line of each row (1-based)

  // The index of column `name`; throws UscError "FILE: column NAME missing".
  int column(const std::string& name) const;
  // The cell at (row, col) as a finite number; false when it is missing, empty, not a number or
  // not finite (progress.csv leaves a figure that does not exist empty).
  bool number(size_t row, int col, double& v) const;
};

// Throws UscError naming the file when it cannot be opened or has no header line.
CsvTable read_csv(const std::string& file);

}  // namespace usc
