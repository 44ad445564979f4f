#include "train/agent_colours.h"

#include <map>

namespace usc {

Rgb agent_colour(const std::string& agent, int fallback_index) {
  static const std::map<std::string, Rgb> fixed = {
      {"ddpg", {0.45, 0.45, 0.45}}, {"sc", {0.12, 0.47, 0.71}}, {"csc", {1.00, 0.50, 0.05}},
      {"usc-nr", {0.58, 0.40, 0.74}}, {"usc", {0.17, 0.63, 0.17}}};
  auto it = fixed.find(agent);
  if (it != fixed.end()) return it->second;
  static const Rgb extra[] = {{0.84, 0.15, 0.16}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.09, 0.75, 0.81}};
  return extra[fallback_index % 4];
}

}  // namespace usc
