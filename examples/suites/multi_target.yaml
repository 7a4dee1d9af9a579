# The paper's Fig. 13 setting as a suite: three consecutive targets in the 60 m cube, 2 static and 1 moving sphere on each leg's way, 100 seeded tasks.
suite: multi_target
episodes: 100
seed: 2131
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 2400}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 3, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20, capture_radius: 2}
  static_spheres: {count: 4, on_path: 3, radius: [2, 4], keep_clear: 3}
  moving_spheres: {count: 2, across_path: 2, radius: [2, 4], speed: [0.3, 1.2], start_clear: true}
