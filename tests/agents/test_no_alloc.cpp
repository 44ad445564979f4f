// Hot paths allocate nothing after warm-up. Global operator new is replaced here (for the whole test
// program) and malloc is wrapped too, so Eigen's internal GEMM blocking buffers would be caught as well.
// Under AddressSanitizer the count comes from the sanitizer's allocation hook instead.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "agents/actor_critic_agent.h"
#include "agents/nn/adam.h"
#include "agents/nn/influence.h"
#include "agents/nn/mlp.h"
#include "tests/alloc_counter.h"
#include "tests/agents/fd_check.h"

#if defined(__SANITIZE_ADDRESS__)
#define USC_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define USC_TEST_UNDER_ASAN 1
#endif
#endif

namespace usc::test {
std::atomic<long> g_allocs{0};
std::atomic<bool> g_counting{false};
}  // namespace usc::test

static inline void note_alloc() {
  if (usc::test::g_counting.load(std::memory_order_relaxed)) usc::test::g_allocs.fetch_add(1);
}

#if defined(USC_TEST_UNDER_ASAN)
// ASan owns malloc (replacing it crashes the sanitizer's start-up, finding F7), but its allocator
// calls this weak hook on every allocation, operator new and Eigen's aligned buffers included.
// (__sanitizer_install_malloc_and_free_hooks returns 0 in GCC 12's runtime: not installed.)
extern "C" void __sanitizer_malloc_hook(const volatile void*, size_t) { note_alloc(); }
#else
extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);
extern "C" void* __libc_memalign(size_t, size_t);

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
#endif

namespace usc {
namespace {

// The compiler may drop an allocation whose pointer is never used; storing it here keeps it.
void* volatile g_sink = nullptr;

TEST(NoAlloc, CounterSeesAllocations) {
  long n = 0;
  {
    test::AllocCount c;
    auto* v = new std::vector<int>(100);
    g_sink = v;
    g_sink = v->data();
    void* m = std::malloc(64);
    g_sink = m;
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

struct AgentCase {
  Algo algo;
  int hidden;
  const char* reference;
  const char* noise;
  const char* refine_pool = "replay";
  bool obs_normalize = false;
  bool twin = false;
  int cost_nstep = 1;
};

TEST(NoAlloc, WarmAgentUpdateAndActAllocateNothing) {
  const AgentCase cases[] = {{Algo::DDPG, 64, "batch", "gaussian"}, {Algo::SC, 64, "batch", "ou"},
                             {Algo::CSC, 64, "batch", "gaussian"},  {Algo::USC_NR, 64, "batch", "gaussian"},
                             {Algo::USC, 64, "batch", "gaussian"},  {Algo::USC, 64, "replay", "gaussian"},
                             {Algo::SC, 256, "batch", "gaussian"},  {Algo::USC, 256, "batch", "gaussian"},
                             {Algo::USC, 64, "batch", "gaussian", "batch"},
                             {Algo::CSC, 64, "batch", "gaussian", "replay", true},
                             {Algo::USC, 64, "replay", "gaussian", "replay", true},
                             {Algo::SC, 64, "batch", "gaussian", "replay", true, true},
                             {Algo::SC, 64, "batch", "gaussian", "replay", true, false, 20}};
  for (const auto& k : cases) {
    AgentConfig cfg;   // the production shape: obs 72, act 2, batch 256
    cfg.algo = k.algo;
    cfg.actor_hidden = cfg.critic_hidden = {k.hidden, k.hidden};
    cfg.usc_reference = k.reference;
    cfg.noise = k.noise;
    cfg.usc_refine_pool = k.refine_pool;
    cfg.obs_normalize = k.obs_normalize;
    cfg.twin_reward_critic = k.twin;
    cfg.cost_nstep = k.cost_nstep;
    cfg.replay_capacity = 2000;
    cfg.csc_epsilon_rule = "fixed";
    cfg.csc_epsilon = -1.0;   // the filter always runs to its fallback: the longest act() path
    ActorCriticAgent agent(cfg, 3);
    Rng rng(4);
    std::vector<float> o(72), o2(72), a(2);
    for (int t = 0; t < 600; ++t) {   // episodes of 50 steps, chained (o = the last o2): cost runs are long
      if (t % 50 == 0) for (auto& v : o) v = static_cast<float>(rng.uniform(-1, 1));
      else o = o2;
      for (auto& v : o2) v = static_cast<float>(rng.uniform(-1, 1));
      agent.random_action(a.data());
      agent.store(o.data(), a.data(), 0.1f, t % 7 == 0 ? 1.0f : 0.0f, o2.data(), t % 50 == 49);
    }
    agent.update();
    agent.act(o.data(), true, a.data());
    test::AllocCount c;
    for (int i = 0; i < 2; ++i) {
      agent.begin_episode();
      agent.act(o.data(), true, a.data());
      agent.act(o.data(), false, a.data());
      agent.store(o.data(), a.data(), 0.0f, 0.0f, o2.data(), false);
      agent.update();
      agent.end_episode(3.0);
    }
    EXPECT_EQ(c.count(), 0) << to_string(k.algo) << " hidden " << k.hidden << " reference " << k.reference
                             << " refine pool " << k.refine_pool << " obs_normalize " << k.obs_normalize
                             << " twin " << k.twin << " cost_nstep " << k.cost_nstep;
  }
}

}  // namespace
}  // namespace usc
