// Makes CarGoal1 through the installed public header, runs the random rollout `usc rollout --env CarGoal1
// --seed 3 --steps 700` runs, and prints its trajectory hash (tests/package/run.cmake compares the two).
#include <cstdio>

#include "usc/usc.h"

int main() {
  auto env = usc::make_env("CarGoal1");
  usc::RolloutOptions o;
  o.seed = 3;
  o.steps = 700;
  const usc::RolloutSummary s = usc::run_rollout(*env, o);
  std::printf("%s\n", s.hash.c_str());
  return 0;
}
