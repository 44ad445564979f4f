#pragma once
// Checks that need more than one field or the whole shape, run by the parser (scenario_parse.cpp):
// polygon geometry, and after parsing the cross-field rules (one goal group, buttons only with
// task: button, unique group names, room for every keepout) plus the legal-but-suspicious warnings.
#include <optional>
#include <vector>

#include "scenarios/scenario.h"
#include "common/yaml/yaml_reader.h"

namespace usc::scenario_detail {

// A parsed group and where its fields are, for the cross-field checks.
struct GroupSource {
  yaml::Value node;
  std::optional<yaml::Value> name, count, keepout, kind;
  std::vector<yaml::Value> poses;
};

// Convex, counter-clockwise, no degenerate edges; fails at `v` (the vertices list) otherwise.
void check_polygon(const yaml::Value& v, const std::vector<Vec2>& vs);

// Throws at the offending field, or appends to s.warnings. `src[i]` locates s.groups[i].
void cross_checks(Scenario& s, const yaml::Value& root, const std::optional<yaml::Value>& objects_v,
                  const std::vector<GroupSource>& src, const std::optional<yaml::Value>& agent_pose_v);

}  // namespace usc::scenario_detail
