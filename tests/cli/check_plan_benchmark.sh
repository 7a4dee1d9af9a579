#!/usr/bin/env bash
# `auvnav plan --benchmark` writes OMPL benchmark logs that ompl_benchmark_statistics (Debian's
# ompl-demos) turns into a Planner Arena database, unchanged.
set -euo pipefail
auvnav=$1 mission=$2 work=$3
rm -rf "$work"
"$auvnav" plan --benchmark "$mission" --planners RRTConnect,RRTstar --runs 3 --time 0.2 --out "$work"
ompl_benchmark_statistics "$work"/*.log -d "$work/planners.db" >/dev/null
/usr/bin/python3 - "$work/planners.db" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
planners = [r[0] for r in db.execute("select name from plannerConfigs")]
runs = db.execute("select count(*) from runs").fetchone()[0]
assert sorted(planners) == ["geometric_RRTConnect", "geometric_RRTstar"], planners
assert runs == 6, runs
print("planner arena database:", planners, runs, "runs")
PY
