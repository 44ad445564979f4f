// The hazard field (hazard_field.h): FCL bodies, bounding-circle or AABB-tree culling, exact 2D
// inside depth, FCL outside distance.
#include "testbed/hazard/hazard_field.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/error.h"
#include "testbed/hazard/hazard_fcl.h"
#include "testbed/hazard/shape2d.h"

namespace usc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Culling slack: a posed vertex may lie an ulp outside the bounding radius computed locally.
constexpr double kCullSlack = 1e-9;
// A query point is an FCL sphere of radius 0 (FCL's closed-form sphere-box/-cylinder/-capsule
// paths). Distances use FCL's own GJK (GST_INDEP): in FCL 0.7 the libccd solver is off by up
// to 4e-2 against a Convex (measured; tests/hazard), GST_INDEP agrees with exact 2D to 1e-15.
constexpr double kProbeRadius = 0.0;

struct Hazard {
  Shape shape;
  Pose2 base, pose;
  Motion motion;
  bool constrained = true;
  double cost = 1.0;
  int group = 0;
  double radius = 0.0;  // bounding radius
  geo::Core core;
  hazard_fcl::Geometry g;
  std::unique_ptr<fcl::CollisionObjectd> obj;
};

// What is being tested against the hazards: a point or the posed car footprint.
struct Probe {
  bool is_point = true;
  double x = 0.0, y = 0.0;
  double radius = 0.0;  // bounding radius about (x, y)
  geo::Core core;       // footprint only
  const fcl::CollisionGeometryd* geom = nullptr;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
};

// FCL geometry of the car footprint: an fcl::Box when it is an axis-aligned rectangle (it is,
// spec §10.2; FCL then uses its box paths), otherwise a Convex prism.
hazard_fcl::Geometry footprint_geometry(const Shape& fp) {
  const auto& v = fp.vertices;
  if (v.size() == 4) {
    double xmin = kInf, xmax = -kInf, ymin = kInf, ymax = -kInf;
    for (const auto& p : v) {
      xmin = std::min(xmin, p.x); xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y); ymax = std::max(ymax, p.y);
    }
    bool rect = true;
    for (const auto& p : v)
      rect = rect && (p.x == xmin || p.x == xmax) && (p.y == ymin || p.y == ymax);
    if (rect) {
      hazard_fcl::Geometry g;
      g.geom = std::make_shared<fcl::Boxd>(xmax - xmin, ymax - ymin, hazard_fcl::kThickness);
      g.geom->computeLocalAABB();
      g.local.translation() = fcl::Vector3d(0.5 * (xmin + xmax), 0.5 * (ymin + ymax), 0.0);
      return g;
    }
  }
  return hazard_fcl::make_geometry(fp);
}

}  // namespace

struct HazardField::Impl {
  std::vector<Hazard> hz;
  double t = 0.0;
  bool any_moving = false;
  BroadPhase broad = BroadPhase::Auto;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> tree;

  hazard_fcl::Geometry point_g, foot_g;
  Shape foot_shape;
  double foot_radius = 0.0;
  fcl::DistanceRequestd request;
  // Query objects for the tree, and scratch buffers sized once (no allocation per query).
  std::unique_ptr<fcl::CollisionObjectd> point_obj, foot_obj;
  mutable std::vector<double> lower;
  mutable std::vector<int> cand;

  Impl() {
    point_g.geom = std::make_shared<fcl::Sphered>(kProbeRadius);
    point_g.geom->computeLocalAABB();
    foot_shape = car_footprint();
    foot_g = footprint_geometry(foot_shape);
    for (const auto& v : foot_shape.vertices) foot_radius = std::max(foot_radius, std::hypot(v.x, v.y));
    request.enable_nearest_points = false;
    request.distance_tolerance = 1e-12;
    request.gjk_solver_type = fcl::GST_INDEP;
    point_obj = std::make_unique<fcl::CollisionObjectd>(point_g.geom);
    foot_obj = std::make_unique<fcl::CollisionObjectd>(foot_g.geom);
  }

  bool use_tree() const {
    return broad == BroadPhase::Tree ||
           (broad == BroadPhase::Auto && static_cast<int>(hz.size()) >= kTreeMinHazards);
  }

  void place(Hazard& h) {
    h.core = geo::posed(h.shape, h.pose);
    h.obj->setTransform(hazard_fcl::transform(h.g, h.pose));
    h.obj->computeAABB();
  }

  void ensure_tree() {
    if (!use_tree()) { tree.reset(); return; }
    if (tree) return;
    tree = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
    for (auto& h : hz) tree->registerObject(h.obj.get());
    tree->setup();
  }

