#include "testbed/mujoco/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <mutex>

namespace usc {
namespace {

thread_local std::string t_last_warning;

// Called by mju_error from inside MuJoCo's C code. MuJoCo's own model compiler relies on the same
// pattern (a throwing handler, unwound through the engine's C frames), so this is safe on this
// build. The mjData of an aborted call may hold a half-finished stack: callers reset it.
[[noreturn]] void throw_mujoco_error(const char* msg) {
  throw MujocoError(std::string("MuJoCo error: ") + (msg ? msg : "(no message)"));
}

void keep_mujoco_warning(const char* msg) { t_last_warning = msg ? msg : ""; }

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_mujoco_error;
    mju_user_warning = keep_mujoco_warning;
  });
}

const std::string& mujoco_last_warning() { return t_last_warning; }

}  // namespace usc
