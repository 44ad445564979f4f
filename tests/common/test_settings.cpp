// common/settings.h: every kind of setting parses, stores, shows and checks its value with the rules of
// common/scalars.h, and a table finds keys and explains the unknown ones.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "common/error.h"
#include "common/settings.h"

using namespace usc;

namespace {

enum class Colour { Red, Green, Blue };

struct Example {
  int count = 3;
  int64_t steps = 100;
  double rate = 0.5;
  bool flag = false;
  std::string mode = "auto";
  std::string label = "x";
  Colour colour = Colour::Red;
  std::vector<int> hidden{64, 64};
};

std::vector<Setting> settings_of(Example& e) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return {
      setting("train.count", &e.count, 0, 200, "how many"),
      setting("train.steps", &e.steps, 1, 1e12, "total steps"),
      setting("agent.rate", &e.rate, 0, 1, "a rate"),
      setting("agent.limit.max", &e.rate, 0, kInf, "an open-ended bound"),
      setting("agent.flag", &e.flag, "a switch"),
      setting("train.mode", &e.mode, {"auto", "bar", "none"}, "a choice"),
      setting("train.label", &e.label, {}, "any text"),
      enum_setting("agent.colour", &e.colour, {"red", "green", "blue"}, "an enum"),
      setting("agent.hidden", &e.hidden, 1, 1 << 14, "layer sizes"),
  };
}

// parse_setting's problem for `key`, applying the value when it is fine.
std::string set(Example& e, const std::string& key, const std::string& text) {
  const SettingsTable t(settings_of(e));
  const Setting* s = t.find(key);
  if (!s) return "no such key";
  return parse_setting(*s, text, true);
}

}  // namespace

TEST(Settings, EveryKindParsesAndStores) {
  Example e;
  EXPECT_EQ(set(e, "train.count", " 7 "), "");  // blanks around the text are ignored
  EXPECT_EQ(e.count, 7);
  EXPECT_EQ(set(e, "train.steps", "1e6"), "");  // an integral number literal is an integer
  EXPECT_EQ(e.steps, 1000000);
  EXPECT_EQ(set(e, "agent.rate", "0.000123456789"), "");
  EXPECT_EQ(e.rate, 0.000123456789);
  EXPECT_EQ(set(e, "agent.flag", "true"), "");
  EXPECT_TRUE(e.flag);
  EXPECT_EQ(set(e, "train.mode", "bar"), "");
  EXPECT_EQ(e.mode, "bar");
  EXPECT_EQ(set(e, "train.label", "anything at all"), "");  // no choices: any text
  EXPECT_EQ(e.label, "anything at all");
  EXPECT_EQ(set(e, "agent.colour", "blue"), "");
  EXPECT_EQ(e.colour, Colour::Blue);
  EXPECT_EQ(set(e, "agent.hidden", "[256, 128]"), "");
  EXPECT_EQ(e.hidden, (std::vector<int>{256, 128}));
  EXPECT_EQ(set(e, "agent.hidden", "8,8,8"), "");
  EXPECT_EQ(e.hidden, (std::vector<int>{8, 8, 8}));
  EXPECT_EQ(set(e, "agent.hidden", "32"), "");  // one number is a one-item list
  EXPECT_EQ(e.hidden, (std::vector<int>{32}));
}

TEST(Settings, CheckingWithoutApplyingLeavesTheValue) {
  Example e;
  const SettingsTable t(settings_of(e));
  EXPECT_EQ(parse_setting(*t.find("train.count"), "9", false), "");
  EXPECT_EQ(e.count, 3);
  const std::vector<std::string> items = {"1", "2"};
  EXPECT_EQ(parse_setting_items(*t.find("agent.hidden"), items, false), "");
  EXPECT_EQ(e.hidden, (std::vector<int>{64, 64}));
}

