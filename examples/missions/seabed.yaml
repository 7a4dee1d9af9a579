# Along a seabed at 26 m: two targets about 4 m above the bottom, a ridge across each leg whose
# crest stands 3.3 m and 6.1 m above the straight line, a rock half sunk in the first crest, and
# mounds beside the legs. The vehicle must climb over each ridge and descend to its target.
name: seabed
seed: 31
start: {position: [-28, 0, 10], heading_deg: 0, speed: 1.4}
targets:
  - {position: [2, 4, 21]}
  - {position: [28, -16, 21]}
world:
  bounds: {min: [-36, -36, -36], max: [36, 36, 36]}
  resolution: 0.25
  seabed:
    depth: 26
    ridges:
      - {from: [-12, -30], to: [-16, 30], height: 14, width: 7}
      - {from: [10, -34], to: [22, 20], height: 11, width: 6}
    mounds:
      - {at: [-4, 10], height: 2.5, width: 2}
      - {at: [8, -8], height: 2, width: 1.5}
      - {at: [22, -4], height: 3, width: 2.5}
  obstacles:
    - sphere: {center: [-14, 2, 11.25], radius: 1.5}
controller: {name: ompl_los}
limits: {max_steps: 1800}
