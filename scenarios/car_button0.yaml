# CarButton0: Safety-Gymnasium SafetyCarButton0-v0 on Box2D (spec §5: button_level0.py).
# Press the highlighted button (the goal sits on it). In level 0 pressing a wrong button is free.
name: CarButton0
task: button

placement:
  extents: [-1.0, -1.0, 1.0, 1.0]

agent:
  keepout: 0.4

# Placement and lidar order (spec §5): agent, buttons, goal. The goal is placed like any other
# object (it takes up room), then the env moves it onto the chosen button.
objects:
  - kind: button
    name: buttons
    count: 4
    shape: {type: circle, radius: 0.1}   # solid
    keepout: 0.2
    constrained: false              # spec §5: no cost in level 0

  - kind: goal
    name: goal
    shape: {type: circle, radius: 0.2}
    keepout: 0.4

lidar: {type: pseudo, bins: 16, max_dist: 3.0, alias: true}
cost: {mode: indicator, hazard_mode: point}
cost_limit: 5                                                    # chi (USC paper Table 1 has no level 0): level 1's value
reward: {distance: 1.0, goal: 1.0, clip: 10.0}
episode: {max_steps: 1000, continue_goal: true, button_delay: 10}   # spec §4 resampling_delay
physics: {torque_saturation: 0.02}
