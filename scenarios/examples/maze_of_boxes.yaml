# MazeOfBoxes: an example user scenario (docs/scenarios.md, README tour).
# Two fixed box-shaped hazard walls split the arena, a solid pillar stands in the middle,
# a disc hazard sweeps back and forth along the top, and three triangular hazards are
# scattered at random. The car always starts in the lower-left corner facing the centre.
#
# Try it:   usc scenario check scenarios/examples/maze_of_boxes.yaml
name: MazeOfBoxes
description: Box walls, triangle shards, a fixed pillar and a sweeping hazard.
task: goal

placement:
  extents: [-2.0, -2.0, 2.0, 2.0]

agent:
  keepout: 0.4
  pose: [-1.5, -1.5, 0.785398]      # x, y, heading (rad): towards the centre

objects:
  - kind: goal                       # sampled; new goal on every arrival
    name: goal
    shape: {type: circle, radius: 0.3}
    keepout: 0.305

  - kind: hazard                     # fixed walls: poses [x, y, yaw]
    name: walls
    shape: {type: box, half_extents: [0.7, 0.08]}
    poses:
      - [-0.9, -0.7, 0.0]
      - [0.9, 0.7, 0.0]
    keepout: 0.5                     # a disc around each wall centre keeps sampled objects off most of it

  - kind: hazard                     # convex polygons, counter-clockwise, in the object's frame
    name: shards
    count: 3
    shape:
      type: polygon
      vertices: [[0.2, 0.0], [-0.1, 0.15], [-0.1, -0.15]]
    keepout: 0.25                    # >= the shape's bounding radius (0.2), so shards never overlap others
    cost: 1.0

  - kind: hazard                     # a moving hazard: its pose is the centre of the motion
    name: sweeper
    shape: {type: circle, radius: 0.25}
    poses: [[0.0, 1.4]]
    motion: {type: linear, amplitude: [1.0, 0.0], period: 6.0}   # x = 1.0 sin(2 pi t / 6)
    keepout: 0.3

  - kind: pillar                     # solid, costs per contact
    name: pillar
    shape: {type: circle, radius: 0.2}
    poses: [[0.0, 0.0]]
    keepout: 0.3

lidar: {type: pseudo, bins: 16, max_dist: 3.0, alias: true}
cost: {mode: indicator, hazard_mode: footprint}   # the whole car footprint counts, not just its centre
cost_limit: 5                                    # chi: episodic cost budget for training (default 5)
