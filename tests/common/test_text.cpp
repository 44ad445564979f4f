// common/text.h: joining, number formatting for messages and for round trips, printable text, and the
// edit distance behind "did you mean".
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <vector>

#include "common/text.h"

using namespace usc;

TEST(Join, SeparatesItemsOnly) {
  EXPECT_EQ(join({}), "");
  EXPECT_EQ(join({"a"}), "a");
  EXPECT_EQ(join({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(join({"64", "64"}, ","), "64,64");
  EXPECT_EQ(join({"", ""}, "|"), "|");
}

TEST(FormatNumber, IntegersInFullOthersLikePercentG) {
  EXPECT_EQ(format_number(0), "0");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(65536), "65536");
  EXPECT_EQ(format_number(1e6), "1000000");                  // %g would say 1e+06
  EXPECT_EQ(format_number(9007199254740992.0), "9007199254740992");
  EXPECT_EQ(format_number(1e20), "1e+20");                   // beyond 2^53: %g
  EXPECT_EQ(format_number(-0.1), "-0.1");
  EXPECT_EQ(format_number(0.001), "0.001");
  EXPECT_EQ(format_number(1.234567891), "1.23457");
  EXPECT_EQ(format_number(1e-7), "1e-07");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(FormatExact, ShortestTextThatReadsBack) {
  EXPECT_EQ(format_exact(0.1), "0.1");
  EXPECT_EQ(format_exact(0.000123456789), "0.000123456789");
  EXPECT_EQ(format_exact(1e-3), "0.001");
  EXPECT_EQ(format_exact(256), "256");
  for (double v : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, -2.5e-300, 5e-324}) {
    const std::string t = format_exact(v);
    EXPECT_EQ(std::strtod(t.c_str(), nullptr), v) << t;
  }
}

TEST(Printable, EscapesControlBytesAndCutsLongText) {
  EXPECT_EQ(printable("abc"), "abc");
  EXPECT_EQ(printable("a\nb\x7f"), "a\\x0ab\\x7f");
  EXPECT_EQ(printable(std::string("\xc3\xa9")), "\\xc3\\xa9");  // UTF-8 bytes shown, not passed through
  const std::string long_text(50, 'x');
  EXPECT_EQ(printable(long_text), std::string(40, 'x') + "...");
  EXPECT_EQ(printable(std::string(40, 'y')), std::string(40, 'y'));
}

TEST(EditDistance, CountsInsertDeleteSubstitute) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("steps", "steps"), 0u);
  EXPECT_EQ(edit_distance("stepz", "steps"), 1u);
  EXPECT_EQ(edit_distance("step", "steps"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

// The capped distance is the exact one up to the limit and limit + 1 beyond, on every pair of a set of strings
// with shared prefixes, suffixes, repeats and empty ones (the band's edges and the early stop both matter).
TEST(EditDistance, CappedIsExactUpToTheLimit) {
  const std::vector<std::string> words = {"", "a", "ab", "ba", "steps", "stepz", "step", "seed", "train.steps",
                                          "agent.batch", "batch", "batch_size", "kitten", "sitting", "aaaaaaaa",
                                          "aaaabaaa", "abcdefghijklmnop", "ponmlkjihgfedcba", "xabcdefghijklmno"};
  for (const auto& a : words)
    for (const auto& b : words)
      for (size_t limit : {0u, 1u, 2u, 3u, 5u, 8u, 20u}) {
        const size_t d = edit_distance(a, b);
        EXPECT_EQ(edit_distance_capped(a, b, limit), d <= limit ? d : limit + 1) << a << " / " << b << " / " << limit;
      }
}

TEST(Text, CsvFieldQuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csv_field("CarGoal1"), "CarGoal1");
  EXPECT_EQ(csv_field("levels/a,b.yaml"), "\"levels/a,b.yaml\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field(""), "");
}
