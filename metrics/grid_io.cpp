// .npy and .csv map files (grid_io.h).
#include "metrics/grid_io.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "common/error.h"

namespace usc {

std::string npy_bytes(const Grid& g) {
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(g.rows) + ", " +
                       std::to_string(g.cols) + "), }";
  // Magic (6) + version (2) + header length (2) + header, padded with spaces to a multiple of 64
  // and ended by '\n' (format 1.0).
  const size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  const uint16_t hl = static_cast<uint16_t>(header.size());
  out.push_back(static_cast<char>(hl & 0xff));
  out.push_back(static_cast<char>(hl >> 8));
  out += header;
  static_assert(sizeof(double) == 8, "float64");
  const size_t off = out.size();
  out.resize(off + g.v.size() * 8);
  for (size_t k = 0; k < g.v.size(); ++k) {
    uint64_t bits;
    std::memcpy(&bits, &g.v[k], 8);
    for (int b = 0; b < 8; ++b) out[off + k * 8 + b] = static_cast<char>((bits >> (8 * b)) & 0xff);
  }
  return out;
}

std::string csv_text(const Grid& g) {
  std::string out;
  char buf[32];
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      std::snprintf(buf, sizeof buf, "%.17g", g.at(r, c));
      if (c) out.push_back(',');
      out += buf;
    }
    out.push_back('\n');
  }
  return out;
}

Grid parse_npy(const std::string& b, const std::string& label) {
  if (b.size() < 10 || b.compare(0, 6, "\x93NUMPY") != 0) throw UscError(label + ": not a .npy file");
  const size_t hl = static_cast<unsigned char>(b[8]) | (static_cast<size_t>(static_cast<unsigned char>(b[9])) << 8);
  if (b.size() < 10 + hl) throw UscError(label + ": truncated .npy header");
  const std::string h = b.substr(10, hl);
  if (h.find("'<f8'") == std::string::npos || h.find("'fortran_order': False") == std::string::npos)
    throw UscError(label + ": only little-endian float64 C-order .npy files are supported");
  int rows = 0, cols = 0;
  const size_t p = h.find("'shape': (");
  if (p == std::string::npos || std::sscanf(h.c_str() + p + 10, "%d, %d", &rows, &cols) != 2 || rows < 1 || cols < 1)
    throw UscError(label + ": .npy shape must be (rows, cols)");
  const size_t off = 10 + hl, n = static_cast<size_t>(rows) * cols;
  if (b.size() != off + n * 8) throw UscError(label + ": .npy data size does not match its shape");
  Grid g(rows, cols, Extents{});
  for (size_t k = 0; k < n; ++k) {
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<uint64_t>(static_cast<unsigned char>(b[off + k * 8 + i])) << (8 * i);
    std::memcpy(&g.v[k], &bits, 8);
  }
  return g;
}

}  // namespace usc
