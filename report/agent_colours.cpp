#include "report/agent_colours.h"

#include <map>

namespace usc {

namespace {
const std::map<std::string, Rgb>& fixed_colours() {
  static const std::map<std::string, Rgb> fixed = {
      {"ddpg", {0.45, 0.45, 0.45}}, {"sc", {0.12, 0.47, 0.71}}, {"csc", {1.00, 0.50, 0.05}},
      {"usc-nr", {0.58, 0.40, 0.74}}, {"usc", {0.17, 0.63, 0.17}}};
  return fixed;
}
}  // namespace

bool agent_colour_is_fixed(const std::string& agent) { return fixed_colours().count(agent) > 0; }

Rgb agent_colour(const std::string& agent, int fallback_index) {
  auto it = fixed_colours().find(agent);
  if (it != fixed_colours().end()) return it->second;
  // Eight extra colours (the rest of matplotlib's tab10 and two darker ones) before any repeats, ordered
  // so that neighbours differ most: a grid's first two variants (often two rows of one agent) get red and cyan.
  static const Rgb extra[] = {{0.84, 0.15, 0.16}, {0.09, 0.75, 0.81}, {0.74, 0.74, 0.13}, {0.10, 0.20, 0.55},
                              {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.00, 0.45, 0.40}, {0.55, 0.10, 0.35}};
  constexpr int n = static_cast<int>(sizeof(extra) / sizeof(extra[0]));
  return extra[fallback_index % n];
}

}  // namespace usc
