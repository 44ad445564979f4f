#include "train/checkpoint_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/hash.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

const char* kManifest = "MANIFEST.json";

std::string step_name(int64_t step) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "step-%012lld", static_cast<long long>(step));
  return buf;
}

void fsync_dir(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) { ::fsync(fd); ::close(fd); }
}

}  // namespace

std::string file_fnv1a(const std::string& path, uint64_t* bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UscError(path + ": cannot open file");
  Hasher h;
  std::vector<char> buf(1 << 20);
  uint64_t total = 0;
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = in.gcount();
    if (n > 0) { h.bytes(buf.data(), static_cast<size_t>(n)); total += static_cast<uint64_t>(n); }
  }
  if (bytes) *bytes = total;
  return h.hex();
}

CheckpointStore::CheckpointStore(std::string run_dir) : dir_(std::move(run_dir) + "/checkpoints") {}

CheckpointRef CheckpointStore::write(int64_t step, const std::function<void(const std::string&)>& write_files,
                                     int keep) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw UscError(dir_ + ": cannot create: " + ec.message());
  const std::string name = step_name(step);
  const std::string tmp = dir_ + "/.tmp-" + name + "-" + std::to_string(::getpid());
  fs::remove_all(tmp, ec);
  fs::create_directory(tmp, ec);
  if (ec) throw UscError(tmp + ": cannot create: " + ec.message());
  try {
    write_files(tmp);
    nlohmann::json m;
    m["format"] = 1;
    m["step"] = step;
    for (const auto& e : fs::directory_iterator(tmp)) {
      if (!e.is_regular_file()) continue;
      const std::string fname = e.path().filename().string();
      uint64_t bytes = 0;
      const std::string hash = file_fnv1a(e.path().string(), &bytes);
      m["files"][fname] = {{"bytes", bytes}, {"fnv1a", hash}};
    }
    write_file_atomic(tmp + "/" + kManifest, m.dump(2) + "\n");
    fsync_dir(tmp);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  const std::string final_dir = dir_ + "/" + name;
  if (fs::exists(final_dir)) fs::remove_all(final_dir, ec);  // same step written again (rerun after resume)
  fs::rename(tmp, final_dir, ec);
  if (ec) {
    fs::remove_all(tmp, ec);
    throw UscError(final_dir + ": cannot rename checkpoint into place");
  }
  fsync_dir(dir_);
  // Prune only after the new one is in place: the last good checkpoint always survives.
  auto all = list();
  // Rename before deleting: a prune killed half-way then leaves a ".tmp-" folder, which latest_good() removes.
  for (size_t i = static_cast<size_t>(std::max(keep, 1)); i < all.size(); ++i) {
    const fs::path doomed = fs::path(dir_) / (".tmp-prune-" + fs::path(all[i].dir).filename().string());
    fs::remove_all(doomed, ec);
    fs::rename(all[i].dir, doomed, ec);
    fs::remove_all(ec ? fs::path(all[i].dir) : doomed, ec);
  }
  remove_half_pruned();
  return {step, final_dir};
}

void CheckpointStore::remove_half_pruned() const {
  // A step folder without a manifest is what a prune killed half-way leaves (checkpoints only appear by
  // rename, complete): list() never sees it, so it would stay for good (findings F8, F8b).
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) return;
  std::vector<fs::path> debris;
  for (const auto& e : fs::directory_iterator(dir_, ec))
    if (e.is_directory() && e.path().filename().string().rfind("step-", 0) == 0 && !fs::exists(e.path() / kManifest))
      debris.push_back(e.path());
  for (const auto& d : debris) fs::remove_all(d, ec);
}

std::vector<CheckpointRef> CheckpointStore::list() const {
  std::vector<CheckpointRef> out;
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string n = e.path().filename().string();
    if (!e.is_directory() || n.rfind("step-", 0) != 0) continue;
    char* end = nullptr;
    const long long s = std::strtoll(n.c_str() + 5, &end, 10);
    if (*end != '\0') continue;
    if (!fs::exists(e.path() / kManifest)) continue;
    out.push_back({s, e.path().string()});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.step > b.step; });
  return out;
}

std::string CheckpointStore::verify(const CheckpointRef& c) {
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(read_file(c.dir + "/" + kManifest));
    if (m.at("step").get<int64_t>() != c.step) return "manifest step does not match the folder name";
    if (!m.contains("files") || !m["files"].is_object() || m["files"].empty()) return "manifest lists no files";
    for (auto it = m["files"].begin(); it != m["files"].end(); ++it) {
      const std::string p = c.dir + "/" + it.key();
      if (!fs::exists(p)) return it.key() + " is missing";
      uint64_t bytes = 0;
      const std::string h = file_fnv1a(p, &bytes);
      if (bytes != it.value().at("bytes").get<uint64_t>())
        return it.key() + " has " + std::to_string(bytes) + " bytes, manifest says " +
               std::to_string(it.value().at("bytes").get<uint64_t>()) + " (truncated?)";
      if (h != it.value().at("fnv1a").get<std::string>()) return it.key() + " checksum mismatch (corrupted)";
    }
  } catch (const nlohmann::json::exception& e) {
    return std::string("manifest unreadable: ") + e.what();
  } catch (const UscError& e) {
    return e.what();
  }
  return "";
}

void CheckpointStore::quarantine(const CheckpointRef& c) const {
  std::error_code ec;
  const std::string to = dir_ + "/corrupt-" + fs::path(c.dir).filename().string();
  fs::remove_all(to, ec);
  fs::rename(c.dir, to, ec);
}

std::optional<CheckpointRef> CheckpointStore::latest_good(const std::function<void(const std::string&)>& warn) const {
  // Half-written checkpoints of killed processes: never complete, never used; remove them.
  std::error_code ec;
  if (fs::is_directory(dir_, ec))
    for (const auto& e : fs::directory_iterator(dir_, ec))
      if (e.path().filename().string().rfind(".tmp-", 0) == 0) fs::remove_all(e.path(), ec);
  remove_half_pruned();
  std::optional<CheckpointRef> good;
  for (const auto& c : list()) {
    const std::string why = verify(c);
    if (why.empty()) {
      if (!good) good = c;
      continue;
    }
    // Older damaged ones (a prune killed mid-way) are moved aside too, so they never linger.
    if (warn && !good) warn("checkpoint " + c.dir + " is damaged (" + why + "); moved aside, trying the previous one");
    quarantine(c);
  }
  return good;
}

void CheckpointStore::drop_newer_than(int64_t step, const std::function<void(const std::string&)>& warn) const {
  for (const auto& c : list()) {
    if (c.step <= step) continue;
    if (warn) warn("checkpoint " + c.dir + " is newer than the one resumed from; moved aside");
    quarantine(c);
  }
}

}  // namespace usc
