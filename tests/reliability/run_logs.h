#pragma once
// A run folder's logs with the fields that depend on the wall clock removed, so two runs of the same
// seed (one interrupted and resumed, one not) can be compared byte for byte.
#include <nlohmann/json.hpp>

#include <string>

#include "tests/reliability/usc_process.h"

namespace usc::reltest {

// progress.csv without its wall-clock columns (Time, Time/FPS: the last two).
inline std::string progress_without_clock(const std::string& csv) {
  std::string out;
  for (auto l : lines_of(csv)) {
    for (int k = 0; k < 2; ++k)
      if (const auto p = l.rfind(','); p != std::string::npos) l.resize(p);
    out += l + "\n";
  }
  return out;
}

// metrics.jsonl without timings.
inline std::string metrics_without_timings(const std::string& jsonl) {
  std::string out;
  for (const auto& l : lines_of(jsonl)) {
    if (l.empty()) continue;
    auto j = nlohmann::json::parse(l);
    for (const char* k : {"time", "steps_per_s", "updates_per_s", "time_fraction", "loop_overhead_percent"}) j.erase(k);
    out += j.dump() + "\n";
  }
  return out;
}

}  // namespace usc::reltest
