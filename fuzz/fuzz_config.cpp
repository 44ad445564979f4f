// libFuzzer target: the training config parser and --set (fuzz/config_harness.h). Build and run
// with scripts/fuzz.sh.
#include "fuzz/config_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  usc::fuzz::config_input(data, size);
  return 0;
}
