#include "report/plot_curves.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "common/error.h"
#include "metrics/canvas.h"
#include "report/agent_colours.h"
#include "train/config/run_config.h"
#include "common/csv_table.h"
#include "train/run_log.h"
#include "sweep/sweep_item.h"

namespace usc {
namespace {

std::vector<double> smoothed(const std::vector<double>& y, int w) {
  if (w <= 1) return y;
  std::vector<double> out(y.size());
  for (size_t i = 0; i < y.size(); ++i) {
    const size_t lo = i + 1 >= static_cast<size_t>(w) ? i + 1 - static_cast<size_t>(w) : 0;
    double s = 0;
    for (size_t k = lo; k <= i; ++k) s += y[k];
    out[i] = s / static_cast<double>(i - lo + 1);
  }
  return out;
}

double interp(const CurveSeries& s, const std::vector<double>& y, double x) {
  if (x <= s.x.front()) return y.front();
  if (x >= s.x.back()) return y.back();
  const auto it = std::upper_bound(s.x.begin(), s.x.end(), x);
  const size_t i = static_cast<size_t>(it - s.x.begin());
  const double t = (x - s.x[i - 1]) / (s.x[i] - s.x[i - 1]);
  return y[i - 1] + t * (y[i] - y[i - 1]);
}

void draw_panel(cairo_t* cr, const Frame& p, const std::vector<BandCurve>& curves, const std::vector<double>& limits,
                const std::string& title, const std::string& ylabel, const std::map<std::string, Rgb>& colours) {
  // Background, grid and tick labels; the frame goes on top of the curves.
  set_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, p.x0, p.y0, p.w, p.h);
  cairo_fill(cr);
  AxisStyle axes;
  axes.font = 12;
  axes.mark = 0;
  axes.grid = true;
  axes.ink = {0.2, 0.2, 0.2};
  draw_ticks(cr, p, step_ticks(p.xmin, p.xmax, 6), step_ticks(p.ymin, p.ymax, 6), axes);
  // Curves: band first, then the mean line.
  cairo_save(cr);
  cairo_rectangle(cr, p.x0, p.y0, p.w, p.h);
  cairo_clip(cr);
  for (const auto& c : curves) {
    if (c.x.empty()) continue;
    const Rgb col = colours.at(c.label);
    if (c.runs > 1) {
      set_rgb(cr, col.r, col.g, col.b, 0.2);
      for (size_t i = 0; i < c.x.size(); ++i) {
        const double X = p.px(c.x[i]), Y = p.py(c.mean[i] + c.std[i]);
        if (i == 0) cairo_move_to(cr, X, Y); else cairo_line_to(cr, X, Y);
      }
      for (size_t i = c.x.size(); i-- > 0;) cairo_line_to(cr, p.px(c.x[i]), p.py(c.mean[i] - c.std[i]));
      cairo_close_path(cr);
      cairo_fill(cr);
    }
    set_rgb(cr, col);
    cairo_set_line_width(cr, 2);
    for (size_t i = 0; i < c.x.size(); ++i) {
      if (i == 0) cairo_move_to(cr, p.px(c.x[i]), p.py(c.mean[i]));
      else cairo_line_to(cr, p.px(c.x[i]), p.py(c.mean[i]));
    }
    if (c.x.size() == 1) cairo_arc(cr, p.px(c.x[0]), p.py(c.mean[0]), 3, 0, 2 * M_PI);
    cairo_stroke(cr);
  }
  const double dash[] = {8.0, 5.0};
  for (double lim : limits) {
    set_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, p.x0, p.py(lim));
    cairo_line_to(cr, p.x0 + p.w, p.py(lim));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  cairo_restore(cr);
  draw_frame(cr, p, {0.3, 0.3, 0.3});
  set_rgb(cr, 0, 0, 0);
  draw_text(cr, p.x0 + p.w / 2, p.y0 - 10, title, 14, 0.5);
  draw_text(cr, p.x0 + p.w / 2, p.y0 + p.h + 34, "env steps", 12, 0.5);
  draw_text_up(cr, p.x0 - 52, p.y0 + p.h / 2, ylabel, 12);
}

void data_range(const std::vector<BandCurve>& curves, const std::vector<double>& extra_y, Frame& p) {
  p.xmin = 0; p.xmax = 1; p.ymin = 1e300; p.ymax = -1e300;
  for (const auto& c : curves)
    for (size_t i = 0; i < c.x.size(); ++i) {
      p.xmax = std::max(p.xmax, c.x[i]);
      p.ymin = std::min(p.ymin, c.mean[i] - c.std[i]);
      p.ymax = std::max(p.ymax, c.mean[i] + c.std[i]);
    }
  for (double y : extra_y) { p.ymin = std::min(p.ymin, y); p.ymax = std::max(p.ymax, y); }
  if (p.ymin > p.ymax) { p.ymin = 0; p.ymax = 1; }
  if (p.ymax - p.ymin < 1e-9) { p.ymin -= 0.5; p.ymax += 0.5; }
  const double pad = 0.05 * (p.ymax - p.ymin);
  p.ymin -= pad;
  p.ymax += pad;
}

}  // namespace

