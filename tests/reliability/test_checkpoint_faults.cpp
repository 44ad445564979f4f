// Checkpoint faults through the `usc` binary: a damaged newest checkpoint (truncated, corrupted,
// unreadable state, incomplete) is reported and skipped, and `usc resume` continues from the
// previous good one to exactly the parameters of a run never damaged; with no good checkpoint left
// the error is one clear line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>

#include "common/atomic_file.h"
#include "tests/reliability/usc_process.h"
#include "train/checkpoint_store.h"

namespace fs = std::filesystem;
using namespace usc::reltest;

namespace {

std::vector<std::string> run_args(const std::string& dir, int steps) {
  return split_args("train --env CarGoal1 --agent usc --seed 3 --steps " + std::to_string(steps) + " --out " + dir) +
         small_run_args() + split_args("--set train.keep_checkpoints=3");
}

std::string final_hash(const ProcResult& r) {
  if (r.code != 0) return "(failed: " + r.err + ")";
  return nlohmann::json::parse(r.last_out_line()).at("parameter_hash");
}

void truncate_file(const std::string& p, double keep) {
  const auto n = fs::file_size(p);
  fs::resize_file(p, static_cast<uintmax_t>(n * keep));
}

void flip_byte(const std::string& p, size_t at) {
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(at));
  char c = 0;
  f.get(c);
  f.seekp(static_cast<std::streamoff>(at));
  f.put(static_cast<char>(c ^ 0x5a));
}

// Rewrites the manifest so that it matches the files again (a fault the checksums cannot see).
void rehash_manifest(const std::string& ckpt) {
  auto m = nlohmann::json::parse(usc::read_file(ckpt + "/MANIFEST.json"));
  for (auto it = m["files"].begin(); it != m["files"].end(); ++it) {
    uint64_t bytes = 0;
    it.value()["fnv1a"] = usc::file_fnv1a(ckpt + "/" + it.key(), &bytes);
    it.value()["bytes"] = bytes;
  }
  usc::write_file_atomic(ckpt + "/MANIFEST.json", m.dump(2));
}

struct Fault {
  std::string name;
  std::function<void(const std::string& ckpt)> damage;
  std::string warning;  // expected in the resume's stderr
};

class CheckpointFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new std::string(scratch_dir("ckpt_faults"));
    // The reference: 600 steps never interrupted. The damaged run: 400 steps (checkpoints at 200,
    // 300 and 400 kept), then resumed to 600 from whatever checkpoint survives.
    const ProcResult ref = run_usc(run_args(*tmp_ + "/ref", 600) + split_args("--json"), *tmp_ + "/logs");
    ref_hash_ = new std::string(final_hash(ref));
    const ProcResult base = run_usc(run_args(*tmp_ + "/base", 400), *tmp_ + "/logs");
    ASSERT_EQ(base.code, 0) << base.err;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*tmp_);
    delete tmp_;
    delete ref_hash_;
  }
  // A fresh copy of the 400-step run.
  std::string copy_base(const std::string& name) {
    const std::string d = *tmp_ + "/" + name;
    fs::remove_all(d);
    fs::copy(*tmp_ + "/base", d, fs::copy_options::recursive);
    return d;
  }
  static std::string ckpt(const std::string& run, int step) {
    char b[64];
    std::snprintf(b, sizeof b, "/checkpoints/step-%012d", step);
    return run + b;
  }
  static std::string* tmp_;
  static std::string* ref_hash_;
};
std::string* CheckpointFaults::tmp_ = nullptr;
std::string* CheckpointFaults::ref_hash_ = nullptr;

}  // namespace

TEST_F(CheckpointFaults, DamagedNewestCheckpointFallsBackToThePreviousGoodOne) {
  ASSERT_EQ(ref_hash_->size(), 16u) << *ref_hash_;
  const std::vector<Fault> faults = {
      {"truncated_agent", [](const std::string& c) { truncate_file(c + "/agent.bin", 0.5); },
       "agent.bin has "},
      {"empty_agent", [](const std::string& c) { truncate_file(c + "/agent.bin", 0.0); }, "(truncated?)"},
      {"flipped_agent_byte", [](const std::string& c) { flip_byte(c + "/agent.bin", 1234); },
       "agent.bin checksum mismatch (corrupted)"},
      {"truncated_state", [](const std::string& c) { truncate_file(c + "/trainer.json", 0.7); },
       "trainer.json has "},
      {"missing_agent", [](const std::string& c) { fs::remove(c + "/agent.bin"); }, "agent.bin is missing"},
      {"garbage_manifest", [](const std::string& c) { usc::write_file_atomic(c + "/MANIFEST.json", "{{{"); },
       "manifest unreadable"},
      // Checksums rewritten to match: the loaders themselves must refuse the contents.
      {"state_not_json", [](const std::string& c) {
         usc::write_file_atomic(c + "/trainer.json", "not json at all");
         rehash_manifest(c);
       }, "cannot be loaded"},
      {"agent_truncated_behind_manifest", [](const std::string& c) {
         truncate_file(c + "/agent.bin", 0.9);
         rehash_manifest(c);
       }, "checkpoint is truncated"},
      {"state_wrong_fields", [](const std::string& c) {
         auto j = nlohmann::json::parse(usc::read_file(c + "/trainer.json"));
         j.erase("episode_actions");
         usc::write_file_atomic(c + "/trainer.json", j.dump());
         rehash_manifest(c);
       }, "damaged trainer state"},
  };
  for (const auto& f : faults) {
    SCOPED_TRACE(f.name);
    const std::string run = copy_base(f.name);
    f.damage(ckpt(run, 400));
    const ProcResult r = run_usc(split_args("resume --run " + run + " --steps 600 --json"), *tmp_ + "/logs");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("usc: warning: checkpoint " + ckpt(run, 400)), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(f.warning), std::string::npos) << r.err;
    EXPECT_EQ(final_hash(r), *ref_hash_) << "resumed from the previous checkpoint, the run must end as the reference";
    // The damaged one was moved aside, not deleted: nothing is lost that a user may want to inspect.
    EXPECT_TRUE(fs::exists(run + "/checkpoints/corrupt-step-000000000400")) << f.name;
    const auto fin = nlohmann::json::parse(usc::read_file(run + "/final.json"));
    EXPECT_EQ(fin["status"], "completed");
    EXPECT_EQ(fin["total_env_steps"], 600);
  }
}

