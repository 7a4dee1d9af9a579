# Training family shaped like the paper's dynamic test scenes (dynamic100.yaml: 3 static spheres
# on the straight line to the target, 3 moving ones across it, radius 2-4 m), with its own seed:
# no task of dynamic100 is in it. Used for offline datasets (models/cql/README.md).
suite: train_dynamic
episodes: 10000000
seed: 20241215
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 800}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20, capture_radius: 2}
  static_spheres: {count: 3, on_path: 3, radius: [2, 4], keep_clear: 3}
  moving_spheres: {count: 3, across_path: 3, radius: [2, 4], speed: [0.3, 1.2]}
