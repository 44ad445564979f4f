#include "common/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace usc {

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += separator;
    out += items[i];
  }
  return out;
}

std::string format_number(double v) {
  // Every integer up to 2^53 is exact in a double; %g would turn 1000000 into 1e+06.
  if (v == std::floor(v) && std::fabs(v) <= 9007199254740992.0) return std::to_string(static_cast<long long>(v));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string format_exact(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip, locale-free
  return std::string(buf, res.ptr);
}

std::string printable(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    }
  }
  if (s.size() > 40) out += "...";
  return out;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// Fuzz builds (clang, -fsanitize=fuzzer-no-link) would put a coverage callback on every comparison of the table:
// a hint is computed for every key of a table, so that was most of a config fuzz run. The distance has no
// branches worth guiding a fuzzer through; ASan and UBSan still check it.
#if defined(__clang__)
__attribute__((no_sanitize("coverage")))
#endif
size_t edit_distance_capped(std::string_view a, std::string_view b, size_t limit) {
  const size_t n = a.size(), m = b.size(), over = limit + 1;
  if ((n > m ? n - m : m - n) > limit) return over;  // at least one edit per length difference
  // Cells outside the band count as `over`; the rows start so and only band cells are written. Short strings
  // (all keys) use rows on the stack: a hint is computed for every key of a table.
  constexpr size_t kStack = 128;
  size_t stack_rows[2][kStack];
  std::vector<size_t> heap_rows;
  size_t* prev = stack_rows[0];
  size_t* cur = stack_rows[1];
  if (m + 1 > kStack) {
    heap_rows.resize(2 * (m + 1));
    prev = heap_rows.data();
    cur = prev + m + 1;
  }
  std::fill(prev, prev + m + 1, over);
  std::fill(cur, cur + m + 1, over);
  for (size_t j = 0; j <= std::min(m, limit); ++j) prev[j] = j;
  for (size_t i = 1; i <= n; ++i) {
    const size_t lo = i > limit ? i - limit : 1, hi = std::min(m, i + limit);
    cur[0] = i <= limit ? i : over;
    if (lo > 1) cur[lo - 1] = over;  // left of the band (a value from two rows up otherwise)
    size_t row_min = cur[0];
    for (size_t j = lo; j <= hi; ++j) {
      size_t v = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      v = std::min(v, prev[j] + 1);
      v = std::min(v, cur[j - 1] + 1);
      cur[j] = std::min(v, over);
      row_min = std::min(row_min, cur[j]);
    }
    if (row_min > limit) return over;  // every path through this row costs more already
    std::swap(prev, cur);
  }
  return std::min(prev[m], over);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace usc
