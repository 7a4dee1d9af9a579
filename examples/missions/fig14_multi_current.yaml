# The paper's Fig. 14: navigation under an ocean current with Gauss-Markov variation, five consecutive targets.
name: fig14-multi-current
seed: 14
start: {position: [0, 0, 0], heading_deg: 45, speed: 1.4}
targets:
  - {position: [30, 30, 30], capture_radius: 2}
  - {position: [60, 55, 50], capture_radius: 2}
  - {position: [80, 80, 80], capture_radius: 2}
  - {position: [100, 100, 100], capture_radius: 2}
  - {position: [120, 120, 120], capture_radius: 2}
world:
  bounds: {min: [-15, -15, -15], max: [135, 135, 135]}
  resolution: 0.25
  obstacles:
    - sphere: {center: [14, 15, 15.5], radius: 3.5}
    - sphere: {center: [45, 42, 40], radius: 3}
    - sphere: {center: [70, 68, 65], radius: 3}
    - sphere: {center: [90, 90.5, 90], radius: 3.5}
    - sphere: {center: [110, 110, 109], radius: 3}
ocean: {current: [0.25, -0.15, 0.02], current_sigma: [0.05, 0.05, 0.01], current_time_constant: 60}
controller: {name: pid_apf}
limits: {max_steps: 6000}
