#include "sweep/sweep_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "common/atomic_file.h"
#include "common/error.h"
#include "sweep/sweep_item.h"
#include "sweep/sweep_status.h"
#include "train/trainer.h"

namespace usc {
namespace {

using Clock = std::chrono::steady_clock;

struct Worker {
  int index;
  Clock::time_point start;
};

pid_t spawn(const std::string& exe, const std::string& dir, const SweepItem& it) {
  const ItemPaths p = item_paths(dir, it);
  std::filesystem::create_directories(p.dir);
  const std::string index = std::to_string(it.index);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw UscError("sweep run: cannot start a worker (fork failed)");
  if (pid == 0) {
    // The worker dies with the pool, like every process of a crashed machine: resuming then
    // starts from the checkpoints, which is what a killed sweep must survive.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(kWorkerFailed);
    const int fd = ::open(p.log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    const char* argv[] = {"usc", "sweep", "run", dir.c_str(), "--index", index.c_str(), "--worker", nullptr};
    ::execv(exe.c_str(), const_cast<char* const*>(argv));
    ::_exit(127);
  }
  return pid;
}

// Steps done so far: the first field of progress.csv's last complete row (no row yet: 0), read from its tail.
long long steps_done(const std::string& run_dir) {
  return std::max<long long>(0, last_logged_step(run_dir + "/progress.csv"));
}

std::string last_error(const ItemPaths& p) {
  try {
    return nlohmann::json::parse(read_file(p.error)).value("error", "failed");
  } catch (const std::exception&) {
    return "worker failed (see " + p.log + ")";
  }
}

class Display {
 public:
  Display(std::FILE* out, int total) : out_(out), tty_(::isatty(::fileno(out)) != 0), total_(total) {}

  void event(const std::string& line) {
    clear();
    std::fprintf(out_, "%s\n", line.c_str());
    std::fflush(out_);
  }

  void draw(const std::string& dir, const SweepManifest& m, const std::map<pid_t, Worker>& running,
            const SweepCounts& c) {
    if (!tty_) return;  // a log file gets the start and end events only
    clear();
    std::string head = "sweep " + m.name + ": " + std::to_string(c.completed + c.skipped) + "/" +
                       std::to_string(total_) + " done";
    if (c.failed) head += ", " + std::to_string(c.failed) + " failed";
    std::fprintf(out_, "%s\n", head.c_str());
    lines_ = 1;
    for (const auto& [pid, w] : running) {
      const SweepItem& it = m.items[w.index];
      const long long done = steps_done(item_paths(dir, it).run);
      const double secs = std::chrono::duration<double>(Clock::now() - w.start).count();
      std::fprintf(out_, "  [%d] %s %s %s seed %lld: %lld/%lld steps (%.0f%%) %.0f s\n", it.index, it.id.c_str(),
                   it.env.c_str(), it.label.c_str(), it.seed, done, it.steps,
                   it.steps > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(it.steps) : 0.0, secs);
      ++lines_;
    }
    std::fflush(out_);
  }

  void clear() {
    if (tty_ && lines_ > 0) std::fprintf(out_, "\033[%dA\033[J", lines_);
    lines_ = 0;
  }

 private:
  std::FILE* out_;
  bool tty_;
  int total_;
  int lines_ = 0;
};

}  // namespace

SweepCounts run_pool(const std::string& dir, const SweepManifest& m, const std::vector<int>& indices, int jobs,
                     const std::string& usc_exe, std::FILE* out) {
  SweepCounts c;
  std::vector<int> todo;
  for (int i : indices) {
    if (std::filesystem::exists(item_paths(dir, m.items[i]).result)) ++c.skipped;
    else todo.push_back(i);
  }
  Display display(out, static_cast<int>(indices.size()));
  std::map<pid_t, Worker> running;
  size_t next = 0;
  auto last_draw = Clock::now() - std::chrono::seconds(10);
  bool stopping = false;
  // After a stop request, pending items stay pending: the loop only waits for the running ones.
  while ((!stopping && next < todo.size()) || !running.empty()) {
    if (stop_requested() && !stopping) {
      stopping = true;
      display.event("sweep: stop requested; the running items write a checkpoint and stop");
      for (const auto& [pid, w] : running) ::kill(pid, SIGTERM);
    }
    while (!stopping && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const SweepItem& it = m.items[todo[next++]];
      running[spawn(usc_exe, dir, it)] = Worker{it.index, Clock::now()};
      display.event("start  [" + std::to_string(it.index) + "] " + it.id + " " + it.env + " " + it.label + " seed " +
                    std::to_string(it.seed));
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Worker w = running[pid];
      running.erase(pid);
      const SweepItem& it = m.items[w.index];
      const ItemPaths p = item_paths(dir, it);
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      const double secs = std::chrono::duration<double>(Clock::now() - w.start).count();
      std::string what;
      if (code == kWorkerCompleted) {
        ++c.completed;
        what = "done  ";
      } else if (code == kWorkerSkipped || code == kWorkerBusy) {
        ++c.skipped;
        what = code == kWorkerBusy ? "busy  " : "skip  ";
      } else if (stopping) {
        what = "stop  ";
      } else {
        ++c.failed;
        c.errors.emplace_back(it.index, last_error(p));
        what = "FAIL  ";
      }
      char buf[64];
      std::snprintf(buf, sizeof buf, " (%.0f s)", secs);
      display.event(what + " [" + std::to_string(it.index) + "] " + it.id + " " + it.env + " " + it.label + " seed " +
                    std::to_string(it.seed) + buf + (what == "FAIL  " ? ": " + c.errors.back().second : ""));
      continue;
    }
    if (Clock::now() - last_draw > std::chrono::seconds(1)) {
      display.draw(dir, m, running, c);
      last_draw = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  display.clear();
  if (stopping) throw UscError("sweep run: stopped; run the same command again to resume");
  return c;
}

}  // namespace usc
