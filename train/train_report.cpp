#include "train/train_report.h"

#include <cstdio>

namespace usc {
namespace {
double num(const nlohmann::json& j, const char* k) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : 0.0 / 0.0;
}
}  // namespace

std::string final_report_text(const std::string& dir, const nlohmann::json& f) {
  char buf[512];
  std::string s;
  std::snprintf(buf, sizeof buf, "run %s: %s / %s, %lld env steps, %lld episodes, seed %lld\n", dir.c_str(),
                f.value("env", "?").c_str(), f.value("agent", "?").c_str(), f.value("total_env_steps", 0LL),
                f.value("episodes", 0LL), f.value("seed", 0LL));
  s += buf;
  if (f.contains("final_test") && f["final_test"].is_object()) {
    const auto& t = f["final_test"];
    std::snprintf(buf, sizeof buf, "  test (%d episodes): return %.3f +- %.3f, cost %.3f +- %.3f (limit %.3g)\n",
                  t.value("episodes", 0), num(t, "return_mean"), num(t, "return_std"), num(t, "cost_mean"),
                  num(t, "cost_std"), num(f, "cost_limit"));
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "  %.0f env steps/s end to end, loop overhead %.2f%% of the time, lambda %.4g\n",
                num(f, "env_steps_per_s"), num(f, "loop_overhead_percent"), num(f, "lambda"));
  s += buf;
  s += "  files: progress.csv, metrics.jsonl, config.json, final.json, agent.bin, checkpoints/\n";
  s += "  next: usc eval --run " + dir + " --episodes 10 ; usc plot --runs " + dir + " --out " + dir + "/curves.png\n";
  return s;
}

}  // namespace usc
