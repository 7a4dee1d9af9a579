# Validation family of the dynamic test scenes (dynamic100.yaml's generator, another seed): for
# choosing among training runs without looking at dynamic100 itself.
suite: validation_dynamic
episodes: 100
seed: 31337
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 800}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20, capture_radius: 2}
  static_spheres: {count: 3, on_path: 3, radius: [2, 4], keep_clear: 3}
  moving_spheres: {count: 3, across_path: 3, radius: [2, 4], speed: [0.3, 1.2]}
