#!/bin/sh
# auvnav compare --report writes one self-contained report.html that Debian's headless Chromium
# opens with no JavaScript error: its table holds summary.csv's numbers, choosing a task draws its
# tracks (the canvas is not blank, and differs between two tasks), and the time slider moves the
# moving spheres (the page's #selftest hook reports all of it); a run folder's report and a
# training run's curves too. A folder that is none of these, a cut episodes.csv and a cut or
# missing track file are refused with the file named.
set -eu
AUVNAV=$1 SUITE=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
command -v chromium > /dev/null || { echo "chromium not found (scripts/install-deps.sh installs it)"; exit 1; }

"$AUVNAV" compare --suite "$SUITE" --controllers pid_apf,los_pid --episodes 3 --threads 2 \
  --report --out "$OUT/cmp" > "$OUT/compare.log"
grep -q "wrote $OUT/cmp/report.html (.* MB; 6 episodes, tracks of 3 tasks)" "$OUT/compare.log" ||
  { cat "$OUT/compare.log"; exit 1; }
# Nothing is fetched at view time: no address other than the page's own.
if grep -Eo '(src|href)="(https?:)?//[^"]*' "$OUT/cmp/report.html"; then
  echo "report.html loads something from the network"; exit 1
fi

timeout 120 chromium --headless --no-sandbox --enable-unsafe-swiftshader --window-size=1300,1000 \
  --virtual-time-budget=5000 --dump-dom "file://$OUT/cmp/report.html#selftest" \
  > "$OUT/dom.html" 2> "$OUT/chromium.log"
/usr/bin/python3 - "$OUT/dom.html" "$OUT/cmp/summary.csv" <<'PY'
import csv, html, json, re, sys
dom = open(sys.argv[1]).read()
m = re.search(r'<pre id="selftest"[^>]*>([^<]*)</pre>', dom)
assert m and m.group(1), "the page wrote no self-test result"
r = json.loads(html.unescape(m.group(1)))
assert r["errors"] == [], f"JavaScript errors: {r['errors']}"
rows = {row["controller"]: row for row in csv.DictReader(open(sys.argv[2]))}
assert sorted(rows) == sorted(t["controller"] for t in r["table"]), (rows.keys(), r["table"])
columns = {"episodes": "episodes", "success [95 % CI]": "success_rate",
           "collisions": "collision_rate", "timeouts": "timeout_rate",
           "clearance (m)": "min_clearance_median_m", "path (m)": "path_length_median_m"}
for shown in r["table"]:
    for page_column, csv_column in columns.items():
        a, b = float(shown[page_column]), float(rows[shown["controller"]][csv_column])
        assert abs(a - b) <= 1e-9 * max(1.0, abs(b)), (shown["controller"], page_column, a, b)
views = r["views"]
assert len(views) == 2 and all(v["tracks"] == 2 for v in views), views
for v in views:
    assert v["drawn"] > v["pixels"] // 50, f"task {v['task']}: the canvas is nearly blank: {v}"
assert views[0]["hash"] != views[1]["hash"], f"tasks 0 and 1 draw the same picture: {views}"
mv = r["moving"]
assert mv and mv["moved"] > 0.1 and mv["hash_changed"], f"the slider moved no sphere: {mv}"
print("report: table, tracks of two tasks, moving spheres: ok")
PY

# A run folder (auvnav run) is reported as a comparison of one task: its track drawn, its sphere moving.
"$AUVNAV" run "$(dirname "$SUITE")/../missions/fig10_dynamic.yaml" --out "$OUT/run" > /dev/null
"$AUVNAV" report "$OUT/run" > "$OUT/run.log"
grep -q "wrote $OUT/run/report.html (.* MB; 1 episodes, tracks of 1 tasks)" "$OUT/run.log" || { cat "$OUT/run.log"; exit 1; }
timeout 120 chromium --headless --no-sandbox --enable-unsafe-swiftshader --window-size=1300,1000 \
  --virtual-time-budget=5000 --dump-dom "file://$OUT/run/report.html#selftest" \
  > "$OUT/run_dom.html" 2>> "$OUT/chromium.log"
/usr/bin/python3 - "$OUT/run_dom.html" <<'PY'
import html, json, re, sys
r = json.loads(html.unescape(re.search(r'<pre id="selftest"[^>]*>([^<]*)</pre>', open(sys.argv[1]).read()).group(1)))
assert r["errors"] == [] and len(r["views"]) == 1 and r["views"][0]["tracks"] == 1, r
assert r["views"][0]["drawn"] > r["views"][0]["pixels"] // 50 and r["moving"]["moved"] > 0.1, r
print("report of a run folder: ok")
PY

