// libFuzzer target: the scenario loader, then the layout sampler on every accepted scenario
// (fuzz/scenario_harness.h). Build and run with scripts/fuzz.sh.
#include <atomic>
#include <cstdio>
#include <cstdlib>

#include "fuzz/scenario_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool report = [] {
    std::atexit([] {
      if (long n = usc::fuzz::tolerated_count()) std::fprintf(stderr, "fuzz: %ld multi-line messages tolerated\n", n);
    });
    return true;
  }();
  (void)report;
  usc::fuzz::scenario_input(data, size);
  return 0;
}
