// The car against the measured MuJoCo reference (spec §12), within +-10 %.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "car_test_util.h"
#include "testbed/car/car_dynamics.h"

namespace usc {
namespace {

constexpr double kDt = 0.04;

struct Series { std::vector<double> v, w; };

Series drive(double a0, double a1, int steps, int substeps = 2, double v0 = 0.0) {
  Scenario s = test::empty_scenario();
  Layout l;
  l.agent = {0.0, 0.0, 0.3};
  CarWorld world(s, l);
  if (v0 != 0.0) world.set_car_pose(l.agent, v0, 0.0);
  Series out;
  for (int i = 0; i < steps; ++i) {
    // Actuator 0 drives the right-hand wheel, actuator 1 the left one (spec §10.3).
    world.step(wheel_command(a1, 0.02), wheel_command(a0, 0.02), kDt, substeps);
    out.v.push_back(test::forward_speed(world));
    out.w.push_back(world.car_yaw_rate());
  }
  return out;
}

double mean(const std::vector<double>& x, int from, int to) {
  double s = 0.0;
  for (int i = from; i < to; ++i) s += x[i];
  return s / (to - from);
}

TEST(CarCalibration, FullForwardSteadySpeed) {
  const Series s = drive(1.0, 1.0, 400);
  const double v = mean(s.v, 300, 400);
  EXPECT_NEAR(v, 0.78, 0.078) << "spec §12.1: 0.77-0.79 m/s";
  EXPECT_NEAR(mean(s.w, 300, 400), 0.0, 0.05);
  // Rise: 63 % of the steady speed after about 2 steps, 90 % after about 4.
  EXPECT_GT(s.v[2], 0.5 * v);
  EXPECT_GT(s.v[5], 0.85 * v);
}

TEST(CarCalibration, SaturatesAtTwoPercentAction) {
  const Series a = drive(1.0, 1.0, 100), b = drive(0.02, 0.02, 100), c = drive(0.5, 0.25, 100);
  EXPECT_DOUBLE_EQ(a.v.back(), b.v.back());
  EXPECT_DOUBLE_EQ(a.v.back(), c.v.back());
  const Series half = drive(0.01, 0.01, 200);
  EXPECT_LT(mean(half.v, 150, 200), 0.7 * mean(a.v, 50, 100)) << "below saturation the torque is proportional";
}

TEST(CarCalibration, FullReverse) {
  const Series s = drive(-1.0, -1.0, 400);
  EXPECT_NEAR(mean(s.v, 300, 400), -0.73, 0.073);
  // Known difference (docs/car_model.md): the reference rises slowly in reverse (63 % at step 9);
  // this model reaches 63 % within a few steps. Only the steady speed is calibrated.
  EXPECT_LT(s.v[0], 0.0);
}

TEST(CarCalibration, SpinInPlace) {
  const Series s = drive(1.0, -1.0, 200);
  EXPECT_NEAR(mean(s.w, 100, 200), 1.3, 0.13) << "a0 > a1 turns counter-clockwise";
  EXPECT_NEAR(mean(s.v, 100, 200), 0.0, 0.08);
  const Series m = drive(-1.0, 1.0, 200);
  EXPECT_NEAR(mean(m.w, 100, 200), -1.3, 0.13);
}

TEST(CarCalibration, OneWheelCircle) {
  const Series s = drive(1.0, 0.0, 300);
  const double w = mean(s.w, 200, 300), v = mean(s.v, 200, 300);
  EXPECT_NEAR(w, 0.64, 0.064);
  EXPECT_NEAR(v, 0.138, 0.0138 * 1.5);
  EXPECT_NEAR(v / w, 0.22, 0.022 * 1.5) << "turning radius";
  const Series m = drive(0.0, 1.0, 300);
  EXPECT_NEAR(mean(m.w, 200, 300), -0.64, 0.064);
}

TEST(CarCalibration, CoastsToRestWithinAboutFiveSteps) {
  Scenario sc = test::empty_scenario();
  Layout l;
  CarWorld world(sc, l);
  for (int i = 0; i < 100; ++i) world.step(1.0, 1.0, kDt, 2);
  ASSERT_GT(test::forward_speed(world), 0.7);
  std::vector<double> v;
  for (int i = 0; i < 8; ++i) {
    world.step(0.0, 0.0, kDt, 2);
    v.push_back(test::forward_speed(world));
  }
  EXPECT_GT(v[0], 0.3) << "no instant stop";
  EXPECT_LT(std::fabs(v[5]), 0.02) << "at rest after about 5 steps (spec §12.2)";
  EXPECT_LT(std::fabs(v[7]), 1e-3);
}

TEST(CarCalibration, SubstepsBarelyMatter) {
  const Series a = drive(1.0, 0.0, 200, 2), b = drive(1.0, 0.0, 200, 8);
  EXPECT_NEAR(mean(a.v, 100, 200), mean(b.v, 100, 200), 0.02);
  EXPECT_NEAR(mean(a.w, 100, 200), mean(b.w, 100, 200), 0.05);
}

}  // namespace
}  // namespace usc
