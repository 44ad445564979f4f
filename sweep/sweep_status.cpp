#include "sweep/sweep_status.h"

#include <nlohmann/json.hpp>

#include <filesystem>

#include "common/atomic_file.h"
#include "sweep/sweep_item.h"

namespace usc {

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
