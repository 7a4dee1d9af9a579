# The paper's Fig. 14: navigation under Gaussian disturbance forces, one target.
name: fig14-single-disturbance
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
ocean: {disturbance_sigma: [3, 3, 3, 0.6, 0.6]}
controller: {name: pid_apf}
limits: {max_steps: 1500}
