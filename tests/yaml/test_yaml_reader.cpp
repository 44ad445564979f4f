// Tests the located-YAML reader (common/yaml/yaml_reader.h): the message format, the two error modes
// (collect every problem; stop at the first), documents and their syntax errors, entries' paths and
// positions, typed reads and checked maps. The scenario and config suites test the schemas built on it.
#include "common/yaml/yaml_reader.h"

#include <gtest/gtest.h>

#include <functional>

#include "common/error.h"

namespace usc::yaml {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UscError& e) {
    return e.what();
  }
  return "(no error)";
}

// ---------------------------------------------------------------------------------------------
// Errors

TEST(YamlErrors, CollectsLocatedMessagesAndReportsTheFirst) {
  Errors errors;
  errors.add("f.yaml", 3, 5, "train.steps", "duplicate key");
  errors.add("f.yaml", 0, 0, "", "second");
  errors.add("f.yaml", 7, 0, "x", "third");
  ASSERT_EQ(errors.messages.size(), 3u);
  EXPECT_EQ(errors.messages[0], "f.yaml:3:5: train.steps: duplicate key");
  EXPECT_EQ(errors.messages[1], "f.yaml: second");
  EXPECT_EQ(errors.messages[2], "f.yaml:7: x: third");
  EXPECT_EQ(error_of([&] { errors.throw_if_any(); }), "f.yaml:3:5: train.steps: duplicate key (and 2 more problems)");
  Errors one;
  one.add("f.yaml", 1, 1, "", "only");
  EXPECT_EQ(error_of([&] { one.throw_if_any(); }), "f.yaml:1:1: only");
  Errors none;
  EXPECT_NO_THROW(none.throw_if_any());
}

TEST(YamlErrors, FirstThrowsModeThrowsAtOnce) {
  Errors errors(Errors::Mode::FirstThrows);
  EXPECT_EQ(error_of([&] { errors.add("f.yaml", 2, 1, "a", "bad"); }), "f.yaml:2:1: a: bad");
  EXPECT_TRUE(errors.empty());
}

// ---------------------------------------------------------------------------------------------
// Documents

TEST(YamlDocument, SyntaxErrorsAreLocatedWithTheCallersPrefix) {
  Errors errors;
  Document doc("c.yaml", errors);
  EXPECT_FALSE(doc.parse("a: [1, 2\n", "YAML syntax error: "));
  ASSERT_EQ(errors.messages.size(), 1u);
  EXPECT_EQ(errors.messages[0].rfind("c.yaml:", 0), 0u) << errors.messages[0];
  EXPECT_NE(errors.messages[0].find(": YAML syntax error: "), std::string::npos) << errors.messages[0];
  EXPECT_TRUE(doc.root().is_null());
}

TEST(YamlDocument, EntriesCarryPathsAndPositions) {
  Errors errors;
  Document doc("c.yaml", errors);
  ASSERT_TRUE(doc.parse("train:\n  steps: 10\n  seed:\n  [a]: 1\n", ""));
  const auto top = doc.root().entries();
  ASSERT_EQ(top.size(), 1u);
  EXPECT_EQ(top[0].name, "train");
  EXPECT_EQ(top[0].key.path(), "train");
  const auto e = top[0].value.entries();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].value.path(), "train.steps");
  EXPECT_EQ(e[0].value.located("bad"), "c.yaml:2:10: train.steps: bad");
  EXPECT_EQ(e[0].key.located("bad"), "c.yaml:2:3: train.steps: bad");
  EXPECT_TRUE(e[1].value.is_null());
  EXPECT_FALSE(e[2].plain);
  EXPECT_EQ(e[2].name, "?");
  e[0].key.renamed("steps").report("renamed");
  e[0].value.report("reported");
  ASSERT_EQ(errors.messages.size(), 2u);
  EXPECT_EQ(errors.messages[0], "c.yaml:2:3: steps: renamed");
  EXPECT_EQ(errors.messages[1], "c.yaml:2:10: train.steps: reported");
  EXPECT_TRUE(doc.root().child(YAML::Node(), "x", YAML::Mark::null_mark()).located("m") == "c.yaml: x: m");
}

// ---------------------------------------------------------------------------------------------
// Typed reads and checked maps

TEST(YamlValue, TypedReadsFailAtTheField) {
  Errors errors(Errors::Mode::FirstThrows);
  Document doc("s.yaml", errors);
  ASSERT_TRUE(doc.parse("a: 2.5\nb: x\nc: [1, 2, 3]\nd: \"7\"\n", ""));
  const Map m(doc.root(), {"a", "b", "c", "d"});
  EXPECT_EQ(m.get("a").number({0.0, 10.0}), 2.5);
  EXPECT_EQ(error_of([&] { m.get("a").number({0.0, 1.0}); }), "s.yaml:1:4: a: 2.5 is out of range (valid: 0 <= a <= 1)");
  EXPECT_EQ(error_of([&] { m.get("b").integer(0, 3); }),
            "s.yaml:2:4: b: expected an integer, got 'x' (valid: 0 <= b <= 3)");
  EXPECT_EQ(error_of([&] { m.get("c").numbers(2, 2, {0.0, 9.0}); }), "s.yaml:3:4: c: has 3 entries (valid: 2)");
  EXPECT_EQ(error_of([&] { m.get("d").number({0.0, 9.0}); }),
            "s.yaml:4:4: d: expected a number, got '7' (a quoted string) (valid: 0 <= d <= 9)");
  EXPECT_EQ(error_of([&] { m.require("e"); }), "s.yaml:1:1: e: missing required field");
  EXPECT_EQ(error_of([&] { Map(doc.root(), {"a", "b", "c"}); }),
            "s.yaml:4:1: d: unknown key; did you mean 'a'? (valid: a, b, c)");
}

TEST(YamlGuards, NameTheKindOfFile) {
  EXPECT_EQ(error_of([] { guard_input(std::string(20, 'a'), "g.yaml", 10, 8, "grid"); }),
            "g.yaml: file is 20 bytes, more than the 10 a grid may have");
  EXPECT_EQ(error_of([] { guard_events("a: 1\n---\nb: 2\n", "g.yaml", 100, "grid"); }),
            "g.yaml:2:1: a second YAML document (valid: exactly one document per grid file)");
}

}  // namespace
}  // namespace usc::yaml
