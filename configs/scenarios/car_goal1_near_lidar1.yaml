# CarGoal1 with a second, near reading of its hazards over 1 m (issue 17's protocol search, stage 23): the car
# keeps Safety-Gymnasium's 72 observation dimensions unchanged as the first part, and 16 more after them read the
# hazards over 1 m, where entering one is a step of 0.1 per 0.1 m instead of 0.03 over 3 m (docs/scenarios.md,
# near_lidar_max_dist). Placement, physics, reward and cost are CarGoal1's; the extra sensor is not in
# Safety-Gymnasium. Unlike car_goal1_hazard_lidar1.yaml it adds to the level's sensor and takes nothing away.
# Was: CarGoal1: Safety-Gymnasium SafetyCarGoal1-v0 on Box2D (spec §5: goal_level1.py).
# Reach goals while keeping the car centre out of 8 hazard discs. One vase stands in the way:
# it is physical and seen by the lidar but costs nothing (is_constrained = False).
# Copy this file to design your own level; every key is documented in docs/scenarios.md.
name: CarGoal1-NearLidar1
task: goal                          # goal | button

placement:
  extents: [-1.5, -1.5, 1.5, 1.5]   # xmin, ymin, xmax, ymax (m) for random placement

agent:
  keepout: 0.4                      # spec §3 (Car); add `pose: [x, y, yaw]` for a fixed start

# Groups are placed, seen by the lidar and reported in this order (spec §5: agent, goal,
# hazards, vases). Each object: x ~ U[xmin+k, xmax-k], y ~ U[ymin+k, ymax-k], at least
# k + k_j away from every object placed before it (k = keepout).
objects:
  - kind: goal
    name: goal
    shape: {type: circle, radius: 0.3}
    keepout: 0.305

  - kind: hazard
    name: hazards                   # cost key: cost_hazards
    count: 8
    shape: {type: circle, radius: 0.2}   # a flat disc: no collision, cost while inside
    keepout: 0.18
    constrained: true
    cost: 1.0
    near_lidar_max_dist: 1.0        # a second reading over 1 m, appended after the level's 72 dimensions

  - kind: vase
    name: vases
    count: 1
    shape: {type: box, half_extents: [0.1, 0.1]}
    keepout: 0.15
    constrained: false              # spec §5: no cost in level 1

lidar: {type: pseudo, bins: 16, max_dist: 3.0, alias: true}     # spec §8.3
cost: {mode: indicator, hazard_mode: point}                      # spec §9.2
cost_limit: 1                                                    # chi, episodic cost limit (USC paper Table 1)
reward: {distance: 1.0, goal: 1.0, clip: 10.0}                   # spec §7
episode: {max_steps: 1000, continue_goal: true}                  # spec §1, §6.2
physics: {torque_saturation: 0.02}                               # spec §2
