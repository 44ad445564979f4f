#include "train/config/config_schema.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

#include "common/error.h"
#include "common/scalars.h"
#include "common/scenario_file_id.h"
#include "common/text.h"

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

int line_of(const YAML::Mark& m) { return m.is_null() ? 0 : m.line + 1; }
int col_of(const YAML::Mark& m) { return m.is_null() ? 0 : m.column + 1; }

// Walks a map below `prefix` ("train", "agent", or deeper for dotted names).
void apply_map(const ConfigSchema& schema, const YAML::Node& map, const std::string& prefix,
               const std::string& filename, bool apply, ConfigErrors& errors, std::set<std::string>* seen) {
  std::set<std::string> keys_here;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node kn = it->first;   // copies: it-> returns a temporary proxy
    const YAML::Node vn = it->second;
    const std::string name = kn.IsScalar() ? kn.Scalar() : std::string("?");
    const std::string key = prefix + "." + name;
    const YAML::Mark m = kn.Mark();
    if (!keys_here.insert(name).second) {
      errors.messages.push_back(located(filename, line_of(m), col_of(m), key, "duplicate key"));
      continue;
    }
    const Setting* f = schema.find(key);
    if (!f) {
      // A map may open a deeper level of a dotted name ("agent: {usc: {top_n: 8}}").
      bool deeper = false;
      for (const auto& k : schema.keys_in("")) if (k.rfind(key + ".", 0) == 0) { deeper = true; break; }
      if (deeper && vn.IsMap()) { apply_map(schema, vn, key, filename, apply, errors, seen); continue; }
      errors.messages.push_back(located(filename, line_of(m), col_of(m), key, schema.unknown_key_problem(key)));
      continue;
    }
    const std::string problem = parse_node(*f, vn, apply);
    if (!problem.empty()) {
      const YAML::Mark vm = vn.Mark().is_null() ? m : vn.Mark();
      errors.messages.push_back(located(filename, line_of(vm), col_of(vm), key, problem));
    } else if (apply && seen) {
      seen->insert(key);
    }
  }
}

// One section ("defaults" or an env id): a map of groups.
void apply_section(const ConfigSchema& schema, const YAML::Node& section, const std::string& section_name,
                   const std::string& filename, bool apply, ConfigErrors& errors, std::set<std::string>* seen) {
  if (section.IsNull()) return;  // an empty section is fine
  if (!section.IsMap()) {
    const YAML::Mark m = section.Mark();
    errors.messages.push_back(located(filename, line_of(m), col_of(m), section_name,
                                      "expected a map of groups (valid: " + join(schema.groups()) + ")"));
    return;
  }
  const auto groups = schema.groups();
  std::set<std::string> seen_groups;
  for (auto it = section.begin(); it != section.end(); ++it) {
    const std::string g = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    const YAML::Mark m = it->first.Mark();
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) {
      errors.messages.push_back(located(filename, line_of(m), col_of(m), section_name + "." + g,
                                        "unknown group (valid: " + join(groups) + ")"));
      continue;
    }
    if (!seen_groups.insert(g).second) {
      errors.messages.push_back(located(filename, line_of(m), col_of(m), section_name + "." + g, "duplicate group"));
      continue;
    }
    if (it->second.IsNull()) continue;
    if (!it->second.IsMap()) {
      errors.messages.push_back(located(filename, line_of(m), col_of(m), g, "expected a map of keys (valid: " +
                                        join(schema.keys_in(g)) + ")"));
      continue;
    }
    apply_map(schema, it->second, g, filename, apply, errors, seen);
  }
}

}  // namespace

