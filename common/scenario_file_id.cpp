#include "common/scenario_file_id.h"

namespace usc {

bool is_scenario_file_id(const std::string& id) {
  auto ends = [&](const std::string& suffix) {
    return id.size() >= suffix.size() && id.compare(id.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends(".yaml") || ends(".yml") || id.find('/') != std::string::npos;
}

}  // namespace usc
