#include "common/settings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "common/error.h"
#include "common/text.h"

namespace usc {
namespace {

using K = SettingKind;
constexpr double kMaxExactInteger = 9007199254740992.0;  // 2^53: every int64 up to it is exact in a double

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// The name shown in a range: "refine_n" for "agent.usc.refine_n".
std::string range_name(const std::string& key) {
  const size_t dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// The key without its group: "usc.refine_n" for "agent.usc.refine_n".
std::string_view without_group(std::string_view key) {
  const size_t dot = key.find('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

Setting make(std::string key, K kind, void* p, double lo, double hi, std::string help) {
  Setting s;
  s.key = std::move(key);
  s.kind = kind;
  s.ptr = p;
  s.range.lo = lo;
  s.range.hi = hi;
  s.help = std::move(help);
  return s;
}

// Integer kinds can hold only so much: the range says so, so a huge value is "out of range".
Setting clamped(Setting s, double lo, double hi) {
  s.range.lo = std::max(s.range.lo, lo);
  s.range.hi = std::min(s.range.hi, hi);
  return s;
}

constexpr double kIntMin = std::numeric_limits<int>::min(), kIntMax = std::numeric_limits<int>::max();

const char* kListExample = "a list of integers such as [64, 64]";

// "64,64" -> {"64", "64"}; an empty text is an empty list, "64," has an empty last item.
std::vector<std::string> split_items(const std::string& t) {
  std::vector<std::string> out;
  if (trim(t).empty()) return out;
  size_t start = 0;
  while (true) {
    const size_t comma = t.find(',', start);
    out.push_back(trim(t.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

Setting setting(std::string key, int* p, double lo, double hi, std::string help) {
  return clamped(make(std::move(key), K::Int, p, lo, hi, std::move(help)), kIntMin, kIntMax);
}
Setting setting(std::string key, int64_t* p, double lo, double hi, std::string help) {
  return clamped(make(std::move(key), K::Int64, p, lo, hi, std::move(help)), -kMaxExactInteger, kMaxExactInteger);
}
Setting setting(std::string key, double* p, double lo, double hi, std::string help) {
  return make(std::move(key), K::Double, p, lo, hi, std::move(help));
}
Setting setting(std::string key, bool* p, std::string help) {
  return make(std::move(key), K::Bool, p, 0, 1, std::move(help));
}
Setting setting(std::string key, std::string* p, std::vector<std::string> choices, std::string help) {
  Setting s = make(std::move(key), K::String, p, 0, 0, std::move(help));
  s.choices = std::move(choices);
  return s;
}
Setting setting(std::string key, std::vector<int>* p, double lo, double hi, std::string help) {
  return clamped(make(std::move(key), K::IntList, p, lo, hi, std::move(help)), kIntMin, kIntMax);
}

std::string parse_setting_items(const Setting& s, const std::vector<std::string>& items, bool apply) {
  if (items.empty()) return expected(kListExample, "an empty list");
  std::vector<int> values;
  for (const auto& item : items) {
    double d = 0;
    const std::string problem = read_integer(item, s.range, range_name(s.key), d);
    if (!problem.empty()) return problem;
    values.push_back(static_cast<int>(d));
  }
  if (apply) *static_cast<std::vector<int>*>(s.ptr) = values;
  return "";
}

std::string parse_setting(const Setting& s, const std::string& text, bool apply) {
  const std::string t = trim(text);
  const std::string name = range_name(s.key);
  double d = 0;
  switch (s.kind) {
    case K::Int:
    case K::Int64: {
      const std::string problem = read_integer(t, s.range, name, d);
      if (!problem.empty()) return problem;
      if (apply && s.kind == K::Int) *static_cast<int*>(s.ptr) = static_cast<int>(d);
      if (apply && s.kind == K::Int64) *static_cast<int64_t*>(s.ptr) = static_cast<int64_t>(d);
      return "";
    }
    case K::Double: {
      const std::string problem = read_number(t, s.range, name, d);
      if (!problem.empty()) return problem;
      if (apply) *static_cast<double*>(s.ptr) = d;
      return "";
    }
    case K::Bool: {
      bool b = false;
      const std::string problem = read_bool(t, b);
      if (!problem.empty()) return problem;
      if (apply) *static_cast<bool*>(s.ptr) = b;
      return "";
    }
    case K::String:
    case K::Enum: {
      int index = 0;
      if (!s.choices.empty() || s.kind == K::Enum) {
        const std::string problem = read_choice(t, s.choices, index);
        if (!problem.empty()) return problem;
      }
      if (apply && s.kind == K::String) *static_cast<std::string*>(s.ptr) = t;
      if (apply && s.kind == K::Enum) s.enum_set(s.ptr, index);
      return "";
    }
    case K::IntList: {
      std::string inner = t;
      if (!inner.empty() && inner.front() == '[') {
        if (inner.back() != ']') return expected(kListExample, quote(t));
        inner = inner.substr(1, inner.size() - 2);
      }
      return parse_setting_items(s, split_items(inner), apply);
    }
  }
  return "";
}

std::string setting_text(const Setting& s) {
  switch (s.kind) {
    case K::Int: return std::to_string(*static_cast<const int*>(s.ptr));
    case K::Int64: return std::to_string(*static_cast<const int64_t*>(s.ptr));
    case K::Double: return format_exact(*static_cast<const double*>(s.ptr));
    case K::Bool: return *static_cast<const bool*>(s.ptr) ? "true" : "false";
    case K::String: return *static_cast<const std::string*>(s.ptr);
    case K::Enum: {
      const int i = s.enum_get(s.ptr);
      return i >= 0 && i < static_cast<int>(s.choices.size()) ? s.choices[i] : std::to_string(i);
    }
    case K::IntList: {
      std::vector<std::string> items;
      for (int v : *static_cast<const std::vector<int>*>(s.ptr)) items.push_back(std::to_string(v));
      return join(items, ",");
    }
  }
  return "";
}

nlohmann::json setting_json(const Setting& s) {
  switch (s.kind) {
    case K::Int: return *static_cast<const int*>(s.ptr);
    case K::Int64: return *static_cast<const int64_t*>(s.ptr);
    case K::Double: return *static_cast<const double*>(s.ptr);
    case K::Bool: return *static_cast<const bool*>(s.ptr);
    case K::String:
    case K::Enum: return setting_text(s);
    case K::IntList: return *static_cast<const std::vector<int>*>(s.ptr);
  }
  return nullptr;
}

std::string check_setting(const Setting& s) {
  const std::string name = range_name(s.key);
  auto in_range = [&](double v) {
    return s.range.contains(v) ? std::string() : out_of_range(format_number(v), s.range.text(name));
  };
  switch (s.kind) {
    case K::Int: return in_range(*static_cast<const int*>(s.ptr));
    case K::Int64: return in_range(static_cast<double>(*static_cast<const int64_t*>(s.ptr)));
    case K::Double: return in_range(*static_cast<const double*>(s.ptr));
    case K::Bool: return "";
    case K::String:
    case K::Enum: {
      const std::string v = setting_text(s);
      if (s.choices.empty() || std::find(s.choices.begin(), s.choices.end(), v) != s.choices.end()) return "";
      return not_a_choice(quote(v), s.choices);
    }
    case K::IntList: {
      const auto& l = *static_cast<const std::vector<int>*>(s.ptr);
      if (l.empty()) return expected(kListExample, "an empty list");
      for (int v : l)
        if (auto p = in_range(v); !p.empty()) return p;
      return "";
    }
  }
  return "";
}

SettingsTable::SettingsTable(std::vector<Setting> settings) {
  for (auto& s : settings) add(std::move(s));
}

void SettingsTable::add(Setting s) {
  if (find(s.key)) throw UscError("settings: duplicate key " + s.key);
  settings_.push_back(std::move(s));
}

const Setting* SettingsTable::find(const std::string& key) const {
  for (const auto& s : settings_)
    if (s.key == key) return &s;
  return nullptr;
}

namespace {
// "group." starts `key` (no temporary strings: the config parser asks for every key it reads).
bool in_group(const std::string& key, const std::string& group) {
  return key.size() > group.size() && key[group.size()] == '.' && key.compare(0, group.size(), group) == 0;
}
}  // namespace

std::vector<std::string> SettingsTable::keys_in(const std::string& group) const {
  std::vector<std::string> out;
  for (const auto& s : settings_)
    if (group.empty() || in_group(s.key, group)) out.push_back(s.key);
  return out;
}

std::vector<std::string> SettingsTable::groups() const {
  std::vector<std::string> out;
  for (const auto& s : settings_) {
    const std::string_view g = std::string_view(s.key).substr(0, s.key.find('.'));
    if (std::find(out.begin(), out.end(), g) == out.end()) out.emplace_back(g);
  }
  return out;
}

std::string SettingsTable::unknown_key_problem(const std::string& key) const {
  for (const auto& [k, why] : reserved_)
    if (k == key) return why;
  // The keys of its group (every key when the group is unknown), without copying them.
  const std::string group = key.substr(0, key.find('.'));
  std::vector<const std::string*> valid;
  for (const auto& s : settings_)
    if (in_group(s.key, group)) valid.push_back(&s.key);
  if (valid.empty())
    for (const auto& s : settings_) valid.push_back(&s.key);
  // The closest key, by the whole key or by its part after the group; a prefix of 3+ characters
  // ("batch" for "batch_size") counts as close.
  // Only a key within `close` edits is shown, so distances are computed up to close + 1 (edit_distance_capped):
  // the same hint as the full distances, without the quadratic table for every key.
  // Within one group ("agent.x" against "agent.y") the two distances are equal: a common prefix changes no
  // edit distance, so the whole keys are compared only across groups.
  const std::string* best = nullptr;
  size_t best_d = 1000;
  const std::string_view b = without_group(key);
  const size_t close = std::max<size_t>(2, b.size() / 3);
  for (const std::string* kp : valid) {
    const std::string& k = *kp;
    const std::string_view a = without_group(k);
    if (k.size() > 100 || key.size() > 100) continue;  // long keys are never "close": skip the quadratic distance
    const bool same_group = k.size() - a.size() == key.size() - b.size() &&
                            std::string_view(k).substr(0, k.size() - a.size()) ==
                                std::string_view(key).substr(0, key.size() - b.size());
    size_t d = edit_distance_capped(a, b, close);
    if (!same_group) d = std::min(d, edit_distance_capped(k, key, close));
    if (std::min(a.size(), b.size()) >= 3 && (a.rfind(b, 0) == 0 || b.rfind(a, 0) == 0)) d = std::min<size_t>(d, 1);
    if (d < best_d) {
      best_d = d;
      best = kp;
    }
  }
  std::string msg = "unknown key";
  msg.reserve(64 + 24 * valid.size());
  if (best && !best->empty() && best_d <= close) msg += " (did you mean " + *best + "?)";
  msg += " (valid: ";
  for (size_t i = 0; i < valid.size(); ++i) (msg += i ? ", " : "") += *valid[i];  // join(valid)
  return msg + ")";
}

}  // namespace usc
