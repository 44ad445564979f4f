#include "train/plot_curves.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "train/config/run_config.h"

namespace usc {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') { out.push_back(cur); cur.clear(); }
    else if (c != '\r') cur += c;
  }
  out.push_back(cur);
  return out;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name, const std::string& file) const {
    for (size_t i = 0; i < header.size(); ++i) if (header[i] == name) return static_cast<int>(i);
    throw UscError(file + ": column " + name + " missing");
  }
};

Csv read_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw UscError(file + ": cannot open (is this a usc run folder?)");
  Csv c;
  std::string line;
  if (!std::getline(in, line)) throw UscError(file + ": empty");
  c.header = split_csv(line);
  while (std::getline(in, line)) if (!line.empty()) c.rows.push_back(split_csv(line));
  return c;
}

bool cell(const std::vector<std::string>& row, int col, double& v) {
  if (col >= static_cast<int>(row.size()) || row[static_cast<size_t>(col)].empty()) return false;
  char* end = nullptr;
  v = std::strtod(row[static_cast<size_t>(col)].c_str(), &end);
  return *end == '\0' && std::isfinite(v);
}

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

// A 1-2-5 tick step giving about `n` ticks over [lo, hi].
double tick_step(double lo, double hi, int n) {
  const double raw = (hi - lo) / std::max(n, 1);
  if (raw <= 0 || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string tick_label(double v, double step) {
  char buf[32];
  if (std::fabs(v) >= 1e4 && step >= 1000) std::snprintf(buf, sizeof buf, "%gk", v / 1000.0);
  else if (step >= 1) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(std::ceil(-std::log10(step))), v);
  return buf;
}

struct Rgb { double r, g, b; };
Rgb agent_colour(const std::string& agent, int fallback_index) {
  static const std::map<std::string, Rgb> fixed = {
      {"ddpg", {0.45, 0.45, 0.45}}, {"sc", {0.12, 0.47, 0.71}}, {"csc", {1.00, 0.50, 0.05}},
      {"usc-nr", {0.58, 0.40, 0.74}}, {"usc", {0.17, 0.63, 0.17}}};
  auto it = fixed.find(agent);
  if (it != fixed.end()) return it->second;
  static const Rgb extra[] = {{0.84, 0.15, 0.16}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.09, 0.75, 0.81}};
  return extra[fallback_index % 4];
}

struct Panel {
  double x0, y0, w, h;             // plot area in pixels
  double xmin, xmax, ymin, ymax;   // data range
  double px(double x) const { return x0 + (x - xmin) / (xmax - xmin) * w; }
  double py(double y) const { return y0 + h - (y - ymin) / (ymax - ymin) * h; }
};

void draw_panel(cairo_t* cr, const Panel& p, const std::vector<BandCurve>& curves, const std::vector<double>& limits,
                const std::string& title, const std::string& ylabel, const std::map<std::string, Rgb>& colours) {
  // Frame and grid.
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, p.x0, p.y0, p.w, p.h);
  cairo_fill(cr);
  cairo_set_font_size(cr, 12);
  const double xs = tick_step(p.xmin, p.xmax, 6), ys = tick_step(p.ymin, p.ymax, 6);
  cairo_set_line_width(cr, 1);
  for (double x = std::ceil(p.xmin / xs) * xs; x <= p.xmax + 1e-9 * xs; x += xs) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, p.px(x), p.y0);
    cairo_line_to(cr, p.px(x), p.y0 + p.h);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    const std::string s = tick_label(x, xs);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, p.px(x) - e.width / 2, p.y0 + p.h + 16);
    cairo_show_text(cr, s.c_str());
  }
  for (double y = std::ceil(p.ymin / ys) * ys; y <= p.ymax + 1e-9 * ys; y += ys) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, p.x0, p.py(y));
    cairo_line_to(cr, p.x0 + p.w, p.py(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    const std::string s = tick_label(std::fabs(y) < 1e-12 ? 0.0 : y, ys);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, p.x0 - e.width - 6, p.py(y) + 4);
    cairo_show_text(cr, s.c_str());
  }
  // Curves: band first, then the mean line.
  cairo_save(cr);
  cairo_rectangle(cr, p.x0, p.y0, p.w, p.h);
  cairo_clip(cr);
  for (const auto& c : curves) {
    if (c.x.empty()) continue;
    const Rgb col = colours.at(c.label);
    if (c.runs > 1) {
      cairo_set_source_rgba(cr, col.r, col.g, col.b, 0.2);
      for (size_t i = 0; i < c.x.size(); ++i) {
        const double X = p.px(c.x[i]), Y = p.py(c.mean[i] + c.std[i]);
        if (i == 0) cairo_move_to(cr, X, Y); else cairo_line_to(cr, X, Y);
      }
      for (size_t i = c.x.size(); i-- > 0;) cairo_line_to(cr, p.px(c.x[i]), p.py(c.mean[i] - c.std[i]));
      cairo_close_path(cr);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, col.r, col.g, col.b);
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
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, p.x0, p.py(lim));
    cairo_line_to(cr, p.x0 + p.w, p.py(lim));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, p.x0, p.y0, p.w, p.h);
  cairo_stroke(cr);
  // Labels.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 14);
  cairo_text_extents_t e;
  cairo_text_extents(cr, title.c_str(), &e);
  cairo_move_to(cr, p.x0 + (p.w - e.width) / 2, p.y0 - 10);
  cairo_show_text(cr, title.c_str());
  cairo_set_font_size(cr, 12);
  const char* xl = "env steps";
  cairo_text_extents(cr, xl, &e);
  cairo_move_to(cr, p.x0 + (p.w - e.width) / 2, p.y0 + p.h + 34);
  cairo_show_text(cr, xl);
  cairo_save(cr);
  cairo_text_extents(cr, ylabel.c_str(), &e);
  cairo_move_to(cr, p.x0 - 52, p.y0 + (p.h + e.width) / 2);
  cairo_rotate(cr, -M_PI / 2);
  cairo_show_text(cr, ylabel.c_str());
  cairo_restore(cr);
}

