# The paper's Fig. 13 (second mission): six consecutive targets, climbing and diving legs.
name: fig13-multi-target-b
seed: 131
start: {position: [0, 0, 0], heading_deg: -135, speed: 1.4}
targets:
  - {position: [-20, -20, -20], capture_radius: 2}
  - {position: [-40, -40, -20], capture_radius: 2}
  - {position: [-60, -60, -60], capture_radius: 2}
  - {position: [-80, -80, -80], capture_radius: 2}
  - {position: [-90, -90, -100], capture_radius: 2}
  - {position: [-120, -120, -120], capture_radius: 2}
world:
  bounds: {min: [-135, -135, -135], max: [15, 15, 15]}
  resolution: 0.25
  obstacles:
    - sphere: {center: [-10, -10.5, -9.5], radius: 3}
    - sphere: {center: [-30, -30, -20.5], radius: 3}
    - sphere: {center: [-50, -50.5, -40], radius: 4}
    - sphere: {center: [-70, -69.5, -70], radius: 3}
    - sphere: {center: [-105, -105, -110.5], radius: 4}
controller: {name: pid_apf}
limits: {max_steps: 6000}
