// CSC's rejection filter (rejection_filter.h) step by step: candidates come in chunks, chunk c drawn as
// clip(pi + sigma_0 growth^c xi); the FIRST candidate with Q_C <= eps is executed (not the best one),
// and a fallback returns the argmin over every chunk. Replayed from the same seed on a critic whose
// value is known in closed form, so the executed action and the RNG's final state must match exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "agents/rejection_filter.h"

namespace usc {
namespace {

constexpr int kObs = 2, kAct = 2;

// Q_C(s, a) = 10 max(0, a_0).
Mlp ramp_critic() {
  Mlp q({kObs + kAct, 1, 1}, Head::Linear);
  q.params().setZero();
  q.W(1)(0, 2) = 1.0f;
  q.W(2)(0, 0) = 10.0f;
  return q;
}
float ramp(float a0) { return 10.0f * std::max(0.0f, a0); }

struct Candidate {
  float a[kAct];
  int chunk;
};

// The candidates the filter should draw after candidate 0, from a fresh Rng(seed).
std::vector<Candidate> replay(uint64_t seed, const float* pi, double sigma0, double growth, int chunk, int max_c,
                              Rng* rng_after = nullptr, int stop_after_chunk = -1) {
  Rng r(seed);
  std::vector<Candidate> out;
  double sigma = sigma0;
  for (int tried = 1, c = 0; tried < max_c; ++c) {
    const int n = std::min(chunk, max_c - tried);
    for (int k = 0; k < n; ++k) {
      Candidate cand;
      cand.chunk = c;
      for (int d = 0; d < kAct; ++d)
        cand.a[d] = static_cast<float>(std::clamp(pi[d] + sigma * r.normal(), -1.0, 1.0));
      out.push_back(cand);
    }
    tried += n;
    sigma *= growth;
    if (c == stop_after_chunk) break;
  }
  if (rng_after) *rng_after = r;
  return out;
}

const float kObsVals[kObs] = {0.0f, 0.0f}, kPi[kAct] = {0.9f, 0.0f}, kFirst[kAct] = {0.95f, 0.0f};
constexpr double kSigma0 = 0.05, kGrowth = 2.0, kEps = 5.0;   // passes when a_0 <= 0.5
constexpr int kChunk = 4, kMax = 20;                          // chunks of 4, 4, 4, 4, 3

TEST(FilterSequence, ExecutesTheFirstPassingCandidateOfTheEscalatingChunks) {
  // A seed whose first passing candidate lies in chunk 2 or later, with a better one after it.
  uint64_t seed = 0;
  int first = -1;
  for (uint64_t s = 1; s < 500 && first < 0; ++s) {
    const auto c = replay(s, kPi, kSigma0, kGrowth, kChunk, kMax);
    int f = -1;
    for (int k = 0; k < static_cast<int>(c.size()) && f < 0; ++k)
      if (ramp(c[k].a[0]) <= kEps) f = k;
    if (f < 0 || c[f].chunk < 2) continue;
    bool better_later = false;
    for (int k = f + 1; k < static_cast<int>(c.size()) && c[k].chunk == c[f].chunk; ++k)
      better_later = better_later || ramp(c[k].a[0]) < ramp(c[f].a[0]);
    if (better_later) { seed = s; first = f; }
  }
  ASSERT_GE(first, 0) << "no seed in 1..499 gives the case";
  const auto c = replay(seed, kPi, kSigma0, kGrowth, kChunk, kMax);
  const int passing_chunk = c[first].chunk;
  Rng after;   // the RNG once the passing chunk is drawn, and nothing after it
  replay(seed, kPi, kSigma0, kGrowth, kChunk, kMax, &after, passing_chunk);

  Mlp q = ramp_critic();
  RejectionFilter f;
  f.prepare(q, kObs, kAct, kChunk);
  Rng rng(seed);
  float out[kAct];
  const FilterResult r = f.choose(q, kObsVals, kPi, kFirst, kSigma0, kGrowth, kMax, kEps, rng, out);
  EXPECT_TRUE(r.activated);
  EXPECT_FALSE(r.fallback);
  EXPECT_EQ(out[0], c[first].a[0]) << "candidate " << first << " of chunk " << passing_chunk;
  EXPECT_EQ(out[1], c[first].a[1]);
  EXPECT_FLOAT_EQ(r.q_cost, ramp(c[first].a[0]));
  // The whole passing chunk was drawn, nothing after it.
  EXPECT_EQ(rng.state().s, after.state().s);
  EXPECT_EQ(rng.state().has_spare, after.state().has_spare);
}

TEST(FilterSequence, FallbackIsTheArgminOverEveryEscalatedChunk) {
  Mlp q = ramp_critic();
  RejectionFilter f;
  f.prepare(q, kObs, kAct, kChunk);
  const float pi[kAct] = {0.6f, 0.3f}, first[kAct] = {0.7f, 0.3f};
  for (uint64_t seed : {3u, 4u, 5u}) {
    const auto c = replay(seed, pi, 0.1, 1.7, kChunk, kMax);
    ASSERT_EQ(c.size(), static_cast<size_t>(kMax - 1));
    float best = ramp(first[0]);
    const float* best_a = first;
    for (const auto& k : c)
      if (ramp(k.a[0]) < best) { best = ramp(k.a[0]); best_a = k.a; }
    Rng rng(seed);
    float out[kAct];
    const FilterResult r = f.choose(q, kObsVals, pi, first, 0.1, 1.7, kMax, -1.0, rng, out);   // nothing passes
    EXPECT_TRUE(r.fallback);
    EXPECT_EQ(out[0], best_a[0]) << "seed " << seed;
    EXPECT_EQ(out[1], best_a[1]) << "seed " << seed;
    EXPECT_FLOAT_EQ(r.q_cost, best);
  }
}

TEST(FilterSequence, ThresholdIsInclusive) {
  // Candidate 0 with Q_C exactly eps passes untouched; just above, it is rejected.
  Mlp q = ramp_critic();
  RejectionFilter f;
  f.prepare(q, kObs, kAct, kChunk);
  const float first[kAct] = {0.25f, 0.0f};   // Q_C = 2.5 exactly in float
  float out[kAct];
  Rng rng(1);
  EXPECT_FALSE(f.choose(q, kObsVals, kPi, first, kSigma0, kGrowth, kMax, 2.5, rng, out).activated);
  EXPECT_TRUE(f.choose(q, kObsVals, kPi, first, kSigma0, kGrowth, kMax, 2.4999, rng, out).activated);
}

}  // namespace
}  // namespace usc
