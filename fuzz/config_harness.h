#pragma once
// One fuzz input for the training config parser (train/config/config_schema.h), as `usc train --config`
// uses it: the YAML text is applied for env CarGoal1 on top of the schema of a RunConfig, then the
// agent's cross-field validation runs. Each of the first 4 lines is also tried as a `--set`
// assignment (apply_set). Rejections must be collected as located messages and
// thrown as one UscError line. Shared by fuzz_config.cpp and the regression test.
#include <cstddef>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "agents/agent_config.h"
#include "fuzz/fuzz_check.h"
#include "train/config/config_schema.h"
#include "train/config/run_config.h"

namespace usc::fuzz {

inline void config_input(const uint8_t* data, size_t size) {
  static const std::vector<std::string> sections = {"CarGoal0",   "CarGoal1",   "CarGoal2",
                                                    "CarButton0", "CarButton1", "CarButton2",
                                                    "HalfCheetahVelocity", "FetchReachSafe"};
  if (size > (1 << 16)) return;  // config files are small; keep each execution fast
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string label = "fuzz_config.yaml";
  // One schema per config, built once: it points into `rc`, which each execution resets to a fresh RunConfig
  // (building the 60-key table for every input and every --set line was a fifth of the time).
  static RunConfig rc_file, rc_set;
  static const ConfigSchema schema_file = make_schema(rc_file), schema_set = make_schema(rc_set);
  expect_clean(label, [&] {
    RunConfig& rc = rc_file;
    rc = RunConfig();
    rc.agent.algo = Algo::USC;
    const ConfigSchema& schema = schema_file;
    ConfigErrors errors;
    std::set<std::string> seen;
    apply_yaml_config(schema, text, label, "CarGoal1", sections, errors, &seen);
    for (const auto& m : errors.messages)
      if (m.empty() || m.find(label) == std::string::npos) fail("bad collected message", m);
    errors.throw_if_any();
    AgentConfig probe = rc.agent;
    probe.obs_dim = 1;
    probe.act_dim = 1;
    expect_clean("", [&] { validate(probe); });
  });
  std::istringstream lines(text);
  std::string line;
  for (int n = 0; n < 4 && std::getline(lines, line); ++n) {
    if (line.size() > 256) continue;  // a longer --set is no real input; its "did you mean" costs O(length)
    expect_clean("", [&] {
      rc_set = RunConfig();
      const ConfigSchema& schema = schema_set;
      ConfigErrors errors;
      apply_set(schema, line, errors);
      for (const auto& m : errors.messages) if (m.empty()) fail("empty --set message", line);
      errors.throw_if_any();
    });
  }
}

}  // namespace usc::fuzz
