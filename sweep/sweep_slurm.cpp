#include "sweep/sweep_slurm.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"

namespace usc {
namespace {

// Single quotes for a POSIX shell word.
std::string sh_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool valid_time(const std::string& t) {
  // [D-]HH:MM:SS or MM:SS or minutes, as sbatch --time takes them; only the characters are checked here.
  return !t.empty() && t.find_first_not_of("0123456789:-") == std::string::npos;
}

}  // namespace

std::string sbatch_script(const std::string& dir, const SweepManifest& m, const SlurmOptions& o) {
  if (m.items.empty()) throw UscError(dir + ": the manifest has no items");
  if (!valid_time(o.time)) throw InputError("time", "time: '" + o.time + "' is not a Slurm time (HH:MM:SS or D-HH:MM:SS)");
  if (o.cpus_per_task < 1) throw InputError("cpus_per_task", "cpus_per_task: must be >= 1");
  if (o.max_parallel < 0) throw InputError("max_parallel", "max_parallel: must be >= 0");
  std::string array = o.array.empty() ? "0-" + std::to_string(m.items.size() - 1) : o.array;
  if (o.max_parallel > 0) array += "%" + std::to_string(o.max_parallel);
  std::string s;
  s += "#!/bin/bash\n";
  s += "# Slurm job array for sweep '" + m.name + "' (" + std::to_string(m.items.size()) + " items), written by\n";
  s += "# `usc sweep slurm`. Task i runs item i; a finished item is skipped and an interrupted one resumes\n";
  s += "# from its last good checkpoint, so requeueing or resubmitting is always safe.\n";
  s += "# Resubmit only the unfinished items:\n";
  s += "#   sbatch --array=$(" + sh_quote(o.usc_exe) + " sweep status " + sh_quote(dir) + " --pending-array) " +
       sh_quote(dir + "/sweep.sbatch") + "\n";
  s += "#SBATCH --job-name=usc-" + m.name + "\n";
  s += "#SBATCH --array=" + array + "\n";
  s += "#SBATCH --output=" + dir + "/slurm/%A_%a.out\n";
  s += "#SBATCH --error=" + dir + "/slurm/%A_%a.out\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  s += "#SBATCH --time=" + o.time + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  s += "#SBATCH --requeue\n";
  s += "#SBATCH --open-mode=append\n";
  s += "set -euo pipefail\n";
  s += "exec " + sh_quote(o.usc_exe) + " sweep run " + sh_quote(dir) + " --index \"$SLURM_ARRAY_TASK_ID\"\n";
  return s;
}

std::string write_sbatch(const std::string& dir, const SweepManifest& m, const SlurmOptions& o) {
  const std::string abs_dir = std::filesystem::absolute(dir).lexically_normal().string();
  const std::string text = sbatch_script(abs_dir, m, o);
  std::filesystem::create_directories(abs_dir + "/slurm");
  const std::string path = abs_dir + "/sweep.sbatch";
  write_file_atomic(path, text);
  ::chmod(path.c_str(), 0755);
  return path;
}

std::string submit_sbatch(const std::string& file, const std::string& array) {
  std::string cmd = "sbatch --parsable";
  if (!array.empty()) cmd += " --array=" + sh_quote(array);
  cmd += " " + sh_quote(file) + " 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw InputError("submit", "submit: cannot run sbatch");
  std::string out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = ::pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) == 127)
    throw InputError("submit", "submit: sbatch not found (install slurm-client, or submit " + file + " yourself)");
  if (WEXITSTATUS(status) != 0) throw InputError("submit", "submit: sbatch failed: " + out);
  // --parsable prints "jobid" or "jobid;cluster".
  return out.substr(0, out.find(';'));
}

}  // namespace usc
