#include "testbed/mujoco/mujoco_model.h"

#include <mujoco/mujoco.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

#include "common/error.h"
#include "testbed/mujoco/mujoco_errors.h"

#ifndef USC_SOURCE_DIR
#error "USC_SOURCE_DIR must be defined (CMakeLists.txt) to locate the models directory"
#endif

namespace usc {
namespace {

ModelPtr wrap(mjModel* m) {
  return ModelPtr(m, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
}

std::string load_error(const std::string& path, const std::string& why, int line = 0) {
  return located(path, line, 0, "", "cannot load MuJoCo model: " + why);
}

// The line number MuJoCo puts into its parse ("Line number=N") or compile ("line = N") messages.
int line_in(const std::string& msg) {
  for (const char* key : {"Line number=", "line = "}) {
    const size_t at = msg.find(key);
    if (at != std::string::npos) return std::atoi(msg.c_str() + at + std::strlen(key));
  }
  return 0;
}

// MuJoCo's multi-line message as one line.
std::string one_line(const char* msg) {
  std::string s;
  for (const char* c = msg; *c; ++c) {
    if (*c == '\n') {
      if (!s.empty() && s.back() != ' ') s += s.back() == ':' ? " " : "; ";
    } else {
      s += *c;
    }
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == ';')) s.pop_back();
  return s.empty() ? "unknown MuJoCo error" : s;
}

}  // namespace

void DataDeleter::operator()(mjData* d) const { mj_deleteData(d); }

std::string mujoco_model_dir() {
  const char* env = std::getenv("USC_MODEL_DIR");
  if (env && *env) return env;
  return std::string(USC_SOURCE_DIR) + "/models";
}

std::string mujoco_model_path(const std::string& file) { return mujoco_model_dir() + "/" + file; }

ModelPtr load_mujoco_model(const std::string& path) {
  install_mujoco_handlers();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw UscError(load_error(path, std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) throw UscError(load_error(path, "not a regular file"));
  char err[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  } catch (const MujocoError& e) {  // an engine error outside the compiler's own handler
    throw UscError(load_error(path, e.what()));
  }
  if (!m) throw UscError(load_error(path, one_line(err), line_in(err)));
  return wrap(m);
}

ModelPtr load_mujoco_model_from_string(const std::string& xml, const std::string& name) {
  install_mujoco_handlers();
  // mjVFS is about 2 MB in 2.2 (2000 fixed-size names): never on the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  struct VfsGuard { mjVFS* v; ~VfsGuard() { mj_deleteVFS(v); } } guard{vfs.get()};
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0)
    throw UscError(load_error(name, "cannot create the in-memory file"));
  const int idx = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char err[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(name.c_str(), vfs.get(), err, sizeof err);
  } catch (const MujocoError& e) {
    throw UscError(load_error(name, e.what()));
  }
  if (!m) throw UscError(load_error(name, one_line(err), line_in(err)));
  return wrap(m);
}

ModelPtr shared_mujoco_model(const std::string& file) {
  static std::mutex mutex;
  static std::map<std::string, ModelPtr> cache;
  const std::string path = mujoco_model_path(file);
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(path);
  if (it != cache.end()) return it->second;
  ModelPtr m = load_mujoco_model(path);
  cache.emplace(path, m);
  return m;
}

DataPtr make_mujoco_data(const mjModel* m) {
  install_mujoco_handlers();
  mjData* d = mj_makeData(m);
  if (!d) throw MujocoError("MuJoCo error: mj_makeData failed (out of memory?)");
  return DataPtr(d);
}

}  // namespace usc
