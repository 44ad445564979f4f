#pragma once
// Whether an env id names a scenario file rather than a built-in id: it ends in .yaml/.yml or has a '/'.
// The registry, config sections, sweep grids and plot titles all ask this one function, so they agree.
#include <string>

namespace usc {

bool is_scenario_file_id(const std::string& id);

}  // namespace usc
