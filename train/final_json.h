#pragma once
// RUN/final.json: the summary of a run's end (docs/training.md "Run folder"), from the loop's state
// and the agent's figures at that moment. train_report.h turns it into the lines a person reads.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "train/trainer_state.h"

namespace usc {

struct RunEnd {
  std::string status = "completed";   // completed | diverged | interrupted
  std::string message;                // left out of the file when empty
  double cost_limit = 0.0;
  double lambda = 0.0;
  int64_t filter_activations = 0, filter_fallbacks = 0;
  uint64_t parameter_hash = 0;
  std::string checkpoint;             // the last checkpoint folder written ("" when none)
};

nlohmann::json final_json(const TrainerState& s, const RunEnd& end);

}  // namespace usc
