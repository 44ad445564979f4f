// The built-in levels: ids mapped to the scenario files embedded at build time.
#include <string_view>

#include "common/error.h"
#include "scenarios/builtin_data.h"
#include "scenarios/scenario_loader.h"

namespace usc {
namespace {

struct Builtin { const char* id; const char* label; };
constexpr Builtin kBuiltins[] = {
    {"CarGoal0", "scenarios/car_goal0.yaml"},     {"CarGoal1", "scenarios/car_goal1.yaml"},
    {"CarGoal2", "scenarios/car_goal2.yaml"},     {"CarButton0", "scenarios/car_button0.yaml"},
    {"CarButton1", "scenarios/car_button1.yaml"}, {"CarButton2", "scenarios/car_button2.yaml"},
};

const Builtin* find_builtin(const std::string& id) {
  for (const auto& b : kBuiltins)
    if (id == b.id) return &b;
  return nullptr;
}

const builtin_data::EmbeddedFile* find_file(std::string_view label) {
  for (size_t i = 0; i < builtin_data::kFileCount; ++i)
    if (label == builtin_data::kFiles[i].label) return &builtin_data::kFiles[i];
  return nullptr;
}

std::string ids_text() {
  std::string s;
  for (const auto& b : kBuiltins) s += std::string(s.empty() ? "" : ", ") + b.id;
  return s;
}

}  // namespace

std::vector<std::string> builtin_scenario_ids() {
  std::vector<std::string> ids;
  for (const auto& b : kBuiltins) ids.emplace_back(b.id);
  return ids;
}

bool is_builtin_scenario(const std::string& id) { return find_builtin(id) != nullptr; }

std::string builtin_scenario_text(const std::string& id) {
  const Builtin* b = find_builtin(id);
  if (!b) throw UscError("unknown built-in scenario '" + id + "' (valid: " + ids_text() + ")");
  const auto* f = find_file(b->label);
  if (!f) throw UscError(std::string(b->label) + ": not embedded in this build (re-run cmake)");
  return std::string(f->data, f->size);
}

Scenario load_builtin_scenario(const std::string& id) {
  const std::string text = builtin_scenario_text(id);
  return parse_scenario(text, find_builtin(id)->label);
}

Scenario load_scenario(const std::string& id_or_path) {
  if (is_builtin_scenario(id_or_path)) return load_builtin_scenario(id_or_path);
  return load_scenario_file(id_or_path);
}

}  // namespace usc
