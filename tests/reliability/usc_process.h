#pragma once
// Runs the built `usc` program (USC_BINARY_DIR "/usc") as a child process with stdout and stderr
// captured separately, or starts it in the background so a test can kill it.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace usc::reltest {

inline std::string usc_binary() { return std::string(USC_BINARY_DIR) + "/usc"; }

// A fresh, empty folder under the system temp dir, unique per test process.
inline std::string scratch_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("usc_rel_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

struct ProcResult {
  int code = -1;          // exit status, -1 when killed by a signal
  int signal = 0;         // the signal that ended it, 0 when it exited
  std::string out, err;
  std::string last_out_line() const {
    std::string last;
    for (const auto& l : lines_of(out)) if (!l.empty()) last = l;
    return last;
  }
};

// A started child: stdout/stderr go to files in `log_dir`.
class UscProcess {
 public:
  UscProcess(const std::vector<std::string>& args, const std::string& log_dir) {
    out_path_ = log_dir + "/stdout.txt";
    err_path_ = log_dir + "/stderr.txt";
    std::vector<std::string> argv_s = {usc_binary()};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      const int o = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in = ::open("/dev/null", O_RDONLY);
      ::dup2(o, 1);
      ::dup2(e, 2);
      ::dup2(in, 0);
      std::vector<char*> argv;
      for (auto& a : argv_s) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  UscProcess(const UscProcess&) = delete;
  UscProcess& operator=(const UscProcess&) = delete;
  ~UscProcess() {
    if (pid_ > 0 && !done_) { ::kill(pid_, SIGKILL); wait(); }
  }
  pid_t pid() const { return pid_; }
  // True while the child has not exited (reaps it when it has).
  bool running() {
    if (done_) return false;
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_) { finish(st); return false; }
    return true;
  }
  void kill(int sig) { if (!done_) ::kill(pid_, sig); }
  ProcResult wait() {
    if (!done_) {
      int st = 0;
      while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {}
      finish(st);
    }
    result_.out = slurp(out_path_);
    result_.err = slurp(err_path_);
    return result_;
  }

 private:
  void finish(int st) {
    done_ = true;
    if (WIFEXITED(st)) result_.code = WEXITSTATUS(st);
    if (WIFSIGNALED(st)) result_.signal = WTERMSIG(st);
  }
  pid_t pid_ = -1;
  bool done_ = false;
  std::string out_path_, err_path_;
  ProcResult result_;
};

// Runs `usc args...` to completion. Each call logs into its own folder under `log_root`.
inline ProcResult run_usc(const std::vector<std::string>& args, const std::string& log_root) {
  static int n = 0;
  const std::string d = log_root + "/call" + std::to_string(n++);
  std::filesystem::create_directories(d);
  UscProcess p(args, d);
  return p.wait();
}

// "a b c" -> {"a", "b", "c"} (no quoting; test arguments have no spaces).
inline std::vector<std::string> split_args(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  std::string w;
  while (in >> w) v.push_back(w);
  return v;
}

inline std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The fast CI settings: tiny networks, short episodes, frequent logs and checkpoints.
inline std::vector<std::string> small_run_args() {
  return split_args(
      "--set agent.actor_hidden=[8,8] --set agent.critic_hidden=[8,8] --set agent.batch=16"
      " --set agent.warmup_steps=40 --set agent.update_after=40 --set agent.usc.refine_n=4"
      " --set agent.usc.penalty_batch=8 --set agent.csc.n_actions=4 --set agent.usc.n_actions=4"
      " --set train.max_episode_steps=60 --set train.eval_every=0 --set train.eval_episodes=1"
      " --set train.log_every=50 --set train.checkpoint_every=100 --set train.progress=none");
}

}  // namespace usc::reltest
