// usc_testbed._core.Env: the C++ side of usc_testbed.Env (env.py adds the spaces, spec and render
// settings in Python; reset and step stay C++ calls with nothing in between).
#include "py_env.h"

namespace usc::py {

void bind_env(pyb::module_& m) {
  using namespace pybind11::literals;
  pyb::class_<PyEnv>(m, "Env", "One env (Safety-Gymnasium conventions); made by usc_testbed.make()")
      .def(pyb::init<const std::string&, const pyb::dict&>(), "id"_a, "overrides"_a = pyb::dict())
      .def("reset", &PyEnv::reset, "seed"_a = pyb::none(), "options"_a = pyb::none(),
           "reset(seed=None, options=None) -> (obs, info). An int seed re-seeds the env; None continues its stream.")
      .def("step", &PyEnv::step, "action"_a,
           "step(action) -> (obs, reward, cost, terminated, truncated, info)")
      .def("close", &PyEnv::close, "Closes the env; later calls raise RuntimeError.")
      .def_property_readonly("closed", &PyEnv::closed)
      .def_property_readonly("needs_reset", &PyEnv::needs_reset,
                             "True before the first reset() and after a step that ended the episode")
      .def_property_readonly("is_car", &PyEnv::is_car)
      .def("_spec_dict", &PyEnv::spec_dict)
      .def("_render", &PyEnv::render, "size"_a, "title"_a)
      .def("observe_at", &PyEnv::observe_at, "x"_a, "y"_a, "yaw"_a = 0.0,
           "The observation the car would see at pose (x, y, yaw) with zero velocity in the current world "
           "(car levels; used to probe a learned critic).")
      .def_property_readonly("car_pose", &PyEnv::car_pose, "(x, y, yaw) of the car (car levels)");
}

}  // namespace usc::py
