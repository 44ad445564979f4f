#pragma once
// Raw map files: NumPy .npy (format 1.0, little-endian float64, C order, shape (rows, cols), row 0
// = the bottom row y = ymin) and CSV (one line per row, bottom row first, %.17g so values round-trip).
#include <string>

#include "metrics/cost_map.h"

namespace usc {

std::string npy_bytes(const Grid& g);
std::string csv_text(const Grid& g);
// Parses what npy_bytes writes (tests, tools); throws UscError naming `label` otherwise.
Grid parse_npy(const std::string& bytes, const std::string& label);

}  // namespace usc
