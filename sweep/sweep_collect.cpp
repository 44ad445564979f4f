#include "sweep/sweep_collect.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/error.h"
#include "common/text.h"
#include "metrics/costmap_report.h"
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

// One CSV line of already quoted cells.
void append_row(std::string& csv, const std::vector<std::string>& cells) {
  for (size_t i = 0; i < cells.size(); ++i) csv += (i ? "," : "") + cells[i];
  csv += "\n";
}

// The flat map's scores on the item's layouts (costmap/layout-J), mean over layouts: what its maps are read against.
nlohmann::json flat_means(const ItemPaths& p, size_t layouts) {
  double g = 0.0, c = 0.0, e = 0.0;
  for (size_t j = 0; j < layouts; ++j) {
    const MapMetrics m = flat_prediction_metrics(p.dir + "/costmap/layout-" + std::to_string(j));
    g += m.grad_mse / layouts;
    c += m.contrast_error / layouts;
    e += m.entropy_error / layouts;
  }
  return {{"gradient_mse", g}, {"contrast_error", c}, {"entropy_error", e}};
}

struct KeptRow {
  std::vector<std::string> cells;   // in results_columns() order
  std::string where;                // FILE:LINE
};

// The rows of the keep files by id, each checked against the manifest item of that id.
std::map<std::string, KeptRow> read_kept_rows(const std::vector<std::string>& files, const SweepManifest& m,
                                              int& foreign) {
  std::map<std::string, const SweepItem*> by_id;
  for (const auto& it : m.items) by_id[it.id] = &it;
  std::map<std::string, KeptRow> kept;
  for (const std::string& f : files) {
    const CsvTable t = read_csv(f);
    std::vector<int> col;   // -1: a column the file's build did not write yet (left empty)
    for (const std::string& name : results_columns())
      col.push_back(name.rfind("flat_", 0) == 0 && std::find(t.header.begin(), t.header.end(), name) == t.header.end()
                        ? -1
                        : t.column(name));
    for (size_t r = 0; r < t.rows.size(); ++r) {
      const std::string where = f + ":" + std::to_string(t.lines[r]);
      auto cell = [&](int c) -> std::string {
        return c >= 0 && c < static_cast<int>(t.rows[r].size()) ? t.rows[r][c] : "";
      };
      const std::string id = cell(col[0]);
      const auto item = by_id.find(id);
      if (item == by_id.end()) {
        ++foreign;
        continue;
      }
      const auto seen = kept.find(id);
      if (seen != kept.end()) throw UscError(where + ": id " + id + " appears again (first at " + seen->second.where + ")");
      const SweepItem& it = *item->second;
      const std::pair<const char*, std::string> expect[] = {
          {"index", std::to_string(it.index)}, {"env", it.env},     {"agent", it.agent},
          {"label", it.label},                 {"seed", std::to_string(it.seed)}, {"steps", std::to_string(it.steps)}};
      KeptRow k{{}, where};
      for (size_t c = 0; c < col.size(); ++c) k.cells.push_back(cell(col[c]));
      for (const auto& [name, want] : expect) {
        const size_t c = static_cast<size_t>(
            std::find(results_columns().begin(), results_columns().end(), name) - results_columns().begin());
        if (k.cells[c] != want)
          throw UscError(where + ": id " + id + ": " + name + " is '" + k.cells[c] + "', the manifest's item has '" +
                         want + "'");
      }
      // Cells are copied as read; quote again what needs it (a scenario path with a comma).
      for (std::string& v : k.cells) v = csv_field(v);
      kept.emplace(id, std::move(k));
    }
  }
  return kept;
}

}  // namespace

const std::vector<std::string>& results_columns() {
  static const std::vector<std::string> cols = {
      "id", "index", "env", "agent", "label", "seed", "steps", "cost_limit", "episodes", "return_mean",
      "return_std", "cost_mean", "cost_std", "length_mean", "wall_seconds", "gradient_mse", "contrast_error",
      "entropy_error", "layouts", "cost_median", "cost_above_limit", "flat_gradient_mse", "flat_contrast_error",
      "flat_entropy_error"};
  return cols;
}

CollectReport collect_sweep(const std::string& dir, const SweepManifest& m, const std::vector<std::string>& keep) {
  CollectReport rep;
  const std::map<std::string, KeptRow> kept = read_kept_rows(keep, m, rep.foreign);
  std::string csv;
  append_row(csv, results_columns());
  for (const auto& it : m.items) {
    const ItemPaths p = item_paths(dir, it);
    if (!std::filesystem::exists(p.result)) {
      const auto k = kept.find(it.id);
      if (k == kept.end()) {
        ++rep.missing;
        continue;
      }
      append_row(csv, k->second.cells);
      ++rep.rows;
      ++rep.kept;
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
    const nlohmann::json flat =
        r.contains("costmap") ? flat_means(p, r["costmap"].at("layouts").size()) : nlohmann::json::object();
    const std::vector<std::string> row = {
        it.id,          std::to_string(it.index), csv_field(it.env),          it.agent,
        csv_field(it.label), std::to_string(it.seed), std::to_string(it.steps), num(r, "cost_limit"),
        num(ev, "episodes"), num(ev, "return_mean"), num(ev, "return_std"), num(ev, "cost_mean"),
        num(ev, "cost_std"), num(ev, "length_mean"), num(r, "wall_seconds"), num(cm, "gradient_mse"),
        num(cm, "contrast_error"), num(cm, "entropy_error"), layouts, num(ev, "cost_median"),
        num(ev, "cost_above_limit"), num(flat, "gradient_mse"), num(flat, "contrast_error"),
        num(flat, "entropy_error")};
    append_row(csv, row);
    ++rep.rows;
  }
  rep.csv = dir + "/results.csv";
  write_file_atomic(rep.csv, csv);
  return rep;
}

}  // namespace usc
