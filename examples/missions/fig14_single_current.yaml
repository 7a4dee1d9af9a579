# The paper's Fig. 14: navigation under an ocean current with Gauss-Markov variation, one target.
name: fig14-single-current
seed: 14
start: {position: [0, 0, 0], heading_deg: 45, speed: 1.4}
targets:
  - {position: [30, 30, 30], capture_radius: 2}
world:
  bounds: {min: [-15, -15, -15], max: [45, 45, 45]}
  resolution: 0.25
  obstacles:
    - sphere: {center: [14, 15, 15.5], radius: 3.5}
    - sphere: {center: [24, 23, 24], radius: 2.5}
ocean: {current: [0.25, -0.15, 0.02], current_sigma: [0.05, 0.05, 0.01], current_time_constant: 60}
controller: {name: pid_apf}
limits: {max_steps: 1500}
