#pragma once
// The field's published figures for our agents on our tasks, as data: OmniSafe's off-policy benchmark
// (omnisafe benchmarks/off-policy/README.md, omnisafe 0.5.0; shared/reference/field_benchmarks.md), the one
// place they are written down in the project (`usc table --reference omnisafe` prints them beside ours).
// Our ddpg is its DDPG and our sc its DDPGLag (configs/field.yaml maps the settings).
#include <optional>
#include <string>

#include "report/paper_results.h"

namespace usc {

// Per task (our env id) and label ("ddpg" | "sc"), the episodic reward or cost ("reward" | "cost"), mean ± std
// over its 5 seeds, cost limit 25.
std::optional<PaperValue> omnisafe_table1(const std::string& env_id, const std::string& label, const std::string& what);
// OmniSafe's task name and budget for one of our env ids ("" when it publishes no off-policy row for it).
std::string omnisafe_task_name(const std::string& env_id);

}  // namespace usc
