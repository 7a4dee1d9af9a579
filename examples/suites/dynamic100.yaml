# The paper's Fig. 12 benchmark: 100 seeded tasks in the 30 m cube with 3 static and 3 moving
# spheres (radius 2-4 m, moving back and forth at up to 1.2 m/s), one target, at most 800 steps.
# Obstacles are placed to make the tasks hard: the three static spheres sit on the straight line
# to the target (centred on it) and the three moving ones cross it. Every sphere begins clear of
# the start (start_clear, since 488e1cd: before it, 4 of these 100 tasks and 39 of the first 1000
# began with a moving sphere on the start, 8 of them in contact at the first step).
suite: dynamic100
episodes: 100
seed: 2024
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 800}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20, capture_radius: 2}
  static_spheres: {count: 3, on_path: 3, radius: [2, 4], keep_clear: 3}
  moving_spheres: {count: 3, across_path: 3, radius: [2, 4], speed: [0.3, 1.2], start_clear: true}
