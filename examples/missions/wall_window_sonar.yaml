# A wall 18 m ahead with a 7 x 7 m window 10 m to port and 3 m below the line, flown with a
# forward-looking sonar of the default fan (docs/mission-format.md): trajectory.csv gets its
# 128 ranges (sonar_0 ... sonar_127) on every row.
name: wall-window-sonar
seed: 31
start: {position: [0, 0, 0], heading_deg: 0, speed: 1.4}
targets:
  - {position: [34, 0, 0]}
world:
  bounds: {min: [-36, -36, -36], max: [36, 36, 36]}
  resolution: 0.25
  obstacles:
    - box: {center: [18.5, -25.25, 0], half_extents: [0.5, 11.75, 37]}   # west of the window
    - box: {center: [18.5, 15.25, 0], half_extents: [0.5, 21.75, 37]}    # east of it
    - box: {center: [18.5, -10, -18.75], half_extents: [0.5, 3.5, 18.25]}   # above it
    - box: {center: [18.5, -10, 21.75], half_extents: [0.5, 3.5, 15.25]}    # below it
sonar: {}   # 16 x 8 beams over 120 x 30 deg, 40 m, 5 cm range noise, 10 Hz
controller: {name: ompl_los}
limits: {max_steps: 1200}
