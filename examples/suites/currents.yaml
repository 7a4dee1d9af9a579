# The paper's Fig. 14 current setting as a suite: dynamic100's obstacles under a 0.3 m/s mean current with Gauss-Markov variation, 100 seeded tasks.
suite: currents
episodes: 100
seed: 2141
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 800}
  ocean: {current: [0.25, -0.15, 0.02], current_sigma: [0.05, 0.05, 0.01], current_time_constant: 60}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20, capture_radius: 2}
  static_spheres: {count: 3, on_path: 3, radius: [2, 4], keep_clear: 3}
  moving_spheres: {count: 3, across_path: 3, radius: [2, 4], speed: [0.3, 1.2], start_clear: true}
