#!/usr/bin/env bash
# `auvnav compare` on a few tasks with one recorded task, then every figure kind rendered from it
# and checked to be a real PNG and SVG; the OMPL-format log parsed by ompl_benchmark_statistics.
set -euo pipefail
auvnav=$1 suite=$2 plot=$3 work=$4
rm -rf "$work"
"$auvnav" compare --suite "$suite" --episodes 4 --controllers pid_apf,los_pid --plots --out "$work" >/dev/null
rm "$work"/*.png "$work"/*.svg
"$auvnav" plot "$work" >/dev/null   # the same figures again, from the results alone
for f in success clearance trajectories; do
  head -c 8 "$work/$f.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || { echo "$f.png is not a PNG"; exit 1; }
  grep -q "<svg" "$work/$f.svg" || { echo "$f.svg is not an SVG"; exit 1; }
  [ "$(stat -c %s "$work/$f.png")" -gt 10000 ] || { echo "$f.png is suspiciously small"; exit 1; }
done
python3 -c "import json,sys; s=json.load(open('$work/summary.json')); assert [c['controller'] for c in s['controllers']]==['pid_apf','los_pid']"
ompl_benchmark_statistics "$work/comparison.log" -d "$work/arena.db" >/dev/null
/usr/bin/python3 - "$work/arena.db" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
names = sorted(r[0] for r in db.execute("select name from plannerConfigs"))
assert names == ["controller_los_pid", "controller_pid_apf"], names
assert db.execute("select count(*) from runs").fetchone()[0] == 8
# EpisodeStatus's numbering, as datasets store it (docs/outputs.md): success is 1.
statuses = [r[0] for r in db.execute("select description from enums where name = 'episode_status' order by value")]
assert statuses == ["running", "success", "collision", "timeout", "diverged", "controller_error"], statuses
solved = db.execute("select count(*) from runs where solved = 1").fetchone()[0]
assert solved == db.execute("select count(*) from runs where episode_status = 1").fetchone()[0]
PY
# A spec naming a folder (a '/') records its track under a percent-encoded file name that the
# figure script reads back as the spec.
models=$(cd "$(dirname "$suite")/../../models" && pwd)
"$auvnav" compare --suite "$suite" --episodes 1 --controllers "pid_apf,policy:model=$models/sac" \
  --plots --out "$work/folder" >/dev/null
test -s "$work/folder/trajectories.png"
/usr/bin/python3 - "$work/folder/trajectories" "policy:model=$models/sac" <<'PY'
import os, sys, urllib.parse
names = sorted(urllib.parse.unquote(f[:-4]) for f in os.listdir(sys.argv[1]) if f.endswith(".csv"))
assert names == sorted(["pid_apf", sys.argv[2]]), names
PY
# Two shards merged give the unsharded tables.
"$auvnav" compare --suite "$suite" --controllers pid_apf,los_pid --episodes 4 --shard 0/2 --out "$work/s0" > /dev/null
"$auvnav" compare --suite "$suite" --controllers pid_apf,los_pid --episodes 4 --shard 1/2 --out "$work/s1" > /dev/null
"$auvnav" compare-merge "$work/s1" "$work/s0" --out "$work/merged" > /dev/null
# Everything but the controllers' wall-clock compute time, which no two runs share.
cmp <(cut -d, -f1-11 "$work/merged/episodes.csv") <(cut -d, -f1-11 "$work/episodes.csv")
cmp <(cut -d, -f1-12 "$work/merged/summary.csv") <(cut -d, -f1-12 "$work/summary.csv")
if "$auvnav" compare-merge "$work/s0" "$work/s0" --out "$work/twice" 2> "$work/twice.err"; then
  echo "the same shard merged twice was accepted"; exit 1
fi
grep -q "is also in" "$work/twice.err"
# One shard of two, or a shard whose episodes were cut short, is not the whole run.
if "$auvnav" compare-merge "$work/s1" --out "$work/half" 2> "$work/half.err"; then
  echo "one shard of two was merged as the whole run"; exit 1
fi
grep -q "shard 0/2 missing" "$work/half.err"
if "$auvnav" compare --suite "$suite" --controllers los_pid --episodes 1 --shard 1/2 \
    --out "$work/none" 2> "$work/none.err"; then
  echo "a shard of no task was flown"; exit 1
fi
grep -q -- "--shard 1/2: no task of the 1 falls to it" "$work/none.err"
# A spec given twice, or a recorded task that is not compared, is refused.
if "$auvnav" compare --suite "$suite" --controllers los_pid,los_pid --episodes 1 \
    --out "$work/twice_spec" 2> "$work/twice_spec.err"; then
  echo "a controller given twice was flown"; exit 1
fi
grep -q -- "--controllers: 'los_pid' given twice" "$work/twice_spec.err"
if "$auvnav" compare --suite "$suite" --controllers los_pid --episodes 2 --trajectories 5 \
    --out "$work/far_task" 2> "$work/far_task.err"; then
  echo "a task beyond those compared was recorded"; exit 1
fi
grep -q -- "--trajectories 5: task 5 is not one of the 2 compared" "$work/far_task.err"
cp -r "$work/s0" "$work/s0cut" && sed -i '$d' "$work/s0cut/episodes.csv"
if "$auvnav" compare-merge "$work/s0cut" "$work/s1" --out "$work/cut" 2> "$work/cut.err"; then
  echo "a shard with a missing episode was merged"; exit 1
fi
grep -q "7 episodes, where 4 tasks x 2 controllers were flown" "$work/cut.err"
# An edited row of a shard (a task beyond the comparison or of the other shard, a controller not
# compared, a number that is not one) is refused naming the file, the line and the column.
edit_refused() {  # NAME SED_SCRIPT EXPECTED
  rm -rf "$work/$1" && cp -r "$work/s1" "$work/$1" && sed -i "$2" "$work/$1/episodes.csv"
  if "$auvnav" compare-merge "$work/s0" "$work/$1" --out "$work/$1_merged" 2> "$work/$1.err"; then
    echo "a shard with an edited row ($1) was merged"; exit 1
  fi
  grep -Fq -- "$work/$1/episodes.csv:$3" "$work/$1.err" || { echo "$1:"; cat "$work/$1.err"; exit 1; }
  test ! -e "$work/$1_merged"
}
edit_refused task99 '3s/^[0-9]*,/99,/' "3: column 1 (task): '99', expected a task of this comparison: 0 to 3 with task % 2 == 1 (summary.json: 4 tasks, shard 1/2)"
edit_refused task0 '3s/^[0-9]*,/0,/' "3: column 1 (task): '0', expected a task of this comparison"
edit_refused controller '2s/,pid_apf,/,rrt,/' "2: column 2 (controller): 'rrt', expected one of the comparison's controllers (pid_apf, los_pid, as its summary.json lists them)"
edit_refused nan '2s/^\(\([^,]*,\)\{6\}\)[^,]*/\1nan/' "2: column 7 (path_length_m): 'nan', expected a finite number of metres >= 0"
edit_refused steps '2s/^\(\([^,]*,\)\{9\}\)[^,]*/\1many/' "2: column 10 (steps): 'many', expected a whole number of steps >= 0"
# A controller's episode note (select's decisions per member) has a column of its own, kept by a
# merge.
select="select:model=$models/offline_select"
for part in 0/2 1/2; do
  "$auvnav" compare --suite "$suite" --controllers "$select" --episodes 2 --shard "$part" \
    --out "$work/select${part%/2}" > /dev/null
done
"$auvnav" compare --suite "$suite" --controllers "$select" --episodes 2 --out "$work/select" > /dev/null
"$auvnav" compare-merge "$work/select0" "$work/select1" --out "$work/select_merged" > /dev/null
[ "$(head -1 "$work/select/episodes.csv" | cut -d, -f14)" = controller_note ]
cmp <(cut -d, -f14 "$work/select_merged/episodes.csv") <(cut -d, -f14 "$work/select/episodes.csv")
[ "$(grep -c "switches=" "$work/select/episodes.csv")" = 2 ]
