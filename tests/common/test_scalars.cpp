// common/scalars.h: the one boolean rule, the one number rule, ranges, and the wording of each problem.
#include <gtest/gtest.h>

#include <cmath>

#include "common/scalars.h"

using namespace usc;

TEST(ParseBool, Yaml12CoreSpellingsOnly) {
  for (const char* t : {"true", "True", "TRUE"}) EXPECT_EQ(parse_bool(t), std::optional<bool>(true)) << t;
  for (const char* t : {"false", "False", "FALSE"}) EXPECT_EQ(parse_bool(t), std::optional<bool>(false)) << t;
  for (const char* t : {"yes", "no", "on", "off", "y", "n", "1", "0", "tRuE", "", " true", "true "})
    EXPECT_FALSE(parse_bool(t).has_value()) << t;
}

TEST(ParseNumber, DecimalLiterals) {
  EXPECT_EQ(parse_number("3"), 3.0);
  EXPECT_EQ(parse_number("-0.5"), -0.5);
  EXPECT_EQ(parse_number("+2"), 2.0);
  EXPECT_EQ(parse_number(".5"), 0.5);
  EXPECT_EQ(parse_number("5."), 5.0);
  EXPECT_EQ(parse_number("1e6"), 1e6);
  EXPECT_EQ(parse_number("1E-3"), 1e-3);
  EXPECT_EQ(parse_number("2.5e+2"), 250.0);
  EXPECT_EQ(parse_number("0.000123456789"), 0.000123456789);  // correctly rounded, as strtod
}

TEST(ParseNumber, YamlInfinityAndNanAreReadThenNotFinite) {
  for (const char* t : {".inf", ".Inf", ".INF", "+.inf"}) EXPECT_EQ(parse_number(t), INFINITY) << t;
  EXPECT_EQ(parse_number("-.inf"), -INFINITY);
  for (const char* t : {".nan", ".NaN", ".NAN"}) {
    ASSERT_TRUE(parse_number(t).has_value()) << t;
    EXPECT_TRUE(std::isnan(*parse_number(t))) << t;
  }
  EXPECT_EQ(parse_number("1e999"), INFINITY);    // too large for a double
  EXPECT_EQ(parse_number("-1e999"), -INFINITY);
  EXPECT_EQ(parse_number("0.5e999"), INFINITY);
  EXPECT_EQ(parse_number("1e-999"), 0.0);        // too small: zero
}

TEST(ParseNumber, EverythingElseIsNotANumber) {
  for (const char* t : {"", "abc", "inf", "nan", "infinity", "0x10", "1_000", "1,5", " 1", "1 ", "--1", "+-1", "1e",
                        "e5", ".", "-", "1.2.3", "1e5.5", "true"})
    EXPECT_FALSE(parse_number(t).has_value()) << t;
}

TEST(Range, ContainsAndText) {
  const Range closed{0.0, 10.0};
  EXPECT_TRUE(closed.contains(0.0));
  EXPECT_TRUE(closed.contains(10.0));
  EXPECT_FALSE(closed.contains(10.5));
  EXPECT_FALSE(closed.contains(NAN));
  EXPECT_EQ(closed.text("keepout"), "0 <= keepout <= 10");
  const Range open_lo{0.0, 10.0, true, false};
  EXPECT_FALSE(open_lo.contains(0.0));
  EXPECT_EQ(open_lo.text("radius"), "0 < radius <= 10");
  Range lower;
  lower.lo = 0;
  EXPECT_TRUE(lower.contains(1e300));
  EXPECT_FALSE(lower.contains(INFINITY));
  EXPECT_EQ(lower.text("cost_limit"), "cost_limit >= 0");
  Range upper;
  upper.hi = 1;
  upper.hi_open = true;
  EXPECT_EQ(upper.text("x"), "x < 1");
  EXPECT_EQ(Range{}.text("x"), "any finite number");
  EXPECT_EQ((Range{1, 1e9}).text("n"), "1 <= n <= 1000000000");
}

TEST(ReadScalars, ValuesAndProblems) {
  double v = -1;
  EXPECT_EQ(read_number("0.25", Range{0, 1}, "tau", v), "");
  EXPECT_EQ(v, 0.25);
  EXPECT_EQ(read_number("fast", Range{0, 1}, "lr", v), "expected a number, got 'fast' (valid: 0 <= lr <= 1)");
  EXPECT_EQ(read_number("1.5", Range{0, 1}, "tau", v), "1.5 is out of range (valid: 0 <= tau <= 1)");
  EXPECT_EQ(read_number(".nan", Range{0, 1}, "lr", v), "must be finite, got '.nan' (valid: 0 <= lr <= 1)");
  EXPECT_EQ(v, 0.25);  // untouched by a rejected value

  EXPECT_EQ(read_integer("1e6", Range{1, 1e12}, "steps", v), "");
  EXPECT_EQ(v, 1e6);
  EXPECT_EQ(read_integer("-0", Range{0, 5}, "n", v), "");
  EXPECT_EQ(read_integer("2.5", Range{1, 65536}, "batch", v),
            "expected an integer, got '2.5' (valid: 1 <= batch <= 65536)");
  EXPECT_EQ(read_integer(".inf", Range{1, 9}, "n", v), "expected an integer, got '.inf' (valid: 1 <= n <= 9)");
  EXPECT_EQ(read_integer("-1", Range{0, 100000}, "eval_episodes", v),
            "-1 is out of range (valid: 0 <= eval_episodes <= 100000)");
  EXPECT_EQ(read_integer("99999999999999999999", Range{0, 200}, "count", v),
            "99999999999999999999 is out of range (valid: 0 <= count <= 200)");

  bool b = false;
  EXPECT_EQ(read_bool("True", b), "");
  EXPECT_TRUE(b);
  EXPECT_EQ(read_bool("yes", b), "expected true or false, got 'yes' (valid: true, false)");
  EXPECT_EQ(read_bool("1", b), "expected true or false, got '1' (valid: true, false)");

  int i = -1;
  EXPECT_EQ(read_choice("ou", {"gaussian", "ou"}, i), "");
  EXPECT_EQ(i, 1);
  EXPECT_EQ(read_choice("pink", {"gaussian", "ou"}, i), "'pink' is not a valid choice (valid: gaussian, ou)");
}

TEST(Phrasing, QuotesArePrintableAndValidIsOptional) {
  EXPECT_EQ(quote("a\nb"), "'a\\x0ab'");
  EXPECT_EQ(expected("a string", "a list"), "expected a string, got a list");
  EXPECT_EQ(expected("a number", "'x'", "0 <= y <= 1"), "expected a number, got 'x' (valid: 0 <= y <= 1)");
  EXPECT_EQ(out_of_range("7", "0 <= y <= 1"), "7 is out of range (valid: 0 <= y <= 1)");
  EXPECT_EQ(not_a_choice("'x'", {"a", "b"}), "'x' is not a valid choice (valid: a, b)");
}
