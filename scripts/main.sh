#!/usr/bin/env bash
# The main job of the README: set-up, build, then a mission run. Until the comparison tool lands
# this is the paper's dynamic scene (Fig. 10/11: three static and three moving obstacles) flown
# by the PID-APF baseline; it prints the summary and writes the trajectory and its figure to
# out/main/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh release >/dev/null
build/release/bin/auvnav run examples/missions/fig10_dynamic.yaml --out out/main "$@"
/usr/bin/python3 apps/plot/plot_trajectory.py out/main/trajectory.csv
