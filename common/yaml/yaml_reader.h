#pragma once
// One located-YAML reader for every YAML input (scenario files, training configs, sweep grids). A
// Document owns the file name, the parsed tree and the place its errors go (Errors); a Value is one node of
// it with its field path ("objects[0].shape.radius", "train.steps") and its position. Every error is
// "FILE:LINE:COLUMN: field.path: problem (valid: ...)", written here and nowhere else; numbers, integers,
// booleans, choices and the problems' wording follow common/scalars.h.
//
// Two ways to read. A reader that stops at the first problem (scenarios, grids) calls the typed
// accessors, which return a valid value or throw UscError (Value::fail). A reader that reports every
// problem at once (configs) walks entries() and calls Value::report, which adds to Errors in
// Errors::Mode::Collect (in Mode::FirstThrows it throws instead).
// The reader never walks the tree on its own: it visits only what the schema asks for, so anchors, aliases
// and cycles cannot make it loop.
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "common/scalars.h"
#include "common/text.h"

namespace usc::yaml {

// Located error messages, in the order they were found.
class Errors {
 public:
  enum class Mode { Collect, FirstThrows };
  explicit Errors(Mode mode = Mode::Collect) : mode_(mode) {}

  // "file:line:column: field: problem" (line/column 1-based; 0 means unknown and is omitted).
  // In Mode::FirstThrows, throws it as UscError instead of keeping it.
  void add(const std::string& file, int line, int column, const std::string& field, const std::string& problem);
  void add(std::string message);

  std::vector<std::string> messages;
  bool empty() const { return messages.empty(); }
  // Throws UscError with the first message (and how many more there were) when not empty.
  void throw_if_any() const;

 private:
  Mode mode_;
};

// Rejects inputs the YAML parser should never see: more than max_bytes, or a nesting estimate (flow brackets
// plus indentation levels plus block indicators on one line) above max_depth. Conservative: it may reject odd
// but valid YAML, never lets deep input through. Throws UscError; `what` names the kind of file in it
// ("scenario": "... the 65536 bytes a scenario may have").
void guard_input(const std::string& text, const std::string& file, size_t max_bytes, int max_depth,
                 const std::string& what);

// Runs the YAML event parser once without building nodes and throws UscError when the text has
// a second document or more than max_events events. yaml-cpp 0.7 loops forever, allocating, on
// some inputs (a stray ',' at block level); this pass stops it before YAML::Load runs.
void guard_events(const std::string& text, const std::string& file, long max_events, const std::string& what);

// Numeric ranges and the scalar rules are those of every other input (common/scalars.h).
using usc::Range;

class Document;

class Value {
 public:
  // A node of `doc` at field path `path`; `fallback` is its position when the node has none.
  Value(const Document* doc, YAML::Node node, std::string path, YAML::Mark fallback);

  const std::string& path() const { return path_; }
  const std::string& file() const;
  const Document* document() const { return doc_; }
  const YAML::Node& node() const { return node_; }
  int line() const;    // 1-based, 0 when unknown
  int column() const;  // 1-based, 0 when unknown
  bool is_null() const { return node_.IsNull(); }

  // A node below this one (same document) at `path`, positioned at `fallback` when it has no position.
  Value child(YAML::Node node, std::string path, YAML::Mark fallback) const;
  // The same node under another field name (a config's "train.steps" inside section "defaults").
  Value renamed(std::string path) const;

  // "file:line:column: path: problem" at this node.
  std::string located(const std::string& problem) const;
  // Stops reading: throws UscError located(problem).
  [[noreturn]] void fail(const std::string& problem) const;
  // Adds located(problem) to the document's errors (which throw it in Mode::FirstThrows) and goes on.
  void report(const std::string& problem) const;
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

  // A mapping's entries in file order, unchecked: the key's text ("?" when the key is not a plain scalar),
  // the key (at path "<path>.<name>") and the value (same path, at the key's position when it has none).
  // Empty when this is not a mapping.
  struct Entry;
  std::vector<Entry> entries() const;

 private:
  const Document* doc_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
};

struct Value::Entry {
  std::string name;
  bool plain = false;  // the key is a scalar
  Value key;
  Value value;
};

// A mapping whose keys were checked: all plain scalars, no duplicates, none outside `allowed`.
class Map {
 public:
  // `foreign` lists keys that are valid elsewhere, with the reason shown when one appears here
  // (e.g. {"travel", "only for kind gremlin"}).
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

// One YAML text: its file name, its tree and where its errors go. Values point into it: it must outlive them.
class Document {
 public:
  Document(std::string file, Errors& errors) : file_(std::move(file)), errors_(&errors) {}
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  // Parses `text`. On a YAML error, reports "<syntax_prefix><yaml-cpp's message>" at its position and
  // returns false (the root is then null).
  bool parse(const std::string& text, const std::string& syntax_prefix);
  // The root node at path "", positioned at 1:1 when it has no position of its own.
  Value root() const;

  const std::string& file() const { return file_; }
  Errors& errors() const { return *errors_; }
  // Adds "file:line:column: field: problem" at `mark` (a yaml-cpp position, 0-based; null: no position).
  void report(const YAML::Mark& mark, const std::string& field, const std::string& problem) const;
  std::string located(const YAML::Mark& mark, const std::string& field, const std::string& problem) const;

 private:
  std::string file_;
  Errors* errors_;
  YAML::Node root_;
};

}  // namespace usc::yaml
