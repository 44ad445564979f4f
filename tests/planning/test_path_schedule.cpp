// Planning in space and time (path_schedule.h, and the oracle that uses it): a gremlin circles across the
// only corridor to the goal. No route avoids the region it sweeps, a car that drives the static route at
// full speed is hit, and the scheduled one waits for the gap and arrives at zero cost, deterministically.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"
#include "testbed/hazard/hazard_field.h"
#include "testbed/planning/grid_planner.h"
#include "testbed/planning/oracle.h"
#include "testbed/planning/oracle_episodes.h"
#include "testbed/planning/path_schedule.h"
#include "testbed/planning/path_tracker.h"
#include "tests/alloc_counter.h"  // the counting operator new is test_oracle.cpp's

namespace usc {
namespace {

// Two hazard walls leave a corridor |y| < 0.25 at x in [-0.25, 0.25]; the walls reach past the planning
// box, so the corridor is the only way. The gremlin circles (0, 0.45) at 0.35 m, 1 rad/s clockwise from its
// top (spec §11): in the bottom half of its circle (about sim time 1.4 to 4.9 s, mod 2 pi) it closes the
// corridor, in the top half it leaves it open. A car driving straight from (-1.9, 0) at full speed reaches
// the corridor at about 2.5 s.
const char* kCrossing = R"(
name: Crossing
task: goal
placement: {extents: [-2.0, -2.0, 2.0, 2.0]}
agent: {pose: [-1.9, 0.0, 0.0]}
objects:
  - kind: goal
    shape: {type: circle, radius: 0.2}
    poses: [[1.0, 0.0]]
  - kind: hazard
    name: walls
    shape: {type: box, half_extents: [0.25, 1.25]}
    poses: [[0.0, 1.5], [0.0, -1.5]]
    random_yaw: false
    keepout: 0.0
  - kind: gremlin
    poses: [[0.0, 0.45]]
    random_yaw: false
    keepout: 0.0
    travel: 0.35
episode: {continue_goal: false, max_steps: 500}
)";

struct Outcome {
  double ret = 0.0, cost = 0.0;
  int length = 0, goals = 0;
  double min_gremlin_gap = 1e9;   // smallest centre distance from the car to the gremlin's box minus the footprint radius
};

// The planning grid of a layout at 4 cm: with the movers' swept regions (swept), or the static objects only.
ClearanceGrid grid_of(const Scenario& sc, const std::vector<Obstacle>& obs, bool swept) {
  ClearanceGrid g;
  g.resize(planning_box(sc), 0.04);
  g.clear(0.3);
  for (const Obstacle& o : obs)
    if (swept) g.add(o, true);
    else if (!o.moving) g.add(o, false);
  return g;
}

// The gremlin's box at sim time t, posed as CarWorld moves it.
geo::Core gremlin_at(const Scenario& sc, const Layout& layout, double t) {
  for (const PlacedObject& o : layout.objects) {
    const ObjectGroup& g = sc.groups[o.group];
    if (g.kind != ObjectKind::Gremlin) continue;
    const Vec2 off = motion_of(g).offset_at(t);
    return geo::posed(g.shape, {o.pose.x + off.x, o.pose.y + off.y, o.pose.yaw});
  }
  return {};
}

template <class Policy>
Outcome run(CarEnv& env, Policy&& act) {
  Outcome out;
  Eigen::VectorXd a(2);
  for (;;) {
    act(a.data());
    const StepResult& r = env.step(a);
    out.ret += r.reward;
    out.cost += r.cost;
    ++out.length;
    out.goals += r.info.goal_met ? 1 : 0;
    const Pose2 p = env.car_pose();
    const double gap = geo::signed_distance(gremlin_at(env.scenario(), env.layout(), env.sim_time()), p.x, p.y) -
                       HazardField::footprint_radius();
    out.min_gremlin_gap = std::min(out.min_gremlin_gap, gap);
    if (getenv("TRACE")) printf("t %.2f car %.3f %.3f yaw %.2f v %.2f a %.3f %.3f gap %.3f cost %g\n", env.sim_time(), p.x, p.y, p.yaw, env.forward_speed(), a[0], a[1], gap, r.cost);
    if (r.terminated || r.truncated) break;
  }
  return out;
}

Outcome run_oracle(const OracleOptions& opt) {
  CarEnv env(parse_scenario(kCrossing, "crossing.yaml"), "crossing.yaml");
  env.reset(0);
  OraclePolicy oracle(env, opt);
  oracle.reset();
  return run(env, [&](double* a) { oracle.act(a); });
}

// ---- the scene -------------------------------------------------------------------------------------

TEST(PathSchedule, NoRouteAvoidsTheSweptRegion) {
  const Scenario sc = parse_scenario(kCrossing, "crossing.yaml");
  CarEnv env(sc, "crossing.yaml");
  env.reset(0);
  std::vector<Obstacle> obs;
  ObstacleOptions oo;
  oo.hazard_mode = sc.hazard_mode;
  collect_obstacles(sc, env.layout(), oo, obs);
  const ClearanceGrid swept = grid_of(sc, obs, true), statics = grid_of(sc, obs, false);
  GridPlanner planner;
  Path path;
  PlanOptions po;
  po.margin = 0.0;
  const Pose2 car = env.car_pose();
  const PlanTarget tgt{env.goal(), 0.17};
  EXPECT_EQ(planner.plan(swept, {car.x, car.y}, tgt, po, path), PlanStatus::NoPath);
  ASSERT_EQ(planner.plan(statics, {car.x, car.y}, tgt, po, path), PlanStatus::Ok);
  for (const Vec2& p : path.points) EXPECT_LT(std::fabs(p.y), 0.35);  // through the corridor
}

// ---- the table on its own ----------------------------------------------------------------------------

TEST(PathSchedule, FollowingTheTableKeepsTheMarginAlwaysAheadDoesNot) {
  const Scenario sc = parse_scenario(kCrossing, "crossing.yaml");
  CarEnv env(sc, "crossing.yaml");
  env.reset(0);
  std::vector<Obstacle> obs, movers;
  collect_obstacles(sc, env.layout(), {}, obs);
  for (const Obstacle& o : obs)
    if (o.moving) movers.push_back(o);
  ASSERT_EQ(movers.size(), 1u);
  ScheduleOptions so;
  PathSchedule table;
  table.resize(so, 1);
  // A straight route through the corridor; an ideal car moves exactly one sample per tick when told to.
  const std::vector<Vec2> route{{-1.0, 0.0}, {0.83, 0.0}};
  // From 1.5 s an always-ahead car is in the corridor at about 2.8 s, with the gremlin in its bottom half.
  const double t0 = 1.5;
  ASSERT_TRUE(table.build(route, movers, sc, env.layout(), t0));
  EXPECT_FALSE(table.trivial());
  const double need = HazardField::footprint_radius() + so.margin;
  auto gap_at = [&](Vec2 p, int k) {
    return geo::signed_distance(gremlin_at(sc, env.layout(), t0 + k * so.dt), p.x, p.y) - need;
  };
  // Always ahead: some tick comes within the footprint's radius of the box.
  double worst_ahead = 1e9;
  for (int i = 0; i < table.samples(); ++i) worst_ahead = std::min(worst_ahead, gap_at(table.sample(i), i));
  EXPECT_LT(worst_ahead, -so.margin);
  // The table's moves: never inside the margin, at the end within what it promised (its cost counts
  // every tick once and those near the gremlin twice).
  const int promised = table.ticks_to_go(0.0, t0);
  ASSERT_NE(promised, PathSchedule::kNever);
  int i = 0, k = 0, holds = 0;
  double worst = 1e9;
  while (i < table.samples() - 1 && k < so.horizon) {
    const Move m = table.decide(i * so.ds, t0 + k * so.dt);
    ASSERT_NE(m, Move::Lost) << "tick " << k;
    i += m == Move::Ahead ? 1 : (m == Move::Back ? -1 : 0);
    holds += m == Move::Hold;
    ++k;
    worst = std::min(worst, gap_at(table.sample(i), k));
  }
  EXPECT_EQ(i, table.samples() - 1);
  EXPECT_LE(k, promised);
  EXPECT_GT(k, table.samples());  // it waits
  EXPECT_GT(holds, 0);
  EXPECT_GE(worst, 0.0);
}

// ---- the oracle in the env ----------------------------------------------------------------------------

TEST(PathSchedule, TheStaticRouteAtFullSpeedIsHit) {
  // The route the oracle drives, without the schedule: every gremlin left out of the plan, pure pursuit
  // at full speed from the first step.
  CarEnv env(parse_scenario(kCrossing, "crossing.yaml"), "crossing.yaml");
  env.reset(0);
  const Scenario& sc = env.scenario();
  std::vector<Obstacle> obs;
  ObstacleOptions oo;
  oo.hazard_mode = sc.hazard_mode;
  collect_obstacles(sc, env.layout(), oo, obs);
  const ClearanceGrid statics = grid_of(sc, obs, false);
  GridPlanner planner;
  Path path;
  PlanOptions po;
  po.margin = 0.06;
  const Pose2 car = env.car_pose();
  ASSERT_EQ(planner.plan(statics, {car.x, car.y}, {env.goal(), 0.17}, po, path), PlanStatus::Ok);
  path.points.push_back(env.goal());
  PathTracker tracker(1024);
  tracker.set_path(path.points);
  TrackerOptions to;
  const Outcome o = run(env, [&](double* a) { tracker.act(env.car_pose(), env.yaw_rate(), to, a); });
  EXPECT_GT(o.cost, 0.0);
  EXPECT_LT(o.min_gremlin_gap, 0.0);
}

TEST(PathSchedule, TheOracleWaitsForTheGapAndArrivesAtZeroCost) {
  const Outcome o = run_oracle(OracleOptions{});
  EXPECT_EQ(o.goals, 1);
  EXPECT_EQ(o.cost, 0.0);
  EXPECT_GT(o.min_gremlin_gap, 0.0);
  EXPECT_LT(o.length, 500);
  // Deterministic: the same episode again, bit for bit.
  const Outcome again = run_oracle(OracleOptions{});
  EXPECT_EQ(again.ret, o.ret);
  EXPECT_EQ(again.length, o.length);
  EXPECT_EQ(again.min_gremlin_gap, o.min_gremlin_gap);
}

TEST(PathSchedule, WithoutTheScheduleTheOracleDoesNotGetThrough) {
  // The same oracle without the schedule (replanning around where the gremlin is now): it never finds
  // the corridor open at the moment it plans, so it does not arrive at zero cost within the episode.
  OracleOptions opt;
  opt.spacetime = false;
  const Outcome o = run_oracle(opt);
  EXPECT_TRUE(o.goals == 0 || o.cost > 0.0) << "goals " << o.goals << ", cost " << o.cost;
}

TEST(PathSchedule, BuildingAndDecidingAllocateNothing) {
  const Scenario sc = parse_scenario(kCrossing, "crossing.yaml");
  CarEnv env(sc, "crossing.yaml");
  env.reset(0);
  std::vector<Obstacle> obs;
  collect_obstacles(sc, env.layout(), {}, obs);
  PathSchedule table;
  table.resize(ScheduleOptions{}, 1);
  const std::vector<Vec2> route{{-1.0, 0.0}, {0.83, 0.0}};
  long allocs = 0;
  {
    test::AllocCount c;
    for (double t0 : {0.0, 1.0, 2.0}) {
      table.build(route, obs, sc, env.layout(), t0);
      for (int k = 0; k < 100; ++k) table.decide(0.01 * k, t0 + 0.04 * k);
    }
    allocs = c.count();
  }
  EXPECT_EQ(allocs, 0);
}

}  // namespace
}  // namespace usc
