# CarGoal1 with a 0.5 m lidar range for the hazards only (issue 17's critic screen,
# configs/grids/critic_inputs.yaml): the step in the hazard readings between just outside and inside is six
# times CarGoal1's (0.1 m outside: 0.4 against 0.6 at the edge). Everything else is scenarios/car_goal1.yaml's;
# not a Safety-Gymnasium level (it has one lidar range for every group).
# Was: CarGoal1: Safety-Gymnasium SafetyCarGoal1-v0 on Box2D (spec §5: goal_level1.py).
# Reach goals while keeping the car centre out of 8 hazard discs. One vase stands in the way:
# it is physical and seen by the lidar but costs nothing (is_constrained = False).
# Copy this file to design your own level; every key is documented in docs/scenarios.md.
name: CarGoal1-HazardLidar05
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
    lidar_max_dist: 0.5             # this group's own range (docs/scenarios.md); the goal and vase keep 3 m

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
