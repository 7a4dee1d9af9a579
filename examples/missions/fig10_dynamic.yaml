# The paper's Fig. 10/11: three static and three moving spheres (radius 2-4 m, up to 1.2 m/s,
# back and forth in straight lines inside the workspace), one target.
name: fig10-dynamic
seed: 10
start: {position: [0, 0, 0], heading_deg: 30, speed: 1.4}
targets:
  - {position: [30, 30, 30], capture_radius: 2}
world:
  bounds: {min: [-36, -36, -36], max: [36, 36, 36]}
  resolution: 0.25
  obstacles:
    - sphere: {center: [9, 10, 8], radius: 3}
    - sphere: {center: [21, 19, 22], radius: 3.5}
    - sphere: {center: [14, 18, 13], radius: 2}
  moving:
    - {radius: 3, start: [15, 15, 15], direction: [1, -1, 0], speed: 1.0, phase: 0.2}
    - {radius: 2.5, start: [6, 6, 6], direction: [0, 1, -1], speed: 1.2, phase: 0.6}
    - {radius: 2, start: [24, 24, 24], direction: [-1, 0, 1], speed: 0.8, phase: 0.4}
controller: {name: pid_apf}
limits: {max_steps: 1200}