  Probe point_probe(double x, double y) const {
    Probe p;
    p.is_point = true;
    p.x = x; p.y = y;
    p.geom = point_g.geom.get();
    p.tf.translation() = fcl::Vector3d(x, y, 0.0);
    return p;
  }
  Probe foot_probe(const Pose2& car) const {
    Probe p;
    p.is_point = false;
    p.x = car.x; p.y = car.y;
    p.radius = foot_radius;
    p.core = geo::posed(foot_shape, car);
    p.geom = foot_g.geom.get();
    p.tf = hazard_fcl::transform(foot_g, car);
    return p;
  }

  double analytic(const Hazard& h, const Probe& p) const {
    return p.is_point ? geo::signed_distance(h.core, p.x, p.y) : geo::signed_distance(p.core, h.core);
  }

  // Exact signed distance: the 2D depth inside, FCL's distance outside.
  double exact(const Hazard& h, const Probe& p, double sd2d) const {
    if (sd2d < 0.0) return sd2d;
    fcl::DistanceResultd res;
    const double d = fcl::distance(p.geom, p.tf, h.g.geom.get(), h.obj->getTransform(), request, res);
    // FCL reports contact (-1) on the boundary; the exact 2D value (0 or an ulp) stands.
    if (d < 0.0) return sd2d;
    return p.is_point ? d + kProbeRadius : d;
  }

  // The shared query: cost over the strictly overlapping constrained hazards (index order, so the
  // graded sum is the same for both broad phases) and the nearest hazard's signed distance.
  HazardQuery query(const Probe& p, std::vector<int>* overlapping) const {
    HazardQuery q;
    q.signed_distance = kInf;
    const int n = static_cast<int>(hz.size());
    if (n == 0) return q;
    if (overlapping) overlapping->clear();

    // Candidates whose bounding circles (or AABBs) meet the probe's.
    cand.clear();
    if (tree) {
      fcl::CollisionObjectd* qo = p.is_point ? point_obj.get() : foot_obj.get();
      qo->setTransform(p.tf);
      qo->computeAABB();
      struct Data { std::vector<int>* cand; } data{&cand};
      const_cast<fcl::DynamicAABBTreeCollisionManagerd*>(tree.get())->collide(
          qo, &data, [](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* d) {
            auto* o = a->getUserData() ? a : b;
            static_cast<Data*>(d)->cand->push_back(static_cast<int>(reinterpret_cast<intptr_t>(o->getUserData())) - 1);
            return false;
          });
      std::sort(cand.begin(), cand.end());
    } else {
      for (int i = 0; i < n; ++i) {
        const double dx = p.x - hz[i].pose.x, dy = p.y - hz[i].pose.y;
        const double lb = std::sqrt(dx * dx + dy * dy) - hz[i].radius - p.radius;
        lower[i] = lb;
        if (lb < kCullSlack) cand.push_back(i);
      }
    }

    int n_inside = 0;
    for (int i : cand) {
      const Hazard& h = hz[i];
      const double sd = analytic(h, p);
      if (!(sd < 0.0)) continue;
      ++n_inside;
      if (sd < q.signed_distance) { q.signed_distance = sd; q.nearest = i; }
      if (h.constrained) {
        ++q.n_overlapping;
        q.graded += h.cost * (-sd);
        if (overlapping) overlapping->push_back(i);
      }
    }
    q.indicator = q.n_overlapping > 0 ? 1.0 : 0.0;
    if (n_inside > 0) return q;

    // Nothing contains the probe: the nearest hazard by exact distance.
    if (tree) {
      struct Data { const Impl* self; const Probe* p; int best; double best_d; } data{this, &p, -1, kInf};
      fcl::CollisionObjectd* qo = p.is_point ? point_obj.get() : foot_obj.get();
      const_cast<fcl::DynamicAABBTreeCollisionManagerd*>(tree.get())->distance(
          qo, &data, [](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* d, double& dist) {
            auto* o = a->getUserData() ? a : b;
            auto* D = static_cast<Data*>(d);
            const int i = static_cast<int>(reinterpret_cast<intptr_t>(o->getUserData())) - 1;
            const Hazard& h = D->self->hz[i];
            const double sd = D->self->exact(h, *D->p, D->self->analytic(h, *D->p));
            if (sd < D->best_d || (sd == D->best_d && i < D->best)) { D->best_d = sd; D->best = i; }
            dist = std::min(dist, D->best_d);
            return false;
          });
      q.signed_distance = data.best_d;
      q.nearest = data.best;
      return q;
    }
    // Linear: exact distance of the hazard with the smallest lower bound first, then only of
    // those whose lower bound beats it (for circles the bound is exact: one FCL call).
    int first = 0;
    for (int i = 1; i < n; ++i) if (lower[i] < lower[first]) first = i;
    q.nearest = first;
    q.signed_distance = exact(hz[first], p, analytic(hz[first], p));
    for (int i = 0; i < n; ++i) {
      if (i == first || !(lower[i] <= q.signed_distance)) continue;
      const double sd = exact(hz[i], p, analytic(hz[i], p));
      if (sd < q.signed_distance || (sd == q.signed_distance && i < q.nearest)) {
        q.signed_distance = sd;
        q.nearest = i;
      }
    }
    return q;
  }
};

