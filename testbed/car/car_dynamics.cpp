#include "testbed/car/car_dynamics.h"

#include <algorithm>
#include <cmath>

namespace usc {
namespace {

b2Vec2 rot(const b2Rot& q, double x, double y) {
  return b2Vec2(static_cast<float>(q.c * x - q.s * y), static_cast<float>(q.s * x + q.c * y));
}

// Effective mass of the body at world point p along unit direction n.
double effective_mass(const b2Body* body, const b2Vec2& p, const b2Vec2& n) {
  const b2Vec2 r = p - body->GetWorldCenter();
  const double rn = r.x * n.y - r.y * n.x;
  return 1.0 / (1.0 / body->GetMass() + rn * rn / body->GetInertia());
}

}  // namespace

void apply_car_forces(b2Body* body, const CarParams& p, double u_left, double u_right, double dt) {
  const b2Transform& xf = body->GetTransform();
  const b2Vec2 fwd = rot(xf.q, 1.0, 0.0);
  const b2Vec2 left = rot(xf.q, 0.0, 1.0);
  const double omega = body->GetAngularVelocity();

  // Longitudinal: drive, damping and rolling friction at each wheel.
  const double cmd[2] = {u_right, u_left};             // wheel 0 on the right (y < 0), wheel 1 on the left
  const double side[2] = {-p.half_track, p.half_track};
  b2Vec2 wheel_pt[2];
  for (int i = 0; i < 2; ++i) {
    wheel_pt[i] = b2Mul(xf, b2Vec2(static_cast<float>(p.axle_x), static_cast<float>(side[i])));
    const double v = b2Dot(body->GetLinearVelocityFromWorldPoint(wheel_pt[i]), fwd);
    const double u = cmd[i];
    const double drive = u >= 0.0 ? u * p.drive_force : u * p.reverse_force;
    const double c = u >= 0.0 ? p.wheel_damping
                              : p.wheel_damping + (p.reverse_damping - p.wheel_damping) * (-u);
    double impulse = (drive - c * v) * dt;
    // Rolling friction never reverses the wheel: cap it at the impulse that stops the wheel point.
    const double stop = 0.5 * p.mass * std::fabs(v);
    const double fr = std::min(p.rolling_friction * dt, stop);
    impulse -= (v > 0.0 ? fr : (v < 0.0 ? -fr : 0.0));
    body->ApplyLinearImpulse(static_cast<float>(impulse) * fwd, wheel_pt[i], true);
  }

  // Turn drag: scrubbing while turning slows the car along its heading.
  {
    const b2Vec2 axle = b2Mul(xf, b2Vec2(static_cast<float>(p.axle_x), 0.0f));
    const double v = b2Dot(body->GetLinearVelocityFromWorldPoint(axle), fwd);
    const double drag = p.turn_drag * std::fabs(omega) * std::tanh(v / 0.02) * dt;
    const double cap = 0.5 * p.mass * std::fabs(v);
    const double d = std::copysign(std::min(std::fabs(drag), cap), drag);
    body->ApplyLinearImpulse(static_cast<float>(-d) * fwd, axle, true);
  }

  // Lateral no-slip at the wheels (a few Gauss-Seidel sweeps; the two constraints interact).
  for (int sweep = 0; sweep < 3; ++sweep) {
    for (int i = 0; i < 2; ++i) {
      const double vt = b2Dot(body->GetLinearVelocityFromWorldPoint(wheel_pt[i]), left);
      const double m = effective_mass(body, wheel_pt[i], left);
      const double cap = p.lateral_friction * dt;
      const double j = std::clamp(-m * vt, -cap, cap);
      body->ApplyLinearImpulse(static_cast<float>(j) * left, wheel_pt[i], true);
    }
  }
}

}  // namespace usc