TEST_F(CheckpointFaults, IncompleteCheckpointsAreIgnored) {
  const std::string run = copy_base("incomplete");
  // What a process killed while writing leaves: a temporary folder, and (impossible with the
  // rename, but cheap to cover) a step folder without its manifest.
  fs::create_directories(run + "/checkpoints/.tmp-step-000000000500-99999");
  usc::write_file_atomic(run + "/checkpoints/.tmp-step-000000000500-99999/agent.bin", "half");
  fs::remove(ckpt(run, 400) + "/MANIFEST.json");
  const ProcResult r = run_usc(split_args("resume --run " + run + " --steps 600 --json"), *tmp_ + "/logs");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(final_hash(r), *ref_hash_);
  EXPECT_FALSE(fs::exists(run + "/checkpoints/.tmp-step-000000000500-99999"));
}

TEST_F(CheckpointFaults, NoGoodCheckpointIsOneClearError) {
  const std::string run = copy_base("all_bad");
  for (int s : {200, 300, 400}) truncate_file(ckpt(run, s) + "/agent.bin", 0.3);
  const std::string before = usc::read_file(run + "/progress.csv");
  const ProcResult r = run_usc(split_args("resume --run " + run + " --steps 600"), *tmp_ + "/logs");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  int errors = 0, warnings = 0;
  for (const auto& l : lines_of(r.err)) {
    if (l.rfind("usc: error: ", 0) == 0) ++errors;
    else if (l.rfind("usc: warning: checkpoint ", 0) == 0) ++warnings;
    else ADD_FAILURE() << "unexpected stderr line: " << l;
  }
  EXPECT_EQ(errors, 1) << r.err;
  EXPECT_EQ(warnings, 3) << r.err;  // one per damaged checkpoint, newest first
  EXPECT_NE(r.err.find("usc: error: " + run + "/checkpoints: no usable checkpoint to resume from"), std::string::npos)
      << r.err;
  // The logs were not cut: a failed resume changes nothing a user could still want.
  EXPECT_EQ(usc::read_file(run + "/progress.csv"), before);
}

TEST_F(CheckpointFaults, DamagedFinalAgentIsAClearErrorForEval) {
  const std::string run = copy_base("bad_final_agent");
  truncate_file(run + "/agent.bin", 0.5);
  const ProcResult r = run_usc(split_args("eval --run " + run + " --episodes 1"), *tmp_ + "/logs");
  EXPECT_EQ(r.code, 2);
  ASSERT_FALSE(lines_of(r.err).empty());
  EXPECT_EQ(lines_of(r.err)[0].rfind("usc: error: " + run + "/agent.bin: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
}

// Finding F8 (docs/reliability.md): a process killed while pruning an old
// checkpoint (fs::remove_all, file by file) leaves part of it, possibly without its manifest; list()
// ignored such a folder, so no later prune or resume ever removed it.
TEST_F(CheckpointFaults, HalfDeletedOldCheckpointIsRemoved) {
  const std::string run = copy_base("half_pruned");
  const std::string old = ckpt(run, 150);
  fs::create_directories(old);
  usc::write_file_atomic(old + "/agent.bin", "what remove_all had not reached yet");
  const ProcResult r = run_usc(split_args("resume --run " + run + " --steps 600 --json"), *tmp_ + "/logs");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(final_hash(r), *ref_hash_);
  EXPECT_FALSE(fs::exists(old)) << "a half-deleted checkpoint folder stays in the run for good";
}

// F8, second path (open): killed after the final checkpoint, while the prune that follows it was
// half-way. The resume that then only finishes the run (final test round, final.json) writes no
// checkpoint, so the clean-up in CheckpointStore::write never runs and the debris stays. Depending on
// where remove_all was, the debris has no manifest, or a manifest whose files are partly gone.
TEST_F(CheckpointFaults, HalfDeletedOldCheckpointIsRemovedWhenResumeOnlyFinishes) {
  for (const bool with_manifest : {false, true}) {
    SCOPED_TRACE(with_manifest ? "manifest kept, agent.bin gone" : "manifest gone");
    const std::string run = copy_base(with_manifest ? "half_pruned_finish_m" : "half_pruned_finish");
    fs::remove(run + "/final.json");  // killed before final.json was written
    const std::string old = ckpt(run, 150);
    if (with_manifest) {
      fs::copy(ckpt(run, 200), old, fs::copy_options::recursive);
      auto m = nlohmann::json::parse(usc::read_file(old + "/MANIFEST.json"));
      m["step"] = 150;
      usc::write_file_atomic(old + "/MANIFEST.json", m.dump(2));
      fs::remove(old + "/agent.bin");
    } else {
      fs::create_directories(old);
      usc::write_file_atomic(old + "/agent.bin", "what remove_all had not reached yet");
    }
    const ProcResult r = run_usc(split_args("resume --run " + run + " --json"), *tmp_ + "/logs");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(run + "/final.json"));
    EXPECT_FALSE(fs::exists(old)) << "a half-deleted checkpoint folder stays in the run for good";
  }
}
