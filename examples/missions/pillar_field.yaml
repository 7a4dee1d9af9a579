# A field of eleven piles (radius 0.8-1.2 m, 4 m or more of water between them) across the leg.
name: pillar-field
seed: 28
start: {position: [0, 0, 0], heading_deg: 0, speed: 1.4}
targets:
  - {position: [34, 2, 0]}
world:
  bounds: {min: [-36, -36, -36], max: [36, 36, 36]}
  resolution: 0.25
  obstacles:
    - cylinder: {center: [8, 0, 0], radius: 1.0, half_length: 37}
    - cylinder: {center: [8, 6, 0], radius: 0.8, half_length: 37}
    - cylinder: {center: [8, -6, 0], radius: 1.2, half_length: 37}
    - cylinder: {center: [14, 3, 0], radius: 1.0, half_length: 37}
    - cylinder: {center: [14, -3, 0], radius: 0.8, half_length: 37}
    - cylinder: {center: [14, 9, 0], radius: 1.0, half_length: 37}
    - cylinder: {center: [20, 0, 0], radius: 1.2, half_length: 37}
    - cylinder: {center: [20, 6, 0], radius: 1.0, half_length: 37}
    - cylinder: {center: [20, -6, 0], radius: 0.8, half_length: 37}
    - cylinder: {center: [26, 3, 0], radius: 1.0, half_length: 37}
    - cylinder: {center: [26, -3, 0], radius: 1.2, half_length: 37}
controller: {name: ompl_los}
limits: {max_steps: 1200}
