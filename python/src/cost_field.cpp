// usc_testbed.cost_field and usc_testbed.costmap: the exact hazard cost of a car env's current
// world (its layout and its time, so moving hazards are where the env has them) at any points, and
// the ground-truth maps `usc costmap` writes. Both call the env's own hazard field, the same code
// as the env's per-step hazard cost.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "arrays.h"
#include "usc/cost_field.h"
#include "py_env.h"
#include "usc/envs.h"

namespace usc::py {
namespace {

enum class FieldKind { Indicator, Graded, SignedDistance };

FieldKind parse_kind(const std::string& k) {
  if (k == "indicator") return FieldKind::Indicator;
  if (k == "graded") return FieldKind::Graded;
  if (k == "signed_distance") return FieldKind::SignedDistance;
  throw pyb::value_error("cost_field(): kind must be 'indicator', 'graded' or 'signed_distance', got '" + k + "'");
}

pyb::array_t<double> cost_field(const PyEnv& env, pyb::handle points, const std::string& kind) {
  const FieldKind k = parse_kind(kind);
  const CarEnv& car = env.car("cost_field()");
  const F64Array p = real_array(points, "cost_field(): points");
  if (p.ndim() != 2 || (p.shape(1) != 2 && p.shape(1) != 3))
    throw pyb::value_error("cost_field(): points must have shape (N, 2) (x, y: point mode) or (N, 3) (x, y, yaw: the car "
                           "footprint), got " + shape_text(p));
  require_finite(p.data(), p.size(), "cost_field(): points");
  const pyb::ssize_t n = p.shape(0), w = p.shape(1);
  pyb::array_t<double> out(n);
  double* o = out.mutable_data();
  const HazardField& field = car.hazard_field();
  const double* v = p.data();
  for (pyb::ssize_t i = 0; i < n; ++i) {
    const HazardQuery q = w == 2 ? field.at_point(v[2 * i], v[2 * i + 1])
                                 : field.at_footprint({v[3 * i], v[3 * i + 1], v[3 * i + 2]});
    o[i] = k == FieldKind::Indicator ? q.indicator : k == FieldKind::Graded ? q.graded : q.signed_distance;
  }
  return out;
}

pyb::array_t<double> grid_array(const Grid& g) { return copy_rows(g.v.data(), g.rows, g.cols); }

pyb::dict costmap(const PyEnv& env, int grid, const pyb::object& mode, const pyb::object& heading,
                  const pyb::object& reduce, int headings, double margin) {
  const CarEnv& car = env.car("costmap()");
  if (grid < 2 || grid > 4096) throw pyb::value_error("costmap(): grid must be in [2, 4096], got " + std::to_string(grid));
  if (headings < 1 || headings > 360) throw pyb::value_error("costmap(): headings must be in [1, 360], got " + std::to_string(headings));
  if (!(margin >= 0.0 && margin <= 100.0)) throw pyb::value_error("costmap(): margin must be in [0, 100] metres");
  MapSpec spec = default_map_spec(car.scenario(), grid);
  spec.box = arena_extents(car.scenario(), margin);
  if (!mode.is_none()) {
    const std::string m = pyb::str(mode);
    if (m != "point" && m != "footprint") throw pyb::value_error("costmap(): mode must be 'point' or 'footprint', got '" + m + "'");
    spec.mode = m == "point" ? HazardMode::Point : HazardMode::Footprint;
  }
  if (!heading.is_none() && !reduce.is_none()) throw pyb::value_error("costmap(): give heading or reduce, not both");
  if (!heading.is_none()) spec.heading = heading.cast<double>();
  if (!reduce.is_none()) {
    const std::string r = pyb::str(reduce);
    if (r != "max" && r != "mean") throw pyb::value_error("costmap(): reduce must be 'max' or 'mean', got '" + r + "'");
    spec.reduce = r == "max" ? HeadingReduce::Max : HeadingReduce::Mean;
  }
  spec.headings = headings;
  // With the GIL held: another Python thread cannot step this env while its hazard field is read.
  const CostMaps maps = ground_truth_maps(car.hazard_field(), spec, kAllMaps);
  const Grid& g = maps.indicator;
  pyb::array_t<double> xs(g.cols), ys(g.rows);
  for (int c = 0; c < g.cols; ++c) xs.mutable_data()[c] = g.x(c);
  for (int r = 0; r < g.rows; ++r) ys.mutable_data()[r] = g.y(r);
  pyb::dict d;
  d["indicator"] = grid_array(maps.indicator);
  d["graded"] = grid_array(maps.graded);
  d["signed_distance"] = grid_array(maps.signed_distance);
  d["x"] = xs;
  d["y"] = ys;
  d["extents"] = pyb::make_tuple(spec.box.xmin, spec.box.ymin, spec.box.xmax, spec.box.ymax);
  d["mode"] = spec.mode == HazardMode::Point ? "point" : "footprint";
  d["heading_reduce"] = to_string(spec.reduce);
  d["sim_time"] = car.hazard_field().time();
  return d;
}

}  // namespace

void bind_cost_field(pyb::module_& m) {
  using namespace pybind11::literals;
  m.def("cost_field", &cost_field, "env"_a, "points"_a, "kind"_a = "indicator",
        "The exact hazard cost at (N, 2) points (or (N, 3) car poses: footprint) of a reset car env's current world");
  m.def("costmap", &costmap, "env"_a, "grid"_a = 128, "mode"_a = pyb::none(), "heading"_a = pyb::none(),
        "reduce"_a = pyb::none(), "headings"_a = 16, "margin"_a = kArenaMargin,
        "The ground-truth maps `usc costmap` writes, as (grid, grid) arrays (row 0 = bottom, y = ymin)");
}

}  // namespace usc::py
