// VectorEnv equals stepping the same envs one by one, in every autoreset mode and for any
// thread count.
#include <gtest/gtest.h>

#include "common/error.h"
#include "common/hash.h"
#include "common/rng.h"
#include "testbed/mujoco/fetch_reach_env.h"
#include "testbed/mujoco/half_cheetah_env.h"
#include "testbed/core/vector_env.h"


namespace usc {
namespace {

// Actions for step t, env i, from one seeded stream shared by both runs.
Eigen::MatrixXd actions_for(Rng& rng, int act_dim, int n) {
  Eigen::MatrixXd a(act_dim, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < act_dim; ++k) a(k, i) = rng.uniform(-1.2, 1.2);
  return a;
}

template <class E>
VectorEnv::Factory factory() {
  return [](int) { return std::make_unique<E>(); };
}

// Reference: n envs stepped sequentially, SameStep autoreset emulated by hand.
template <class E>
void check_same_step(int n, int threads, int steps, uint64_t seed) {
  VectorEnv venv(n, factory<E>(), threads, AutoReset::SameStep);
  std::vector<std::unique_ptr<E>> seq;
  for (int i = 0; i < n; ++i) seq.push_back(std::make_unique<E>());
  venv.reset(seed);
  for (int i = 0; i < n; ++i) ASSERT_EQ(venv.observations().col(i), seq[i]->reset(seed + i).obs);
  Rng rng(seed, 1234);
  const int act_dim = venv.spec().action_space.size();
  int dones = 0;
  for (int t = 0; t < steps; ++t) {
    const Eigen::MatrixXd a = actions_for(rng, act_dim, n);
    venv.step(a);
    for (int i = 0; i < n; ++i) {
      const StepResult& r = seq[i]->step(a.col(i));
      ASSERT_EQ(venv.rewards()[i], r.reward) << "t " << t << " env " << i;
      ASSERT_EQ(venv.costs()[i], r.cost);
      ASSERT_EQ(venv.terminated()[i], r.terminated);
      ASSERT_EQ(venv.truncated()[i], r.truncated);
      ASSERT_EQ(venv.infos()[i].episode_done, r.info.episode_done);
      ASSERT_EQ(venv.infos()[i].episode_return, r.info.episode_return);
      ASSERT_EQ(venv.infos()[i].is_success, r.info.is_success);
      if (r.terminated || r.truncated) {
        ++dones;
        ASSERT_EQ(venv.final_observations().col(i), r.obs);
        ASSERT_EQ(venv.observations().col(i), seq[i]->reset().obs);   // seed nullopt: stream continues
      } else {
        ASSERT_EQ(venv.observations().col(i), r.obs);
      }
    }
  }
  if (steps > E().spec().max_episode_steps) {
    EXPECT_GT(dones, 0);
  }
}

TEST(VectorEnv, FetchReachEqualsSequentialWithAutoreset) {
  check_same_step<FetchReachEnv>(3, 2, 120, 17);   // 50-step episodes: two autoresets per env
}

TEST(VectorEnv, HalfCheetahEqualsSequential) { check_same_step<HalfCheetahEnv>(3, 3, 60, 5); }

uint64_t vector_hash(int n, int threads, AutoReset mode, int steps) {
  VectorEnv venv(n, factory<FetchReachEnv>(), threads, mode);
  venv.reset(100);
  Rng rng(1, 2);
  Hasher h;
  for (int t = 0; t < steps; ++t) {
    venv.step(actions_for(rng, 4, n));
    h.range_f64(venv.observations().data(), venv.observations().data() + venv.observations().size());
    h.range_f64(venv.rewards().data(), venv.rewards().data() + n);
    h.range_f64(venv.costs().data(), venv.costs().data() + n);
    if (mode == AutoReset::Disabled)
      for (int i = 0; i < n; ++i)
        if (venv.truncated()[i]) venv.reset_env(i);
  }
  return h.value();
}

TEST(VectorEnv, ThreadCountDoesNotChangeResults) {
  const uint64_t one = vector_hash(4, 1, AutoReset::NextStep, 60);
  EXPECT_EQ(one, vector_hash(4, 2, AutoReset::NextStep, 60));
  EXPECT_EQ(one, vector_hash(4, 4, AutoReset::NextStep, 60));
  EXPECT_EQ(vector_hash(3, 1, AutoReset::Disabled, 60), vector_hash(3, 3, AutoReset::Disabled, 60));
}

TEST(VectorEnv, NextStepModeResetsOnTheFollowingCall) {
  VectorEnv venv(2, factory<FetchReachEnv>(), 2, AutoReset::NextStep);
  FetchReachEnv ref;
  venv.reset(3);
  ref.reset(3);
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(4, 2);
  for (int t = 1; t <= 50; ++t) {
    venv.step(zero);
    const StepResult& r = ref.step(zero.col(0));
    ASSERT_EQ(venv.observations().col(0), r.obs);
    ASSERT_EQ(venv.truncated()[0], t == 50);
  }
  venv.step(zero);   // resets instead of stepping
  EXPECT_EQ(venv.observations().col(0), ref.reset().obs);
  EXPECT_EQ(venv.rewards()[0], 0.0);
  EXPECT_FALSE(venv.truncated()[0]);
  EXPECT_FALSE(venv.infos()[0].episode_done);
  venv.step(zero);   // and steps normally again
  EXPECT_EQ(venv.observations().col(0), ref.step(zero.col(0)).obs);
}

TEST(VectorEnv, DisabledModeNeedsExplicitReset) {
  VectorEnv venv(2, factory<FetchReachEnv>(), 1, AutoReset::Disabled);
  venv.reset(0);
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(4, 2);
  for (int t = 0; t < 50; ++t) venv.step(zero);
  EXPECT_THROW(venv.step(zero), UscError);   // env 0 finished and was not reset
  venv.reset_env(0);
  venv.reset_env(1);
  EXPECT_NO_THROW(venv.step(zero));
}

// A toy env whose step fails for chosen indices.
class FailingEnv : public Env {
 public:
  explicit FailingEnv(int index, bool fails) : index_(index), fails_(fails) {
    spec_.id = "Failing";
    spec_.observation_space.shape = {1};
    spec_.observation_space.low = spec_.observation_space.high = Eigen::VectorXd::Zero(1);
    spec_.action_space = spec_.observation_space;
    reset_.obs = Eigen::VectorXd::Zero(1);
    step_.obs = Eigen::VectorXd::Zero(1);
  }
  const EnvSpec& spec() const override { return spec_; }
  const ResetResult& reset(std::optional<uint64_t>) override { return reset_; }
  const StepResult& step(const Eigen::Ref<const Eigen::VectorXd>&) override {
    if (fails_) throw UscError("env " + std::to_string(index_) + " failed");
    return step_;
  }

