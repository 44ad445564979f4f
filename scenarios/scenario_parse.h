#pragma once
// The YAML tree of a scenario file -> a Scenario: every key read with its type and range, the
// defaults (scenario_defaults.h) for what is left out, then the cross-field checks
// (scenario_checks.h). Internal to the loader; scenario_loader.h is the public entry.
#include <string>

#include "scenarios/scenario.h"
#include "common/yaml/yaml_reader.h"

namespace usc::scenario_detail {

Scenario parse_root(const yaml::Value& root, const std::string& label);

}  // namespace usc::scenario_detail
