#pragma once
// Heap allocation counter; the replacement allocators live in test_no_alloc.cpp.
#include <atomic>

namespace usc::test {
extern std::atomic<long> g_allocs;
extern std::atomic<bool> g_counting;

struct AllocCount {
  long start;
  AllocCount() : start(g_allocs.load()) { g_counting = true; }
  ~AllocCount() { g_counting = false; }
  long count() const { return g_allocs.load() - start; }
};
}  // namespace usc::test
