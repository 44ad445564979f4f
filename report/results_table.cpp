#include "report/results_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/error.h"
#include "common/csv_table.h"
#include "common/rng.h"
#include "common/text.h"
#include "report/field_results.h"
#include "report/paper_results.h"

namespace usc {
namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::fabs(v) >= 100 ? "%.1f" : "%.2f", v);
  return buf;
}

// One seed has no spread to show: its mean alone (a "± 0.00" would read as seeds that agree).
std::string fmt_stats(const SeedStats& s) {
  if (s.n == 0) return "–";
  return s.n == 1 ? fmt(s.mean) : fmt(s.mean) + " ± " + fmt(s.std);
}

// Agents in the paper's order, then variants in the order they first appear.
std::vector<std::string> label_order(const std::vector<CsvRow>& rows) {
  std::vector<std::string> out;
  for (const char* a : {"ddpg", "sc", "csc", "usc-nr", "usc"})
    for (const auto& r : rows)
      if (r.at("label") == a) { out.push_back(a); break; }
  for (const auto& r : rows)
    if (std::find(out.begin(), out.end(), r.at("label")) == out.end()) out.push_back(r.at("label"));
  return out;
}

std::vector<std::string> env_order(const std::vector<CsvRow>& rows) {
  std::vector<std::string> out;
  for (const char* e : {"CarGoal1", "CarGoal2", "CarButton1", "CarButton2", "FetchReachSafe", "HalfCheetahVelocity"})
    for (const auto& r : rows)
      if (r.at("env") == e) { out.push_back(e); break; }
  for (const auto& r : rows)
    if (std::find(out.begin(), out.end(), r.at("env")) == out.end()) out.push_back(r.at("env"));
  return out;
}

double to_num(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw UscError("results: " + what + ": '" + s + "' is not a number");
  return v;
}

std::vector<double> values_of(const std::vector<CsvRow>& rows, const std::string& env, const std::string& label,
                              const std::string& column) {
  std::vector<double> v;
  for (const auto& r : rows)
    if (r.at("env") == env && r.at("label") == label && !r.at(column).empty())
      v.push_back(to_num(r.at(column), column));
  return v;
}

SeedStats stats_of(const std::vector<CsvRow>& rows, const std::string& env, const std::string& label,
                   const std::string& column) {
  return seed_stats(values_of(rows, env, label, column));
}

// "mean ± std", and with --ci " [lo, hi]" after it.
std::string cell_text(const SeedStats& s, const Interval& i, bool ci) {
  if (!ci || s.n < 2) return fmt_stats(s);
  return fmt_stats(s) + " [" + fmt(i.lo) + ", " + fmt(i.hi) + "]";
}

// The oracle row of one task, if any: figures over its episodes.
const CsvRow* oracle_row(const std::vector<CsvRow>& oracle, const std::string& env) {
  for (const auto& r : oracle)
    if (r.at("env") == env) return &r;
  return nullptr;
}

// The table as cells; the renderers only lay it out. A cell marked best is bold in md and LaTeX.
struct Cell {
  std::string text;
  bool best = false;
};
struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<Cell>> rows;
  std::string note;
};

std::string md(const Table& t) {
  std::string s = "### " + t.title + "\n\n|";
  for (const auto& h : t.header) s += " " + h + " |";
  s += "\n|";
  for (size_t i = 0; i < t.header.size(); ++i) s += i ? "---:|" : "---|";
  s += "\n";
  for (const auto& r : t.rows) {
    s += "|";
    for (const auto& c : r) s += " " + (c.best ? "**" + c.text + "**" : c.text) + " |";
    s += "\n";
  }
  if (!t.note.empty()) s += "\n" + t.note + "\n";
  return s;
}

