#pragma once
// One colour per agent in every picture (learning curves, the reward-cost trade-off): the five
// agents have fixed colours, anything else (a variant) takes the next of a few extra ones.
#include <string>

#include "metrics/colormap.h"

namespace usc {

Rgb agent_colour(const std::string& agent, int fallback_index);
bool agent_colour_is_fixed(const std::string& agent);   // one of the five agents

}  // namespace usc
