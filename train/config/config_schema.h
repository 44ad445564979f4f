#pragma once
// The training config's keys ("train.steps", "agent.batch", ...) form one settings table
// (common/settings.h): "<group>.<name>", each pointing at a field of a plain struct. The YAML files,
// `--set key=value` and config.json all go through it, so a key is spelled, typed and validated in
// exactly one place. This file reads the YAML layout around the keys: sections, groups, nested names.
#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

#include "common/settings.h"
#include "common/yaml/yaml_reader.h"

namespace usc {

using ConfigSchema = SettingsTable;

// Errors found while reading config sources (the located-YAML reader's): all are collected, the first is
// reported by throw_if_any(), with how many more there were.
using ConfigErrors = yaml::Errors;

// Parses `yaml_text` (a YAML scalar or flow sequence, as `--set` and config.json give it) for `f`;
// when `apply`, stores it. Returns the problem, "" when fine.
std::string parse_yaml_value(const Setting& f, const std::string& yaml_text, bool apply);

// The current values as nested JSON {"train": {"steps": ...}, "agent": {...}}.
nlohmann::json config_to_json(const ConfigSchema& schema);
// Applies nested JSON written by config_to_json(); `file` names the source in messages.
void apply_json_config(const ConfigSchema& schema, const nlohmann::json& j, const std::string& file,
                       ConfigErrors& errors, std::set<std::string>* explicitly_set = nullptr);

// Applies one config file: `defaults:` first, then the section named `env_id` (if any). Every other
// top-level section must be one of `valid_sections` (env ids) and is type-checked but not applied,
// so a typo anywhere in the file is caught. Keys seen are added to `explicitly_set`.
void apply_yaml_config(const ConfigSchema& schema, const std::string& text, const std::string& filename,
                       const std::string& env_id, const std::vector<std::string>& valid_sections,
                       ConfigErrors& errors, std::set<std::string>* explicitly_set = nullptr);

// Applies one "--set key=value" (value in YAML syntax: 32, 1e-3, true, [64,64]). A bare name
// ("batch") is accepted when it matches exactly one key's part after the group.
void apply_set(const ConfigSchema& schema, const std::string& assignment, ConfigErrors& errors,
               std::set<std::string>* explicitly_set = nullptr);

}  // namespace usc
