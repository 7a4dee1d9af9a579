# A short mission for the plugin test: one target, one sphere beside the line.
name: plugin-open-water
seed: 1
start: {position: [0, 0, 0], heading_deg: 0, speed: 1.4}
targets:
  - {position: [40, 10, 5], capture_radius: 3}
world:
  bounds: {min: [-20, -30, -20], max: [60, 40, 30]}
  obstacles:
    - sphere: {center: [20, 10, 2.5], radius: 2}
limits: {max_steps: 1500}