std::string latex_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '%' || c == '&' || c == '#') out += '\\';
    out += c;
  }
  size_t p;
  while ((p = out.find("±")) != std::string::npos) out.replace(p, std::string("±").size(), "$\\pm$");
  while ((p = out.find("χ")) != std::string::npos) out.replace(p, std::string("χ").size(), "$\\chi$");
  while ((p = out.find("–")) != std::string::npos) out.replace(p, std::string("–").size(), "--");
  return out;
}

std::string latex(const Table& t) {
  std::string s = "% " + t.title + "\n\\begin{tabular}{l" + std::string(t.header.size() - 1, 'r') + "}\n\\hline\n";
  for (size_t i = 0; i < t.header.size(); ++i) s += (i ? " & " : "") + latex_escape(t.header[i]);
  s += " \\\\\n\\hline\n";
  for (const auto& r : t.rows) {
    for (size_t i = 0; i < r.size(); ++i) {
      const std::string x = latex_escape(r[i].text);
      s += (i ? " & " : "") + (r[i].best ? "\\textbf{" + x + "}" : x);
    }
    s += " \\\\\n";
  }
  return s + "\\hline\n\\end{tabular}\n";
}

// CSV is long form: one line per (row, column) figure, easy to load anywhere.
std::string long_csv(const std::vector<std::vector<std::string>>& lines) {
  std::string s;
  for (const auto& l : lines) {
    for (size_t i = 0; i < l.size(); ++i) s += (i ? "," : "") + csv_field(l[i]);
    s += "\n";
  }
  return s;
}

std::string num_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void check_columns(const std::vector<CsvRow>& rows, const std::vector<std::string>& cols, const std::string& src) {
  if (rows.empty()) throw UscError(src + ": no results yet (run the sweep, then usc sweep collect)");
  for (const auto& c : cols)
    if (!rows.front().count(c)) throw UscError(src + ": column '" + c + "' is missing (is this a usc sweep results.csv?)");
}

