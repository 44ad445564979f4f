#include "train/run_log.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iterator>

#include "common/error.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

std::FILE* open_cut(const std::string& path, int64_t offset) {
  std::error_code ec;
  if (offset >= 0 && fs::exists(path, ec)) {
    if (static_cast<int64_t>(fs::file_size(path, ec)) < offset)
      throw UscError(path + ": shorter than the checkpoint says (" + std::to_string(offset) + " bytes); the log was cut");
    fs::resize_file(path, static_cast<uintmax_t>(offset), ec);
    if (ec) throw UscError(path + ": cannot truncate: " + ec.message());
  }
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f) throw UscError(path + ": cannot open for writing: " + std::strerror(errno));
  std::fseek(f, 0, SEEK_END);  // ftell() then gives the size (append mode leaves it unspecified)
  return f;
}

void cell(std::FILE* f, double v) {
  if (std::isfinite(v)) std::fprintf(f, ",%.10g", v);
  else std::fputc(',', f);
}

}  // namespace

std::string progress_csv_header() {
  std::string h;
  for (const char* c : progress_csv::kColumns) h += (h.empty() ? "" : ",") + std::string(c);
  return h;
}

RunLog::RunLog(const std::string& run_dir, int64_t progress_offset, int64_t metrics_offset) : dir_(run_dir) {
  progress_ = open_cut(run_dir + "/progress.csv", progress_offset);
  metrics_ = open_cut(run_dir + "/metrics.jsonl", metrics_offset);
  if (std::ftell(progress_) == 0) std::fprintf(progress_, "%s\n", progress_csv_header().c_str());
}

RunLog::~RunLog() {
  if (progress_) std::fclose(progress_);
  if (metrics_) std::fclose(metrics_);
}

void RunLog::progress(const ProgressRow& r) {
  std::fprintf(progress_, "%lld,%lld", static_cast<long long>(r.total_env_steps), static_cast<long long>(r.episodes));
  const double cells[] = {r.ep_ret,       r.ep_cost,       r.ep_len, r.test_ret, r.test_cost, r.test_len,
                          r.test_ret_std, r.test_cost_std, r.lambda, r.time_s,   r.fps};
  static_assert(2 + std::size(cells) == progress_csv::kColumns.size(), "one cell per column");
  for (double v : cells) cell(progress_, v);
  std::fputc('\n', progress_);
}

void RunLog::metrics(const nlohmann::json& record) {
  const std::string s = record.dump();  // NaN becomes null
  std::fwrite(s.data(), 1, s.size(), metrics_);
  std::fputc('\n', metrics_);
}

void RunLog::flush() {
  std::fflush(progress_);
  std::fflush(metrics_);
}

int64_t RunLog::progress_bytes() const { return std::ftell(progress_); }
int64_t RunLog::metrics_bytes() const { return std::ftell(metrics_); }

}  // namespace usc
