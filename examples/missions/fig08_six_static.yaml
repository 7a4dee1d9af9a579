# The paper's Fig. 8: six static spheres in the 30 m cube, start at the origin, the four targets
# of sec. 4.2.1 flown in order. Depth is z (NED): z = 30 is 30 m below the start.
name: fig08-six-static
seed: 8
start: {position: [0, 0, 0], heading_deg: 45, speed: 1.4}
targets:
  - {position: [22, 25, 10], capture_radius: 2}
  - {position: [26, 27, 15], capture_radius: 2}
  - {position: [30, 30, 30], capture_radius: 2}
  - {position: [-30, -27, 29], capture_radius: 2}
world:
  bounds: {min: [-36, -36, -36], max: [36, 36, 36]}
  resolution: 0.25
  obstacles:
    - sphere: {center: [11, 12.5, 5], radius: 3}
    - sphere: {center: [28, 28.5, 22.5], radius: 2.5}
    - sphere: {center: [12, 13, 29.5], radius: 3}
    - sphere: {center: [0, 1.5, 29.5], radius: 4}
    - sphere: {center: [-15, -12.5, 29], radius: 3}
    - sphere: {center: [10, -15, 20], radius: 3}
controller: {name: pid_apf}
limits: {max_steps: 3000}
