// Replays the fuzz targets' inputs without libFuzzer, through the same harness: the seed corpus
// (the shipped scenario and config files), the fixed findings in fuzz/regressions/<target>/, and
// the open findings in fuzz/regressions/open/ (expected to fail until fixed). Under
// scripts/sanitize.sh this also runs them with ASan and UBSan.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "fuzz/config_harness.h"
#include "fuzz/scenario_harness.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> files_in(const std::string& dir, const std::string& prefix = "", const std::string& ext = "") {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (!e.is_regular_file() || n[0] == '.' || n == "README.md") continue;
    if (!prefix.empty() && n.rfind(prefix, 0) != 0) continue;
    if (!ext.empty() && e.path().extension() != ext) continue;
    out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// "" when the harness accepts the input's outcome, else what went wrong.
template <class Harness>
std::string replay(Harness h, const std::string& file) {
  const std::string bytes = usc::read_file(file);
  usc::fuzz::throw_on_failure() = true;
  try {
    h(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  } catch (const usc::fuzz::FuzzFailure& f) {
    return f.what;
  }
  return "";
}

const std::string kSrc = USC_SOURCE_DIR;

}  // namespace

TEST(FuzzRegressions, ScenarioSeedsAndFixedFindings) {
  std::vector<std::string> files = files_in(kSrc + "/scenarios", "", ".yaml");
  for (const auto& f : files_in(kSrc + "/scenarios/examples", "", ".yaml")) files.push_back(f);
  ASSERT_GE(files.size(), 7u);
  for (const auto& f : files_in(kSrc + "/fuzz/regressions/scenario")) files.push_back(f);
  for (const auto& f : files) EXPECT_EQ(replay(usc::fuzz::scenario_input, f), "") << f;
}

TEST(FuzzRegressions, ConfigSeedsAndFixedFindings) {
  std::vector<std::string> files = files_in(kSrc + "/configs", "", ".yaml");
  ASSERT_GE(files.size(), 1u);
  for (const auto& f : files_in(kSrc + "/fuzz/regressions/config")) files.push_back(f);
  for (const auto& f : files) EXPECT_EQ(replay(usc::fuzz::config_input, f), "") << f;
}

// The harness itself can fail: a clean UscError passes, an escaped std::exception does not.
TEST(FuzzRegressions, HarnessRejectsForeignExceptions) {
  usc::fuzz::throw_on_failure() = true;
  EXPECT_NO_THROW(usc::fuzz::expect_clean("f.yaml", [] { throw usc::UscError("f.yaml:1:1: x: bad"); }));
  EXPECT_THROW(usc::fuzz::expect_clean("f.yaml", [] { throw std::out_of_range("vector"); }), usc::fuzz::FuzzFailure);
  EXPECT_THROW(usc::fuzz::expect_clean("f.yaml", [] { throw usc::UscError(""); }), usc::fuzz::FuzzFailure);
  // UscError itself keeps messages on one line (control characters escaped), so user text with a newline
  // can no longer split an error message.
  EXPECT_EQ(std::string(usc::UscError("f.yaml: two\nlines").what()), "f.yaml: two\\nlines");
  EXPECT_THROW(usc::fuzz::expect_clean("f.yaml", [] { throw usc::UscError("other.yaml: x"); }), usc::fuzz::FuzzFailure);
}

// Open findings (docs/reliability.md, "Findings"): fail until fixed, then move the file.
TEST(FuzzRegressionsKnownGaps, OpenFindings) {
  for (const auto& f : files_in(kSrc + "/fuzz/regressions/open", "scenario_"))
    EXPECT_EQ(replay(usc::fuzz::scenario_input, f), "") << f;
  for (const auto& f : files_in(kSrc + "/fuzz/regressions/open", "config_"))
    EXPECT_EQ(replay(usc::fuzz::config_input, f), "") << f;
}