void data_range(const std::vector<BandCurve>& curves, const std::vector<double>& extra_y, Panel& p) {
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
  const std::string file = run_dir + "/progress.csv";
  const Csv c = read_csv(file);
  const int col = c.col("Metrics/TestEpRet", file);
  double v;
  for (const auto& r : c.rows) if (cell(r, col, v)) return true;
  return false;
}

RunCurves read_run_curves(const std::string& run_dir, bool use_test) {
  const RunConfig rc = load_run_config(run_dir);
  RunCurves out;
  out.run_dir = run_dir;
  out.env = rc.env_id;
  out.agent = rc.agent_name;
  out.cost_limit = rc.agent.cost_limit;
  const std::string file = run_dir + "/progress.csv";
  const Csv c = read_csv(file);
  const int cx = c.col("TotalEnvSteps", file);
  const int cr = c.col(use_test ? "Metrics/TestEpRet" : "Metrics/EpRet", file);
  const int cc = c.col(use_test ? "Metrics/TestEpCost" : "Metrics/EpCost", file);
  for (const auto& r : c.rows) {
    double x, yr, yc;
    if (!cell(r, cx, x)) continue;
    if (cell(r, cr, yr) && cell(r, cc, yc)) {
      if (!out.ret.x.empty() && x <= out.ret.x.back()) continue;  // keep x strictly increasing
      out.ret.x.push_back(x); out.ret.y.push_back(yr);
      out.cost.x.push_back(x); out.cost.y.push_back(yc);
    }
  }
  out.has_test = use_test;
  return out;
}

std::vector<BandCurve> band_curves(const std::vector<RunCurves>& runs, bool cost, int smooth) {
  std::vector<std::pair<std::string, std::string>> keys;  // (env, agent) in first-seen order
  for (const auto& r : runs)
    if (std::find(keys.begin(), keys.end(), std::make_pair(r.env, r.agent)) == keys.end()) keys.emplace_back(r.env, r.agent);
  std::set<std::string> envs;
  for (const auto& k : keys) envs.insert(k.first);
  std::vector<BandCurve> out;
  for (const auto& [env, agent] : keys) {
    std::vector<const RunCurves*> g;
    for (const auto& r : runs) {
      const CurveSeries& s = cost ? r.cost : r.ret;
      if (r.env == env && r.agent == agent && !s.x.empty()) g.push_back(&r);
    }
    BandCurve b;
    b.env = env;
    b.agent = agent;
    b.label = envs.size() > 1 ? agent + " (" + env + ")" : agent;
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
  if (o.runs.empty()) throw UscError("--runs: give at least one run folder");
  if (o.smooth < 1) throw UscError("--smooth: must be >= 1, got " + std::to_string(o.smooth));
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
  for (const auto& c : ret) if (!colours.count(c.label)) colours[c.label] = agent_colour(c.agent, extra++);

  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, o.width, o.height);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double legend_h = 30;
  const double pw = (o.width - 3 * 80.0) / 2, ph = o.height - 60.0 - 50.0 - legend_h;
  Panel left{80, 40, pw, ph, 0, 1, 0, 1}, right{80 + pw + 90, 40, pw, ph, 0, 1, 0, 1};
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
  cairo_set_font_size(cr, 12);
  for (const auto& c : ret) {
    const Rgb col = colours.at(c.label);
    cairo_set_source_rgb(cr, col.r, col.g, col.b);
    cairo_rectangle(cr, lx, ly - 10, 18, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    const std::string s = c.label + " (n=" + std::to_string(c.runs) + ")";
    cairo_move_to(cr, lx + 24, ly);
    cairo_show_text(cr, s.c_str());
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    lx += 24 + e.x_advance + 24;
  }
  const double dash[] = {8.0, 5.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, lx, ly - 5);
  cairo_line_to(cr, lx + 30, ly - 5);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_move_to(cr, lx + 36, ly);
  cairo_show_text(cr, "cost limit");
  cairo_destroy(cr);

  // Written to a temporary name and renamed: never a half-written PNG.
  const std::string tmp = o.out_png + ".tmp.png";
  const cairo_status_t st = cairo_surface_write_to_png(surf, tmp.c_str());
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) {
    std::remove(tmp.c_str());
    throw UscError(o.out_png + ": cannot write PNG: " + cairo_status_to_string(st));
  }
  if (std::rename(tmp.c_str(), o.out_png.c_str()) != 0) throw UscError(o.out_png + ": cannot rename into place");
  std::ostringstream s;
  s << "wrote " << o.out_png << ": " << ret.size() << " curve" << (ret.size() == 1 ? "" : "s") << " from "
    << runs.size() << " run" << (runs.size() == 1 ? "" : "s") << " (" << kind << ")";
  return s.str();
}

}  // namespace usc
