#pragma once
// The two logs of a run folder. progress.csv: one row per log interval (and per test round) with
// OmniSafe's column names; a cell is empty when the figure does not exist for that row (no episode
// finished in the interval, no test round at that step). metrics.jsonl: one JSON object per log
// interval with the learner's figures. Both are opened for appending; on resume they are first cut
// back to the byte offsets stored in the checkpoint, so no row is duplicated.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>

namespace usc {

// progress.csv's column names, in file order; readers of the file (usc plot) use these names too.
namespace progress_csv {
inline constexpr const char* kTotalEnvSteps = "TotalEnvSteps";
inline constexpr const char* kEpisodes = "Episodes";
inline constexpr const char* kEpRet = "Metrics/EpRet";
inline constexpr const char* kEpCost = "Metrics/EpCost";
inline constexpr const char* kEpLen = "Metrics/EpLen";
inline constexpr const char* kTestEpRet = "Metrics/TestEpRet";
inline constexpr const char* kTestEpCost = "Metrics/TestEpCost";
inline constexpr const char* kTestEpLen = "Metrics/TestEpLen";
inline constexpr const char* kTestEpRetStd = "Metrics/TestEpRetStd";
inline constexpr const char* kTestEpCostStd = "Metrics/TestEpCostStd";
inline constexpr const char* kLambda = "Train/Lambda";
inline constexpr const char* kTime = "Time";
inline constexpr const char* kFps = "Time/FPS";
inline constexpr std::array<const char*, 13> kColumns = {
    kTotalEnvSteps, kEpisodes,     kEpRet,         kEpCost, kEpLen, kTestEpRet, kTestEpCost,
    kTestEpLen,     kTestEpRetStd, kTestEpCostStd, kLambda, kTime,  kFps};
}  // namespace progress_csv

// One row of progress.csv, its fields in column order.
struct ProgressRow {
  int64_t total_env_steps = 0;
  int64_t episodes = 0;
  double ep_ret, ep_cost, ep_len;                        // mean over episodes finished in the interval
  double test_ret, test_cost, test_len, test_ret_std, test_cost_std;  // NaN when no test round
  double lambda = 0.0;
  double time_s = 0.0;                                   // wall seconds since the run started
  double fps = 0.0;                                      // env steps per second over the interval
};

// The header line of progress.csv: the column names joined by commas.
std::string progress_csv_header();

class RunLog {
 public:
  // Opens RUN/progress.csv and RUN/metrics.jsonl; when the offsets are given the files are cut there.
  RunLog(const std::string& run_dir, int64_t progress_offset = -1, int64_t metrics_offset = -1);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  void progress(const ProgressRow& row);
  void metrics(const nlohmann::json& record);
  void flush();
  int64_t progress_bytes() const;
  int64_t metrics_bytes() const;

 private:
  std::FILE* progress_ = nullptr;
  std::FILE* metrics_ = nullptr;
  std::string dir_;
};

}  // namespace usc