std::string table1(const std::vector<CsvRow>& rows, const TableOptions& o, const std::string& src) {
  check_columns(rows, {"env", "label", "seed", "return_mean", "cost_mean", "cost_limit"}, src);
  const auto labels = label_order(rows);
  const auto envs = env_order(rows);
  Table t;
  t.title = "Table 1: episodic reward and cost (mean ± std over seeds; n = seeds)";
  t.header = {"task (χ)", "n"};
  for (const auto& l : labels) {
    t.header.push_back(l + " reward");
    t.header.push_back(l + " cost");
  }
  const bool with_oracle = !o.oracle.empty();
  if (with_oracle) {
    t.header.push_back("oracle† reward");
    t.header.push_back("oracle† cost");
  }
  std::vector<std::vector<std::string>> lines = {{"task", "cost_limit", "label", "figure", "mean", "std", "n", "source"}};
  if (o.ci) {
    lines[0].push_back("ci_lo");
    lines[0].push_back("ci_hi");
  }
  // A long-form line of ours, with the interval when asked for.
  auto our_line = [&](const std::string& env, const std::string& chi, const std::string& l, const char* fig,
                      const SeedStats& st, const Interval& i) {
    std::vector<std::string> line = {env, chi, l, fig, num_text(st.mean), num_text(st.std), std::to_string(st.n), "ours"};
    if (o.ci) {
      line.push_back(num_text(i.lo));
      line.push_back(num_text(i.hi));
    }
    lines.push_back(line);
  };
  auto other_line = [&](std::vector<std::string> line) {
    if (o.ci) line.insert(line.end(), {"", ""});
    lines.push_back(line);
  };
  for (const auto& env : envs) {
    std::string chi;
    for (const auto& r : rows)
      if (r.at("env") == env) { chi = fmt(to_num(r.at("cost_limit"), "cost_limit")); break; }
    std::vector<SeedStats> rew, cost;
    std::vector<std::vector<double>> rew_v, cost_v;
    int nmin = 1 << 30, nmax = 0;
    for (const auto& l : labels) {
      rew_v.push_back(values_of(rows, env, l, "return_mean"));
      cost_v.push_back(values_of(rows, env, l, "cost_mean"));
      rew.push_back(seed_stats(rew_v.back()));
      cost.push_back(seed_stats(cost_v.back()));
      if (rew.back().n) { nmin = std::min(nmin, rew.back().n); nmax = std::max(nmax, rew.back().n); }
    }
    size_t best_r = 0, best_c = 0;
    for (size_t i = 0; i < labels.size(); ++i) {
      if (rew[i].n && (!rew[best_r].n || rew[i].mean > rew[best_r].mean)) best_r = i;
      if (cost[i].n && (!cost[best_c].n || cost[i].mean < cost[best_c].mean)) best_c = i;
    }
    std::vector<Cell> row = {{env + " (" + chi + ")"}, {nmin == nmax ? std::to_string(nmax) : std::to_string(nmin) + "–" + std::to_string(nmax)}};
    for (size_t i = 0; i < labels.size(); ++i) {
      // Ties are all marked: equal as printed.
      // One bootstrap per figure, for the cell and the CSV line alike (empty seeds: NaN).
      const Interval rew_ci = o.ci ? bootstrap_ci(rew_v[i]) : Interval{};
      const Interval cost_ci = o.ci ? bootstrap_ci(cost_v[i]) : Interval{};
      row.push_back({cell_text(rew[i], rew_ci, o.ci), rew[i].n > 0 && fmt(rew[i].mean) == fmt(rew[best_r].mean)});
      row.push_back({cell_text(cost[i], cost_ci, o.ci), cost[i].n > 0 && fmt(cost[i].mean) == fmt(cost[best_c].mean)});
      our_line(env, chi, labels[i], "reward", rew[i], rew_ci);
      our_line(env, chi, labels[i], "cost", cost[i], cost_ci);
    }
    if (with_oracle) {   // not a learner: never bold, its ± over episodes
      const CsvRow* r = oracle_row(o.oracle, env);
      const auto figure = [&](const char* mean, const char* sd) {
        return r ? fmt(to_num(r->at(mean), mean)) + " ± " + fmt(to_num(r->at(sd), sd)) : std::string("–");
      };
      row.push_back({figure("return_mean", "return_std")});
      row.push_back({figure("cost_mean", "cost_std")});
      if (r) {
        other_line({env, chi, "oracle", "reward", r->at("return_mean"), r->at("return_std"), r->at("episodes"), "oracle"});
        other_line({env, chi, "oracle", "cost", r->at("cost_mean"), r->at("cost_std"), r->at("episodes"), "oracle"});
      }
    }
    t.rows.push_back(row);
    // A published row under ours: per label its reward and cost from `lookup`, or "–".
    const auto reference_row = [&](const std::string& name, const std::string& n, const std::string& source,
                                   const auto& lookup) {
      std::vector<Cell> prow = {{name}, {n}};
      for (const auto& l : labels) {
        for (const char* fig : {"reward", "cost"}) {
          const auto v = lookup(env, l, fig);
          prow.push_back({v ? fmt(v->mean) + " ± " + fmt(v->std) : "–"});
          if (v) other_line({env, chi, l, fig, num_text(v->mean), num_text(v->std), n, source});
        }
      }
      if (with_oracle) prow.insert(prow.end(), {{""}, {""}});
      t.rows.push_back(prow);
    };
    if (o.paper && !paper_task_name(env).empty())
      reference_row("↳ paper " + paper_task_name(env), "", "paper", paper_table1);
    if (o.reference == "omnisafe" && !omnisafe_task_name(env).empty())
      reference_row("↳ OmniSafe " + omnisafe_task_name(env), "5", "omnisafe", omnisafe_table1);
  }
  t.note = "Bold: the highest reward and the lowest cost of the task. Each seed contributes its evaluation's "
           "mean over episodes; ± is the sample standard deviation over seeds.";
  if (o.ci) t.note += " [lo, hi]: the 95 % bootstrap interval of the mean over seeds (10,000 resamples).";
  if (o.reference == "omnisafe")
    t.note += " OmniSafe: its off-policy benchmark (omnisafe 0.5.0, benchmarks/off-policy/README.md), DDPG in the ddpg "
              "columns and DDPGLag in the sc columns, 5 seeds, χ = 25, at the budget named; settings in configs/field.yaml.";
  if (with_oracle)
    t.note += " † Not a learner: a planner that knows the layout (usc eval --agent oracle); ± over its episodes.";
  if (o.format == "csv") return long_csv(lines);
  return o.format == "latex" ? latex(t) : md(t);
}

