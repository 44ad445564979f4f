#pragma once
// MuJoCo 2.2's default error handler prints, waits on stdin and calls exit(1), and its default
// warning handler appends to MUJOCO_LOG.TXT in the working directory. We replace both, once per
// process: an error becomes a C++ exception (MujocoError) thrown from inside the MuJoCo call,
// a warning is kept as the calling thread's last warning. Instability itself (NaN, huge values)
// is detected by the envs from mjData's warning counters, which MuJoCo raises in any case.
#include <string>

#include "common/error.h"

namespace usc {

class MujocoError : public UscError {
 public:
  explicit MujocoError(const std::string& msg) : UscError(msg) {}
};

// Installs the handlers (idempotent, thread-safe). Every function in testbed/mujoco that touches
// MuJoCo calls it first, so users never see the default handlers.
void install_mujoco_handlers();

// The last MuJoCo warning text seen by the calling thread ("" if none).
const std::string& mujoco_last_warning();

}  // namespace usc
