// usc_testbed._core: the compiled half of the usc_testbed package (python/usc_testbed/ is the other).
// Errors: bad user input the library rejects (unknown id, bad scenario file, bad run folder) is
// usc_testbed.UscError, a ValueError carrying the library's one-line file:line:field message; the
// bindings' own checks raise TypeError / ValueError / RuntimeError (arrays.h, py_env.h).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "usc/envs.h"

namespace usc::py {
namespace pyb = pybind11;
void bind_env(pyb::module_& m);
void bind_vector_env(pyb::module_& m);
void bind_cost_field(pyb::module_& m);
void bind_run_agent(pyb::module_& m);
}  // namespace usc::py

PYBIND11_MODULE(_core, m) {
  namespace pyb = pybind11;
  m.doc() = "usc-testbed envs, vector env, exact cost field and trained agents (use the usc_testbed package)";
  m.attr("__version__") = USC_VERSION;
  pyb::register_exception<usc::UscError>(m, "UscError", PyExc_ValueError);
  m.def("list_envs", [] {
    pyb::list out;
    for (const auto& e : usc::list_envs()) {
      pyb::dict d;
      d["id"] = e.id;
      d["family"] = e.family;
      d["obs_dim"] = e.obs_dim;
      d["act_dim"] = e.act_dim;
      d["max_episode_steps"] = e.max_episode_steps;
      d["cost_limit"] = e.cost_limit;
      out.append(d);
    }
    return out;
  });
  m.def("env_aliases", [] {  // Safety-Gymnasium's ids of our levels, as `usc list` shows them
    pyb::dict out;
    for (const auto& a : usc::env_aliases()) out[pyb::str(a.alias)] = a.id;
    return out;
  });
  usc::py::bind_env(m);
  usc::py::bind_vector_env(m);
  usc::py::bind_cost_field(m);
  usc::py::bind_run_agent(m);
}
