# Training family for the learned policies (the paper's sec. 4.1): start at the origin with a
# random heading, one target uniform in the 60 m cube, random spheres of radius up to 4 m, plus
# moving spheres like the test scenes; at most 800 steps.
suite: train
episodes: 10000000
seed: 20240601
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.5}
  limits: {max_steps: 800}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 15, capture_radius: 2}
  static_spheres: {count: 4, on_path: 2, radius: [1, 4], keep_clear: 3}
  moving_spheres: {count: 2, across_path: 1, radius: [2, 4], speed: [0.3, 1.2]}