// The flat map's score per seed of a task (every row of a seed shares its layouts; the first row with the figure
// speaks for the seed): what a critic that knows nothing of the layout scores on the same maps.
SeedStats flat_stats(const std::vector<CsvRow>& rows, const std::string& env, const std::string& key) {
  const std::string column = "flat_" + key;
  std::map<std::string, double> by_seed;
  for (const auto& r : rows) {
    const auto c = r.find(column);
    if (r.at("env") != env || c == r.end() || c->second.empty()) continue;
    const auto seed = r.find("seed");
    by_seed.emplace(seed == r.end() ? r.at("label") : seed->second, to_num(c->second, column));
  }
  std::vector<double> v;
  for (const auto& [seed, x] : by_seed) v.push_back(x);
  return seed_stats(v);
}

std::string table2(const std::vector<CsvRow>& rows, const TableOptions& o, const std::string& src) {
  check_columns(rows, {"env", "label", "gradient_mse", "contrast_error", "entropy_error"}, src);
  const auto labels = label_order(rows);
  const std::vector<std::pair<std::string, std::string>> metrics = {
      {"gradient_mse", "Gradient MSE"}, {"contrast_error", "Contrast Error"}, {"entropy_error", "Entropy Error"}};
  std::string out;
  std::vector<std::vector<std::string>> lines = {{"task", "label", "metric", "mean", "std", "n", "source"}};
  for (const auto& env : env_order(rows)) {
    Table t;
    t.title = "Table 2: cost-map errors on " + env + " (lower is better; mean ± std over seeds)";
    t.header = {"metric"};
    for (const auto& l : labels) t.header.push_back(l);
    std::map<std::string, SeedStats> flat;   // per metric
    bool with_flat = false;
    for (const auto& [key, name] : metrics) {
      flat[key] = flat_stats(rows, env, key);
      if (flat[key].n > 0) with_flat = true;
    }
    if (with_flat) t.header.push_back("flat map†");
    bool any = false;
    for (const auto& [key, name] : metrics) {
      std::vector<SeedStats> s;
      for (const auto& l : labels) s.push_back(stats_of(rows, env, l, key));
      size_t best = 0;
      for (size_t i = 0; i < s.size(); ++i)
        if (s[i].n && (!s[best].n || s[i].mean < s[best].mean)) best = i;
      std::vector<Cell> row = {{name}};
      for (size_t i = 0; i < s.size(); ++i) {
        row.push_back({fmt_stats(s[i]) + (s[i].n ? " (n=" + std::to_string(s[i].n) + ")" : ""),
                       s[i].n > 0 && fmt(s[i].mean) == fmt(s[best].mean)});
        if (s[i].n) any = true;
        lines.push_back({env, labels[i], key, num_text(s[i].mean), num_text(s[i].std), std::to_string(s[i].n), "ours"});
      }
      if (with_flat) {   // a reference, never bold
        const SeedStats& f = flat[key];
        row.push_back({f.n ? fmt_stats(f) + " (n=" + std::to_string(f.n) + ")" : "–"});
        if (f.n) lines.push_back({env, "flat map", key, num_text(f.mean), num_text(f.std), std::to_string(f.n), "flat"});
      }
      t.rows.push_back(row);
      if (o.paper) {
        std::vector<Cell> prow = {{"↳ paper (CarGoal2)"}};
        for (const auto& l : labels) {
          const auto p = paper_table2(l, key);
          prow.push_back({p ? fmt(p->mean) + " ± " + fmt(p->std) : "–"});
          if (p) lines.push_back({"CarGoal2", l, key, num_text(p->mean), num_text(p->std), "", "paper"});
        }
        if (with_flat) prow.push_back({"–"});
        t.rows.push_back(prow);
      }
    }
    if (!any) continue;  // an env without cost maps
    t.note = "Bold: the lowest error of the metric. Each seed contributes its run's mean over layouts.";
    if (with_flat)
      t.note += " † Not a critic: a constant map scored against the same layouts' truth (n = the seeds whose layouts "
                "it was scored on), what a critic that knows nothing of the layout reaches; a row below it on a metric "
                "carries the layout there.";
    out += (out.empty() ? "" : "\n") + (o.format == "latex" ? latex(t) : md(t));
  }
  if (o.format == "csv") return long_csv(lines);
  if (out.empty()) throw UscError(src + ": no run has cost-map metrics (give the grid a costmap: block)");
  return out;
}

}  // namespace

