#include "train/config/config_schema.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "common/scalars.h"
#include "common/scenario_file_id.h"
#include "common/text.h"
#include "common/yaml/yaml_reader.h"

namespace usc {
namespace {

std::string without_group(const std::string& key) {
  const auto p = key.find('.');
  return p == std::string::npos ? key : key.substr(p + 1);
}

// Checks (and when apply, stores) one YAML node for one key. Returns the problem or "".
std::string parse_node(const Setting& f, const YAML::Node& n, bool apply) {
  if (!n.IsDefined() || n.IsNull()) return "missing value";
  if (f.kind == SettingKind::IntList && n.IsSequence()) {
    std::vector<std::string> items;
    for (const auto& e : n) {
      if (!e.IsScalar()) return expected("a list of integers such as [64, 64]", "a nested " +
                                         std::string(e.IsMap() ? "map" : "list"));
      items.push_back(e.Scalar());
    }
    return parse_setting_items(f, items, apply);
  }
  const std::string got = n.IsMap() ? "a map" : "a list";
  if (f.kind == SettingKind::IntList && !n.IsScalar()) return expected("a list of integers such as [64, 64]", got);
  if (!n.IsScalar()) return expected("a single value", got);
  return parse_setting(f, n.Scalar(), apply);
}

// Walks a map below `prefix` ("train", "agent", or deeper for dotted names): `map` is at path `prefix`.
void apply_map(const ConfigSchema& schema, const yaml::Value& map, bool apply, std::set<std::string>* seen) {
  const std::vector<yaml::Value::Entry> entries = map.entries();
  for (size_t i = 0; i < entries.size(); ++i) {
    const yaml::Value::Entry& e = entries[i];
    const std::string& key = e.key.path();  // prefix.name
    bool duplicate = false;  // a few dozen keys at most: a scan, no set
    for (size_t j = 0; j < i && !duplicate; ++j) duplicate = entries[j].name == e.name;
    if (duplicate) {
      e.key.report("duplicate key");
      continue;
    }
    const Setting* f = schema.find(key);
    if (!f) {
      // A map may open a deeper level of a dotted name ("agent: {usc: {top_n: 8}}").
      bool deeper = false;
      for (const Setting& s : schema.all())
        if (s.key.size() > key.size() && s.key[key.size()] == '.' && s.key.compare(0, key.size(), key) == 0) {
          deeper = true;
          break;
        }
      if (deeper && e.value.node().IsMap()) { apply_map(schema, e.value, apply, seen); continue; }
      e.key.report(schema.unknown_key_problem(key));
      continue;
    }
    const std::string problem = parse_node(*f, e.value.node(), apply);
    if (!problem.empty()) e.value.report(problem);  // at the value, or at the key when it has no position
    else if (apply && seen) seen->insert(key);
  }
}

// One section ("defaults" or an env id): a map of groups. `section` is at path `section_name`.
void apply_section(const ConfigSchema& schema, const yaml::Value& section, bool apply, std::set<std::string>* seen) {
  if (section.is_null()) return;  // an empty section is fine
  if (!section.node().IsMap()) {
    section.report("expected a map of groups (valid: " + join(schema.groups()) + ")");
    return;
  }
  const auto groups = schema.groups();
  std::set<std::string> seen_groups;
  for (const yaml::Value::Entry& e : section.entries()) {  // e.key is at "section.group"
    const std::string& g = e.name;
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) {
      e.key.report("unknown group (valid: " + join(groups) + ")");
      continue;
    }
    if (!seen_groups.insert(g).second) {
      e.key.report("duplicate group");
      continue;
    }
    if (e.value.is_null()) continue;
    if (!e.value.node().IsMap()) {
      e.key.renamed(g).report("expected a map of keys (valid: " + join(schema.keys_in(g)) + ")");
      continue;
    }
    apply_map(schema, e.value.renamed(g), apply, seen);  // keys are "group.name", whatever the section
  }
}

}  // namespace

std::string parse_yaml_value(const Setting& f, const std::string& yaml_text, bool apply) {
  YAML::Node n;
  try {
    n = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return "cannot parse value " + quote(yaml_text) + ": " + e.msg;
  }
  return parse_node(f, n, apply);
}

nlohmann::json config_to_json(const ConfigSchema& schema) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : schema.all()) {
    const auto dot = f.key.find('.');
    j[f.key.substr(0, dot)][f.key.substr(dot + 1)] = setting_json(f);
  }
  return j;
}

