// The ffmpeg child process (ffmpeg_pipe.h).
#include "video/ffmpeg_pipe.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/error.h"

extern char** environ;

namespace usc {

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream dirs(path);
  std::string d;
  while (std::getline(dirs, d, ':')) {
    if (d.empty()) continue;
    const std::string exe = d + "/ffmpeg";
    struct stat st {};
    if (::stat(exe.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(exe.c_str(), X_OK) == 0) return exe;
  }
  return {};
}

FfmpegPipe::FfmpegPipe(const std::string& exe, const std::vector<std::string>& args) {
  char log_template[] = "/tmp/usc-ffmpeg-XXXXXX";
  const int log_fd = ::mkostemp(log_template, O_CLOEXEC);
  if (log_fd < 0) throw UscError(std::string("ffmpeg: cannot create its log file: ") + std::strerror(errno));
  log_path_ = log_template;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    ::close(log_fd);
    ::unlink(log_path_.c_str());
    throw UscError(std::string("ffmpeg: cannot create a pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[0], 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, log_fd, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  std::vector<std::string> argv_s = {exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = ::posix_spawn(&pid_, exe.c_str(), &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  ::close(log_fd);
  if (rc != 0) {
    pid_ = -1;
    ::close(fds[1]);
    ::unlink(log_path_.c_str());
    throw UscError(exe + ": cannot start ffmpeg: " + std::strerror(rc));
  }
  fd_ = fds[1];
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  ::sigaction(SIGPIPE, &ign, &old_pipe_);
}

FfmpegPipe::~FfmpegPipe() {
  if (pid_ > 0) ::kill(pid_, SIGKILL);
  close_and_wait();
  remove_log();
}

int FfmpegPipe::close_and_wait() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
    ::sigaction(SIGPIPE, &old_pipe_, nullptr);
  }
  int st = 0;
  if (pid_ > 0) {
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {}
    pid_ = -1;
  }
  return st;
}

void FfmpegPipe::remove_log() {
  if (log_path_.empty()) return;
  ::unlink(log_path_.c_str());
  log_path_.clear();
}

std::string FfmpegPipe::last_log_line() const {
  // ffmpeg often names the cause on one line and ends with a generic one: keep the last two.
  std::ifstream in(log_path_);
  std::string line, prev, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) { prev = last; last = line; }
  return one_line(prev.empty() ? last : prev + "; " + last);
}

void FfmpegPipe::fail(const std::string& what) {
  close_and_wait();  // ffmpeg has exited or exits on end of input; its last words are in the log then
  const std::string why = last_log_line();
  remove_log();
  throw UscError("ffmpeg " + what + (why.empty() ? "" : ": " + why));
}

void FfmpegPipe::write(const unsigned char* data, size_t n) {
  if (fd_ < 0) throw UscError("ffmpeg: frame written after finish()");
  while (n > 0) {
    const ssize_t w = ::write(fd_, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail(std::string("stopped reading frames (") + std::strerror(errno) + ")");
    }
    data += w;
    n -= static_cast<size_t>(w);
  }
}

void FfmpegPipe::finish() {
  const int st = close_and_wait();
  if (WIFEXITED(st) && WEXITSTATUS(st) == 0) {
    remove_log();
    return;
  }
  fail(WIFEXITED(st) ? "failed with exit code " + std::to_string(WEXITSTATUS(st))
                     : "was killed by signal " + std::to_string(WTERMSIG(st)));
}

}  // namespace usc
