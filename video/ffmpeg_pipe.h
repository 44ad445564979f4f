#pragma once
// A running ffmpeg that reads raw video frames on its standard input (docs/video.md). ffmpeg is a
// separate program (Debian's `ffmpeg` package), started with posix_spawn in a process group of its
// own, so a Ctrl-C reaches `usc` only and `usc` decides what happens to the half-written file.
#include <sys/types.h>

#include <csignal>
#include <string>
#include <vector>

namespace usc {

// The first executable `ffmpeg` on PATH; empty when there is none.
std::string find_ffmpeg();

class FfmpegPipe {
 public:
  // Starts `exe args...` with its stdin on a pipe, stdout to /dev/null and stderr to a temporary
  // log (read for the error message). Throws UscError when it cannot be started.
  FfmpegPipe(const std::string& exe, const std::vector<std::string>& args);
  // A pipe that was not finished: ffmpeg is killed and reaped.
  ~FfmpegPipe();
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  // Writes all `n` bytes. Throws UscError with ffmpeg's last error line when it has exited.
  void write(const unsigned char* data, size_t n);
  // Closes ffmpeg's input and waits for it. Throws UscError with its last error line unless it exits 0.
  void finish();

 private:
  [[noreturn]] void fail(const std::string& what);
  int close_and_wait();  // the wait status (0 when there was no child)
  void remove_log();
  std::string last_log_line() const;  // its last two lines of log, as one line

  pid_t pid_ = -1;
  int fd_ = -1;
  std::string log_path_;
  struct sigaction old_pipe_ {};  // SIGPIPE is ignored while the pipe is open: a dead ffmpeg is an error, not a kill
};

}  // namespace usc
