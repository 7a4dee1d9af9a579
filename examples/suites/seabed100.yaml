# Seabeds: a bottom at 24-30 m; across each of the two legs a ridge 30-60 m long whose crest
# stands at least 2-6 m above the straight line (more where another ridge's flank lifts the bottom
# there too), six mounds beside the legs, four rocks half sunk in the crests, and the targets 4-7 m
# above the bottom: the vehicle must climb over the ridges (or round their ends) and descend to
# its targets. 100 seeded tasks.
suite: seabed100
episodes: 100
seed: 2606
template:
  world: {bounds: {min: [-36, -36, -36], max: [36, 36, 36]}, resolution: 0.25}
  limits: {max_steps: 2400}
generate:
  start: {position: [0, 0, 8], heading_deg: [-180, 180], speed: 1.36}
  targets: {count: 2, min: [-30, -30, 0], max: [30, 30, 0], min_leg_length: 30, capture_radius: 2}
  seabed: {depth: [24, 30], target_altitude: [4, 7], ridge_climb: [2, 6], ridge_slope: [0.6, 1.0],
           ridge_length: [30, 60], ridge_yaw_deg: [-30, 30], mounds: 6, mound_height: [1, 3],
           mound_width: [1.5, 3], rocks: 4, rock_radius: [1, 2.5]}
