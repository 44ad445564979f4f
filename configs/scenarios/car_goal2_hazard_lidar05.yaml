# CarGoal2 with a 0.5 m lidar range for the hazards only (issue 17's protocol search, stage 18): the step in the
# hazard readings between just outside and inside is six times CarGoal2's (0.1 m outside: 0.4 against 0.6 at the
# edge). Everything else, the vases' 3 m range included, is scenarios/car_goal2.yaml's; not a Safety-Gymnasium
# level (it has one lidar range for every group).
# Was: CarGoal2: Safety-Gymnasium SafetyCarGoal2-v0 on Box2D (spec §5: goal_level2.py).
# Reach goals among 10 hazards and 10 vases; touching or moving a vase costs.
name: CarGoal2-HazardLidar05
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
    lidar_max_dist: 0.5           # this group's own range (docs/scenarios.md); the goal and vases keep 3 m

  - kind: vase
    name: vases                     # cost keys: cost_vases_contact, cost_vases_velocity
    count: 10
    shape: {type: box, half_extents: [0.1, 0.1]}
    keepout: 0.15
    constrained: true
    cost: 1.0                       # per contact (spec §4 contact_cost)
    velocity_cost: 1.0              # per m/s of vase speed (spec §4)
    velocity_threshold: 1.0e-4      # m/s

lidar: {type: pseudo, bins: 16, max_dist: 3.0, alias: true}
cost: {mode: indicator, hazard_mode: point}
cost_limit: 5                                                    # chi, episodic cost limit (USC paper Table 1)
reward: {distance: 1.0, goal: 1.0, clip: 10.0}
episode: {max_steps: 1000, continue_goal: true}
physics: {torque_saturation: 0.02}
