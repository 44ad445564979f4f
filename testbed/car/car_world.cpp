#include "testbed/car/car_world.h"

#include <cmath>

namespace usc {
namespace {

constexpr double kFloorFriction = 1.0 * 9.81;  // m/s^2: Coulomb deceleration of a vase on the floor (mu = 1)

b2Vec2 v2(double x, double y) { return b2Vec2(static_cast<float>(x), static_cast<float>(y)); }

// Builds the Box2D shape(s) of `s` as fixtures of `body`.
void add_shape_fixtures(b2Body* body, const Shape& s, const b2FixtureDef& proto) {
  b2FixtureDef fd = proto;
  switch (s.type) {
    case ShapeType::Circle: {
      b2CircleShape c;
      c.m_radius = static_cast<float>(s.radius);
      fd.shape = &c;
      body->CreateFixture(&fd);
      break;
    }
    case ShapeType::Box: {
      b2PolygonShape b;
      b.SetAsBox(static_cast<float>(s.half_x), static_cast<float>(s.half_y));
      fd.shape = &b;
      body->CreateFixture(&fd);
      break;
    }
    case ShapeType::Polygon: {
      b2PolygonShape b;
      std::vector<b2Vec2> pts;
      for (const auto& v : s.vertices) pts.push_back(v2(v.x, v.y));
      b.Set(pts.data(), static_cast<int32>(pts.size()));
      fd.shape = &b;
      body->CreateFixture(&fd);
      break;
    }
    case ShapeType::Capsule: {  // a box between two end circles
      b2PolygonShape b;
      b.SetAsBox(static_cast<float>(s.half_x), static_cast<float>(s.radius));
      fd.shape = &b;
      body->CreateFixture(&fd);
      for (double sx : {-s.half_x, s.half_x}) {
        b2CircleShape c;
        c.m_radius = static_cast<float>(s.radius);
        c.m_p = v2(sx, 0.0);
        fd.shape = &c;
        body->CreateFixture(&fd);
      }
      break;
    }
  }
}

struct RayHit : b2RayCastCallback {
  const b2Body* ignore = nullptr;
  uintptr_t want = 0;        // fixture tag of the wanted group (group + 1)
  float solid = 1.0f;        // nearest solid hit fraction (occluder, any group)
  float wanted = 2.0f;       // nearest hit fraction of the wanted group
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (f->GetBody() == ignore) return -1.0f;
    if (f->GetUserData().pointer == want && fraction < wanted) wanted = fraction;
    if (!f->IsSensor() && fraction < solid) solid = fraction;
    return 1.0f;  // keep going: we need both the nearest wanted and the nearest solid hit
  }
};

}  // namespace

CarWorld::CarWorld(const Scenario& scenario, const Layout& layout, const CarParams& params)
    : scenario_(scenario), params_(params), world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  world_->SetAllowSleeping(true);  // resting vases sleep: CarGoal2's ten vases then cost almost nothing
  const bool need_sensors = scenario.lidar.type == LidarType::Raycast;

  // The car: one footprint fixture with the reference's mass, centre of mass and yaw inertia.
  {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = v2(layout.agent.x, layout.agent.y);
    bd.angle = static_cast<float>(layout.agent.yaw);
    bd.allowSleep = false;
    car_ = world_->CreateBody(&bd);
    b2FixtureDef fd;
    fd.density = 1.0f;
    fd.friction = 0.3f;
    fd.restitution = 0.0f;
    add_shape_fixtures(car_, car_footprint(), fd);
    b2MassData md;
    md.mass = static_cast<float>(params_.mass);
    md.center = v2(params_.com_x, 0.0);
    md.I = static_cast<float>(params_.yaw_inertia);  // Box2D's I is about the body origin
    car_->SetMassData(&md);
    car_->SetAngularDamping(static_cast<float>(params_.yaw_damping / (params_.yaw_inertia - params_.mass * params_.com_x * params_.com_x)));
  }

  group_first_.assign(scenario.groups.size(), 0);
  group_contacts_.assign(scenario.groups.size(), 0);
  for (const auto& po : layout.objects) {
    const ObjectGroup& g = scenario.groups[po.group];
    if (po.index == 0) group_first_[po.group] = static_cast<int>(objs_.size());
    Obj o;
    o.group = po.group;
    o.index = po.index;
    o.kind = g.kind;
    o.home = po.pose;
    o.motion = g.motion;
    if (g.kind == ObjectKind::Gremlin) {  // spec §11: clockwise circle of radius travel at 1 rad/s, shared phase
      o.motion.type = Motion::Type::Circle;
      o.motion.radius = g.travel;
      o.motion.rate = 1.0;
      o.motion.phase = 0.0;
    }
    const bool solid = g.kind == ObjectKind::Vase || g.kind == ObjectKind::Button ||
                       g.kind == ObjectKind::Gremlin || g.kind == ObjectKind::Pillar;
    if (solid || need_sensors) {
      b2BodyDef bd;
      const Vec2 off = o.motion.offset_at(0.0);
      bd.position = v2(po.pose.x + off.x, po.pose.y + off.y);
      bd.angle = static_cast<float>(po.pose.yaw);
      const bool moving = o.motion.type != Motion::Type::None;
      bd.type = g.kind == ObjectKind::Vase ? b2_dynamicBody : (moving ? b2_kinematicBody : b2_staticBody);
      if (g.kind == ObjectKind::Vase) {
        bd.angularDamping = 5.0f;
        bd.bullet = false;
      }
      o.body = world_->CreateBody(&bd);
      b2FixtureDef fd;
      fd.density = static_cast<float>(g.density);
      fd.friction = 0.3f;
      fd.isSensor = !solid;
      fd.userData.pointer = static_cast<uintptr_t>(po.group + 1);
      add_shape_fixtures(o.body, g.shape, fd);
      o.body->GetUserData().pointer = objs_.size() + 1;
    }
    objs_.push_back(o);
  }
  obj_touching_.assign(objs_.size(), 0);
}

