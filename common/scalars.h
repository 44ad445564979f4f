#pragma once
// The one rule for each kind of scalar a user writes (in a scenario file, a config file, `--set` or
// config.json) and the one phrasing of what is wrong with it. A problem is the part that follows
// "file:line:column: key: " in located() (common/error.h):
//   expected an integer, got 'abc' (valid: 1 <= batch <= 65536)
//   -1 is out of range (valid: 0 <= eval_episodes <= 100000)
//   must be finite, got '.nan' (valid: 0 <= lr_actor <= 1)
//   'fancy' is not a valid choice (valid: auto, bar, lines, none)
//   expected true or false, got 'yes' (valid: true, false)
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace usc {

// A boolean is true, True, TRUE, false, False or FALSE: YAML 1.2's core schema. YAML 1.1's
// yes/no/on/off and the numbers 1/0 are not booleans, so a typo cannot silently flip a flag.
std::optional<bool> parse_bool(const std::string& text);

// A number is a decimal literal: an optional sign, digits with an optional fraction, an optional
// exponent ("3", "-0.5", ".5", "+1e-3"); or YAML's .inf, +.inf, -.inf, .nan (in any of YAML's three
// casings), read so that they can be refused as not finite. Nothing else: no hex, no "inf"/"nan",
// no blanks around it.
std::optional<double> parse_number(const std::string& text);

// lo <= v <= hi, or lo < v when lo_open (hi likewise). An infinite bound is no bound.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;                    // false for a non-finite v
  std::string text(const std::string& name) const;  // "0 < radius <= 10", "cost_limit >= 0"
};

// Reads a finite number inside `r` ("" and the value in `out`) or returns the problem. `name` is
// the key's last part, shown in the range.
std::string read_number(const std::string& text, const Range& r, const std::string& name, double& out);
// Reads an integer inside `r`: a number whose value is integral ("200", "1e6").
std::string read_integer(const std::string& text, const Range& r, const std::string& name, double& out);
std::string read_bool(const std::string& text, bool& out);
// Reads one of `choices`; its index in `out`.
std::string read_choice(const std::string& text, const std::vector<std::string>& choices, int& out);

// The phrasing, for callers that judge a value themselves (a YAML list where a number belongs).
std::string quote(const std::string& text);  // 'text', made printable
// "expected <what>, got <got> (valid: <valid>)"; no "(valid: ...)" when valid is empty.
std::string expected(const std::string& what, const std::string& got, const std::string& valid = "");
// "<value> is out of range (valid: <valid>)"
std::string out_of_range(const std::string& value, const std::string& valid);
// "<got> is not a valid choice (valid: a, b)"
std::string not_a_choice(const std::string& got, const std::vector<std::string>& choices);

}  // namespace usc
