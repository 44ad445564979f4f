#include "sweep/sweep_collect.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "sweep/sweep_item.h"

namespace usc {
namespace {

std::string num(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) return "";
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

const std::vector<std::string>& results_columns() {
  static const std::vector<std::string> cols = {
      "id", "index", "env", "agent", "label", "seed", "steps", "cost_limit", "episodes", "return_mean",
      "return_std", "cost_mean", "cost_std", "length_mean", "wall_seconds", "gradient_mse", "contrast_error",
      "entropy_error", "layouts", "cost_median", "cost_above_limit"};
  return cols;
}

CollectReport collect_sweep(const std::string& dir, const SweepManifest& m) {
  CollectReport rep;
  std::string csv;
  for (size_t i = 0; i < results_columns().size(); ++i) csv += (i ? "," : "") + results_columns()[i];
  csv += "\n";
  for (const auto& it : m.items) {
    const ItemPaths p = item_paths(dir, it);
    if (!std::filesystem::exists(p.result)) {
      ++rep.missing;
      continue;
    }
    nlohmann::json r;
    try {
      r = nlohmann::json::parse(read_file(p.result));
    } catch (const nlohmann::json::exception& e) {
      throw UscError(p.result + ": damaged result: " + e.what());
    }
    const nlohmann::json& ev = r.at("eval");
    const nlohmann::json cm = r.contains("costmap") ? r["costmap"].at("mean") : nlohmann::json::object();
    const std::string layouts = r.contains("costmap") ? std::to_string(r["costmap"].at("layouts").size()) : "";
    const std::vector<std::string> row = {
        it.id,          std::to_string(it.index), csv_field(it.env),          it.agent,
        csv_field(it.label), std::to_string(it.seed), std::to_string(it.steps), num(r, "cost_limit"),
        num(ev, "episodes"), num(ev, "return_mean"), num(ev, "return_std"), num(ev, "cost_mean"),
        num(ev, "cost_std"), num(ev, "length_mean"), num(r, "wall_seconds"), num(cm, "gradient_mse"),
        num(cm, "contrast_error"), num(cm, "entropy_error"), layouts, num(ev, "cost_median"),
        num(ev, "cost_above_limit")};
    for (size_t i = 0; i < row.size(); ++i) csv += (i ? "," : "") + row[i];
    csv += "\n";
    ++rep.rows;
  }
  rep.csv = dir + "/results.csv";
  write_file_atomic(rep.csv, csv);
  return rep;
}

}  // namespace usc
