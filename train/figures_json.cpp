#include "train/figures_json.h"

#include <cmath>

namespace usc {
namespace {
double number_or_nan(const nlohmann::json& j) { return j.is_null() ? std::nan("") : j.get<double>(); }
}  // namespace

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

void to_json(nlohmann::json& j, const EvalSummary& s) {
  j = {{"episodes", s.episodes},
       {"return_mean", number_or_null(s.return_mean)},
       {"return_std", number_or_null(s.return_std)},
       {"cost_mean", number_or_null(s.cost_mean)},
       {"cost_std", number_or_null(s.cost_std)},
       {"length_mean", number_or_null(s.length_mean)}};
}

void from_json(const nlohmann::json& j, EvalSummary& s) {
  s.episodes = j.at("episodes").get<int>();
  s.return_mean = number_or_nan(j.at("return_mean"));
  s.return_std = number_or_nan(j.at("return_std"));
  s.cost_mean = number_or_nan(j.at("cost_mean"));
  s.cost_std = number_or_nan(j.at("cost_std"));
  s.length_mean = number_or_nan(j.at("length_mean"));
}

void to_json(nlohmann::json& j, const EpisodeFigures& e) { j = {e.ret, e.cost, e.length}; }

void from_json(const nlohmann::json& j, EpisodeFigures& e) {
  e = {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<int>()};
}

}  // namespace usc
