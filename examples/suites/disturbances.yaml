# The paper's Fig. 14 disturbance setting as a suite: dynamic100's obstacles with Gaussian body forces (3 N, 0.6 N m), 100 seeded tasks.
suite: disturbances
episodes: 100
seed: 2142
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 800}
  ocean: {disturbance_sigma: [3, 3, 3, 0.6, 0.6]}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20, capture_radius: 2}
  static_spheres: {count: 3, on_path: 3, radius: [2, 4], keep_clear: 3}
  moving_spheres: {count: 3, across_path: 3, radius: [2, 4], speed: [0.3, 1.2], start_clear: true}
