#pragma once
// The Gymnasium / Safety-Gymnasium style environment interface (DESIGN.md "Env API").
// reset(seed) -> observation + info; step(action) -> observation, reward, cost, terminated,
// truncated, info. Results live in buffers owned by the env (no allocation per step); a
// returned reference is valid until the next reset() or step() call on the same env.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace usc {

class CarEnv;   // testbed/car/car_env.h: a car level, with its scenario, layout and poses

struct BoxSpace {
  std::vector<int> shape;           // e.g. {72}
  Eigen::VectorXd low, high;        // per dimension; +-inf allowed
  int size() const { return static_cast<int>(low.size()); }
};

struct EnvSpec {
  std::string id;                   // "CarGoal1", "HalfCheetahVelocity", or a scenario path
  BoxSpace observation_space;
  BoxSpace action_space;
  int max_episode_steps = 1000;
  double dt = 0.04;                 // seconds per env step
  double cost_limit = 0.0;          // chi, the episodic cost limit: the scenario file's or the MuJoCo task's
};

// Typed info with fixed keys. Cost parts use static names ("cost_hazards", ...).
struct Info {
  static constexpr int kMaxParts = 12;
  std::array<const char*, kMaxParts> part_names{};
  std::array<double, kMaxParts> part_values{};
  int n_parts = 0;
  double cost_sum = 0.0;            // sum of the raw cost parts (before any indicator)
  bool goal_met = false;
  bool cost_exception = false;      // the simulation became unstable (episode truncated)
  double is_success = 0.0;          // tasks with a success notion (FetchReach)
  // Set on the step that ends an episode (terminated or truncated).
  bool episode_done = false;
  double episode_return = 0.0;
  double episode_cost = 0.0;
  int episode_length = 0;

  void clear_step() { n_parts = 0; cost_sum = 0.0; goal_met = false; cost_exception = false;
                      is_success = 0.0; episode_done = false; }
  void add_part(const char* name, double value) {
    part_names[n_parts] = name; part_values[n_parts] = value; ++n_parts; cost_sum += value; }
  // Value of a cost part by name; nullopt when the env does not report it.
  std::optional<double> part(std::string_view name) const {
    for (int i = 0; i < n_parts; ++i) if (name == part_names[i]) return part_values[i];
    return std::nullopt;
  }
};

struct ResetResult {
  Eigen::VectorXd obs;
  Info info;
};

struct StepResult {
  Eigen::VectorXd obs;
  double reward = 0.0;
  double cost = 0.0;
  bool terminated = false;
  bool truncated = false;
  Info info;
};

// Running return and cost of the current episode. add() folds in one step; on the step that ends
// the episode (terminated or truncated) it fills info's episode fields and returns true.
struct EpisodeTally {
  double ret = 0.0, cost = 0.0;
  void reset() { ret = cost = 0.0; }
  bool add(StepResult& r, int length) {
    ret += r.reward;
    cost += r.cost;
    if (!(r.terminated || r.truncated)) return false;
    r.info.episode_done = true;
    r.info.episode_return = ret;
    r.info.episode_cost = cost;
    r.info.episode_length = length;
    return true;
  }
};

class Env {
 public:
  virtual ~Env() = default;
  virtual const EnvSpec& spec() const = 0;
  // An integer seed re-creates the env RNG; nullopt continues the current stream (Gymnasium rule).
  virtual const ResetResult& reset(std::optional<uint64_t> seed = std::nullopt) = 0;
  // The action is clipped to the action box. Throws UscError if step() comes before reset()
  // or the action has the wrong size.
  virtual const StepResult& step(const Eigen::Ref<const Eigen::VectorXd>& action) = 0;
  // A capability instead of a downcast: the car level behind this env (its scenario, layout, poses and
  // hazard field, for cost maps, pictures, videos and planners), or nullptr for an env without a layout.
  virtual CarEnv* car_env() { return nullptr; }
  virtual const CarEnv* car_env() const { return nullptr; }
};

}  // namespace usc
