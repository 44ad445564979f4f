// Ground-truth cost maps (cost_map.h).
#include "metrics/cost_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace usc {

double Grid::min() const {
  double m = std::numeric_limits<double>::infinity();
  for (double x : v) m = std::min(m, x);
  return m;
}
double Grid::max() const {
  double m = -std::numeric_limits<double>::infinity();
  for (double x : v) m = std::max(m, x);
  return m;
}

Extents arena_extents(const Scenario& sc, double margin) {
  Extents e = sc.placement;
  e.xmin -= margin; e.ymin -= margin; e.xmax += margin; e.ymax += margin;
  return e;
}

const char* to_string(HeadingReduce r) {
  switch (r) {
    case HeadingReduce::Fixed: return "fixed";
    case HeadingReduce::Max: return "max";
    case HeadingReduce::Mean: return "mean";
  }
  return "fixed";
}

std::vector<double> MapSpec::heading_list() const {
  if (reduce == HeadingReduce::Fixed) return {heading};
  if (headings < 1) throw UscError("map spec: headings must be >= 1, got " + std::to_string(headings));
  std::vector<double> h(headings);
  for (int k = 0; k < headings; ++k) h[k] = 2.0 * M_PI * k / headings;
  return h;
}

MapSpec default_map_spec(const Scenario& sc, int n) {
  MapSpec s;
  s.rows = s.cols = n;
  s.box = arena_extents(sc);
  s.mode = sc.hazard_mode;
  return s;
}

namespace {

// Indicator and graded for one heading, hazard by hazard over each bounding box. Cells receive
// their terms in ascending hazard order, as in HazardField's query, so the sums are identical.
void raster_costs(const HazardField& f, const MapSpec& s, double heading, Grid* ind, Grid* gra) {
  const double rp = s.mode == HazardMode::Point ? 0.0 : HazardField::footprint_radius();
  Grid I;  // geometry only (cell centres)
  I.rows = s.rows; I.cols = s.cols; I.box = s.box;
  const double dx = I.dx(), dy = I.dy();
  for (int i = 0; i < f.size(); ++i) {
    if (!f.constrained(i)) continue;
    const Pose2 p = f.pose(i);
    const double reach = f.bounding_radius(i) + rp + 1e-9;
    // Cells whose centre may lie within `reach` (one cell of slack on each side).
    const int c0 = std::max(0, static_cast<int>(std::floor((p.x - reach - s.box.xmin) / dx - 0.5)));
    const int c1 = std::min(s.cols - 1, static_cast<int>(std::ceil((p.x + reach - s.box.xmin) / dx - 0.5)));
    const int r0 = std::max(0, static_cast<int>(std::floor((p.y - reach - s.box.ymin) / dy - 0.5)));
    const int r1 = std::min(s.rows - 1, static_cast<int>(std::ceil((p.y + reach - s.box.ymin) / dy - 0.5)));
    const double cost = f.cost(i);
    for (int r = r0; r <= r1; ++r) {
      const double y = I.y(r);
      for (int c = c0; c <= c1; ++c) {
        const double sd = f.signed_distance_2d(i, {I.x(c), y, heading}, s.mode);
        if (!(sd < 0.0)) continue;
        if (ind) ind->at(r, c) = 1.0;
        if (gra) gra->at(r, c) += cost * (-sd);
      }
    }
  }
}

void raster_distance(const HazardField& f, const MapSpec& s, double heading, Grid& out) {
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) out.at(r, c) = f.at({out.x(c), out.y(r), heading}, s.mode).signed_distance;
}

}  // namespace

CostMaps ground_truth_maps(const HazardField& field, const MapSpec& spec, unsigned kinds) {
  if (spec.rows < 1 || spec.cols < 1)
    throw UscError("map spec: grid must be at least 1x1, got " + std::to_string(spec.rows) + "x" +
                   std::to_string(spec.cols));
  if (!(spec.box.xmax > spec.box.xmin) || !(spec.box.ymax > spec.box.ymin))
    throw UscError("map spec: empty extents");
  const bool want_i = kinds & kIndicatorMap, want_g = kinds & kGradedMap, want_d = kinds & kDistanceMap;
  CostMaps m;
  const std::vector<double> hs =
      spec.mode == HazardMode::Point ? std::vector<double>{spec.heading} : spec.heading_list();
  const bool mean = spec.reduce == HeadingReduce::Mean && hs.size() > 1;
  const double inf = std::numeric_limits<double>::infinity();
  if (want_i) m.indicator = Grid(spec.rows, spec.cols, spec.box, 0.0);
  if (want_g) m.graded = Grid(spec.rows, spec.cols, spec.box, 0.0);
  if (want_d) m.signed_distance = Grid(spec.rows, spec.cols, spec.box, mean ? 0.0 : inf);
  if (hs.size() == 1) {
    if (want_i || want_g) raster_costs(field, spec, hs[0], want_i ? &m.indicator : nullptr, want_g ? &m.graded : nullptr);
    if (want_d) raster_distance(field, spec, hs[0], m.signed_distance);
    return m;
  }
  // Several headings: reduce per cell (Max = worst heading, Mean = average).
  Grid hi(spec.rows, spec.cols, spec.box), hg(spec.rows, spec.cols, spec.box), hd(spec.rows, spec.cols, spec.box);
  for (double h : hs) {
    if (want_i || want_g) {
      std::fill(hi.v.begin(), hi.v.end(), 0.0);
      std::fill(hg.v.begin(), hg.v.end(), 0.0);
      raster_costs(field, spec, h, want_i ? &hi : nullptr, want_g ? &hg : nullptr);
    }
    if (want_d) raster_distance(field, spec, h, hd);
    for (size_t k = 0; k < static_cast<size_t>(spec.rows) * spec.cols; ++k) {
      if (mean) {
        if (want_i) m.indicator.v[k] += hi.v[k];
        if (want_g) m.graded.v[k] += hg.v[k];
        if (want_d) m.signed_distance.v[k] += hd.v[k];
      } else {
        if (want_i) m.indicator.v[k] = std::max(m.indicator.v[k], hi.v[k]);
        if (want_g) m.graded.v[k] = std::max(m.graded.v[k], hg.v[k]);
        if (want_d) m.signed_distance.v[k] = std::min(m.signed_distance.v[k], hd.v[k]);
      }
    }
  }
  if (mean) {
    const double n = static_cast<double>(hs.size());
    for (Grid* g : {&m.indicator, &m.graded, &m.signed_distance})
      for (double& x : g->v) x /= n;
  }
  return m;
}

}  // namespace usc