bool run_has_test_rows(const std::string& run_dir) {
  const CsvTable c = read_csv(run_dir + "/progress.csv");
  const int col = c.column(progress_csv::kTestEpRet);
  double v;
  for (size_t r = 0; r < c.rows.size(); ++r) if (c.number(r, col, v)) return true;
  return false;
}

RunCurves read_run_curves(const std::string& run_dir, bool use_test) {
  const RunConfig rc = load_run_config(run_dir);
  RunCurves out;
  out.run_dir = run_dir;
  out.env = rc.env_id;
  out.agent = rc.agent_name;
  out.label = item_label_of_run(run_dir);
  out.cost_limit = rc.agent.cost_limit;
  const CsvTable c = read_csv(run_dir + "/progress.csv");
  const int cx = c.column(progress_csv::kTotalEnvSteps);
  const int cr = c.column(use_test ? progress_csv::kTestEpRet : progress_csv::kEpRet);
  const int cc = c.column(use_test ? progress_csv::kTestEpCost : progress_csv::kEpCost);
  for (size_t r = 0; r < c.rows.size(); ++r) {
    double x, yr, yc;
    if (!c.number(r, cx, x)) continue;
    if (c.number(r, cr, yr) && c.number(r, cc, yc)) {
      if (!out.ret.x.empty() && x <= out.ret.x.back()) continue;  // keep x strictly increasing
      out.ret.x.push_back(x); out.ret.y.push_back(yr);
      out.cost.x.push_back(x); out.cost.y.push_back(yc);
    }
  }
  out.has_test = use_test;
  return out;
}

std::vector<BandCurve> band_curves(const std::vector<RunCurves>& runs, bool cost, int smooth) {
  const auto row_of = [](const RunCurves& r) -> const std::string& { return r.label.empty() ? r.agent : r.label; };
  std::vector<std::pair<std::string, std::string>> keys;  // (env, row) in first-seen order
  for (const auto& r : runs)
    if (std::find(keys.begin(), keys.end(), std::make_pair(r.env, row_of(r))) == keys.end()) keys.emplace_back(r.env, row_of(r));
  std::set<std::string> envs;
  for (const auto& k : keys) envs.insert(k.first);
  std::vector<BandCurve> out;
  for (const auto& [env, row] : keys) {
    std::vector<const RunCurves*> g;
    for (const auto& r : runs) {
      const CurveSeries& s = cost ? r.cost : r.ret;
      if (r.env == env && row_of(r) == row && !s.x.empty()) g.push_back(&r);
    }
    BandCurve b;
    b.env = env;
    b.row = row;
    b.label = envs.size() > 1 ? row + " (" + env + ")" : row;
    b.runs = static_cast<int>(g.size());
    if (g.empty()) { out.push_back(b); continue; }
    double xend = 1e300;
    std::vector<std::vector<double>> ys;
    for (const auto* r : g) {
      const CurveSeries& s = cost ? r->cost : r->ret;
      xend = std::min(xend, s.x.back());
      ys.push_back(smoothed(s.y, smooth));
    }
    const CurveSeries& base = cost ? g[0]->cost : g[0]->ret;
    for (double x : base.x) {
      if (x > xend) break;
      double m = 0, v = 0;
      std::vector<double> vals;
      for (size_t i = 0; i < g.size(); ++i) vals.push_back(interp(cost ? g[i]->cost : g[i]->ret, ys[i], x));
      for (double y : vals) m += y;
      m /= static_cast<double>(vals.size());
      for (double y : vals) v += (y - m) * (y - m);
      b.x.push_back(x);
      b.mean.push_back(m);
      b.std.push_back(std::sqrt(v / static_cast<double>(vals.size())));
    }
    out.push_back(b);
  }
  return out;
}

