#pragma once
// Reads tests/golden/hashes.txt, the golden behaviour hashes: one "<build flavour> <family> <key> <hash>"
// line each, '#' comments. Shared by the golden test and the trainer test that asks which CPUs have lines.
#include <sstream>
#include <string>
#include <vector>

namespace usc {

inline const std::string& golden_file() {
  static const std::string path = std::string(USC_SOURCE_DIR) + "/tests/golden/hashes.txt";
  return path;
}

// Every line of the text in order; `parsed` is false for comments, blank and malformed lines.
struct GoldenEntry {
  std::string text;
  bool parsed = false;
  std::string flavour, family, key, hash;
};
inline std::vector<GoldenEntry> golden_entries(const std::string& text) {
  std::vector<GoldenEntry> out;
  std::istringstream in(text);
  std::string raw;
  while (std::getline(in, raw)) {
    GoldenEntry e;
    e.text = raw;
    std::istringstream f(raw);
    e.parsed = !raw.empty() && raw[0] != '#' && static_cast<bool>(f >> e.flavour >> e.family >> e.key >> e.hash);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace usc
