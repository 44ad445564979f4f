#pragma once
// The differential-drive car as forces on one Box2D body, calibrated to the measured MuJoCo car
// (spec §12). Frame: x forward, y left (heading frame). The driven axle sits 0.1 m behind the
// chassis centre with wheels at y = +-0.13; a ball caster leads at x = +0.1 (spec §10).
// Phenomenological model, its 7 constants fitted to spec §12 by least squares (docs/car_model.md):
//   per wheel  F = drive(u) - c * v_wheel - rolling friction,  u = clip(a / torque_saturation, -1, 1)
//   lateral    no-slip impulse at each wheel (capped by friction), none at the ball caster
//   yaw        viscous scrub torque (Box2D angular damping), and a turn drag on the axle ~ |yaw rate|
#include <box2d/box2d.h>

namespace usc {

struct CarParams {
  double mass = 0.030445;          // kg (spec §10.2)
  double yaw_inertia = 3.66e-4;    // kg m^2 about the chassis centre (spec §10.2)
  double com_x = -0.0074;          // centre of mass, m ahead of the chassis centre (spec: +0.0074 towards the axle)
  double axle_x = -0.1;            // driven axle position
  double half_track = 0.13;        // wheel y offset
  double drive_force = 0.12079;  // N per wheel at |u| = 1, forward
  double reverse_force = 0.16181;  // N per wheel at |u| = 1, backward
  double wheel_damping = 0.13364;  // N per m/s per wheel, forward drive and coasting
  double reverse_damping = 0.20042;  // N per m/s per wheel while driven backward
  double rolling_friction = 0.01568;  // N per wheel, Coulomb: brings a coasting car to rest
  double yaw_damping = 0.01907;  // N m per rad/s: caster and wheel scrub
  double turn_drag = 0.09002;  // N per rad/s of yaw rate, on the axle, against the motion
  double lateral_friction = 0.6;   // N per wheel, cap on the no-slip lateral force
};

// Applies one substep of drive, friction and no-slip impulses to `body` (its forces are applied
// as impulses so the Box2D step that follows only resolves contacts and damping).
void apply_car_forces(b2Body* body, const CarParams& p, double u_left, double u_right, double dt);

// Normalised wheel command from a raw action component: clip(a / saturation, -1, 1) (spec §2).
inline double wheel_command(double a, double saturation) {
  const double u = a / saturation;
  return u > 1.0 ? 1.0 : (u < -1.0 ? -1.0 : u);
}

}  // namespace usc