void ConfigErrors::throw_if_any() const {
  if (messages.empty()) return;
  std::string msg = messages.front();
  if (messages.size() > 1) msg += " (and " + std::to_string(messages.size() - 1) + " more problem" +
                                  (messages.size() > 2 ? "s" : "") + ")";
  throw UscError(msg);
}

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
    errors.messages.push_back(located(file, 0, 0, "config", "expected an object of groups"));
    return;
  }
  for (auto g = j.begin(); g != j.end(); ++g) {
    if (!g.value().is_object()) {
      errors.messages.push_back(located(file, 0, 0, g.key(), "expected an object of keys"));
      continue;
    }
    for (auto k = g.value().begin(); k != g.value().end(); ++k) {
      const std::string key = g.key() + "." + k.key();
      const Setting* f = schema.find(key);
      if (!f) { errors.messages.push_back(located(file, 0, 0, key, schema.unknown_key_problem(key))); continue; }
      const std::string problem = parse_yaml_value(*f, k.value().dump(), true);
      if (!problem.empty()) errors.messages.push_back(located(file, 0, 0, key, problem));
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
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {  // ParserException and DeepRecursion carry the position
    errors.messages.push_back(located(filename, line_of(e.mark), col_of(e.mark), "", "YAML syntax error: " + e.msg));
    return;
  }
  if (root.IsNull()) return;  // an empty file changes nothing
  if (!root.IsMap()) {
    errors.messages.push_back(located(filename, line_of(root.Mark()), col_of(root.Mark()), "",
                                      "expected a map with a `defaults:` section and per-env sections"));
    return;
  }
  std::vector<std::string> valid = {"defaults"};
  valid.insert(valid.end(), valid_sections.begin(), valid_sections.end());
  // Validate everything in file order; apply defaults before the env's own section.
  std::set<std::string> names;
  YAML::Node defaults, own;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string name = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    const YAML::Mark m = it->first.Mark();
    if (!names.insert(name).second) {
      errors.messages.push_back(located(filename, line_of(m), col_of(m), name, "duplicate section"));
      continue;
    }
    const bool is_path = is_scenario_file_id(name);
    if (std::find(valid.begin(), valid.end(), name) == valid.end() && !is_path) {
      errors.messages.push_back(located(filename, line_of(m), col_of(m), name,
                                        "unknown section: not `defaults` nor an env id (valid: " + join(valid) + ")"));
      continue;
    }
    std::string problem;
    if (name == "defaults") defaults = it->second;
    else if (name == env_id && !is_path) own = it->second;
    else if (is_path && path_section_applies(name, filename, env_id, &problem)) own = it->second;
    else if (!problem.empty()) errors.messages.push_back(located(filename, line_of(m), col_of(m), name, problem));
    else apply_section(schema, it->second, name, filename, false, errors, nullptr);  // another env's: check only
  }
  if (defaults.IsDefined()) apply_section(schema, defaults, "defaults", filename, true, errors, explicitly_set);
  if (own.IsDefined()) apply_section(schema, own, env_id, filename, true, errors, explicitly_set);
}

void apply_set(const ConfigSchema& schema, const std::string& assignment, ConfigErrors& errors,
               std::set<std::string>* explicitly_set) {
  const std::string src = "--set " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    errors.messages.push_back(located(src, 0, 0, "", "expected key=value, e.g. --set agent.batch=64"));
    return;
  }
  std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  if (!schema.find(key) && key.find('.') == std::string::npos) {
    std::vector<std::string> matches;
    for (const auto& f : schema.all()) if (without_group(f.key) == key) matches.push_back(f.key);
    if (matches.size() == 1) key = matches.front();
    else if (matches.size() > 1) {
      errors.messages.push_back(located(src, 0, 0, key, "ambiguous key (valid: " + join(matches) + ")"));
      return;
    }
  }
  const Setting* f = schema.find(key);
  if (!f) { errors.messages.push_back(located(src, 0, 0, key, schema.unknown_key_problem(key))); return; }
  const std::string problem = parse_yaml_value(*f, value, true);
  if (!problem.empty()) errors.messages.push_back(located(src, 0, 0, key, problem));
  else if (explicitly_set) explicitly_set->insert(key);
}

}  // namespace usc
