#include "train/config_schema.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "common/error.h"
#include "common/text.h"

namespace usc {
namespace {

std::string range_text(const SchemaField& f) {
  const bool has_lo = f.lo > -1e299, has_hi = f.hi < 1e299;
  if (has_lo && has_hi) return format_number(f.lo) + " to " + format_number(f.hi);
  if (has_lo) return ">= " + format_number(f.lo);
  if (has_hi) return "<= " + format_number(f.hi);
  return "any number";
}

std::string last_part(const std::string& key) {
  const auto p = key.find('.');
  return p == std::string::npos ? key : key.substr(p + 1);
}

// Parses an integer from YAML scalar text; accepts an integral float literal such as 1e6.
bool parse_integer(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno == 0 && *end == '\0') { out = static_cast<double>(v); return true; }
  const double d = std::strtod(s.c_str(), &end);
  if (*end != '\0' || !std::isfinite(d) || d != std::floor(d) || std::fabs(d) > 9.007199254740992e15) return false;
  out = d;
  return true;
}

bool parse_real(const std::string& s, double& out) {
  if (s.empty()) return false;
  std::string l = s;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
  if (l == ".nan" || l == ".inf" || l == "+.inf" || l == "-.inf") {  // YAML's spellings
    out = l == ".nan" ? NAN : (l[0] == '-' ? -INFINITY : INFINITY);
    return true;
  }
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return *end == '\0';
}

bool parse_bool(const std::string& s, bool& out) {
  std::string l = s;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
  if (l == "true" || l == "yes" || l == "on") { out = true; return true; }
  if (l == "false" || l == "no" || l == "off") { out = false; return true; }
  return false;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// Checks (and when apply, stores) one YAML node for one field. Returns the problem or "".
std::string parse_node(const SchemaField& f, const YAML::Node& n, bool apply) {
  if (!n.IsDefined() || n.IsNull()) return "missing value";
  if (f.kind == SchemaKind::IntList) {
    std::vector<int> vals;
    auto one = [&](const YAML::Node& e) -> std::string {
      if (!e.IsScalar()) return "expected a list of integers, e.g. [64, 64]";
      double d;
      if (!parse_integer(e.Scalar(), d)) return "expected an integer, got " + quoted(e.Scalar());
      if (d < f.lo || d > f.hi) return "element " + e.Scalar() + " is out of range (valid: " + range_text(f) + ")";
      vals.push_back(static_cast<int>(d));
      return "";
    };
    if (n.IsSequence()) {
      if (n.size() == 0) return "expected a non-empty list of integers, e.g. [64, 64]";
      for (const auto& e : n) { auto p = one(e); if (!p.empty()) return p; }
    } else if (n.IsScalar()) {
      auto p = one(n);  // a single number means a one-element list
      if (!p.empty()) return p;
    } else {
      return "expected a list of integers, e.g. [64, 64]";
    }
    if (apply) *static_cast<std::vector<int>*>(f.ptr) = vals;
    return "";
  }
  if (!n.IsScalar()) return "expected a single value, got a " + std::string(n.IsMap() ? "map" : "list");
  const std::string& s = n.Scalar();
  switch (f.kind) {
    case SchemaKind::Int:
    case SchemaKind::Int64: {
      double d;
      if (!parse_integer(s, d)) return "expected an integer, got " + quoted(s) + " (valid: " + range_text(f) + ")";
      if (d < f.lo || d > f.hi) return s + " is out of range (valid: " + range_text(f) + ")";
      if (f.kind == SchemaKind::Int && std::fabs(d) > 2147483647.0) return s + " is too large for this key";
      if (apply) {
        if (f.kind == SchemaKind::Int) *static_cast<int*>(f.ptr) = static_cast<int>(d);
        else *static_cast<int64_t*>(f.ptr) = static_cast<int64_t>(d);
      }
      return "";
    }
    case SchemaKind::Float:
    case SchemaKind::Double: {
      double d;
      if (!parse_real(s, d)) return "expected a number, got " + quoted(s) + " (valid: " + range_text(f) + ")";
      if (!std::isfinite(d)) return "must be finite, got " + s + " (valid: " + range_text(f) + ")";
      if (d < f.lo || d > f.hi) return s + " is out of range (valid: " + range_text(f) + ")";
      if (apply) {
        if (f.kind == SchemaKind::Float) *static_cast<float*>(f.ptr) = static_cast<float>(d);
        else *static_cast<double*>(f.ptr) = d;
      }
      return "";
    }
    case SchemaKind::Bool: {
      bool b;
      if (!parse_bool(s, b)) return "expected true or false, got " + quoted(s) + " (valid: true, false)";
      if (apply) *static_cast<bool*>(f.ptr) = b;
      return "";
    }
    case SchemaKind::String: {
      if (!f.choices.empty() && std::find(f.choices.begin(), f.choices.end(), s) == f.choices.end())
        return quoted(s) + " is not a valid choice (valid: " + join(f.choices) + ")";
      if (apply) *static_cast<std::string*>(f.ptr) = s;
      return "";
    }
    case SchemaKind::IntList: break;
  }
  return "";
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
    const SchemaField* f = schema.find(key);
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

void ConfigSchema::add(SchemaField f) {
  if (find(f.key)) throw UscError("config schema: duplicate key " + f.key);
  if (f.key.find('.') == std::string::npos) throw UscError("config schema: key without group: " + f.key);
  fields_.push_back(std::move(f));
}

const SchemaField* ConfigSchema::find(const std::string& key) const {
  for (const auto& f : fields_) if (f.key == key) return &f;
  return nullptr;
}

std::vector<std::string> ConfigSchema::keys_in(const std::string& group) const {
  std::vector<std::string> out;
  for (const auto& f : fields_)
    if (group.empty() || f.key.rfind(group + ".", 0) == 0) out.push_back(f.key);
  return out;
}

std::vector<std::string> ConfigSchema::groups() const {
  std::vector<std::string> out;
  for (const auto& f : fields_) {
    const std::string g = f.key.substr(0, f.key.find('.'));
    if (std::find(out.begin(), out.end(), g) == out.end()) out.push_back(g);
  }
  return out;
}

std::string ConfigSchema::reserved_problem(const std::string& key) const {
  for (const auto& [k, why] : reserved_) if (k == key) return why;
  return "";
}

std::string ConfigSchema::unknown_key_problem(const std::string& key) const {
  if (auto r = reserved_problem(key); !r.empty()) return r;
  const std::string g = key.substr(0, key.find('.'));
  auto valid = keys_in(g);
  if (valid.empty()) valid = keys_in("");
  std::string best;
  size_t best_d = 1000;
  for (const auto& k : valid) {
    const std::string a = last_part(k), b = last_part(key);
    size_t d = std::min(edit_distance(k, key), edit_distance(a, b));
    if (std::min(a.size(), b.size()) >= 3 && (a.rfind(b, 0) == 0 || b.rfind(a, 0) == 0)) d = std::min<size_t>(d, 1);
    if (d < best_d) { best_d = d; best = k; }
  }
  std::string msg = "unknown key";
  if (!best.empty() && best_d <= std::max<size_t>(2, last_part(key).size() / 3)) msg += " (did you mean " + best + "?)";
  return msg + " (valid: " + join(valid) + ")";
}

std::string ConfigSchema::parse_value(const SchemaField& f, const std::string& yaml_text, bool apply) const {
  YAML::Node n;
  try {
    n = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return "cannot parse value " + quoted(yaml_text) + ": " + e.msg;
  }
  return parse_node(f, n, apply);
}

std::string ConfigSchema::value_text(const SchemaField& f) {
  switch (f.kind) {
    case SchemaKind::Int: return std::to_string(*static_cast<int*>(f.ptr));
    case SchemaKind::Int64: return std::to_string(*static_cast<int64_t*>(f.ptr));
    case SchemaKind::Float: return format_exact(*static_cast<float*>(f.ptr));
    case SchemaKind::Double: return format_exact(*static_cast<double*>(f.ptr));
    case SchemaKind::Bool: return *static_cast<bool*>(f.ptr) ? "true" : "false";
    case SchemaKind::String: return *static_cast<std::string*>(f.ptr);
    case SchemaKind::IntList: {
      std::string s = "[";
      const auto& v = *static_cast<std::vector<int>*>(f.ptr);
      for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
      return s + "]";
    }
  }
  return "";
}

nlohmann::json ConfigSchema::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : fields_) {
    const auto dot = f.key.find('.');
    const std::string g = f.key.substr(0, dot), name = f.key.substr(dot + 1);
    nlohmann::json& slot = j[g][name];
    switch (f.kind) {
      case SchemaKind::Int: slot = *static_cast<int*>(f.ptr); break;
      case SchemaKind::Int64: slot = *static_cast<int64_t*>(f.ptr); break;
      case SchemaKind::Float: slot = static_cast<double>(*static_cast<float*>(f.ptr)); break;
      case SchemaKind::Double: slot = *static_cast<double*>(f.ptr); break;
      case SchemaKind::Bool: slot = *static_cast<bool*>(f.ptr); break;
      case SchemaKind::String: slot = *static_cast<std::string*>(f.ptr); break;
      case SchemaKind::IntList: slot = *static_cast<std::vector<int>*>(f.ptr); break;
    }
  }
  return j;
}

void ConfigSchema::apply_json(const nlohmann::json& j, const std::string& file, ConfigErrors& errors,
                              std::set<std::string>* explicitly_set) const {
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
      const SchemaField* f = find(key);
      if (!f) { errors.messages.push_back(located(file, 0, 0, key, unknown_key_problem(key))); continue; }
      const std::string problem = parse_value(*f, k.value().dump(), true);
      if (!problem.empty()) errors.messages.push_back(located(file, 0, 0, key, problem));
      else if (explicitly_set) explicitly_set->insert(key);
    }
  }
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
    const bool is_path = name.find('/') != std::string::npos ||
                         (name.size() > 5 && (name.compare(name.size() - 5, 5, ".yaml") == 0 ||
                                              name.compare(name.size() - 4, 4, ".yml") == 0));
    if (std::find(valid.begin(), valid.end(), name) == valid.end() && !is_path) {
      errors.messages.push_back(located(filename, line_of(m), col_of(m), name,
                                        "unknown section: not `defaults` nor an env id (valid: " + join(valid) + ")"));
      continue;
    }
    if (name == "defaults") defaults = it->second;
    else if (name == env_id) own = it->second;
    else apply_section(schema, it->second, name, filename, false, errors, nullptr);  // check only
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
    for (const auto& f : schema.fields()) if (last_part(f.key) == key) matches.push_back(f.key);
    if (matches.size() == 1) key = matches.front();
    else if (matches.size() > 1) {
      errors.messages.push_back(located(src, 0, 0, key, "ambiguous key (valid: " + join(matches) + ")"));
      return;
    }
  }
  const SchemaField* f = schema.find(key);
  if (!f) { errors.messages.push_back(located(src, 0, 0, key, schema.unknown_key_problem(key))); return; }
  const std::string problem = schema.parse_value(*f, value, true);
  if (!problem.empty()) errors.messages.push_back(located(src, 0, 0, key, problem));
  else if (explicitly_set) explicitly_set->insert(key);
}


}  // namespace usc
