#pragma once
// Replaces the global operator new/delete of a test program with ones that count while an
// AllocCount (tests/alloc_counter.h) is alive. Include it in exactly one file of the program: the
// replacements are definitions, and a program may have only one.
#include <cstdlib>
#include <new>

#include "tests/alloc_counter.h"

// GCC sees new's malloc paired with delete's free in the including file; the pairs are consistent.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace usc::test {
std::atomic<long> g_allocs{0};
std::atomic<bool> g_counting{false};
}  // namespace usc::test

void* operator new(std::size_t n) {
  if (usc::test::g_counting.load(std::memory_order_relaxed)) usc::test::g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
