#pragma once
// Learning curves (`usc plot`): two panels, episode return and episode cost against env steps, one
// colour per row, mean +- 1 std band over the runs (seeds) of the same row and env (a row: the agent, or
// the sweep item's label when the run sits in a sweep, so that two variants of one agent stay apart), the cost
// limit as a dashed line. Test-round figures are used when every run has them, else training
// episodes. Reads progress.csv by the column names run_log.h writes; drawn on the canvas of the
// scene pictures (metrics/canvas.h).
#include <string>
#include <vector>

namespace usc {

struct CurveSeries {
  std::vector<double> x, y;
};

struct RunCurves {
  std::string run_dir, env, agent;
  std::string label;           // the sweep item's label (item_label_of_run), "" outside a sweep: the row is the agent
  double cost_limit = 0.0;
  CurveSeries ret, cost;       // the columns chosen (test or train)
  bool has_test = false;
};

// Reads RUN/config.json and RUN/progress.csv; `use_test` picks the TestEp columns.
RunCurves read_run_curves(const std::string& run_dir, bool use_test);
bool run_has_test_rows(const std::string& run_dir);

struct BandCurve {
  std::string label, row, env;   // label: the row, with " (env)" when the picture has several envs
  std::vector<double> x, mean, std;
  int runs = 0;
};

// Groups runs by (env, label) and averages them on the x values of the group's first run (others
// interpolated linearly, up to the shortest run). `smooth` = moving-average window in rows (1 = off).
std::vector<BandCurve> band_curves(const std::vector<RunCurves>& runs, bool cost, int smooth);

struct PlotOptions {
  std::vector<std::string> runs;
  std::string out_png;
  int smooth = 1;
  bool force_train = false;     // plot training episodes even when test rows exist
  int width = 1200, height = 480;
};

// Returns a one-line description of what was drawn. Throws UscError on unreadable runs.
std::string plot_learning_curves(const PlotOptions& opts);

}  // namespace usc