std::string plot_learning_curves(const PlotOptions& o) {
  if (o.runs.empty()) throw InputError("runs", "runs: give at least one run folder");
  if (o.smooth < 1) throw InputError("smooth", "smooth: must be >= 1, got " + std::to_string(o.smooth));
  bool use_test = !o.force_train;
  for (const auto& r : o.runs) use_test = use_test && run_has_test_rows(r);
  std::vector<RunCurves> runs;
  for (const auto& r : o.runs) runs.push_back(read_run_curves(r, use_test));
  const auto ret = band_curves(runs, false, o.smooth);
  const auto cost = band_curves(runs, true, o.smooth);
  std::vector<double> limits;
  std::set<std::string> envs;
  for (const auto& r : runs) {
    envs.insert(r.env);
    if (std::find(limits.begin(), limits.end(), r.cost_limit) == limits.end()) limits.push_back(r.cost_limit);
  }
  std::map<std::string, Rgb> colours;
  int extra = 0;
  // As in the trade-off picture: the five agents keep their colours, any other row (a variant) takes the next extra.
  for (const auto& c : ret)
    if (!colours.count(c.label)) colours[c.label] = agent_colour(c.row, agent_colour_is_fixed(c.row) ? 0 : extra++);

  const Canvas canvas(o.width, o.height);
  cairo_t* cr = canvas.cr();
  const double legend_h = 30;
  const double pw = (o.width - 3 * 80.0) / 2, ph = o.height - 60.0 - 50.0 - legend_h;
  Frame left{80, 40, pw, ph, 0, 1, 0, 1}, right{80 + pw + 90, 40, pw, ph, 0, 1, 0, 1};
  data_range(ret, {}, left);
  data_range(cost, limits, right);
  right.xmax = left.xmax = std::max(left.xmax, right.xmax);
  std::string env_text;
  for (const auto& e : envs) env_text += (env_text.empty() ? "" : ", ") + e;
  const std::string kind = use_test ? "test episodes" : "training episodes";
  draw_panel(cr, left, ret, {}, "Return (" + kind + ") - " + env_text, "episode return", colours);
  draw_panel(cr, right, cost, limits, "Cost (" + kind + ") - " + env_text, "episode cost", colours);
  // Legend along the bottom.
  double lx = 80;
  const double ly = o.height - 14.0;
  for (const auto& c : ret) {
    set_rgb(cr, colours.at(c.label));
    cairo_rectangle(cr, lx, ly - 10, 18, 10);
    cairo_fill(cr);
    set_rgb(cr, 0, 0, 0);
    const std::string s = c.label + " (n=" + std::to_string(c.runs) + ")";
    draw_text(cr, lx + 24, ly, s, 12);
    lx += 24 + text_advance(cr, s, 12) + 24;
  }
  const double dash[] = {8.0, 5.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, lx, ly - 5);
  cairo_line_to(cr, lx + 30, ly - 5);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  draw_text(cr, lx + 36, ly, "cost limit", 12);
  canvas.save_png(o.out_png);
  std::ostringstream s;
  s << "wrote " << o.out_png << ": " << ret.size() << " curve" << (ret.size() == 1 ? "" : "s") << " from "
    << runs.size() << " run" << (runs.size() == 1 ? "" : "s") << " (" << kind << ")";
  return s.str();
}

}  // namespace usc
