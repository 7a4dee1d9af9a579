# Curriculum stage for the learned policies: the training family of train.yaml without
# obstacles, so that flying to a target is learned before avoiding on the way.
suite: train-open
episodes: 10000000
seed: 20240602
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.5}
  limits: {max_steps: 800}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 15, capture_radius: 2}
