// agent.cost_nstep's runs of paid cost (ReplayBuffer::cost_run) against a brute force kept beside the
// buffer: episodes of random lengths, cut by terminals and by time limits, in a buffer that wraps.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "agents/replay_buffer.h"
#include "common/rng.h"

namespace usc {
namespace {

// What the trainer stores, step by step, and what the brute force needs to know of each step.
struct StepLog {
  int episode;
  float cost;
  bool terminal;
};

struct Filled {
  ReplayBuffer buf;
  std::vector<StepLog> log;   // every step stored, oldest first (the buffer holds the last capacity)
};

Filled fill(int capacity, int steps, uint64_t seed) {
  Filled f;
  f.buf.init(3, 1, capacity);
  Rng rng(seed);
  float o[3], o2[3], a[1] = {0.0f};
  int episode = 0, left = 0;
  for (int t = 0; t < steps; ++t) {
    if (left == 0) {   // a new episode: a fresh start state
      ++episode;
      left = 1 + static_cast<int>(rng.below(12));
      for (auto& v : o) v = static_cast<float>(rng.uniform(-1, 1));
    }
    for (auto& v : o2) v = static_cast<float>(rng.uniform(-1, 1));
    --left;
    const bool terminal = left == 0 && rng.uniform(0, 1) < 0.5;   // else a time-limit cut
    const float c = rng.uniform(0, 1) < 0.4 ? static_cast<float>(rng.below(3)) : 0.0f;
    f.buf.add(o, a, 0.0f, c, o2, terminal);
    f.log.push_back({episode, c, terminal});
    for (int i = 0; i < 3; ++i) o[i] = o2[i];
  }
  return f;
}

// The expected run from the step at log index `first`: its length, discounted cost and bootstrap weight.
void brute_force(const Filled& f, int first, int n, float gamma, double* sum, double* discount, int* length) {
  double s = 0.0, g = 1.0;
  int k = 0, t = first;
  for (;; ++k, ++t) {
    s += g * f.log[t].cost;
    g *= gamma;
    const bool last_stored = t + 1 == static_cast<int>(f.log.size());
    if (k + 1 >= n || f.log[t].terminal || last_stored || f.log[t + 1].episode != f.log[t].episode) break;
  }
  *sum = s;
  *discount = f.log[t].terminal ? 0.0 : g;
  *length = k + 1;
}

TEST(CostRuns, EachRunSumsThePaidCostAlongItsEpisodeAndStopsAtItsEnd) {
  const int capacity = 97, steps = 331;   // wraps three times; the oldest stored step is mid-episode
  const Filled f = fill(capacity, steps, 11);
  const float gamma = 0.9f;
  int long_runs = 0, cut_by_end = 0;
  for (int n : {1, 3, 20}) {
    for (int age = 0; age < capacity; ++age) {
      const int t = steps - 1 - age;                                  // its place in the log
      const int col = (f.buf.head() - 1 - age + 2 * capacity) % capacity;   // and in the buffer
      float sum = -1.0f, discount = -1.0f;
      const int last = f.buf.cost_run(col, n, gamma, &sum, &discount);
      double want_sum, want_discount;
      int length;
      brute_force(f, t, n, gamma, &want_sum, &want_discount, &length);
      EXPECT_NEAR(sum, want_sum, 1e-5) << "n " << n << " age " << age;
      EXPECT_NEAR(discount, want_discount, 1e-6) << "n " << n << " age " << age;
      EXPECT_EQ(last, (col + length - 1) % capacity) << "n " << n << " age " << age;
      if (n == 20 && length > 3) ++long_runs;
      if (n == 20 && length < 20) ++cut_by_end;
    }
  }
  EXPECT_GT(long_runs, 10);    // the runs do go along episodes
  EXPECT_GT(cut_by_end, 50);   // and the episode ends cut them
}

TEST(CostRuns, RestoreRebuildsTheEpisodeLinksFromTheStorage) {
  const Filled f = fill(50, 130, 12);
  ReplayBuffer copy;
  copy.init(3, 1, 50);
  copy.obs = f.buf.obs;
  copy.act = f.buf.act;
  copy.next_obs = f.buf.next_obs;
  copy.rew = f.buf.rew;
  copy.cost = f.buf.cost;
  copy.done = f.buf.done;
  copy.restore(f.buf.size(), f.buf.head());
  int links = 0;
  for (int j = 0; j < 50; ++j) {
    EXPECT_EQ(copy.continues(j), f.buf.continues(j)) << "column " << j;
    links += f.buf.continues(j) ? 1 : 0;
  }
  EXPECT_GT(links, 20);
  EXPECT_FALSE(copy.continues((f.buf.head() + 49) % 50));   // the newest step continues nowhere yet
}

}  // namespace
}  // namespace usc