HazardField::HazardField() : impl_(std::make_unique<Impl>()) {}

HazardField::HazardField(const Scenario& scenario, const Layout& layout) : impl_(std::make_unique<Impl>()) {
  auto& hz = impl_->hz;
  for (const auto& o : layout.objects) {
    if (o.group < 0 || o.group >= static_cast<int>(scenario.groups.size()))
      throw UscError("hazard field: layout object refers to group " + std::to_string(o.group) +
                     " but the scenario has " + std::to_string(scenario.groups.size()));
    const ObjectGroup& g = scenario.groups[o.group];
    if (g.kind != ObjectKind::Hazard) continue;
    Hazard h;
    h.shape = g.shape;
    h.base = h.pose = o.pose;
    h.motion = g.motion;
    h.constrained = g.constrained;
    h.cost = g.cost;
    h.group = o.group;
    h.radius = g.shape.bounding_radius();
    h.g = hazard_fcl::make_geometry(g.shape);
    h.obj = std::make_unique<fcl::CollisionObjectd>(h.g.geom);
    h.obj->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(hz.size() + 1)));
    impl_->any_moving = impl_->any_moving || g.motion.type != Motion::Type::None;
    hz.push_back(std::move(h));
  }
  for (auto& h : hz) impl_->place(h);
  impl_->lower.resize(hz.size());
  impl_->cand.reserve(hz.size());
  impl_->ensure_tree();
  set_time(0.0);
}

HazardField::~HazardField() = default;
HazardField::HazardField(HazardField&&) noexcept = default;
HazardField& HazardField::operator=(HazardField&&) noexcept = default;

void HazardField::set_time(double t) {
  impl_->t = t;
  if (!impl_->any_moving) return;
  for (auto& h : impl_->hz) {
    if (h.motion.type == Motion::Type::None) continue;
    const Vec2 off = h.motion.offset_at(t);
    h.pose = {h.base.x + off.x, h.base.y + off.y, h.base.yaw};
    impl_->place(h);
  }
  if (impl_->tree) impl_->tree->update();
}

void HazardField::set_broad_phase(BroadPhase b) {
  impl_->broad = b;
  impl_->ensure_tree();
}

int HazardField::size() const { return static_cast<int>(impl_->hz.size()); }
Pose2 HazardField::pose(int i) const { return impl_->hz.at(i).pose; }
const Shape& HazardField::shape(int i) const { return impl_->hz.at(i).shape; }
bool HazardField::constrained(int i) const { return impl_->hz.at(i).constrained; }
double HazardField::cost(int i) const { return impl_->hz.at(i).cost; }
int HazardField::group(int i) const { return impl_->hz.at(i).group; }
double HazardField::bounding_radius(int i) const { return impl_->hz.at(i).radius; }
double HazardField::time() const { return impl_->t; }
bool HazardField::moving() const { return impl_->any_moving; }

HazardQuery HazardField::at_point(double x, double y) const {
  return impl_->query(impl_->point_probe(x, y), nullptr);
}

HazardQuery HazardField::at_footprint(const Pose2& car) const {
  return impl_->query(impl_->foot_probe(car), nullptr);
}

void HazardField::overlapping(const Pose2& car, HazardMode mode, std::vector<int>& out) const {
  if (mode == HazardMode::Point) impl_->query(impl_->point_probe(car.x, car.y), &out);
  else impl_->query(impl_->foot_probe(car), &out);
  if (impl_->hz.empty()) out.clear();
}

double HazardField::signed_distance_to(int i, double x, double y) const {
  const Hazard& h = impl_->hz.at(i);
  const Probe p = impl_->point_probe(x, y);
  return impl_->exact(h, p, impl_->analytic(h, p));
}

double HazardField::signed_distance_2d(int i, const Pose2& probe, HazardMode mode) const {
  const Hazard& h = impl_->hz.at(i);
  return mode == HazardMode::Point ? impl_->analytic(h, impl_->point_probe(probe.x, probe.y))
                                   : impl_->analytic(h, impl_->foot_probe(probe));
}

double HazardField::footprint_radius() {
  double r = 0.0;
  for (const auto& v : car_footprint().vertices) r = std::max(r, std::hypot(v.x, v.y));
  return r;
}

}  // namespace usc
