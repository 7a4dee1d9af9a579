#!/usr/bin/env bash
# The main job of the README: set-up, build, then the paper's 100-task dynamic-obstacle benchmark
# (examples/suites/dynamic100.yaml) flown by every controller that ships (pid_apf; the learned
# sac, cql (the paper's CQL as shipped, two seeds), cql_single, iql, select and offline_select
# from models/, see models/README.md; ompl_los, los_pid), with the table on
# the terminal, the results and figures (success rates, clearance per task, the tracks of every
# controller through task 0) and report.html (the tables, the task grid and a 3-D replay of every
# task, docs/outputs.md) in out/main/compare/; then the paper's dynamic scene (Fig. 10/11)
# flown by pid_apf, drawn to out/main/trajectory.png.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh release >/dev/null
build/release/bin/auvnav compare --suite examples/suites/dynamic100.yaml \
  --controllers pid_apf,sac,cql,cql_seed2,cql_single,iql,select,offline_select,ompl_los,los_pid \
  --plots --report --out out/main/compare "$@"
build/release/bin/auvnav run examples/missions/fig10_dynamic.yaml --out out/main
build/release/bin/auvnav plot out/main
