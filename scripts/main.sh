#!/usr/bin/env bash
# The main job of the README: set-up, build, then a mission run of the simulator.
# Until the comparison tool lands this is a full-rudder turning trial of the REMUS 100 in a
# Gauss-Markov current with disturbance forces; it prints the trial's figures and writes the
# trajectory to out/main/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh release >/dev/null
build/release/bin/auvnav trial turn --current 0.2,0.1,0 --current-sigma 0.05,0.05,0.01 \
  --disturbance 1,1,1,0.2,0.2 --seed 1 --out out/main "$@"
/usr/bin/python3 apps/plot/plot_trajectory.py out/main/trajectory.csv
