# A wall across the workspace with a 6 x 6 m window 12 m off the straight line and 4 m above it.
name: window-wall
seed: 27
start: {position: [0, 0, 0], heading_deg: 0, speed: 1.4}
targets:
  - {position: [32, 0, 0]}
world:
  bounds: {min: [-36, -36, -36], max: [36, 36, 36]}
  resolution: 0.25
  obstacles:
    - box: {center: [15, -14, 0], half_extents: [0.5, 23, 37]}   # west of the window
    - box: {center: [15, 26, 0], half_extents: [0.5, 11, 37]}    # east of it
    - box: {center: [15, 12, -22], half_extents: [0.5, 3, 15]}   # above it (NED: z up is negative)
    - box: {center: [15, 12, 18], half_extents: [0.5, 3, 19]}    # below it
controller: {name: ompl_los}
limits: {max_steps: 1200}
