// The loader never crashes or hangs: mutated built-in files and random bytes either load or give
// one located UscError line. (fuzz/fuzz_scenario.cpp goes further; this runs in CI.)
#include <gtest/gtest.h>

#include "common/error.h"
#include "common/rng.h"
#include "scenarios/placement.h"
#include "scenarios/scenario_loader.h"

namespace usc {
namespace {

// Parses; returns false when a non-UscError escaped or the message is malformed.
bool parse_is_clean(const std::string& text, std::string* why) {
  try {
    const Scenario s = parse_scenario(text, "fuzz.yaml");
    if (s.groups.empty()) { *why = "loaded without groups"; return false; }
  } catch (const UscError& e) {
    const std::string m = e.what();
    if (m.rfind("fuzz.yaml:", 0) != 0) { *why = "message without the file: " + m; return false; }
    if (m.find('\n') != std::string::npos) { *why = "multi-line message: " + m; return false; }
  } catch (const std::exception& e) {
    *why = std::string("non-UscError escaped: ") + e.what();
    return false;
  } catch (...) {
    *why = "unknown exception escaped";
    return false;
  }
  return true;
}

std::string mutate(std::string s, Rng& rng) {
  static const char* tokens[] = {"[", "]", "{", "}", ":", "- ", "\n", "  ", "&a ", "*a", "!!str ", "\"", "'",
                                 "#", "-1", "1e309", "0x10", ".inf", "~", "? ", "|", ">", "\t", "\xff", "%YAML 1.2\n"};
  const int edits = 1 + static_cast<int>(rng.below(4));
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const size_t pos = rng.below(s.size());
    switch (rng.below(5)) {
      case 0: s[pos] = static_cast<char>(rng.below(256)); break;
      case 1: s.erase(pos, 1 + rng.below(8)); break;
      case 2: s.insert(pos, tokens[rng.below(sizeof tokens / sizeof *tokens)]); break;
      case 3: s.resize(pos); break;
      default: { const size_t from = rng.below(s.size()); s.insert(pos, s.substr(from, 1 + rng.below(40))); }
    }
  }
  return s;
}

TEST(LoaderRobustness, MutatedBuiltinsLoadOrFailCleanly) {
  Rng rng(2024);
  int loaded = 0, rejected = 0;
  for (const auto& id : builtin_scenario_ids()) {
    const std::string base = builtin_scenario_text(id);
    for (int i = 0; i < 150; ++i) {
      const std::string text = mutate(base, rng);
      std::string why;
      ASSERT_TRUE(parse_is_clean(text, &why)) << why << "\n--- input ---\n" << text;
      try {
        const Scenario s = parse_scenario(text, "fuzz.yaml");
        ++loaded;
        // A loaded scenario must also place or fail with a located message (bounded by kMaxLayouts).
        Rng r(1);
        try { sample_layout(s, r); } catch (const UscError&) {}
      } catch (const UscError&) {
        ++rejected;
      }
    }
  }
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, 0);
}

TEST(LoaderRobustness, RandomBytesFailCleanly) {
  Rng rng(7);
  for (int i = 0; i < 500; ++i) {
    std::string text(rng.below(300), '\0');
    for (auto& c : text) c = static_cast<char>(rng.below(256));
    std::string why;
    ASSERT_TRUE(parse_is_clean(text, &why)) << why;
  }
}

TEST(LoaderRobustness, PathologicalInputsAreBounded) {
  std::string why;
  // Billion laughs: aliases are shared, and the reader visits only schema fields.
  std::string laughs = "a: &a [x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'j'; ++c) {
    const std::string prev(1, static_cast<char>(c - 1));
    laughs += std::string(1, c) + ": &" + c + " [*" + prev + ", *" + prev + ", *" + prev + ", *" + prev + "]\n";
  }
  EXPECT_TRUE(parse_is_clean(laughs, &why)) << why;
  EXPECT_TRUE(parse_is_clean("objects: &o\n  - kind: goal\n  - *o\n", &why)) << why;
  EXPECT_TRUE(parse_is_clean(std::string(60, '{'), &why)) << why;
  EXPECT_TRUE(parse_is_clean("objects:\n" + std::string(200000, ' ') + "- kind: goal\n", &why)) << why;
  EXPECT_TRUE(parse_is_clean(std::string("objects:\n  - kind: goal\n    name: \"\\u0000\"\n"), &why)) << why;
  EXPECT_TRUE(parse_is_clean(std::string("\0\0\0", 3), &why)) << why;
}

TEST(LoaderRobustness, StrayCommaDoesNotRunAway) {
  // yaml-cpp 0.7 alone loops forever, allocating, on these; the event guard stops them.
  for (const char* text : {",", "[a],", ", x", "objects:\n  - kind: goal\n,\n"}) {
    std::string why;
    EXPECT_TRUE(parse_is_clean(text, &why)) << text << ": " << why;
    try {
      parse_scenario(text, "fuzz.yaml");
      ADD_FAILURE() << "accepted " << text;
    } catch (const UscError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.yaml:", 0), 0u);
    }
  }
}

}  // namespace
}  // namespace usc
