#include "sweep/sweep_status.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/atomic_file.h"
#include "sweep/sweep_item.h"
#include "train/checkpoint_store.h"

namespace usc {
namespace {

// The newest complete checkpoint (manifest present; not verified: a status must not move folders aside).
int64_t newest_checkpoint_step(const std::string& run_dir) {
  if (!std::filesystem::exists(run_dir + "/checkpoints")) return -1;
  const auto list = CheckpointStore(run_dir).list();
  return list.empty() ? -1 : list.front().step;
}

}  // namespace

int64_t last_logged_step(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) return -1;
  const std::streamoff size = f.tellg();
  const std::streamoff from = size > 4096 ? size - 4096 : 0;  // rows are ~200 bytes
  f.seekg(from);
  std::string tail(static_cast<size_t>(size - from), '\0');
  f.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  // Complete rows end in a newline; a row still being written is not one yet.
  const size_t end = tail.rfind('\n');
  if (end == std::string::npos) return -1;
  tail.resize(end);
  const size_t nl = tail.rfind('\n');
  if (nl == std::string::npos && from > 0) return -1;  // a row longer than the tail read: not a progress row
  const std::string row = nl == std::string::npos ? tail : tail.substr(nl + 1);
  char* stop = nullptr;
  const long long v = std::strtoll(row.c_str(), &stop, 10);
  if (stop == row.c_str() || *stop != ',') return -1;  // the header, or not a progress row
  return v;
}

std::vector<int> SweepStatus::unfinished() const {
  std::vector<int> out;
  for (const auto& s : items)
    if (s.state == "failed" || s.state == "pending") out.push_back(s.index);
  return out;
}

SweepStatus sweep_status(const std::string& dir, const SweepManifest& m) {
  SweepStatus st;
  for (const auto& it : m.items) {
    const ItemPaths p = item_paths(dir, it);
    ItemState s;
    s.index = it.index;
    if (std::filesystem::exists(p.result)) {
      s.state = "done";
      ++st.done;
    } else if (item_is_running(p)) {
      s.state = "running";
      ++st.running;
    } else if (std::filesystem::exists(p.error)) {
      s.state = "failed";
      try {
        s.error = nlohmann::json::parse(read_file(p.error)).value("error", "");
      } catch (const std::exception&) {
        s.error = "(error.json unreadable)";
      }
      ++st.failed;
    } else {
      s.state = "pending";
      ++st.pending;
    }
    if (s.state != "done") {
      s.logged_step = last_logged_step(p.run + "/progress.csv");
      s.checkpoint_step = newest_checkpoint_step(p.run);
    }
    st.items.push_back(s);
  }
  return st;
}

std::string index_ranges(const std::vector<int>& v) {
  std::string out;
  for (size_t i = 0; i < v.size();) {
    size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(v[i]);
    if (j > i) out += "-" + std::to_string(v[j]);
    i = j + 1;
  }
  return out;
}

}  // namespace usc
