// Safety-Gymnasium's ids name our levels: SafetyCarGoal1-v0 is CarGoal1 wherever an env id is taken, and
// SafetyHalfCheetahVelocity-v1 (the field benchmark's id) is HalfCheetahVelocity.
#include <gtest/gtest.h>

#include "common/error.h"
#include "testbed/registry.h"

namespace usc {
namespace {

TEST(RegistryAliases, SafetyGymnasiumIdsMakeTheSameLevels) {
  for (const auto& a : env_aliases()) {
    EXPECT_EQ(canonical_env_id(a.alias), a.id);
    EXPECT_EQ(is_car_env(a.alias), a.id != "HalfCheetahVelocity") << a.alias;
    auto env = make_env(a.alias);
    EXPECT_EQ(env->spec().id, a.id);
    EXPECT_EQ(env->spec().observation_space.size(), make_env(a.id)->spec().observation_space.size());
  }
  EXPECT_EQ(env_aliases().size(), 7u);
  EXPECT_EQ(canonical_env_id("SafetyCarButton2-v0"), "CarButton2");
  EXPECT_EQ(canonical_env_id("SafetyHalfCheetahVelocity-v1"), "HalfCheetahVelocity");
  EXPECT_EQ(env_spec("SafetyHalfCheetahVelocity-v1").id, "HalfCheetahVelocity");
}

TEST(RegistryAliases, OtherIdsAreLeftAlone) {
  for (const char* id : {"CarGoal1", "SafetyCarGoal3-v0", "SafetyCarGoal1-v1", "Safety-v0", "my/Safety.yaml",
                         "SafetyHalfCheetahVelocity-v0", "SafetyHalfCheetah-v1"})
    EXPECT_EQ(canonical_env_id(id), id);
  EXPECT_THROW(make_env("SafetyCarGoal3-v0"), UscError);
  EXPECT_FALSE(is_car_env("SafetyCarGoal3-v0"));
}

}  // namespace
}  // namespace usc
