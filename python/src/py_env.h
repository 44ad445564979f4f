#pragma once
// One env as seen from Python (usc_testbed.Env): Safety-Gymnasium's reset/step tuples with numpy
// observations, a closed state, and the checks the C++ Env leaves to its callers (finite actions).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "usc/envs.h"

namespace usc {
class CarEnv;
}

namespace usc::py {

namespace pyb = pybind11;

class PyEnv {
 public:
  PyEnv(const std::string& id, const pyb::dict& overrides);

  pyb::tuple reset(const pyb::object& seed, const pyb::object& options);
  pyb::tuple step(pyb::handle action);
  void close() { closed_ = true; }
  bool closed() const { return closed_; }
  bool needs_reset() const { return needs_reset_; }

  const EnvSpec& spec() const { return env_->spec(); }
  pyb::dict spec_dict() const;
  bool is_car() const { return car_ != nullptr; }

  // Car levels only (RuntimeError otherwise, or before the first reset).
  pyb::array render(int size, const std::string& title) const;
  pyb::array_t<double> observe_at(double x, double y, double yaw) const;
  pyb::tuple car_pose() const;
  const CarEnv& car(const char* what) const;  // the reset car env, for the cost field

 private:
  void require_open(const char* what) const;   // also refuses while another thread is inside step/reset

  std::unique_ptr<Env> env_;
  CarEnv* car_ = nullptr;          // env_ when it is a car level
  bool closed_ = false;
  bool needs_reset_ = true;
  bool ever_reset_ = false;
  // Set (under the GIL) while reset or step runs with the GIL released: a second Python thread using
  // the same env meanwhile gets a RuntimeError instead of a data race in C++.
  mutable bool busy_ = false;
  Eigen::VectorXd action_;         // the step's action, copied before the GIL is released
};

// info dicts: every cost part by name, cost_sum, goal_met, the car pose (car levels), is_success
// (MuJoCo tasks), and the episode's return, cost and length on the step that ends it.
pyb::dict info_dict(const Info& info, const CarEnv* car);

void bind_env(pyb::module_& m);

}  // namespace usc::py
