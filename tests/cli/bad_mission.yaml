name: bad
start: {position: [0, 0, 0]}
targets:
  - {position: [10, 0, 0], capture_radius: -3}
