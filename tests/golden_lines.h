#pragma once
// Reads tests/golden/hashes.txt, the golden behaviour hashes: one "<build flavour> <family> <key> <hash>"
// line each, '#' comments. Shared by the golden test and the trainer test that asks which CPUs have lines.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace usc {

struct GoldenLine {
  std::string flavour, family, key, hash;
};

inline const std::string& golden_file() {
  static const std::string path = std::string(USC_SOURCE_DIR) + "/tests/golden/hashes.txt";
  return path;
}

// Every line of the text in order; `parsed` is false for comments, blank and malformed lines.
struct GoldenEntry {
  std::string text;
  bool parsed = false;
  GoldenLine line;
};
inline std::vector<GoldenEntry> golden_entries(const std::string& text) {
  std::vector<GoldenEntry> out;
  std::istringstream in(text);
  std::string raw;
  while (std::getline(in, raw)) {
    GoldenEntry e;
    e.text = raw;
    std::istringstream f(raw);
    e.parsed = !raw.empty() && raw[0] != '#' && static_cast<bool>(f >> e.line.flavour >> e.line.family >> e.line.key >> e.line.hash);
    out.push_back(std::move(e));
  }
  return out;
}

inline std::string golden_file_text() {
  std::ifstream in(golden_file());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace usc
