// Typed, located access to YAML nodes (yaml_reader.h).
#include "scenarios/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <sstream>

#include "common/error.h"
#include "common/text.h"

namespace usc::yaml {

// ---------------------------------------------------------------------------------------------
// Input guard

void guard_input(const std::string& text, const std::string& file, size_t max_bytes, int max_depth) {
  if (text.size() > max_bytes)
    throw UscError(located(file, 0, 0, "", "file is " + std::to_string(text.size()) + " bytes, more than the " +
                                               std::to_string(max_bytes) + " a scenario may have"));
  // Nesting estimate, scanned line by line: open flow brackets carried across lines, plus the
  // stack of increasing indentations, plus block indicators ("- ", "? ", ": ") at the start of
  // a line. Quotes are skipped so brackets inside strings do not count.
  std::vector<int> indents;
  int flow = 0;
  size_t i = 0, line = 1;
  auto fail = [&](size_t ln) {
    throw UscError(located(file, static_cast<int>(ln), 1, "",
                           "nesting is deeper than " + std::to_string(max_depth) +
                               " levels; a scenario needs only a few"));
  };
  while (i < text.size()) {
    size_t end = text.find('\n', i);
    if (end == std::string::npos) end = text.size();
    size_t p = i;
    while (p < end && text[p] == ' ') ++p;
    const int indent = static_cast<int>(p - i);
    const bool blank = p >= end || text[p] == '#' || text[p] == '\r';
    if (!blank && flow == 0) {
      while (!indents.empty() && indents.back() > indent) indents.pop_back();
      if (indents.empty() || indents.back() < indent) indents.push_back(indent);
    }
    int indicators = 0;
    for (size_t q = p; q < end;) {
      const char c = text[q];
      if ((c == '-' || c == '?' || c == ':') && (q + 1 == end || text[q + 1] == ' ' || text[q + 1] == '\t')) {
        ++indicators;
        q += 2;
        while (q < end && (text[q] == ' ' || text[q] == '\t')) ++q;
      } else {
        break;
      }
    }
    char quote = 0;
    for (size_t q = p; q < end; ++q) {
      const char c = text[q];
      if (quote) {
        if (quote == '"' && c == '\\') ++q;
        else if (c == quote) quote = 0;
        continue;
      }
      if (c == '#' && (q == i || text[q - 1] == ' ' || text[q - 1] == '\t')) break;
      if ((c == '"' || c == '\'') &&
          (q == p || std::string(" \t[{,:-").find(text[q - 1]) != std::string::npos)) quote = c;
      else if (c == '[' || c == '{') ++flow;
      else if ((c == ']' || c == '}') && flow > 0) --flow;
    }
    if (static_cast<int>(indents.size()) + indicators + flow > max_depth) fail(line);
    i = end + 1;
    ++line;
  }
}

namespace {
// Counts parser events; throws at a second document or past the limit.
class EventGuard : public YAML::EventHandler {
 public:
  EventGuard(const std::string& file, long max_events) : file_(file), max_(max_events) {}
  void OnDocumentStart(const YAML::Mark& m) override {
    if (++docs_ > 1)
      throw UscError(located(file_, m.line + 1, m.column + 1, "",
                             "a second YAML document (valid: exactly one document per scenario file)"));
    tick(m);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { tick(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { tick(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { tick(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { tick(m); }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { tick(m); }
  void OnMapEnd() override {}

 private:
  void tick(const YAML::Mark& m) {
    if (++events_ > max_)
      throw UscError(located(file_, m.line + 1, m.column + 1, "",
                             "more than " + std::to_string(max_) + " YAML nodes (a stray ',' outside [...] can cause this)"));
  }
  const std::string& file_;
  long max_;
  long events_ = 0;
  int docs_ = 0;
};
}  // namespace

void guard_events(const std::string& text, const std::string& file, long max_events) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  EventGuard guard(file, max_events);
  while (parser.HandleNextDocument(guard)) {
  }
}

// ---------------------------------------------------------------------------------------------
// Value

namespace {
YAML::Mark mark_of(const YAML::Node& n, const YAML::Mark& fallback) {
  if (!n.IsDefined()) return fallback;
  const YAML::Mark m = n.Mark();
  return m.is_null() ? fallback : m;
}

std::string last_segment(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string s = dot == std::string::npos ? path : path.substr(dot + 1);
  const size_t br = s.find('[');
  return br == std::string::npos || br == 0 ? s : s.substr(0, br);
}

// A quoted scalar is a string, never a number or a boolean ("0.4" stays text).
bool is_quoted(const YAML::Node& n) { return n.Tag() == "!"; }

// Long strings are never "close": skip the quadratic distance for them.
size_t hint_distance(const std::string& a, const std::string& b) {
  if (a.size() > 40 || b.size() > 40) return 100;
  return usc::edit_distance(a, b);
}
}  // namespace

Value::Value(const std::string* file, YAML::Node node, std::string path, YAML::Mark fallback)
    : file_(file), node_(std::move(node)), path_(std::move(path)), mark_(mark_of(node_, fallback)) {}

int Value::line() const { return mark_.is_null() ? 0 : mark_.line + 1; }
int Value::column() const { return mark_.is_null() ? 0 : mark_.column + 1; }

void Value::fail(const std::string& problem) const {
  throw UscError(located(*file_, line(), column(), path_, problem));
}

std::string Value::describe() const {
  switch (node_.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: {
      return quote(node_.Scalar()) + (is_quoted(node_) ? " (a quoted string)" : "");
    }
    default: return "an undefined value";
  }
}

double Value::number(const Range& r) const {
  const std::string name = last_segment(path_);
  if (!node_.IsScalar() || is_quoted(node_)) fail(expected("a number", describe(), r.text(name)));
  double v = 0.0;
  if (const std::string problem = read_number(node_.Scalar(), r, name, v); !problem.empty()) fail(problem);
  return v;
}

long long Value::integer(long long lo, long long hi) const {
  const std::string name = last_segment(path_);
  Range r;
  r.lo = static_cast<double>(lo);
  r.hi = static_cast<double>(hi);
  if (!node_.IsScalar() || is_quoted(node_)) fail(expected("an integer", describe(), r.text(name)));
  double v = 0.0;
  if (const std::string problem = read_integer(node_.Scalar(), r, name, v); !problem.empty()) fail(problem);
  return static_cast<long long>(v);
}

bool Value::boolean() const {
  bool b = false;
  if (!node_.IsScalar() || is_quoted(node_) || !read_bool(node_.Scalar(), b).empty())
    fail(expected("true or false", describe(), "true, false"));
  return b;
}

std::string Value::string(size_t max_len, bool allow_newlines) const {
  if (!node_.IsScalar()) fail(expected("a string", describe()));
  const std::string& s = node_.Scalar();
  if (s.size() > max_len) fail("is " + std::to_string(s.size()) + " characters long (valid: at most " +
                               std::to_string(max_len) + ")");
  for (unsigned char c : s)
    if ((c < 0x20 || c == 0x7f) && !(allow_newlines && (c == '\n' || c == '\t')))
      fail("contains a control character");
  return s;
}

int Value::choice(const std::vector<std::string>& choices) const {
  if (!node_.IsScalar()) fail(expected("one of " + join(choices), describe(), join(choices)));
  int index = 0;
  if (const std::string problem = read_choice(node_.Scalar(), choices, index); !problem.empty()) fail(problem);
  return index;
}

std::vector<Value> Value::items(size_t min_n, size_t max_n) const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe());
  const size_t n = node_.size();
  if (n < min_n || n > max_n) {
    const std::string want = min_n == max_n ? std::to_string(min_n)
                                            : std::to_string(min_n) + " to " + std::to_string(max_n);
    fail("has " + std::to_string(n) + " entries (valid: " + want + ")");
  }
  std::vector<Value> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i)
    out.emplace_back(file_, node_[i], path_ + "[" + std::to_string(i) + "]", mark_);
  return out;
}

std::vector<double> Value::numbers(size_t min_n, size_t max_n, const Range& r) const {
  std::vector<double> out;
  for (const auto& v : items(min_n, max_n)) out.push_back(v.number(r));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Map

Map::Map(const Value& v, const std::vector<std::string>& allowed,
         const std::vector<std::pair<std::string, std::string>>& foreign)
    : self_(v) {
  const YAML::Node& n = v.node();
  if (!n.IsMap()) v.fail("expected a mapping of keys (" + join(allowed) + "), got " + v.describe());
  const std::string prefix = v.path().empty() ? "" : v.path() + ".";
  for (auto it = n.begin(); it != n.end(); ++it) {
    // Copies: the iterator's pair is a temporary proxy, references into it would dangle.
    const YAML::Node k = it->first;
    const YAML::Node val = it->second;
    Value key(v.file(), k, v.path(), YAML::Mark::null_mark());
    if (!k.IsScalar()) key.fail("a key must be a plain name, got " + key.describe() + " (valid: " + join(allowed) + ")");
    const std::string name = k.Scalar();
    Value at_key(v.file(), k, prefix + name, YAML::Mark::null_mark());
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      for (const auto& [fk, why] : foreign)
        if (fk == name) at_key.fail("not valid here: " + why + " (valid: " + join(allowed) + ")");
      std::string hint;
      size_t best = 3;
      for (const auto& a : allowed) {
        const size_t d = hint_distance(name, a);
        if (d < best) { best = d; hint = "; did you mean '" + a + "'?"; }
      }
      Value shown(v.file(), k, prefix + printable(name), YAML::Mark::null_mark());
      shown.fail("unknown key" + hint + " (valid: " + join(allowed) + ")");
    }
    for (const auto& e : entries_)
      if (e.first == name)
        at_key.fail("duplicate key (first given at line " + std::to_string(e.second.line()) + ")");
    entries_.emplace_back(name, Value(v.file(), val, prefix + name, mark_of(k, YAML::Mark::null_mark())));
  }
}

bool Map::has(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.first == key) return true;
  return false;
}

Value Map::get(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.first == key) return e.second;
  return require(key);
}

Value Map::require(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.first == key) return e.second;
  const std::string p = self_.path().empty() ? key : self_.path() + "." + key;
  throw UscError(located(*self_.file(), self_.line(), self_.column(), p, "missing required field"));
}

}  // namespace usc::yaml