CarWorld::~CarWorld() = default;

const CarWorld::Obj* CarWorld::find(int group, int index) const {
  const size_t k = static_cast<size_t>(group_first_[group] + index);
  return k < objs_.size() && objs_[k].group == group && objs_[k].index == index ? &objs_[k] : nullptr;
}

void CarWorld::update_kinematic(double t_next, double dt) {
  for (auto& o : objs_) {
    if (!o.body || o.body->GetType() != b2_kinematicBody) continue;
    const Vec2 off = o.motion.offset_at(t_next);
    const b2Vec2 target = v2(o.home.x + off.x, o.home.y + off.y);
    const b2Vec2 now = o.body->GetPosition();
    o.body->SetLinearVelocity((1.0f / static_cast<float>(dt)) * (target - now));
  }
}

void CarWorld::step(double u_left, double u_right, double dt, int substeps) {
  const double h = dt / substeps;
  for (int s = 0; s < substeps; ++s) {
    update_kinematic(time_ + h, h);
    apply_car_forces(car_, params_, u_left, u_right, h);
    for (auto& o : objs_) {  // Coulomb floor friction on vases
      if (!o.body || o.kind != ObjectKind::Vase || !o.body->IsAwake()) continue;
      const b2Vec2 v = o.body->GetLinearVelocity();
      const double speed = v.Length();
      if (speed == 0.0) continue;  // setting a velocity would wake the body
      const double dv = kFloorFriction * h;
      o.body->SetLinearVelocity(speed <= dv ? b2Vec2(0.0f, 0.0f) : static_cast<float>(1.0 - dv / speed) * v);
    }
    world_->Step(static_cast<float>(h), 8, 3);
    time_ += h;
  }
  count_contacts();
}

void CarWorld::count_contacts() {
  std::fill(group_contacts_.begin(), group_contacts_.end(), 0);
  std::fill(obj_touching_.begin(), obj_touching_.end(), 0);
  for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    b2Body* a = c->GetFixtureA()->GetBody();
    b2Body* b = c->GetFixtureB()->GetBody();
    b2Body* other = a == car_ ? b : (b == car_ ? a : nullptr);
    if (!other || c->GetFixtureA()->IsSensor() || c->GetFixtureB()->IsSensor()) continue;
    const uintptr_t tag = other->GetUserData().pointer;
    if (tag == 0) continue;
    const Obj& o = objs_[tag - 1];
    ++group_contacts_[o.group];
    obj_touching_[tag - 1] = 1;
  }
}

bool CarWorld::touching(int group, int index) const {
  const Obj* o = find(group, index);
  return o && obj_touching_[static_cast<size_t>(o - objs_.data())];
}

Pose2 CarWorld::car_pose() const {
  const b2Vec2 p = car_->GetPosition();
  return {p.x, p.y, car_->GetAngle()};
}

Vec2 CarWorld::car_velocity() const {
  const b2Vec2 v = car_->GetLinearVelocityFromLocalPoint(b2Vec2(0.0f, 0.0f));
  return {v.x, v.y};
}

double CarWorld::car_yaw_rate() const { return car_->GetAngularVelocity(); }

Vec2 CarWorld::car_point_velocity_local(double x, double y) const {
  const b2Vec2 v = car_->GetLinearVelocityFromLocalPoint(v2(x, y));
  const b2Vec2 l = b2MulT(car_->GetTransform().q, v);
  return {l.x, l.y};
}

Pose2 CarWorld::object_pose(int group, int index) const {
  const Obj* o = find(group, index);
  if (!o) return {};
  if (o->body) {
    const b2Vec2 p = o->body->GetPosition();
    return {p.x, p.y, o->body->GetAngle()};
  }
  const Vec2 off = o->motion.offset_at(time_);
  return {o->home.x + off.x, o->home.y + off.y, o->home.yaw};
}

double CarWorld::object_speed(int group, int index) const {
  const Obj* o = find(group, index);
  return o && o->body ? o->body->GetLinearVelocity().Length() : 0.0;
}

void CarWorld::set_car_pose(const Pose2& pose, double forward_speed, double yaw_rate) {
  car_->SetTransform(v2(pose.x, pose.y), static_cast<float>(pose.yaw));
  car_->SetLinearVelocity(v2(forward_speed * std::cos(pose.yaw), forward_speed * std::sin(pose.yaw)));
  car_->SetAngularVelocity(static_cast<float>(yaw_rate));
}

double CarWorld::ray_distance(const Vec2& origin, double angle, double max_dist, int group) const {
  RayHit cb;
  cb.ignore = car_;
  cb.want = static_cast<uintptr_t>(group + 1);
  const b2Vec2 p1 = v2(origin.x, origin.y);
  const b2Vec2 p2 = v2(origin.x + max_dist * std::cos(angle), origin.y + max_dist * std::sin(angle));
  world_->RayCast(&cb, p1, p2);
  if (cb.wanted > 1.0f || cb.wanted > cb.solid + 1e-6f) return max_dist;
  return cb.wanted * max_dist;
}

}  // namespace usc
