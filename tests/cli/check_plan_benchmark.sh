#!/usr/bin/env bash
# `auvnav plan --benchmark` writes OMPL benchmark logs that ompl_benchmark_statistics (Debian's
# ompl-demos) turns into a Planner Arena database, unchanged: every leg of two missions an
# experiment of its own name, the OMPL version recorded.
set -euo pipefail
auvnav=$1 work=$2
shift 2
rm -rf "$work"
"$auvnav" plan --benchmark "$@" --planners RRTConnect,RRTstar --runs 3 --time 0.2 --out "$work"
ompl_benchmark_statistics "$work"/*.log -d "$work/planners.db" >/dev/null
version=$("$auvnav" version | sed -n 's/.*OMPL \([0-9.]*\).*/\1/p' | head -1)
/usr/bin/python3 - "$work/planners.db" "$version" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
planners = sorted({r[0] for r in db.execute("select name from plannerConfigs")})
experiments = [r[0] for r in db.execute("select name from experiments order by id")]
versions = {r[0] for r in db.execute("select version from experiments")}
runs = db.execute("select count(*) from runs").fetchone()[0]
assert planners == ["geometric_RRTConnect", "geometric_RRTstar"], planners
expected = ["fig14-single-disturbance_leg0"] + [f"fig08-six-static_leg{k}" for k in range(4)]
assert experiments == expected, experiments
assert sys.argv[2] and versions == {"OMPL " + sys.argv[2]}, (versions, sys.argv[2])
assert runs == 5 * 2 * 3, runs  # legs x planners x runs
print("planner arena database:", experiments, planners, runs, "runs, OMPL", sys.argv[2])
PY
