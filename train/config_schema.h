#pragma once
// A typed, range-checked list of config keys ("train.steps", "agent.batch_size", ...), each
// pointing at a field of a plain struct. The YAML loader, `--set key=value` and config.json all go
// through it, so a key is spelled, typed and validated in exactly one place.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace usc {

enum class SchemaKind { Int, Int64, Float, Double, Bool, String, IntList };

struct SchemaField {
  std::string key;                     // dotted: "<group>.<name>", e.g. "train.steps"
  SchemaKind kind = SchemaKind::Int;
  void* ptr = nullptr;                 // int*, int64_t*, float*, double*, bool*, std::string*, std::vector<int>*
  double lo = -1e300, hi = 1e300;      // inclusive range (numbers, list elements)
  std::vector<std::string> choices;    // String: the allowed values (empty = any string)
  std::string help;
};

// Errors found while reading config sources; all are collected, the first is reported.
struct ConfigErrors {
  std::vector<std::string> messages;
  bool empty() const { return messages.empty(); }
  // Throws UscError with the first message (and how many more there were) when not empty.
  void throw_if_any() const;
};

class ConfigSchema {
 public:
  void add(SchemaField f);
  const SchemaField* find(const std::string& key) const;
  // A key that exists but is not settable (e.g. agent.obs_dim comes from the env): `why` is the message.
  void reserve(const std::string& key, const std::string& why) { reserved_.emplace_back(key, why); }
  // The message for a reserved key, "" when the key is not reserved.
  std::string reserved_problem(const std::string& key) const;
  const std::vector<SchemaField>& fields() const { return fields_; }
  // Keys starting with "<group>." (all keys when group is empty).
  std::vector<std::string> keys_in(const std::string& group) const;
  std::vector<std::string> groups() const;
  // "unknown key (did you mean X?) (valid: ...)" for a key not in the schema.
  std::string unknown_key_problem(const std::string& key) const;

  // The current values as nested JSON {"train": {"steps": ...}, "agent": {...}}.
  nlohmann::json to_json() const;
  // Applies nested JSON written by to_json(); `file` names the source in messages.
  void apply_json(const nlohmann::json& j, const std::string& file, ConfigErrors& errors,
                  std::set<std::string>* explicitly_set = nullptr) const;

  // Parses `text` (YAML scalar or flow sequence) for `key`; when `apply`, stores it. Returns the
  // problem ("" when fine). Used by the YAML loader and --set.
  std::string parse_value(const SchemaField& f, const std::string& yaml_text, bool apply) const;
  // A value's text as shown to users (current value of the field).
  static std::string value_text(const SchemaField& f);

 private:
  std::vector<SchemaField> fields_;
  std::vector<std::pair<std::string, std::string>> reserved_;
};

// Applies one config file: `defaults:` first, then the section named `env_id` (if any). Every other
// top-level section must be one of `valid_sections` (env ids) and is type-checked but not applied,
// so a typo anywhere in the file is caught. Keys seen are added to `explicitly_set`.
void apply_yaml_config(const ConfigSchema& schema, const std::string& text, const std::string& filename,
                       const std::string& env_id, const std::vector<std::string>& valid_sections,
                       ConfigErrors& errors, std::set<std::string>* explicitly_set = nullptr);

// Applies one "--set key=value" (value in YAML syntax: 32, 1e-3, true, [64,64]). A bare name
// ("batch_size") is accepted when it matches exactly one key's last part.
void apply_set(const ConfigSchema& schema, const std::string& assignment, ConfigErrors& errors,
               std::set<std::string>* explicitly_set = nullptr);

}  // namespace usc
