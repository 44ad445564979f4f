// Hot paths allocate nothing after warm-up. Global operator new is replaced here (for the whole test
// program) and malloc is wrapped too, so Eigen's internal GEMM blocking buffers would be caught as well.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "agents/adam.h"
#include "agents/influence.h"
#include "agents/mlp.h"
#include "tests/agents/alloc_counter.h"
#include "tests/agents/fd_check.h"

extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);
extern "C" void* __libc_memalign(size_t, size_t);

namespace usc::test {
std::atomic<long> g_allocs{0};
std::atomic<bool> g_counting{false};
}  // namespace usc::test

static inline void note_alloc() {
  if (usc::test::g_counting.load(std::memory_order_relaxed)) usc::test::g_allocs.fetch_add(1);
}

void* operator new(size_t n) {
  note_alloc();
  if (void* p = __libc_malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }

extern "C" void* malloc(size_t n) {
  note_alloc();
  return __libc_malloc(n);
}
extern "C" void* calloc(size_t a, size_t b) {
  note_alloc();
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, size_t n) {
  note_alloc();
  return __libc_realloc(p, n);
}
extern "C" int posix_memalign(void** out, size_t align, size_t n) {
  note_alloc();
  *out = __libc_memalign(align, n);
  return *out ? 0 : ENOMEM;
}
extern "C" void* aligned_alloc(size_t align, size_t n) {
  note_alloc();
  return __libc_memalign(align, n);
}

namespace usc {
namespace {

TEST(NoAlloc, CounterSeesAllocations) {
  long n = 0;
  {
    test::AllocCount c;
    auto* v = new std::vector<int>(100);
    void* m = std::malloc(64);
    n = c.count();
    delete v;
    std::free(m);
  }
  EXPECT_GE(n, 3);
}

TEST(NoAlloc, WarmMlpStepAndInfluence) {
  for (int h : {64, 256}) {
    Rng rng(1);
    Mlp net({74, h, h, 1}, Head::Linear);
    net.init(rng, 3e-3f);
    MlpWork w;
    Adam opt;
    opt.init(net.num_params(), 1e-3f);
    GramInfluence inf;
    Eigen::VectorXf u;
    const Eigen::MatrixXf x = test::random_matrix(rng, 74, 256);
    auto step = [&] {
      net.prepare(w, 256);
      w.input() = x;
      net.forward(w);
      w.output_grad().setOnes();
      net.backprop(w, true);
      inf.build(net, w, 256, 0.1);
      inf.in_reference(u);
      net.zero_grads();
      net.accumulate_grads(w);
      clip_grad_norm(net, 40.0f);
      opt.step(net.params(), net.grads());
    };
    step();
    test::AllocCount c;
    step();
    step();
    EXPECT_EQ(c.count(), 0) << "hidden " << h;
  }
}

}  // namespace
}  // namespace usc
