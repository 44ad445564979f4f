#pragma once
// Checkpoint folders under RUN/checkpoints/: step-<12 digits>/ holding agent.bin (the agent's own
// save), trainer.json (the loop's state) and MANIFEST.json (size and FNV-1a hash of each file).
// A checkpoint is built in a hidden temporary folder and renamed into place, so it is either
// complete or absent; the manifest is checked on load and a damaged checkpoint is skipped (moved
// aside to corrupt-step-...) in favour of the previous good one.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace usc {

struct CheckpointRef {
  int64_t step = 0;
  std::string dir;      // RUN/checkpoints/step-000000001000
};

class CheckpointStore {
 public:
  explicit CheckpointStore(std::string run_dir);

  // Writes a checkpoint for `step`. `write_files(tmp_dir)` writes the payload files into tmp_dir;
  // the store adds the manifest and renames. Then prunes to the newest `keep` checkpoints.
  CheckpointRef write(int64_t step, const std::function<void(const std::string& tmp_dir)>& write_files, int keep);

  // Complete checkpoints, newest first (manifest present; contents not verified).
  std::vector<CheckpointRef> list() const;
  // Newest checkpoint whose manifest matches its files. Damaged ones are reported through `warn`
  // and moved aside. nullopt when there is none.
  std::optional<CheckpointRef> latest_good(const std::function<void(const std::string&)>& warn) const;
  // "" when the manifest matches, else what is wrong.
  static std::string verify(const CheckpointRef& c);
  // Moves a checkpoint aside (to corrupt-step-...) so a later write can reuse its step.
  void quarantine(const CheckpointRef& c) const;
  void remove_half_pruned() const;   // manifest-less step folders left by an interrupted prune
  // Removes checkpoints newer than `step` (after resuming from an older one).
  void drop_newer_than(int64_t step, const std::function<void(const std::string&)>& warn) const;

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

// FNV-1a 64 of a file's bytes (streamed), as 16 hex digits; throws UscError when unreadable.
std::string file_fnv1a(const std::string& path, uint64_t* bytes = nullptr);

}  // namespace usc