# Map-file cells are drawn (instanced cubes): the pillars of pillar_field.yaml rasterized into an
# OctoMap file and flown as a map-only world fill much of the picture.
"$AUVNAV" map build "$(dirname "$SUITE")/../missions/pillar_field.yaml" --out "$OUT/pillars.bt" > /dev/null
cat > "$OUT/mapped.yaml" <<YAML
name: pillars-from-a-map
start: {position: [0, 0, 0], heading_deg: 0, speed: 1.4}
targets:
  - {position: [34, 2, 0]}
world:
  bounds: {min: [-36, -36, -36], max: [36, 36, 36]}
  map_files: [pillars.bt]
limits: {max_steps: 100}
YAML
"$AUVNAV" run "$OUT/mapped.yaml" --controller los_pid --out "$OUT/mapped" > /dev/null || true
"$AUVNAV" report "$OUT/mapped" > /dev/null
timeout 120 chromium --headless --no-sandbox --enable-unsafe-swiftshader --window-size=1300,1000 \
  --virtual-time-budget=5000 --dump-dom "file://$OUT/mapped/report.html#selftest" \
  > "$OUT/mapped_dom.html" 2>> "$OUT/chromium.log"
/usr/bin/python3 - "$OUT/mapped_dom.html" <<'PY'
import html, json, re, sys
r = json.loads(html.unescape(re.search(r'<pre id="selftest"[^>]*>([^<]*)</pre>', open(sys.argv[1]).read()).group(1)))
assert r["errors"] == [], r["errors"]
v = r["views"][0]
assert v["drawn"] > v["pixels"] // 5, f"the map's cells are not drawn: {v}"
print("report of a map-file world: ok")
PY

# A training run (the shipped SAC policy's logs) gets its curves: one chart a column of eval.csv
# and train.csv, each drawn.
mkdir -p "$OUT/training" && cp "$(dirname "$SUITE")/../../models/sac/train.csv" "$(dirname "$SUITE")/../../models/sac/eval.csv" "$OUT/training/"
"$AUVNAV" report "$OUT/training" > "$OUT/training.log"
grep -q "wrote $OUT/training/report.html (.* MB; [0-9]* training rows, [0-9]* evaluations)" "$OUT/training.log" || { cat "$OUT/training.log"; exit 1; }
timeout 120 chromium --headless --no-sandbox --window-size=1300,1000 --virtual-time-budget=3000 \
  --dump-dom "file://$OUT/training/report.html#selftest" > "$OUT/training_dom.html" 2>> "$OUT/chromium.log"
/usr/bin/python3 - "$OUT/training_dom.html" "$OUT/training/train.csv" <<'PY'
import csv, html, json, re, sys
r = json.loads(html.unescape(re.search(r'<pre id="selftest"[^>]*>([^<]*)</pre>', open(sys.argv[1]).read()).group(1)))
assert r["errors"] == [], r["errors"]
rows = list(csv.DictReader(open(sys.argv[2])))
assert "success_rate" in r["curve_titles"] and "critic_loss" in r["curve_titles"], r["curve_titles"]
assert max(r["curves"]) == len(rows), (r["curves"], len(rows))
assert min(r["drawn"]) > 500, r["drawn"]
print("report of a training run: ok")
PY

# refused WHAT DIR EXPECTED: auvnav report DIR fails naming EXPECTED, and writes no report.
refused() {
  if "$AUVNAV" report "$2" --out "$OUT/refused.html" > /dev/null 2> "$OUT/$1.err"; then
    echo "report accepted $1"; exit 1
  fi
  grep -Fq -- "$3" "$OUT/$1.err" || { echo "$1: expected '$3' in:"; cat "$OUT/$1.err"; exit 1; }
  test ! -e "$OUT/refused.html"
}
mkdir -p "$OUT/empty"
refused "a folder that is not a comparison" "$OUT/empty" "$OUT/empty: not a comparison, a run or a training run"
cp -r "$OUT/cmp" "$OUT/cut"
head -c 200 "$OUT/cmp/episodes.csv" > "$OUT/cut/episodes.csv"
refused "a cut episodes.csv" "$OUT/cut" "$OUT/cut/episodes.csv:2:"
cp "$OUT/cmp/episodes.csv" "$OUT/cut/episodes.csv"
head -c 3000 "$OUT/cmp/tracks/task-0001.json" > "$OUT/cut/tracks/task-0001.json"
refused "a cut track file" "$OUT/cut" "$OUT/cut/tracks/task-0001.json: not JSON"
rm "$OUT/cut/tracks/task-0001.json"
refused "a missing track file" "$OUT/cut" "$OUT/cut/tracks/task-0001.json: missing"
echo "report: refusals: ok"