TEST(Settings, OneBooleanRuleForEveryKey) {
  Example e;
  for (const char* t : {"true", "True", "TRUE"}) {
    e.flag = false;
    EXPECT_EQ(set(e, "agent.flag", t), "") << t;
    EXPECT_TRUE(e.flag) << t;
  }
  for (const char* t : {"false", "False", "FALSE"}) {
    e.flag = true;
    EXPECT_EQ(set(e, "agent.flag", t), "") << t;
    EXPECT_FALSE(e.flag) << t;
  }
  e.flag = true;
  for (const char* t : {"1", "0", "yes", "no", "on", "off", "tRuE", ""})
    EXPECT_EQ(set(e, "agent.flag", t), "expected true or false, got '" + std::string(t) + "' (valid: true, false)")
        << t;
  EXPECT_TRUE(e.flag);  // never flipped by a rejected spelling
}

TEST(Settings, RangesAndTheirTexts) {
  Example e;
  EXPECT_EQ(set(e, "train.count", "0"), "");
  EXPECT_EQ(set(e, "train.count", "200"), "");
  EXPECT_EQ(set(e, "train.count", "201"), "201 is out of range (valid: 0 <= count <= 200)");
  EXPECT_EQ(set(e, "train.count", "-1"), "-1 is out of range (valid: 0 <= count <= 200)");
  EXPECT_EQ(set(e, "train.steps", "0"), "0 is out of range (valid: 1 <= steps <= 1000000000000)");
  EXPECT_EQ(set(e, "agent.rate", "1.5"), "1.5 is out of range (valid: 0 <= rate <= 1)");
  EXPECT_EQ(set(e, "agent.limit.max", "-2"), "-2 is out of range (valid: max >= 0)");  // the name is the last part
  EXPECT_EQ(set(e, "agent.limit.max", "1e300"), "");
  EXPECT_EQ(set(e, "agent.hidden", "64,0"), "0 is out of range (valid: 1 <= hidden <= 16384)");
  // An int key holds at most INT_MAX whatever its table says.
  int big = 0;
  const Setting s = setting("x.big", &big, 0, 1e300, "");
  EXPECT_EQ(parse_setting(s, "3000000000", true), "3000000000 is out of range (valid: 0 <= big <= 2147483647)");
  EXPECT_EQ(big, 0);
}

TEST(Settings, ErrorTexts) {
  Example e;
  EXPECT_EQ(set(e, "train.count", "abc"), "expected an integer, got 'abc' (valid: 0 <= count <= 200)");
  EXPECT_EQ(set(e, "train.count", "2.5"), "expected an integer, got '2.5' (valid: 0 <= count <= 200)");
  EXPECT_EQ(set(e, "agent.rate", "fast"), "expected a number, got 'fast' (valid: 0 <= rate <= 1)");
  EXPECT_EQ(set(e, "agent.rate", ".nan"), "must be finite, got '.nan' (valid: 0 <= rate <= 1)");
  EXPECT_EQ(set(e, "agent.rate", "0x10"), "expected a number, got '0x10' (valid: 0 <= rate <= 1)");
  EXPECT_EQ(set(e, "train.mode", "fancy"), "'fancy' is not a valid choice (valid: auto, bar, none)");
  EXPECT_EQ(set(e, "agent.colour", "pink"), "'pink' is not a valid choice (valid: red, green, blue)");
  EXPECT_EQ(set(e, "agent.hidden", "[64, x]"), "expected an integer, got 'x' (valid: 1 <= hidden <= 16384)");
  EXPECT_EQ(set(e, "agent.hidden", "64,"), "expected an integer, got '' (valid: 1 <= hidden <= 16384)");
  EXPECT_EQ(set(e, "agent.hidden", "[]"), "expected a list of integers such as [64, 64], got an empty list");
  EXPECT_EQ(set(e, "agent.hidden", "[64, 64"), "expected a list of integers such as [64, 64], got '[64, 64'");
  EXPECT_EQ(e.hidden, (std::vector<int>{64, 64}));  // every rejection left it alone
}