 private:
  int index_;
  bool fails_;
  EnvSpec spec_;
  ResetResult reset_;
  StepResult step_;
};

TEST(VectorEnv, RethrowsTheLowestFailingEnv) {
  VectorEnv venv(5, [](int i) { return std::make_unique<FailingEnv>(i, i == 2 || i == 3); }, 3);
  venv.reset(0);
  try {
    venv.step(Eigen::MatrixXd::Zero(1, 5));
    FAIL() << "no exception";
  } catch (const UscError& e) {
    EXPECT_STREQ(e.what(), "env 2 failed");
  }
  EXPECT_THROW(venv.step(Eigen::MatrixXd::Zero(2, 5)), UscError);   // wrong action shape
}

TEST(VectorEnv, RejectsBadConstruction) {
  EXPECT_THROW(VectorEnv(0, factory<HalfCheetahEnv>()), UscError);
  EXPECT_THROW(VectorEnv(2, [](int) { return std::unique_ptr<Env>(); }), UscError);
  EXPECT_THROW(VectorEnv(2, [](int i) -> std::unique_ptr<Env> {
                 if (i == 0) return std::make_unique<HalfCheetahEnv>();
                 return std::make_unique<FetchReachEnv>();
               }),
               UscError);
}

}  // namespace
}  // namespace usc
