// The located-YAML reader (yaml_reader.h): input guards, errors, documents, values, checked maps.
#include "common/yaml/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <sstream>

#include "common/error.h"
#include "common/text.h"

namespace usc::yaml {

// ---------------------------------------------------------------------------------------------
// Errors

void Errors::add(std::string message) {
  if (mode_ == Mode::FirstThrows) throw UscError(message);
  messages.push_back(std::move(message));
}

void Errors::add(const std::string& file, int line, int column, const std::string& field, const std::string& problem) {
  add(usc::located(file, line, column, field, problem));
}

void Errors::throw_if_any() const {
  if (messages.empty()) return;
  std::string msg = messages.front();
  if (messages.size() > 1) msg += " (and " + std::to_string(messages.size() - 1) + " more problem" +
                                  (messages.size() > 2 ? "s" : "") + ")";
  throw UscError(msg);
}

// ---------------------------------------------------------------------------------------------
// Input guard

void guard_input(const std::string& text, const std::string& file, size_t max_bytes, int max_depth,
                 const std::string& what) {
  if (text.size() > max_bytes)
    throw UscError(located(file, 0, 0, "", "file is " + std::to_string(text.size()) + " bytes, more than the " +
                                               std::to_string(max_bytes) + " a " + what + " may have"));
  // Nesting estimate, scanned line by line: open flow brackets carried across lines, plus the
  // stack of increasing indentations, plus block indicators ("- ", "? ", ": ") at the start of
  // a line. Quotes are skipped so brackets inside strings do not count.
  std::vector<int> indents;
  int flow = 0;
  size_t i = 0, line = 1;
  auto fail = [&](size_t ln) {
    throw UscError(located(file, static_cast<int>(ln), 1, "",
                           "nesting is deeper than " + std::to_string(max_depth) +
                               " levels; a " + what + " needs only a few"));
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
  EventGuard(const std::string& file, long max_events, const std::string& what)
      : file_(file), what_(what), max_(max_events) {}
  void OnDocumentStart(const YAML::Mark& m) override {
    if (++docs_ > 1)
      throw UscError(located(file_, m.line + 1, m.column + 1, "",
                             "a second YAML document (valid: exactly one document per " + what_ + " file)"));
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
  const std::string& what_;
  long max_;
  long events_ = 0;
  int docs_ = 0;
};
}  // namespace

void guard_events(const std::string& text, const std::string& file, long max_events, const std::string& what) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  EventGuard guard(file, max_events, what);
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

// Long strings are never "close": skip the distance for them. A hint needs a distance below 3, so the
// distance is computed only up to 3 (edit_distance_capped).
size_t hint_distance(const std::string& a, const std::string& b) {
  if (a.size() > 40 || b.size() > 40) return 100;
  return usc::edit_distance_capped(a, b, 2);
}
}  // namespace

Value::Value(const Document* doc, YAML::Node node, std::string path, YAML::Mark fallback)
    : doc_(doc), node_(std::move(node)), path_(std::move(path)), mark_(mark_of(node_, fallback)) {}

const std::string& Value::file() const { return doc_->file(); }
int Value::line() const { return mark_.is_null() ? 0 : mark_.line + 1; }
int Value::column() const { return mark_.is_null() ? 0 : mark_.column + 1; }

Value Value::child(YAML::Node node, std::string path, YAML::Mark fallback) const {
  return Value(doc_, std::move(node), std::move(path), fallback);
}

Value Value::renamed(std::string path) const {
  Value v = *this;
  v.path_ = std::move(path);
  return v;
}

std::string Value::located(const std::string& problem) const {
  return usc::located(doc_->file(), line(), column(), path_, problem);
}

void Value::fail(const std::string& problem) const { throw UscError(located(problem)); }

void Value::report(const std::string& problem) const { doc_->errors().add(located(problem)); }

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
    out.emplace_back(doc_, node_[i], path_ + "[" + std::to_string(i) + "]", mark_);
  return out;
}

std::vector<double> Value::numbers(size_t min_n, size_t max_n, const Range& r) const {
  std::vector<double> out;
  for (const auto& v : items(min_n, max_n)) out.push_back(v.number(r));
  return out;
}

std::vector<Value::Entry> Value::entries() const {
  std::vector<Entry> out;
  if (!node_.IsMap()) return out;
  out.reserve(node_.size());
  const std::string prefix = path_.empty() ? "" : path_ + ".";
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    // Copies: the iterator's pair is a temporary proxy, references into it would dangle.
    const YAML::Node k = it->first;
    const YAML::Node v = it->second;
    const bool plain = k.IsScalar();
    std::string name = plain ? k.Scalar() : std::string("?");
    std::string path = prefix + name;
    Value key(doc_, k, path, YAML::Mark::null_mark());
    Value value(doc_, v, std::move(path), mark_of(k, YAML::Mark::null_mark()));
    out.push_back(Entry{std::move(name), plain, std::move(key), std::move(value)});
  }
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
    const Value key = v.child(k, v.path(), YAML::Mark::null_mark());
    if (!k.IsScalar()) key.fail("a key must be a plain name, got " + key.describe() + " (valid: " + join(allowed) + ")");
    const std::string name = k.Scalar();
    const Value at_key = v.child(k, prefix + name, YAML::Mark::null_mark());
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      for (const auto& [fk, why] : foreign)
        if (fk == name) at_key.fail("not valid here: " + why + " (valid: " + join(allowed) + ")");
      std::string hint;
      size_t best = 3;
      for (const auto& a : allowed) {
        const size_t d = hint_distance(name, a);
        if (d < best) { best = d; hint = "; did you mean '" + a + "'?"; }
      }
      v.child(k, prefix + printable(name), YAML::Mark::null_mark()).fail("unknown key" + hint + " (valid: " + join(allowed) + ")");
    }
    for (const auto& e : entries_)
      if (e.first == name)
        at_key.fail("duplicate key (first given at line " + std::to_string(e.second.line()) + ")");
    entries_.emplace_back(name, v.child(val, prefix + name, mark_of(k, YAML::Mark::null_mark())));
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
  self_.renamed(self_.path().empty() ? key : self_.path() + "." + key).fail("missing required field");
}

// ---------------------------------------------------------------------------------------------
// Document

bool Document::parse(const std::string& text, const std::string& syntax_prefix) {
  try {
    root_ = YAML::Load(text);
    return true;
  } catch (const YAML::Exception& e) {  // ParserException and DeepRecursion carry the position
    root_ = YAML::Node();
    report(e.mark, "", syntax_prefix + e.msg);
    return false;
  }
}

Value Document::root() const {
  const YAML::Mark start;  // line 0, column 0 -> printed as 1:1
  return Value(this, root_, "", start);
}

std::string Document::located(const YAML::Mark& mark, const std::string& field, const std::string& problem) const {
  const bool known = !mark.is_null();
  return usc::located(file_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, field, problem);
}

void Document::report(const YAML::Mark& mark, const std::string& field, const std::string& problem) const {
  errors_->add(located(mark, field, problem));
}

}  // namespace usc::yaml
