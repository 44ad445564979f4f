#pragma once
// Typed, located access to a parsed YAML tree for the scenario loader. Every accessor either
// returns a valid value or throws UscError "file:line:column: field.path: problem (valid: ...)";
// numbers, integers, booleans, choices and the problems' wording follow common/scalars.h.
// The reader never walks the tree on its own: it visits only what the schema asks for, so
// anchors, aliases and cycles cannot make it loop.
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "common/scalars.h"
#include "common/text.h"

namespace usc::yaml {

// Rejects inputs the YAML parser should never see: more than max_bytes, or a nesting estimate
// (flow brackets plus indentation levels plus block indicators on one line) above max_depth.
// Conservative: it may reject odd but valid YAML, never lets deep input through.
void guard_input(const std::string& text, const std::string& file, size_t max_bytes, int max_depth);

// Runs the YAML event parser once without building nodes and throws UscError when the text has
// a second document or more than max_events events. yaml-cpp 0.7 loops forever, allocating, on
// some inputs (a stray ',' at block level); this pass stops it before YAML::Load runs.
void guard_events(const std::string& text, const std::string& file, long max_events);

// Numeric ranges and the scalar rules are those of every other input (common/scalars.h).
using usc::Range;

class Value {
 public:
  Value(const std::string* file, YAML::Node node, std::string path, YAML::Mark fallback);

  const std::string& path() const { return path_; }
  const std::string* file() const { return file_; }
  const YAML::Node& node() const { return node_; }
  int line() const;    // 1-based, 0 when unknown
  int column() const;  // 1-based, 0 when unknown
  bool is_null() const { return node_.IsNull(); }

  [[noreturn]] void fail(const std::string& problem) const;
  std::string describe() const;  // short description of what is there, for "got ..." messages

  double number(const Range& r) const;
  long long integer(long long lo, long long hi) const;
  bool boolean() const;
  std::string string(size_t max_len, bool allow_newlines = false) const;
  // One of `choices`; returns its index.
  int choice(const std::vector<std::string>& choices) const;

  // Sequence access (throws when this is not a sequence, or its length is outside [min_n, max_n]).
  std::vector<Value> items(size_t min_n, size_t max_n) const;
  // Fixed-length numeric list, e.g. [x, y] or [xmin, ymin, xmax, ymax].
  std::vector<double> numbers(size_t min_n, size_t max_n, const Range& r) const;

 private:
  const std::string* file_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
};

// A mapping whose keys were checked: all plain scalars, no duplicates, none outside `allowed`.
class Map {
 public:
  // `what` names the map in messages ("group of kind hazard"); `foreign` lists keys that are
  // valid elsewhere, with the reason shown when one appears here (e.g. {"travel", "only for kind gremlin"}).
  Map(const Value& v, const std::vector<std::string>& allowed,
      const std::vector<std::pair<std::string, std::string>>& foreign = {});

  const Value& self() const { return self_; }
  bool has(const std::string& key) const;
  Value get(const std::string& key) const;       // precondition: has(key)
  Value require(const std::string& key) const;   // "missing required field" when absent
  // Key position, for messages about a field as a whole.
  const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }

 private:
  Value self_;
  std::vector<std::pair<std::string, Value>> entries_;
};


}  // namespace usc::yaml
