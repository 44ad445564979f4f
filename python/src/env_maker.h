#pragma once
// Env ids and keyword overrides -> envs, for usc_testbed.make() and VectorEnv. An id is what the
// registry takes (a built-in level, a MuJoCo task, a scenario file path). Overrides change a few
// scenario fields of a car level without writing a file; every value is checked here.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "usc/envs.h"

namespace usc::py {

// The env factory for `id` with `overrides` (a dict, possibly empty) checked and applied once:
// TypeError for an unknown key or a value of the wrong type, ValueError for a value out of range,
// usc_testbed.UscError (a ValueError) for an unknown id or a bad scenario file.
VectorEnv::Factory env_factory(const std::string& id, const pybind11::dict& overrides);

}  // namespace usc::py
