#pragma once
// Heap allocation counter shared by the no-allocation tests. The counting allocators are defined once per
// test program: tests/counting_new.h (operator new), or tests/agents/test_no_alloc.cpp (malloc too).
#include <atomic>

namespace usc::test {
extern std::atomic<long> g_allocs;
extern std::atomic<bool> g_counting;

// Counts the allocations made while it is alive.
struct AllocCount {
  long start;
  AllocCount() : start(g_allocs.load()) { g_counting = true; }
  ~AllocCount() { g_counting = false; }
  long count() const { return g_allocs.load() - start; }
};
}  // namespace usc::test
