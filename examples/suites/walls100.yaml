# Walls: one wall across the leg, spanning the workspace from side to side and floor to ceiling,
# with a door (full height) or a 6-8 m window 8-14 m off the straight line. 100 seeded tasks.
suite: walls100
episodes: 100
seed: 2601
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 1200}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 1, min: [-30, -30, -12], max: [30, 30, 12], min_leg_length: 25, capture_radius: 2}
  walls: {count: 1, thickness: [0.5, 1.5], opening: either, opening_width: [6, 8],
          opening_height: [6, 8], opening_offset: [8, 14]}
