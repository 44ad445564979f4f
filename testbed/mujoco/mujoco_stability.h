#pragma once
// Detecting an unstable MuJoCo simulation. On a NaN or a value above 1e10 in qpos, qvel or qacc,
// MuJoCo 2.2 raises a warning counter and then silently resets the mjData to qpos0 (mj_checkPos /
// mj_checkVel / mj_checkAcc). Full contact or constraint buffers drop contacts silently. The envs
// compare these counters before and after each substep and end the episode (truncated,
// info.cost_exception) instead of continuing on a reset or corrupted state.
#include <mujoco/mujoco.h>

#include <cmath>

namespace usc {

inline int mujoco_instability_count(const mjData* d) {
  return d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
         d->warning[mjWARN_BADQACC].number + d->warning[mjWARN_CONTACTFULL].number +
         d->warning[mjWARN_CNSTRFULL].number;
}

inline bool all_finite(const double* x, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

}  // namespace usc
