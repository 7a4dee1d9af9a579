# Harbours: from a start near the workspace's edge, a breakwater 12-18 m ahead with a 6-9 m
# entrance 6-14 m off the start's line, a quay 30-40 m behind it, two piers of four piles, a
# moored hull beside each, and three targets inside the basin. 100 seeded tasks.
suite: harbour100
episodes: 100
seed: 2604
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 2400}
generate:
  start: {position: [-28, 0, 0], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 3, min: [-30, -30, -10], max: [30, 30, 10], min_leg_length: 12, capture_radius: 2}
  harbour: {breakwater_distance: [12, 18], basin_depth: [30, 40], entrance_width: [6, 9],
            entrance_offset: [6, 14], piers: 2, pillars_per_pier: 4, pillar_radius: 0.5, hulls: 2}
