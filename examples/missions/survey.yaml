# A lawnmower survey: seven legs 12 m apart among two blocks, two piles and a moving sphere.
name: survey
seed: 29
start: {position: [-28, -24, 5], heading_deg: 90, speed: 1.4}
targets:
  - {position: [-24, 20, 5]}
  - {position: [-12, 20, 5]}
  - {position: [-12, -20, 5]}
  - {position: [0, -20, 5]}
  - {position: [0, 20, 5]}
  - {position: [12, 20, 5]}
  - {position: [12, -20, 5]}
world:
  bounds: {min: [-36, -36, -36], max: [36, 36, 36]}
  resolution: 0.25
  obstacles:
    - box: {center: [-25, 0, 5], half_extents: [3, 2, 2], yaw_deg: 30}
    - box: {center: [0, 4, 6], half_extents: [4, 1.5, 2.5], yaw_deg: -20}
    - cylinder: {center: [-12, 5, 0], radius: 1.0, half_length: 37}
    - cylinder: {center: [12, -5, 0], radius: 1.0, half_length: 37}
  moving:
    - {radius: 2, start: [6, -10, 5], direction: [0, 1, 0], speed: 0.5, phase: 0.1}
controller: {name: ompl_los}
limits: {max_steps: 3000}
