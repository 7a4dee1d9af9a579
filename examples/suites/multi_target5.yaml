# multi_target's generator with five legs: five consecutive targets in the 60 m cube, 8 static
# spheres (5 on the legs) and 4 moving ones crossing them, 100 seeded tasks.
suite: multi_target5
episodes: 100
seed: 2135
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 4000}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 5, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20, capture_radius: 2}
  static_spheres: {count: 8, on_path: 5, radius: [2, 4], keep_clear: 3}
  moving_spheres: {count: 4, across_path: 4, radius: [2, 4], speed: [0.3, 1.2], start_clear: true}
