# The paper's Fig. 13 (first mission): three consecutive targets, obstacles on the legs.
name: fig13-multi-target-a
seed: 13
start: {position: [0, 0, 0], heading_deg: 45, speed: 1.4}
targets:
  - {position: [30, 30, 30], capture_radius: 2}
  - {position: [50, 60, 50], capture_radius: 2}
  - {position: [80, 90, 80], capture_radius: 2}
world:
  bounds: {min: [-15, -15, -15], max: [95, 105, 95]}
  resolution: 0.25
  obstacles:
    - sphere: {center: [15, 15.5, 14], radius: 3}
    - sphere: {center: [40, 45, 40.5], radius: 3.5}
    - sphere: {center: [65, 75, 65], radius: 4}
    - sphere: {center: [58, 70, 60], radius: 2}
controller: {name: pid_apf}
limits: {max_steps: 4000}
