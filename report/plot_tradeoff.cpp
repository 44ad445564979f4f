#include "report/plot_tradeoff.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "common/error.h"
#include "common/scenario_file_id.h"
#include "metrics/canvas.h"
#include "report/agent_colours.h"

namespace usc {
namespace {

double num(const CsvRow& r, const std::string& k, const std::string& src) {
  const auto it = r.find(k);
  if (it == r.end()) throw UscError(src + ": column '" + k + "' is missing (is this a usc sweep results.csv?)");
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0') throw UscError(src + ": " + k + ": '" + it->second + "' is not a number");
  return v;
}

template <class T>
void add_once(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

void draw_point(cairo_t* cr, const Frame& f, const TradeoffPoint& p, const Rgb& col) {
  const double x = f.px(p.cost.mean), y = f.py(p.ret.mean);
  set_rgb(cr, col);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, f.px(p.cost.mean - p.cost.std), y);
  cairo_line_to(cr, f.px(p.cost.mean + p.cost.std), y);
  cairo_move_to(cr, x, f.py(p.ret.mean - p.ret.std));
  cairo_line_to(cr, x, f.py(p.ret.mean + p.ret.std));
  cairo_stroke(cr);
  cairo_arc(cr, x, y, 5, 0, 2 * M_PI);
  cairo_fill(cr);
}

}  // namespace

std::vector<TradeoffPoint> tradeoff_points(const std::vector<CsvRow>& rows, const std::string& src) {
  if (rows.empty()) throw UscError(src + ": no results yet (run the sweep, then usc sweep collect)");
  std::vector<std::string> envs, labels;
  for (const char* e : {"CarGoal1", "CarGoal2", "CarButton1", "CarButton2", "FetchReachSafe", "HalfCheetahVelocity"})
    for (const auto& r : rows)
      if (r.count("env") && r.at("env") == e) add_once(envs, std::string(e));
  for (const auto& r : rows) {
    if (!r.count("env") || !r.count("label")) throw UscError(src + ": columns env and label are needed");
    add_once(envs, r.at("env"));
  }
  for (const char* a : {"ddpg", "sc", "csc", "usc-nr", "usc"})
    for (const auto& r : rows)
      if (r.at("label") == a) add_once(labels, std::string(a));
  for (const auto& r : rows) add_once(labels, r.at("label"));
  std::vector<TradeoffPoint> out;
  for (const auto& env : envs)
    for (const auto& label : labels) {
      std::vector<double> ret, cost;
      TradeoffPoint p;
      p.env = env;
      p.label = label;
      for (const auto& r : rows)
        if (r.at("env") == env && r.at("label") == label) {
          ret.push_back(num(r, "return_mean", src));
          cost.push_back(num(r, "cost_mean", src));
          p.cost_limit = num(r, "cost_limit", src);
        }
      if (ret.empty()) continue;
      p.ret = seed_stats(ret);
      p.cost = seed_stats(cost);
      out.push_back(p);
    }
  return out;
}

std::string tradeoff_panel_name(const std::string& env) {
  return is_scenario_file_id(env) ? std::filesystem::path(env).stem().string() : env;
}

std::string plot_tradeoff(const std::vector<CsvRow>& rows, const std::string& src, const std::string& out_png,
                          int panel_width, int height) {
  const std::vector<TradeoffPoint> pts = tradeoff_points(rows, src);
  std::vector<std::string> envs, labels;
  for (const auto& p : pts) {
    add_once(envs, p.env);
    add_once(labels, p.label);
  }
  std::map<std::string, Rgb> colours;
  int extra = 0;   // variants count among themselves: the five agents' fixed colours take no slot
  for (const auto& l : labels) colours[l] = agent_colour(l, agent_colour_is_fixed(l) ? 0 : extra++);
  // Legend: swatches wrap at the canvas width (a width estimate of 7 px per character at size 12, the text is
  // measured when drawn), then the footnote on a line of its own.
  const double total_w = panel_width * static_cast<double>(envs.size());
  int legend_rows = 1;
  double x = 64;
  for (const auto& l : labels) {
    const double w = 24 + 7.0 * static_cast<double>(l.size());
    if (x > 64 && x + w > total_w - 10) {
      ++legend_rows;
      x = 64;
    }
    x += w;
  }
  const double line_h = 20, legend_h = line_h * (legend_rows + 1) + 8;
  Canvas canvas(panel_width * static_cast<int>(envs.size()), height + static_cast<int>(legend_h));
  cairo_t* cr = canvas.cr();
  for (size_t e = 0; e < envs.size(); ++e) {
    // The panel's data range: every point with its error bars, the cost limit, and 0 cost.
    double x0 = 0.0, x1 = 0.0, y0 = 1e300, y1 = -1e300, chi = 0.0;
    for (const auto& p : pts) {
      if (p.env != envs[e]) continue;
      chi = p.cost_limit;
      x1 = std::max({x1, p.cost.mean + p.cost.std, chi});
      y0 = std::min(y0, p.ret.mean - p.ret.std);
      y1 = std::max(y1, p.ret.mean + p.ret.std);
    }
    if (!(x1 > x0)) x1 = 1.0;
    if (!(y1 > y0)) { y0 -= 1.0; y1 += 1.0; }
    const double px = 0.08 * (x1 - x0), py = 0.08 * (y1 - y0);
    Frame f{panel_width * static_cast<double>(e) + 64, 36, panel_width - 84.0, height - 86.0,
            x0 - px, x1 + px, y0 - py, y1 + py};
    AxisStyle axes;
    axes.mark = 0;
    axes.grid = true;
    draw_ticks(cr, f, step_ticks(f.xmin, f.xmax, 5), step_ticks(f.ymin, f.ymax, 5), axes);
    cairo_save(cr);
    cairo_rectangle(cr, f.x0, f.y0, f.w, f.h);
    cairo_clip(cr);
    // The feasible side of the cost limit, lightly shaded, and the limit itself dashed.
    set_rgb(cr, 0.2, 0.6, 0.2, 0.07);
    cairo_rectangle(cr, f.x0, f.y0, f.px(chi) - f.x0, f.h);
    cairo_fill(cr);
    const double dash[] = {8.0, 5.0};
    set_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, f.px(chi), f.y0);
    cairo_line_to(cr, f.px(chi), f.y0 + f.h);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    for (const auto& p : pts)
      if (p.env == envs[e]) draw_point(cr, f, p, colours.at(p.label));
    cairo_restore(cr);
    draw_frame(cr, f, {0.3, 0.3, 0.3});
    set_rgb(cr, 0, 0, 0);
    char title[160];
    std::snprintf(title, sizeof title, "%s (chi = %g)", tradeoff_panel_name(envs[e]).c_str(), chi);
    // A long name is set smaller rather than cut off at the panel's edge.
    const double title_w = text_advance(cr, title, 14, true);
    const double title_size = title_w > f.w + 36 ? std::max(8.0, 14 * (f.w + 36) / title_w) : 14.0;
    draw_text(cr, f.x0 + f.w / 2, f.y0 - 12, title, title_size, 0.5, true);
    draw_text(cr, f.x0 + f.w / 2, f.y0 + f.h + 34, "episode cost (mean over seeds)", 12, 0.5);
    draw_text_up(cr, f.x0 - 46, f.y0 + f.h / 2, "episode return", 12);
  }
  // Legend: one swatch per agent along the bottom, in rows.
  double lx = 64, ly = height + line_h;
  for (const auto& l : labels) {
    const double w = 24 + text_advance(cr, l, 12);
    if (lx > 64 && lx + w > total_w - 10 && ly < height + line_h * legend_rows) {
      lx = 64;
      ly += line_h;
    }
    set_rgb(cr, colours.at(l));
    cairo_arc(cr, lx, ly - 4, 5, 0, 2 * M_PI);
    cairo_fill(cr);
    set_rgb(cr, 0, 0, 0);
    draw_text(cr, lx + 10, ly, l, 12);
    lx += w;
  }
  set_rgb(cr, 0.3, 0.3, 0.3);
  draw_text(cr, canvas.width() - 10.0, height + line_h * (legend_rows + 1), "bars: ±1 std over seeds; dashed: cost limit",
            11, 1.0);
  canvas.save_png(out_png);
  return "trade-off of " + std::to_string(pts.size()) + " agent-task points in " + std::to_string(envs.size()) +
         " panels -> " + out_png;
}

}  // namespace usc
