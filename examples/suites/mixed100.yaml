# Mixed: every family at once on a three-target mission: a wall with an opening across the first
# leg, six piles, three boxes, two static and three moving spheres, and a current up to 0.3 m/s.
# 100 seeded tasks.
suite: mixed100
episodes: 100
seed: 2605
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 2400}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 3, min: [-30, -30, -12], max: [30, 30, 12], min_leg_length: 25, capture_radius: 2}
  walls: {count: 1, thickness: [0.5, 1.5], opening: either, opening_width: [6, 8],
          opening_height: [6, 8], opening_offset: [8, 14]}
  pillars: {count: 6, on_path: 2, radius: [0.5, 1.5], min_gap: 4}
  boxes: {count: 3, on_path: 1, length: [4, 12], width: [2, 5], height: [2, 5]}
  static_spheres: {count: 2, on_path: 1, radius: [2, 4], keep_clear: 3}
  moving_spheres: {count: 3, across_path: 2, radius: [2, 3], speed: [0.3, 1.0], start_clear: true}
  current: {speed: [0, 0.3]}
