# Boxes: six blocks and hulls of random size (4-12 x 2-5 x 2-5 m) and yaw, three of them centred
# on the straight line. 100 seeded tasks.
suite: boxes100
episodes: 100
seed: 2603
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 1200}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -12], max: [30, 30, 12], min_leg_length: 25, capture_radius: 2}
  boxes: {count: 6, on_path: 3, length: [4, 12], width: [2, 5], height: [2, 5]}
