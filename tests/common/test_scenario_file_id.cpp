// Tests common/scenario_file_id.{h,cpp}: which env ids name a scenario file.
#include <gtest/gtest.h>

#include "common/scenario_file_id.h"

namespace usc {
namespace {

TEST(ScenarioFileId, YamlAndYmlFilesAndPathsAreFilesBuiltInIdsAreNot) {
  EXPECT_TRUE(is_scenario_file_id("level.yaml"));
  EXPECT_TRUE(is_scenario_file_id("level.yml"));
  EXPECT_TRUE(is_scenario_file_id("configs/scenarios/car_goal1_near_lidar1.yaml"));
  EXPECT_TRUE(is_scenario_file_id("levels/no_suffix"));  // a path, whatever its name
  EXPECT_FALSE(is_scenario_file_id("CarGoal1"));
  EXPECT_FALSE(is_scenario_file_id("FetchReachSafe"));
  EXPECT_FALSE(is_scenario_file_id("yaml"));
  EXPECT_FALSE(is_scenario_file_id("level.yaml.bak"));
  EXPECT_FALSE(is_scenario_file_id(""));
}

}  // namespace
}  // namespace usc
