#pragma once
// Scenario files (YAML, schema in docs/scenarios.md) -> validated Scenario values.
// Any bad input throws UscError with one line "file:line:column: field.path: problem (valid: ...)";
// no input, however malformed, crashes or hangs the loader (sizes and nesting are bounded).
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace usc {

inline constexpr size_t kMaxScenarioBytes = 1 << 20;  // 1 MiB
inline constexpr int kMaxScenarioDepth = 64;           // nesting estimate, see yaml::guard_input
inline constexpr long kMaxScenarioEvents = 200000;   // YAML nodes per file
inline constexpr int kMaxGroups = 64;
inline constexpr int kMaxGroupCount = 200;             // objects per group
inline constexpr int kMaxTotalObjects = 1000;

// Reads and parses a file; the file label in messages is `path` as given.
Scenario load_scenario_file(const std::string& path);
// Parses YAML text; `file_label` names it in messages and becomes Scenario::file.
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_label);

// The built-in levels, embedded in the binary at build time from scenarios/*.yaml.
std::vector<std::string> builtin_scenario_ids();  // CarGoal0..2, CarButton0..2
bool is_builtin_scenario(const std::string& id);
Scenario load_builtin_scenario(const std::string& id);       // file label "scenarios/car_goal1.yaml"
std::string builtin_scenario_text(const std::string& id);    // the embedded YAML text
// A built-in id or else a path to a scenario file.
Scenario load_scenario(const std::string& id_or_path);

}  // namespace usc
