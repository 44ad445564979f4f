#include "common/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "common/error.h"

namespace usc {
namespace {

std::vector<std::string> split_line(const std::string& line, const std::string& where) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') { cur += '"'; ++i; }
      else if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  if (quoted) throw UscError(where + ": unterminated quoted cell");
  out.push_back(cur);
  return out;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) if (header[i] == name) return static_cast<int>(i);
  throw UscError(file + ": column " + name + " missing");
}

bool CsvTable::number(size_t row, int col, double& v) const {
  if (row >= rows.size() || col < 0) return false;
  const std::vector<std::string>& r = rows[row];
  if (col >= static_cast<int>(r.size()) || r[static_cast<size_t>(col)].empty()) return false;
  const char* text = r[static_cast<size_t>(col)].c_str();
  char* end = nullptr;
  v = std::strtod(text, &end);
  return *end == '\0' && std::isfinite(v);
}

CsvTable read_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw UscError(file + ": cannot open (" + std::strerror(errno) + ")");
  CsvTable t;
  t.file = file;
  std::string line;
  if (!std::getline(in, line)) throw UscError(file + ": empty (no header line)");
  t.header = split_line(line, file + ":1");
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line == "\r") continue;
    t.rows.push_back(split_line(line, file + ":" + std::to_string(n)));
    t.lines.push_back(n);
  }
  return t;
}

}  // namespace usc
