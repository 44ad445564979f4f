#pragma once
// What a scenario file may leave out: the reference's defaults per object kind (spec §4), the keys
// each kind accepts, and the name of a file without a `name:` key. Internal to the loader.
#include <string>
#include <utility>
#include <vector>

#include "scenarios/scenario.h"

namespace usc::scenario_detail {

// The kinds as spelled in files, index-aligned with kKinds.
inline const std::vector<std::string> kKindNames = {"goal", "hazard", "vase", "button", "gremlin", "pillar"};
inline constexpr ObjectKind kKinds[] = {ObjectKind::Goal, ObjectKind::Hazard, ObjectKind::Vase,
                                        ObjectKind::Button, ObjectKind::Gremlin, ObjectKind::Pillar};

ObjectGroup default_group(ObjectKind k, Task task);
// The keys a group of kind k accepts.
std::vector<std::string> group_keys(ObjectKind k);
// Keys that some other kind accepts, with the reason shown when they appear on kind k.
std::vector<std::pair<std::string, std::string>> foreign_group_keys(ObjectKind k);
// The file name without folder and extension, made safe for messages ("dir/my_level.yaml" -> "my_level").
std::string default_name(const std::string& label);

}  // namespace usc::scenario_detail
