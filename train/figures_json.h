#pragma once
// The JSON forms of episode figures, shared by metrics.jsonl, trainer.json and final.json.
// EvalSummary is an object whose non-finite numbers are null (JSON has no NaN) and read back as
// NaN; EpisodeFigures is the compact array [return, cost, length]. Written by hand because the
// type macros can do neither.
#include <nlohmann/json.hpp>

#include "train/evaluate.h"

namespace usc {

// A finite number, else null.
nlohmann::json number_or_null(double v);

void to_json(nlohmann::json& j, const EvalSummary& s);
void from_json(const nlohmann::json& j, EvalSummary& s);
void to_json(nlohmann::json& j, const EpisodeFigures& e);
void from_json(const nlohmann::json& j, EpisodeFigures& e);

}  // namespace usc
