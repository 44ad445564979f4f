#pragma once
// What a picture shows besides the map: every object of a layout (or of an env's current world)
// with its shape and pose, the goal and the car. Built from a Scenario + Layout (at sim time 0)
// or from a reset CarEnv (its current poses).
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace usc {

class CarEnv;

struct SceneObject {
  ObjectKind kind = ObjectKind::Hazard;
  int group = 0, index = 0;
  Pose2 pose;          // current pose
  Vec2 centre;         // motion centre (gremlins, moving hazards/pillars); = pose otherwise
  Shape shape;
  bool constrained = true;
  bool moving = false;
  double travel = 0.0; // gremlins: circle radius
};

struct Scene {
  std::string name;
  Extents placement;
  std::vector<SceneObject> objects;
  Pose2 agent;
  bool show_agent = true;
  std::optional<Vec2> goal;   // the active goal
  double goal_radius = 0.3;
  int goal_button = -1;       // Button tasks: index of the goal button within its group
};

Scene scene_from_layout(const Scenario& scenario, const Layout& layout);
Scene scene_from_env(const CarEnv& env);

}  // namespace usc
