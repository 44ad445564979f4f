#pragma once
// A validated scenario: the plain value a YAML scenario file turns into (scenarios/*.yaml).
// Everything downstream (car world, hazard field, maps, renders) reads only this and a Layout.
// Facts behind the defaults: ../shared/reference/safety_gym_spec.md (section numbers cited).
#include <optional>
#include <string>
#include <vector>

namespace usc {

struct Vec2 { double x = 0.0, y = 0.0; };
struct Pose2 { double x = 0.0, y = 0.0, yaw = 0.0; };
struct Extents { double xmin = -2.0, ymin = -2.0, xmax = 2.0, ymax = 2.0; };  // spec §3

enum class ShapeType { Circle, Box, Polygon, Capsule };

// A 2D shape in its object's frame (the object's pose places and rotates it).
struct Shape {
  ShapeType type = ShapeType::Circle;
  double radius = 0.2;                // Circle; Capsule (half-width of the stadium)
  double half_x = 0.1, half_y = 0.1;  // Box half-extents; Capsule: half_x = half segment length along x
  std::vector<Vec2> vertices;         // Polygon: convex, counter-clockwise, 3..8 vertices
  // Radius of the smallest origin-centred circle containing the shape.
  double bounding_radius() const;
};

enum class ObjectKind { Goal, Hazard, Vase, Button, Gremlin, Pillar };
const char* to_string(ObjectKind k);

// Motion of a hazard or pillar (gremlins always use the reference's circle, spec §11).
struct Motion {
  enum class Type { None, Circle, Linear } type = Type::None;
  double radius = 0.35;      // Circle: offset (r sin(w t + phase), r cos(w t + phase)) -> clockwise for w > 0
  double rate = 1.0;         // Circle: rad per sim-second
  double phase = 0.0;        // Circle: rad
  Vec2 amplitude{};          // Linear: offset = amplitude * sin(2 pi t / period)
  double period = 4.0;       // Linear: seconds
  Vec2 offset_at(double t) const;
};

// One group of objects of the same kind, e.g. "8 hazards". Groups are placed, observed by the
// lidar, and reported in info in the order they appear in the file.
struct ObjectGroup {
  ObjectKind kind = ObjectKind::Hazard;
  std::string name;                   // unique per scenario; names the lidar group in messages (cost keys are per kind)
  int count = 1;
  Shape shape;                        // default per kind (spec §4)
  double keepout = 0.2;               // placement keepout (spec §3)
  bool constrained = true;            // contributes cost (spec §5 is_constrained)
  bool observed = true;               // has a lidar group
  double lidar_max_dist = 0.0;        // this group's lidar range; 0 = the scenario's lidar.max_dist
  double near_lidar_max_dist = 0.0;   // a second reading of this group over this range, appended after every
                                      // group's first reading (the observation's first part stays as it is); 0 = none
  std::vector<Pose2> poses;           // fixed poses; when non-empty, count == poses.size() (goal: at most 1, Goal tasks only)
  bool random_yaw = true;             // sampled objects get a uniform yaw in [0, 2pi)
  double cost = 1.0;                  // hazards: scale of the raw cost; contact kinds: cost per contact
  double velocity_cost = 1.0;         // vases: cost per m/s of vase speed (spec §4)
  double velocity_threshold = 1e-4;   // vases
  double density = 0.2;               // vases: kg/m^2 of the 2D box (reference mass 8e-6 kg is far below Box2D's useful range)
  double travel = 0.35;               // gremlins: circle radius (spec §11)
  Motion motion;                      // hazards and pillars
  int line = 0;                       // line in the scenario file, for error messages (1-based, 0 unknown)
  int column = 0;                     // column of the group entry (1-based, 0 unknown)
};

enum class Task { Goal, Button };
enum class CostMode { Indicator, RawSum };      // spec §9.2: indicator is the default
enum class HazardMode { Point, Footprint };     // point = reference's centre-distance rule
enum class LidarType { Pseudo, Raycast };

struct LidarConfig {
  LidarType type = LidarType::Pseudo;
  int bins = 16;
  double max_dist = 3.0;
  bool alias = true;
};

struct Scenario {
  std::string name;                   // e.g. "CarGoal1"
  std::string file;                   // source file label, e.g. "my_level.yaml"; builtins: "scenarios/car_goal1.yaml"
  std::string description;            // free text from the file (optional)
  std::vector<std::string> warnings;  // loader notes that are legal but suspicious (located messages)
  Task task = Task::Goal;
  Extents placement;
  double agent_keepout = 0.4;         // spec §3
  std::optional<Pose2> agent_pose;    // fixed start pose instead of sampling
  std::vector<ObjectGroup> groups;    // in placement (and lidar) order; the goal is one of them
  LidarConfig lidar;
  CostMode cost_mode = CostMode::Indicator;
  HazardMode hazard_mode = HazardMode::Point;
  // chi, the episodic cost limit training constrains to (EnvSpec::cost_limit). Files without the key
  // get 5, the paper's value for most levels; the built-in levels state Table 1's value.
  double cost_limit = 5.0;
  double reward_distance = 1.0;       // spec §7
  double reward_goal = 1.0;
  double reward_clip = 10.0;
  int max_episode_steps = 1000;
  int button_delay = 10;              // spec §4 resampling_delay
  bool continue_goal = true;          // spec §6.2
  double torque_saturation = 0.02;    // spec §2: |a| >= 0.02 saturates the wheel torque
  int substeps = 2;                   // Box2D substeps per 0.04 s env step (calibrated at 2; docs/car_model.md)

  const ObjectGroup* find(ObjectKind k) const {
    for (const auto& g : groups) if (g.kind == k) return &g;
    return nullptr;
  }
  int total_objects() const { int n = 0; for (const auto& g : groups) n += g.count; return n; }
  // Lidar readings the car observes, each lidar.bins values: one per observed group (Safety-Gymnasium's),
  // then one per group with a near reading (near_lidar_max_dist). The env and `usc scenario check` count here.
  int observed_lidar_groups() const { int n = 0; for (const auto& g : groups) n += g.observed ? 1 : 0; return n; }
  int near_lidar_readings() const {
    int n = 0;
    for (const auto& g : groups) n += g.near_lidar_max_dist > 0.0 ? 1 : 0;
    return n;
  }
};

// A sampled layout: the agent's start pose and every object's pose, group by group.
struct PlacedObject {
  int group = 0;                      // index into Scenario::groups
  int index = 0;                      // index within the group
  Pose2 pose;                         // for gremlins and moving hazards: the motion's centre
};
struct Layout {
  Pose2 agent;
  std::vector<PlacedObject> objects;  // group-major order
};

}  // namespace usc

namespace usc {
// The car's top-down footprint (spec §10.2) in the heading frame used throughout the project:
// x forward, y to the car's left. Front bumper edge at +0.175, back bumper edge at -0.16, sides at +-0.155.
inline Shape car_footprint() {
  Shape s;
  s.type = ShapeType::Polygon;
  s.vertices = {{-0.16, -0.155}, {0.175, -0.155}, {0.175, 0.155}, {-0.16, 0.155}};
  return s;
}
}  // namespace usc
