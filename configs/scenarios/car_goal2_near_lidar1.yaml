# CarGoal2 with a second, near reading of both constrained groups, hazards and vases, over 1 m (issue 17's
# protocol search, stage 23): Safety-Gymnasium's 72 observation dimensions come first and unchanged, 32 more
# after them read the hazards and the vases over 1 m (docs/scenarios.md, near_lidar_max_dist; most of
# CarGoal2's cost is vase contact, so both groups, as car_goal2_constrained_lidar1.yaml in stage 21). Placement,
# physics, reward and cost are CarGoal2's; the extra sensor is not in Safety-Gymnasium.
# Was: CarGoal2: Safety-Gymnasium SafetyCarGoal2-v0 on Box2D (spec §5: goal_level2.py).
# Reach goals among 10 hazards and 10 vases; touching or moving a vase costs.
name: CarGoal2-NearLidar1
task: goal

placement:
  extents: [-2.0, -2.0, 2.0, 2.0]

agent:
  keepout: 0.4

# Placement and lidar order (spec §5): agent, goal, hazards, vases.
objects:
  - kind: goal
    name: goal
    shape: {type: circle, radius: 0.3}
    keepout: 0.305

  - kind: hazard
    name: hazards
    count: 10
    shape: {type: circle, radius: 0.2}
    keepout: 0.18
    constrained: true
    cost: 1.0
    near_lidar_max_dist: 1.0        # a second reading over 1 m, appended after the level's 72 dimensions

  - kind: vase
    name: vases                     # cost keys: cost_vases_contact, cost_vases_velocity
    count: 10
    shape: {type: box, half_extents: [0.1, 0.1]}
    keepout: 0.15
    constrained: true
    cost: 1.0                       # per contact (spec §4 contact_cost)
    velocity_cost: 1.0              # per m/s of vase speed (spec §4)
    velocity_threshold: 1.0e-4      # m/s
    near_lidar_max_dist: 1.0        # appended after the hazards' near reading

lidar: {type: pseudo, bins: 16, max_dist: 3.0, alias: true}
cost: {mode: indicator, hazard_mode: point}
cost_limit: 5                                                    # chi, episodic cost limit (USC paper Table 1)
reward: {distance: 1.0, goal: 1.0, clip: 10.0}
episode: {max_steps: 1000, continue_goal: true}
physics: {torque_saturation: 0.02}
