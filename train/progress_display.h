#pragma once
// What a person watching `usc train` sees: on a terminal one bar redrawn in place (steps, steps/s,
// ETA, last episode return and cost, lambda); otherwise (CI, a pipe, a log file) a plain line per
// log interval. Writes to stdout.
#include <cstdint>
#include <cstdio>
#include <string>

namespace usc {

struct ProgressInfo {
  int64_t steps = 0, total = 0, episodes = 0;
  double steps_per_s = 0.0;    // recent rate
  double last_ret = 0.0, last_cost = 0.0;
  bool has_episode = false;
  double lambda = 0.0;
  double test_ret = 0.0, test_cost = 0.0;
  bool has_test = false;
};

class ProgressDisplay {
 public:
  enum class Mode { Bar, Lines, None };
  // mode_name: auto | bar | lines | none (auto = bar when stdout is a terminal).
  ProgressDisplay(const std::string& mode_name, std::FILE* out = stdout);
  Mode mode() const { return mode_; }
  // Called often (every few dozen steps); redraws the bar at most 10 times per second.
  void tick(const ProgressInfo& p, double now_s, bool force = false);
  // Called at each log interval: one line in Lines mode.
  void interval(const ProgressInfo& p);
  // Ends the bar's line; `message` is printed after it.
  void finish(const std::string& message);

  static std::string eta_text(double seconds);

 private:
  std::string bar_text(const ProgressInfo& p) const;
  Mode mode_;
  std::FILE* out_;
  double last_draw_ = -1.0;
  bool drawn_ = false;
};

}  // namespace usc
