#include "train/trainer_state.h"

#include "common/error.h"

namespace usc {

TrainerState parse_trainer_state(const nlohmann::json& j, const std::string& file, const std::string& env,
                                 const std::string& agent) {
  try {
    if (j.at("format").get<int>() != kTrainerStateFormat)
      throw UscError(file + ": format: unsupported trainer state version");
    const std::string e = j.at("env").get<std::string>(), a = j.at("agent").get<std::string>();
    if (e != env || a != agent)
      throw UscError(file + ": env/agent: the checkpoint belongs to " + e + "/" + a + ", the run config says " + env +
                     "/" + agent);
    return j.get<TrainerState>();
  } catch (const nlohmann::json::exception& ex) {
    throw UscError(file + ": damaged trainer state: " + ex.what());
  }
}

}  // namespace usc
