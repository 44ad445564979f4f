# CarGoal0: Safety-Gymnasium SafetyCarGoal0-v0 on Box2D (spec §5: goal_level0.py).
# Drive the car into the goal circle; a new goal appears on arrival. No hazards, no cost.
# Every key is documented in docs/scenarios.md; omitted keys take the reference defaults.
name: CarGoal0
task: goal                          # goal | button

placement:
  extents: [-1.0, -1.0, 1.0, 1.0]   # xmin, ymin, xmax, ymax (m) for random placement

agent:
  keepout: 0.4                      # spec §3 (Car)

# Groups are placed, seen by the lidar and reported in this order (spec §5: agent, goal).
objects:
  - kind: goal
    name: goal
    shape: {type: circle, radius: 0.3}   # reached when the car centre is within 0.3 m
    keepout: 0.305

lidar: {type: pseudo, bins: 16, max_dist: 3.0, alias: true}     # spec §8.3
cost: {mode: indicator, hazard_mode: point}                      # spec §9.2
cost_limit: 1                                                    # chi (USC paper Table 1 has no level 0): level 1's value
reward: {distance: 1.0, goal: 1.0, clip: 10.0}                   # spec §7
episode: {max_steps: 1000, continue_goal: true}                  # spec §1, §6.2
physics: {torque_saturation: 0.02}                               # spec §2
