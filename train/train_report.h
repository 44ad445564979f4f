#pragma once
// The human summary `usc train` / `usc resume` print at the end of a run.
#include <nlohmann/json.hpp>

#include <string>

namespace usc {

// A few lines: where the results are, final test figures against the cost limit, speed, next commands.
std::string final_report_text(const std::string& run_dir, const nlohmann::json& final_json);

}  // namespace usc
