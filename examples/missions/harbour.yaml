# A harbour: a breakwater across the first leg with a 6 m entrance off the start's line, a quay,
# a pier of three piles and a moored hull, three targets inside the basin.
name: harbour
seed: 26
start: {position: [0, 0, 0], heading_deg: 0, speed: 1.4}
targets:
  - {position: [22, 12, 0]}
  - {position: [26, -18, 0]}
  - {position: [20, -27, 4]}
world:
  bounds: {min: [-36, -36, -36], max: [36, 36, 36]}
  resolution: 0.25
  obstacles:
    - box: {center: [15, -14.5, 0], half_extents: [1, 22.5, 37]}   # breakwater, west of the entrance
    - box: {center: [15, 25.5, 0], half_extents: [1, 11.5, 37]}    # breakwater, east of it
    - box: {center: [34.5, 0, 0], half_extents: [1.5, 37, 37]}     # quay
    - cylinder: {center: [28, -10, 0], radius: 0.5, half_length: 37}  # pier piles
    - cylinder: {center: [24, -10, 0], radius: 0.5, half_length: 37}
    - cylinder: {center: [20, -10, 0], radius: 0.5, half_length: 37}
    - box: {center: [24, 2, 0], half_extents: [5, 1.5, 1.5]}       # moored hull
controller: {name: ompl_los}
limits: {max_steps: 2400}
