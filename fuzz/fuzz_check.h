#pragma once
// What every fuzz target asserts about a rejected input: it is a UscError whose message is one
// non-empty line that names the source label. Anything else (another exception type, an empty or
// multi-line message) is a failure: under libFuzzer it aborts, so the input is saved as a crash;
// in the regression test (tests/reliability/test_fuzz_regressions.cpp) it throws FuzzFailure.
//
// USC_FUZZ_TOLERATE=newline makes multi-line messages non-fatal (counted, first one printed), so a
// long run can look for other faults while that known one is open (docs/reliability.md).
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "common/error.h"

namespace usc::fuzz {

// Thrown instead of aborting when throw_on_failure() is set (not derived from std::exception, so
// the harness's own catch blocks let it through).
struct FuzzFailure {
  std::string what;
};

inline bool& throw_on_failure() {
  static bool v = false;
  return v;
}

[[noreturn]] inline void fail(const char* what, const std::string& detail) {
  if (throw_on_failure()) throw FuzzFailure{std::string(what) + ": " + detail};
  std::fprintf(stderr, "fuzz: %s: %s\n", what, detail.c_str());
  std::abort();
}

inline bool tolerate_newlines() {
  static const bool v = [] {
    const char* t = std::getenv("USC_FUZZ_TOLERATE");
    return t && std::strstr(t, "newline");
  }();
  return v;
}

inline std::atomic<long>& tolerated_count() {
  static std::atomic<long> n{0};
  return n;
}

// `label` is the file label passed to the parser; "" when the message need not name one.
inline void check_message(const UscError& e, const std::string& label) {
  const std::string m = e.what();
  if (m.empty()) fail("empty error message", "");
  if (m.find('\n') != std::string::npos || m.find('\r') != std::string::npos) {
    if (!tolerate_newlines()) fail("multi-line error message", m);
    if (tolerated_count()++ == 0) std::fprintf(stderr, "fuzz: tolerated multi-line message: %s\n", m.c_str());
  }
  if (!label.empty() && m.find(label) == std::string::npos) fail("message does not name the source", m);
}

// Runs f(); UscErrors are checked, every other exception is a failure.
template <class F>
void expect_clean(const std::string& label, F&& f) {
  try {
    f();
  } catch (const FuzzFailure&) {
    throw;
  } catch (const UscError& e) {
    check_message(e, label);
  } catch (const std::exception& e) {
    fail("non-UscError exception escaped", e.what());
  } catch (...) {
    fail("unknown exception escaped", "");
  }
}

}  // namespace usc::fuzz
