#pragma once
// One fuzz input for the scenario loader: parse_scenario, then sample_layout on an accepted
// scenario. Either it loads (and then places, or fails placement with a located UscError) or it is
// rejected with one UscError line naming the file. Shared by fuzz_scenario.cpp and the regression test.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/hash.h"
#include "common/rng.h"
#include "fuzz/fuzz_check.h"
#include "scenarios/placement.h"
#include "scenarios/scenario_loader.h"

namespace usc::fuzz {

inline void scenario_input(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string label = "fuzz.yaml";
  expect_clean(label, [&] {
    const Scenario s = parse_scenario(text, label);
    if (s.groups.empty()) fail("accepted without object groups", "");
    for (const auto& w : s.warnings)
      if (w.empty() || w.find('\n') != std::string::npos) fail("bad warning", w);
    // Seed the placement from the input, so the same input always places the same way.
    Hasher h;
    h.bytes(data, size);
    Rng rng(h.value(), 0);
    PlacementStats stats;
    expect_clean(label, [&] { (void)sample_layout(s, rng, &stats); });
  });
}

}  // namespace usc::fuzz
