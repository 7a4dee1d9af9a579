# The paper's Fig. 9: the targets of Fig. 8 among nine static spheres.
name: fig09-nine-static
seed: 9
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
    - sphere: {center: [5, 6, 1], radius: 2}
    - sphere: {center: [17, 20, 8.5], radius: 2}
    - sphere: {center: [28, 28.5, 22.5], radius: 2.5}
    - sphere: {center: [12, 13, 29.5], radius: 3}
    - sphere: {center: [0, 1.5, 29.5], radius: 4}
    - sphere: {center: [-15, -12.5, 29], radius: 3}
    - sphere: {center: [-23, -21, 28], radius: 2}
    - sphere: {center: [10, -15, 20], radius: 3}
controller: {name: pid_apf}
limits: {max_steps: 3000}