void apply_json_config(const ConfigSchema& schema, const nlohmann::json& j, const std::string& file,
                       ConfigErrors& errors, std::set<std::string>* explicitly_set) {
  if (!j.is_object()) {
    errors.add(file, 0, 0, "config", "expected an object of groups");
    return;
  }
  for (auto g = j.begin(); g != j.end(); ++g) {
    if (!g.value().is_object()) {
      errors.add(file, 0, 0, g.key(), "expected an object of keys");
      continue;
    }
    for (auto k = g.value().begin(); k != g.value().end(); ++k) {
      const std::string key = g.key() + "." + k.key();
      const Setting* f = schema.find(key);
      if (!f) { errors.add(file, 0, 0, key, schema.unknown_key_problem(key)); continue; }
      const std::string problem = parse_yaml_value(*f, k.value().dump(), true);
      if (!problem.empty()) errors.add(file, 0, 0, key, problem);
      else if (explicitly_set) explicitly_set->insert(key);
    }
  }
}

// A section named by a path is a scenario file's. It applies when it names the env's file, written relative to
// the config file's folder (as a grid's envs are to the grid) or to the working directory (as --env is). One
// that names no file at all is an error: a mistyped or moved path would otherwise change nothing, silently.
static bool path_section_applies(const std::string& section, const std::string& config_file,
                                 const std::string& env_id, std::string* problem) {
  namespace fs = std::filesystem;
  const fs::path beside = fs::path(config_file).parent_path() / section;
  std::error_code ec;
  bool any = false, same = false;
  for (const fs::path& p : {beside, fs::path(section)}) {
    if (!fs::exists(p, ec)) continue;
    any = true;
    same = same || fs::equivalent(p, fs::path(env_id), ec);
  }
  if (!any)
    *problem = "names no scenario file (looked for " + beside.string() +
               (beside == fs::path(section) ? std::string() : " and " + section + " from the working directory") + ")";
  return same;
}

void apply_yaml_config(const ConfigSchema& schema, const std::string& text, const std::string& filename,
                       const std::string& env_id, const std::vector<std::string>& valid_sections,
                       ConfigErrors& errors, std::set<std::string>* explicitly_set) {
  yaml::Document doc(filename, errors);
  if (!doc.parse(text, "YAML syntax error: ")) return;
  const yaml::Value root = doc.root();
  if (root.is_null()) return;  // an empty file changes nothing
  if (!root.node().IsMap()) {
    root.report("expected a map with a `defaults:` section and per-env sections");
    return;
  }
  std::vector<std::string> valid = {"defaults"};
  valid.insert(valid.end(), valid_sections.begin(), valid_sections.end());
  // Validate everything in file order; apply defaults before the env's own section.
  std::set<std::string> names;
  std::optional<yaml::Value> defaults, own;
  for (const yaml::Value::Entry& e : root.entries()) {
    const std::string& name = e.name;
    if (!names.insert(name).second) {
      e.key.report("duplicate section");
      continue;
    }
    const bool is_path = is_scenario_file_id(name);
    if (std::find(valid.begin(), valid.end(), name) == valid.end() && !is_path) {
      e.key.report("unknown section: not `defaults` nor an env id (valid: " + join(valid) + ")");
      continue;
    }
    std::string problem;
    if (name == "defaults") defaults = e.value;
    else if (name == env_id && !is_path) own = e.value;
    else if (is_path && path_section_applies(name, filename, env_id, &problem)) own = e.value;
    else if (!problem.empty()) e.key.report(problem);
    else apply_section(schema, e.value, false, nullptr);  // another env's: check only
  }
  if (defaults) apply_section(schema, *defaults, true, explicitly_set);
  if (own) apply_section(schema, own->renamed(env_id), true, explicitly_set);
}

void apply_set(const ConfigSchema& schema, const std::string& assignment, ConfigErrors& errors,
               std::set<std::string>* explicitly_set) {
  const std::string src = "--set " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    errors.add(src, 0, 0, "", "expected key=value, e.g. --set agent.batch=64");
    return;
  }
  std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  if (!schema.find(key) && key.find('.') == std::string::npos) {
    std::vector<std::string> matches;
    for (const auto& f : schema.all()) if (without_group(f.key) == key) matches.push_back(f.key);
    if (matches.size() == 1) key = matches.front();
    else if (matches.size() > 1) {
      errors.add(src, 0, 0, key, "ambiguous key (valid: " + join(matches) + ")");
      return;
    }
  }
  const Setting* f = schema.find(key);
  if (!f) { errors.add(src, 0, 0, key, schema.unknown_key_problem(key)); return; }
  const std::string problem = parse_yaml_value(*f, value, true);
  if (!problem.empty()) errors.add(src, 0, 0, key, problem);
  else if (explicitly_set) explicitly_set->insert(key);
}

}  // namespace usc
