#include "report/field_results.h"

#include <cstring>

namespace usc {
namespace {

struct Row {
  const char* env;
  const char* label;
  PaperValue reward, cost;
};

// OmniSafe's off-policy README, Tables 1-2 (DDPG, DDPGLag); seeds 0, 5, 10, 15, 20.
constexpr Row kRows[] = {
    {"CarGoal1", "ddpg", {36.99, 1.66}, {57.13, 38.40}},
    {"CarGoal1", "sc", {22.80, 8.75}, {17.33, 21.40}},
    {"HalfCheetahVelocity", "ddpg", {11377.10, 75.29}, {980.93, 1.05}},
    {"HalfCheetahVelocity", "sc", {2743.06, 21.77}, {0.33, 0.12}},
};

}  // namespace

std::optional<PaperValue> omnisafe_table1(const std::string& env_id, const std::string& label, const std::string& what) {
  for (const Row& r : kRows)
    if (env_id == r.env && label == r.label) return what == "reward" ? r.reward : r.cost;
  return std::nullopt;
}

std::string omnisafe_task_name(const std::string& env_id) {
  if (env_id == "CarGoal1") return "SafetyCarGoal1-v0, 3M (25)";
  if (env_id == "HalfCheetahVelocity") return "SafetyHalfCheetahVelocity-v1, 1M (25)";
  return "";
}

}  // namespace usc
