#include "common/scalars.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "common/text.h"

namespace usc {

std::optional<bool> parse_bool(const std::string& t) {
  if (t == "true" || t == "True" || t == "TRUE") return true;
  if (t == "false" || t == "False" || t == "FALSE") return false;
  return std::nullopt;
}

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// [-+]? ( \.[0-9]+ | [0-9]+ ( \.[0-9]* )? ) ( [eE] [-+]? [0-9]+ )?  (YAML 1.2 core float, decimal)
bool is_decimal_literal(const std::string& t) {
  size_t i = 0;
  const size_t n = t.size();
  if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
  size_t digits = 0;
  while (i < n && is_digit(t[i])) ++i, ++digits;
  if (i < n && t[i] == '.') {
    ++i;
    while (i < n && is_digit(t[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    size_t exp_digits = 0;
    while (i < n && is_digit(t[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == n;
}

// About log10 of a decimal literal's size (only its sign matters: it tells overflow from underflow).
long decimal_magnitude(const std::string& t) {
  size_t i = (t[0] == '+' || t[0] == '-') ? 1 : 0;
  long int_digits = 0, leading_zeros = 0;
  bool nonzero = false;
  for (; i < t.size() && is_digit(t[i]); ++i) {
    if (t[i] != '0') nonzero = true;
    if (nonzero) ++int_digits;
  }
  if (i < t.size() && t[i] == '.')
    for (++i; i < t.size() && is_digit(t[i]) && !nonzero; ++i) {
      if (t[i] != '0') nonzero = true;
      else ++leading_zeros;
    }
  while (i < t.size() && t[i] != 'e' && t[i] != 'E') ++i;
  long exponent = 0;
  if (i < t.size()) {
    ++i;
    const bool negative = i < t.size() && t[i] == '-';
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    for (; i < t.size(); ++i) exponent = std::min(exponent * 10 + (t[i] - '0'), 100000L);
    if (negative) exponent = -exponent;
  }
  return (int_digits > 0 ? int_digits : -leading_zeros) + exponent;
}

}  // namespace

std::optional<double> parse_number(const std::string& t) {
  for (const char* inf : {".inf", ".Inf", ".INF"}) {
    if (t == inf || t == std::string("+") + inf) return std::numeric_limits<double>::infinity();
    if (t == std::string("-") + inf) return -std::numeric_limits<double>::infinity();
  }
  if (t == ".nan" || t == ".NaN" || t == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (!is_decimal_literal(t)) return std::nullopt;
  // from_chars takes no '+' and is locale-free and correctly rounded.
  const char* first = t.data() + (t[0] == '+' ? 1 : 0);
  double v = 0.0;
  const auto res = std::from_chars(first, t.data() + t.size(), v);
  if (res.ptr != t.data() + t.size()) return std::nullopt;
  if (res.ec == std::errc::result_out_of_range) {
    // Too large for a double reads as infinite (then refused as not finite), too small as zero.
    const double inf = std::numeric_limits<double>::infinity();
    const bool negative = t[0] == '-';
    if (decimal_magnitude(t) > 0) return negative ? -inf : inf;
    return negative ? -0.0 : 0.0;
  }
  return v;
}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::text(const std::string& name) const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  const std::string lo_op = lo_open ? " < " : " <= ", hi_op = hi_open ? " < " : " <= ";
  if (has_lo && has_hi) return format_number(lo) + lo_op + name + hi_op + format_number(hi);
  if (has_lo) return name + (lo_open ? " > " : " >= ") + format_number(lo);
  if (has_hi) return name + hi_op + format_number(hi);
  return "any finite number";
}

std::string quote(const std::string& text) { return "'" + printable(text) + "'"; }

std::string expected(const std::string& what, const std::string& got, const std::string& valid) {
  return "expected " + what + ", got " + got + (valid.empty() ? "" : " (valid: " + valid + ")");
}

std::string out_of_range(const std::string& value, const std::string& valid) {
  return value + " is out of range (valid: " + valid + ")";
}

std::string not_a_choice(const std::string& got, const std::vector<std::string>& choices) {
  return got + " is not a valid choice (valid: " + join(choices) + ")";
}

std::string read_number(const std::string& text, const Range& r, const std::string& name, double& out) {
  const auto v = parse_number(text);
  if (!v) return expected("a number", quote(text), r.text(name));
  if (!std::isfinite(*v)) return "must be finite, got " + quote(text) + " (valid: " + r.text(name) + ")";
  if (!r.contains(*v)) return out_of_range(printable(text), r.text(name));
  out = *v;
  return "";
}

std::string read_integer(const std::string& text, const Range& r, const std::string& name, double& out) {
  const auto v = parse_number(text);
  if (!v || !std::isfinite(*v) || *v != std::floor(*v)) return expected("an integer", quote(text), r.text(name));
  if (!r.contains(*v)) return out_of_range(printable(text), r.text(name));
  out = *v;
  return "";
}

std::string read_bool(const std::string& text, bool& out) {
  const auto b = parse_bool(text);
  if (!b) return expected("true or false", quote(text), "true, false");
  out = *b;
  return "";
}

std::string read_choice(const std::string& text, const std::vector<std::string>& choices, int& out) {
  for (size_t i = 0; i < choices.size(); ++i)
    if (choices[i] == text) {
      out = static_cast<int>(i);
      return "";
    }
  return not_a_choice(quote(text), choices);
}

}  // namespace usc
