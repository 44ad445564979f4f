#pragma once
// Typed settings: a table of named fields, each pointing into a plain struct, with its kind, range,
// choices and help. The agent's keys (agents/agent_config.h) and the training config's keys
// (train/config/config_schema.h) are both tables of these, so a key is read, range-checked, shown and
// rejected the same way from a config file, `--set`, config.json or `usc bench update --set`. The
// scalar rules and the phrasing of every problem are those of common/scalars.h.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/scalars.h"

namespace usc {

enum class SettingKind { Int, Int64, Double, Bool, String, Enum, IntList };

struct Setting {
  std::string key;                   // may be dotted: "lambda.lr", "train.steps"
  SettingKind kind = SettingKind::Int;
  void* ptr = nullptr;               // int*, int64_t*, double*, bool*, std::string*, the enum, std::vector<int>*
  Range range;                       // numbers and each list item
  std::vector<std::string> choices;  // String (empty: any text) and Enum (the name of value i is choices[i])
  std::string help;
  // Enum only: reads and writes the enum at ptr as the index of its name.
  int (*enum_get)(const void*) = nullptr;
  void (*enum_set)(void*, int) = nullptr;
};

// One constructor per kind; a range is inclusive.
Setting setting(std::string key, int* p, double lo, double hi, std::string help);
Setting setting(std::string key, int64_t* p, double lo, double hi, std::string help);
Setting setting(std::string key, double* p, double lo, double hi, std::string help);
Setting setting(std::string key, bool* p, std::string help);
Setting setting(std::string key, std::string* p, std::vector<std::string> choices, std::string help);
Setting setting(std::string key, std::vector<int>* p, double lo, double hi, std::string help);
// An enum whose values are 0..names.size()-1 in the order of `names`.
template <class E>
Setting enum_setting(std::string key, E* p, std::vector<std::string> names, std::string help) {
  Setting s;
  s.key = std::move(key);
  s.kind = SettingKind::Enum;
  s.ptr = p;
  s.choices = std::move(names);
  s.help = std::move(help);
  s.enum_get = [](const void* q) { return static_cast<int>(*static_cast<const E*>(q)); };
  s.enum_set = [](void* q, int i) { *static_cast<E*>(q) = static_cast<E>(i); };
  return s;
}

// Reads `text` (blanks around it ignored) as the value of `s` and, when `apply`, stores it. Returns
// "" or the problem. Lists are "64,64" or "[64, 64]"; one number is a one-item list.
std::string parse_setting(const Setting& s, const std::string& text, bool apply);
// A list given item by item (a YAML sequence).
std::string parse_setting_items(const Setting& s, const std::vector<std::string>& items, bool apply);
// The current value as text that parse_setting reads back to the same value ("0.001", "64,64").
std::string setting_text(const Setting& s);
nlohmann::json setting_json(const Setting& s);
// "" when the current value is in range and one of the choices (a struct filled in code skips parsing).
std::string check_setting(const Setting& s);

// A table of settings with unique keys, and keys that exist but are not settable here.
class SettingsTable {
 public:
  SettingsTable() = default;
  explicit SettingsTable(std::vector<Setting> settings);  // throws UscError on a duplicate key
  void add(Setting s);                                    // throws UscError on a duplicate key
  // A key that exists but is set elsewhere (agent.obs_dim comes from the env): `why` is the problem.
  void reserve(const std::string& key, const std::string& why) { reserved_.emplace_back(key, why); }

  const Setting* find(const std::string& key) const;
  const std::vector<Setting>& all() const { return settings_; }
  // Keys in "<group>." (every key when group is empty), and the groups (the part before the first '.').
  std::vector<std::string> keys_in(const std::string& group) const;
  std::vector<std::string> groups() const;
  // The problem for a key that is not in the table: the reserved reason, or
  // "unknown key (did you mean X?) (valid: ...)" listing the keys of its group.
  std::string unknown_key_problem(const std::string& key) const;

 private:
  std::vector<Setting> settings_;
  std::vector<std::pair<std::string, std::string>> reserved_;
};

}  // namespace usc