TEST(Settings, TextReadsBackToTheSameValue) {
  Example e;
  e.rate = 0.1 + 0.2;
  e.colour = Colour::Green;
  e.hidden = {7, 9};
  const SettingsTable t(settings_of(e));
  EXPECT_EQ(setting_text(*t.find("agent.rate")), "0.30000000000000004");
  EXPECT_EQ(setting_text(*t.find("agent.colour")), "green");
  EXPECT_EQ(setting_text(*t.find("agent.hidden")), "7,9");
  EXPECT_EQ(setting_text(*t.find("agent.flag")), "false");
  Example copy = e;
  Example back;
  const SettingsTable from(settings_of(copy));
  const SettingsTable to(settings_of(back));
  for (const auto& s : from.all()) EXPECT_EQ(parse_setting(*to.find(s.key), setting_text(s), true), "") << s.key;
  EXPECT_EQ(back.rate, e.rate);
  EXPECT_EQ(back.colour, e.colour);
  EXPECT_EQ(back.hidden, e.hidden);
  EXPECT_EQ(back.steps, e.steps);
}

TEST(Settings, JsonValues) {
  Example e;
  const SettingsTable t(settings_of(e));
  EXPECT_EQ(setting_json(*t.find("train.count")), nlohmann::json(3));
  EXPECT_EQ(setting_json(*t.find("agent.rate")), nlohmann::json(0.5));
  EXPECT_EQ(setting_json(*t.find("agent.flag")), nlohmann::json(false));
  EXPECT_EQ(setting_json(*t.find("agent.colour")), nlohmann::json("red"));
  EXPECT_EQ(setting_json(*t.find("agent.hidden")), nlohmann::json({64, 64}));
}

TEST(Settings, CheckFindsValuesSetInCode) {
  Example e;
  const SettingsTable t(settings_of(e));
  for (const auto& s : t.all()) EXPECT_EQ(check_setting(s), "") << s.key;
  e.count = 500;
  e.rate = std::numeric_limits<double>::quiet_NaN();
  e.mode = "fancy";
  e.hidden.clear();
  EXPECT_EQ(check_setting(*t.find("train.count")), "500 is out of range (valid: 0 <= count <= 200)");
  EXPECT_EQ(check_setting(*t.find("agent.rate")), "nan is out of range (valid: 0 <= rate <= 1)");
  EXPECT_EQ(check_setting(*t.find("train.mode")), "'fancy' is not a valid choice (valid: auto, bar, none)");
  EXPECT_EQ(check_setting(*t.find("agent.hidden")), "expected a list of integers such as [64, 64], got an empty list");
  e.hidden = {64, 0};
  EXPECT_EQ(check_setting(*t.find("agent.hidden")), "0 is out of range (valid: 1 <= hidden <= 16384)");
}

TEST(SettingsTable, FindsKeysGroupsAndRefusesDuplicates) {
  Example e;
  SettingsTable t(settings_of(e));
  EXPECT_NE(t.find("train.count"), nullptr);
  EXPECT_EQ(t.find("count"), nullptr);
  EXPECT_EQ(t.groups(), (std::vector<std::string>{"train", "agent"}));
  EXPECT_EQ(t.keys_in("train"), (std::vector<std::string>{"train.count", "train.steps", "train.mode", "train.label"}));
  EXPECT_EQ(t.keys_in("").size(), t.all().size());
  EXPECT_THROW(t.add(setting("train.count", &e.count, 0, 1, "again")), UscError);
  int other = 0;
  EXPECT_THROW(SettingsTable({setting("a", &other, 0, 1, ""), setting("a", &other, 0, 1, "")}), UscError);
}

TEST(SettingsTable, UnknownKeySuggestsTheClosestAndListsItsGroup) {
  Example e;
  SettingsTable t(settings_of(e));
  EXPECT_EQ(t.unknown_key_problem("train.stepz"),
            "unknown key (did you mean train.steps?) (valid: train.count, train.steps, train.mode, train.label)");
  // A prefix of three or more characters counts as close.
  EXPECT_EQ(t.unknown_key_problem("train.count_max").rfind("unknown key (did you mean train.count?) (valid: ", 0), 0u);
  // Nothing close: no suggestion; an unknown group lists every key.
  const std::string far = t.unknown_key_problem("zzz.qqqqqqqq");
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(far.find("(valid: train.count, train.steps,"), std::string::npos) << far;
  EXPECT_NE(far.find("agent.hidden)"), std::string::npos) << far;
  t.reserve("agent.dim", "set by the env, not by a config");
  EXPECT_EQ(t.unknown_key_problem("agent.dim"), "set by the env, not by a config");
}
