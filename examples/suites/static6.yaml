# The paper's Fig. 8 setting as a suite: 6 static spheres (radius 2-4 m), 3 of them on the straight line to the target, 100 seeded tasks.
suite: static6
episodes: 100
seed: 2081
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 800}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20, capture_radius: 2}
  static_spheres: {count: 6, on_path: 3, radius: [2, 4], keep_clear: 3}
