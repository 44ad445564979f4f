#pragma once
// Loading MuJoCo models and sharing them. A compiled mjModel is read-only after loading and is
// shared by every env of the same file (one mjData per env), the pattern of MuJoCo's testspeed
// sample; mj_step takes a const mjModel*.
#include <memory>
#include <string>

struct mjModel_;
struct mjData_;

namespace usc {

using ModelPtr = std::shared_ptr<const mjModel_>;

struct DataDeleter { void operator()(mjData_* d) const; };
using DataPtr = std::unique_ptr<mjData_, DataDeleter>;

// Directory of the project's MJCF files: $USC_MODEL_DIR if set and non-empty, else
// USC_SOURCE_DIR "/models" (compile definition).
std::string mujoco_model_dir();
// mujoco_model_dir() + "/" + file.
std::string mujoco_model_path(const std::string& file);

// Loads and compiles an MJCF file. Throws UscError "<path>: cannot load MuJoCo model: <reason>"
// for a missing file or MuJoCo's parse/compile message.
ModelPtr load_mujoco_model(const std::string& path);
// Compiles MJCF text through MuJoCo 2.2's virtual file system (2.2 has no string API);
// `name` appears in error messages.
ModelPtr load_mujoco_model_from_string(const std::string& xml, const std::string& name = "model.xml");
// The shared model of a file in the model directory, loaded once per resolved path (thread-safe).
// A failed load is not cached: the next call tries again and throws again.
ModelPtr shared_mujoco_model(const std::string& file);

// A fresh mjData for `m` (throws MujocoError if MuJoCo cannot allocate it).
DataPtr make_mujoco_data(const mjModel_* m);

}  // namespace usc