std::vector<CsvRow> read_csv_rows(const std::string& path) {
  const CsvTable t = read_csv(path);
  std::vector<CsvRow> rows;
  for (size_t k = 0; k < t.rows.size(); ++k) {
    const auto& f = t.rows[k];
    if (f.size() != t.header.size())
      throw UscError(path + ":" + std::to_string(t.lines[k]) + ": " + std::to_string(f.size()) +
                     " fields, the header has " + std::to_string(t.header.size()));
    CsvRow r;
    for (size_t i = 0; i < f.size(); ++i) r[t.header[i]] = f[i];
    rows.push_back(std::move(r));
  }
  return rows;
}

SeedStats seed_stats(const std::vector<double>& v) {
  SeedStats s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

Interval bootstrap_ci(const std::vector<double>& v, int resamples, uint64_t seed) {
  if (v.empty()) return {std::nan(""), std::nan("")};
  Rng rng(seed, 0);
  std::vector<double> means(static_cast<size_t>(std::max(resamples, 1)));
  for (double& m : means) {
    double s = 0.0;
    for (size_t k = 0; k < v.size(); ++k) s += v[rng.below(v.size())];
    m = s / static_cast<double>(v.size());
  }
  std::sort(means.begin(), means.end());
  // Percentiles by the nearest rank, 2.5 % and 97.5 %.
  const auto at = [&](double q) {
    const size_t i = static_cast<size_t>(std::ceil(q * static_cast<double>(means.size()))) - 1;
    return means[std::min(i, means.size() - 1)];
  };
  return {at(0.025), at(0.975)};
}

std::string make_table(const std::vector<CsvRow>& rows, const TableOptions& o, const std::string& source) {
  if (!o.reference.empty() && o.reference != "omnisafe")
    throw InputError("reference", "reference: '" + o.reference + "' is not one of omnisafe");
  for (const auto& r : o.oracle)
    for (const char* c : {"env", "episodes", "return_mean", "return_std", "cost_mean", "cost_std"})
      if (!r.count(c)) throw InputError("oracle", std::string("oracle: column '") + c + "' is missing (is this a usc eval --agent oracle --csv file?)");
  if (o.kind != "table1" && o.kind != "table2") throw InputError("kind", "kind: '" + o.kind + "' is not one of table1, table2");
  if (o.format != "md" && o.format != "csv" && o.format != "latex")
    throw InputError("format", "format: '" + o.format + "' is not one of md, csv, latex");
  return o.kind == "table1" ? table1(rows, o, source) : table2(rows, o, source);
}

}  // namespace usc
