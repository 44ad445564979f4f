#pragma once
// An empty folder of its own per test of the sweep suite: TMP/usc_sweep_<suite>_<name>_<pid>.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace usc {

inline std::string fresh_sweep_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("usc_sweep_" + suite + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

}  // namespace usc
