# Pillars: a field of 14 vertical piles (radius 0.5-1.5 m, at least 4 m of water between them,
# 2 on the straight line) and one horizontal pipe across the leg. 100 seeded tasks.
suite: pillars100
episodes: 100
seed: 2602
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 1200}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -12], max: [30, 30, 12], min_leg_length: 25, capture_radius: 2}
  pillars: {count: 14, on_path: 2, radius: [0.5, 1.5], pipes: 1, pipe_radius: [0.5, 1.0], min_gap: 4}
