#include "train/progress_display.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace usc {

ProgressDisplay::ProgressDisplay(const std::string& mode_name, std::FILE* out) : out_(out) {
  if (mode_name == "bar") mode_ = Mode::Bar;
  else if (mode_name == "lines") mode_ = Mode::Lines;
  else if (mode_name == "none") mode_ = Mode::None;
  else mode_ = ::isatty(::fileno(out)) ? Mode::Bar : Mode::Lines;
}

std::string ProgressDisplay::eta_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

std::string ProgressDisplay::bar_text(const ProgressInfo& p) const {
  const double frac = p.total > 0 ? std::min(1.0, static_cast<double>(p.steps) / p.total) : 0.0;
  constexpr int kWidth = 24;
  const int filled = static_cast<int>(frac * kWidth);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '.');
  const double eta = p.steps_per_s > 0 ? (p.total - p.steps) / p.steps_per_s : NAN;
  char buf[256];
  int n = std::snprintf(buf, sizeof buf, "[%s] %3.0f%% %lld/%lld  %.0f steps/s  ETA %s", bar.c_str(), frac * 100,
                        static_cast<long long>(p.steps), static_cast<long long>(p.total), p.steps_per_s,
                        eta_text(eta).c_str());
  std::string s(buf, static_cast<size_t>(std::max(n, 0)));
  if (p.has_episode) {
    std::snprintf(buf, sizeof buf, "  ret %.2f cost %.2f", p.last_ret, p.last_cost);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "  lambda %.3f", p.lambda);
  s += buf;
  return s;
}

void ProgressDisplay::tick(const ProgressInfo& p, double now_s, bool force) {
  if (mode_ != Mode::Bar) return;
  if (!force && drawn_ && now_s - last_draw_ < 0.1) return;
  last_draw_ = now_s;
  drawn_ = true;
  std::fprintf(out_, "\r%s\033[K", bar_text(p).c_str());
  std::fflush(out_);
}

void ProgressDisplay::interval(const ProgressInfo& p) {
  if (mode_ != Mode::Lines) return;
  const double frac = p.total > 0 ? static_cast<double>(p.steps) / p.total : 0.0;
  const double eta = p.steps_per_s > 0 ? (p.total - p.steps) / p.steps_per_s : NAN;
  std::fprintf(out_, "step %lld/%lld (%.0f%%)  %.0f steps/s  ETA %s  episodes %lld", static_cast<long long>(p.steps),
               static_cast<long long>(p.total), frac * 100, p.steps_per_s, eta_text(eta).c_str(),
               static_cast<long long>(p.episodes));
  if (p.has_episode) std::fprintf(out_, "  ret %.2f cost %.2f", p.last_ret, p.last_cost);
  std::fprintf(out_, "  lambda %.3f", p.lambda);
  if (p.has_test) std::fprintf(out_, "  test ret %.2f cost %.2f", p.test_ret, p.test_cost);
  std::fputc('\n', out_);
  std::fflush(out_);
}

void ProgressDisplay::finish(const std::string& message) {
  if (mode_ == Mode::Bar && drawn_) std::fputc('\n', out_);
  if (!message.empty() && mode_ != Mode::None) std::fprintf(out_, "%s\n", message.c_str());
  std::fflush(out_);
  drawn_ = false;
}

}  // namespace usc
