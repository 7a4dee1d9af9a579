#!/usr/bin/env bash
# `auvnav plan --benchmark` writes OMPL benchmark logs that ompl_benchmark_statistics (Debian's
# ompl-demos) turns into a Planner Arena database, unchanged: every leg of two missions an
# experiment of its own name, the OMPL version recorded; progress on a terminal only.
set -euo pipefail
auvnav=$1 work=$2
shift 2
rm -rf "$work"
mkdir -p "$work"
"$auvnav" plan --benchmark "$@" --planners RRTConnect,RRTstar --runs 3 --time 0.2 --out "$work" \
  2> "$work/stderr"
# Quiet when piped; on a terminal a progress line with the rate and the time left.
if grep -q "plan --benchmark" "$work/stderr"; then
  echo "progress written to a pipe:"; cat "$work/stderr"; exit 1
fi
if command -v script > /dev/null && script -qec true /dev/null > /dev/null 2>&1; then  # a terminal to run on
  script -qec "'$auvnav' plan --benchmark '$1' --planners RRTConnect --runs 2 --time 0.05 --out '$work/tty'" \
    /dev/null > "$work/tty.txt"
  grep -q "\[plan --benchmark\] 2/2 runs .* runs/s  ETA " "$work/tty.txt" ||
    { echo "no progress on a terminal:"; cat "$work/tty.txt"; exit 1; }
fi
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
