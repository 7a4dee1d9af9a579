#!/bin/sh
# auvnav map build and map info on wall_window_sonar.yaml: the wall as an OctoMap file (.bt and
# .ot), its resolution, cells and bounds checked against the mission's numbers; a cut file, a text
# file, a missing file and a wrong extension refused by name. auvnav map import of a bathymetry
# grid the script writes (elevation up, CSV), its cells against the grid's; a bad line, a
# resolution out of range and a point beyond the tree's reach named.
set -eu
AUVNAV=$1 MISSION=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"

"$AUVNAV" map build "$MISSION" --out "$OUT/world.bt" | tee "$OUT/build.txt"
grep -Eq "^wrote $OUT/world.bt: resolution 0.25 m, [1-9][0-9]* occupied cells, occupied \(" \
  "$OUT/build.txt"
"$AUVNAV" map build "$MISSION" --out "$OUT/world.ot" > /dev/null
"$AUVNAV" map info "$OUT/world.bt" --json > "$OUT/info.json"
"$AUVNAV" map info "$OUT/world.ot" --json > "$OUT/info_ot.json"
"$AUVNAV" map info "$OUT/world.bt" | tee "$OUT/info.txt"
for key in "file" "resolution" "tree depth" "occupied min" "occupied max" "occupied leaves" \
  "leaf nodes" "occupied cells" "memory" "metric size"; do
  grep -Eq "^$key: +[^ ]" "$OUT/info.txt" || { echo "map info printed no '$key:' line"; exit 1; }
done
grep -Eq "^resolution: +0.25 m$" "$OUT/info.txt"

/usr/bin/python3 -c '
import json, re, sys
out = sys.argv[1]
info = json.load(open(out + "/info.json"))
ot = json.load(open(out + "/info_ot.json"))
build = open(out + "/build.txt").read()

# wall_window_sonar.yaml: the workspace, the resolution and the four boxes of the wall around
# its window (centre, half extents), NED, m.
ws_min, ws_max, res = [-36.0] * 3, [36.0] * 3, 0.25
boxes = [((18.5, -25.25, 0), (0.5, 11.75, 37)), ((18.5, 15.25, 0), (0.5, 21.75, 37)),
         ((18.5, -10, -18.75), (0.5, 3.5, 18.25)), ((18.5, -10, 21.75), (0.5, 3.5, 15.25))]
# The boxes reach past the workspace (z to +-37): the map holds them clipped to it.
clipped = [([max(c - h, lo) for c, h, lo in zip(ctr, half, ws_min)],
            [min(c + h, hi) for c, h, hi in zip(ctr, half, ws_max)]) for ctr, half in boxes]
wall_min = [min(b[0][a] for b in clipped) for a in range(3)]
wall_max = [max(b[1][a] for b in clipped) for a in range(3)]
wall_volume = sum((b[1][0] - b[0][0]) * (b[1][1] - b[0][1]) * (b[1][2] - b[0][2]) for b in clipped)
assert wall_min == [18, -36, -36] and wall_max == [19, 36, 36], (wall_min, wall_max)

assert info["file"] == out + "/world.bt", info["file"]
assert info["resolution_m"] == res, info["resolution_m"]
assert info["tree_depth"] == 16, info["tree_depth"]
assert info["occupied_cells"] > 0 and info["occupied_leaves"] > 0, info
assert info["leaf_nodes"] >= info["occupied_leaves"], info
assert info["occupied_cells"] >= info["occupied_leaves"], info  # pruned leaves hold several
assert info["memory_bytes"] > 0 and all(s > 0 for s in info["metric_size_m"]), info
lo, hi = info["occupied_min_m"], info["occupied_max_m"]
# Within the workspace. WorldMap rasterizes the cell whose lower face lies on bounds.max (its
# centre is inside the box and the clip box is closed), so the top may be one cell beyond.
assert all(l >= w for l, w in zip(lo, ws_min)), (lo, ws_min)
assert all(h <= w + res for h, w in zip(hi, ws_max)), (hi, ws_max)
# The wall inside them; its faces at x = 18 and 19 lie on cell faces, so the cell boxes (not
# their centres) meet them exactly.
assert all(l <= w for l, w in zip(lo, wall_min)) and all(h >= w for h, w in zip(hi, wall_max)), \
    (lo, hi, wall_min, wall_max)
assert lo[0] == 18 and hi[0] == 19, (lo, hi)
# The count at the finest resolution is the wall volume in cells (the window cut out).
volume = info["occupied_cells"] * res ** 3
assert abs(volume - wall_volume) < 0.02 * wall_volume, (volume, wall_volume)
# What map build printed, and the same content through .ot.
m = re.search(r"resolution ([0-9.]+) m, ([0-9]+) occupied cells", build)
assert float(m.group(1)) == res and int(m.group(2)) == info["occupied_cells"], build
for key in ("resolution_m", "occupied_cells", "occupied_min_m", "occupied_max_m"):
    assert ot[key] == info[key], (key, ot[key], info[key])
print("map info: resolution %g m, %d occupied cells (%.0f of %.0f m3 of wall), bounds %s to %s"
      % (info["resolution_m"], info["occupied_cells"], volume, wall_volume, lo, hi))
' "$OUT"

# Refused, naming the file: half a .bt (OctoMap counts the nodes its header promised), a text
# file, a missing file. (Half an .ot is not caught: OctoMap 1.9 reads it as a partial tree.)
head -c $(($(wc -c < "$OUT/world.bt") / 2)) "$OUT/world.bt" > "$OUT/cut.bt"
echo "these are notes, not a map" > "$OUT/notes.bt"
for bad in cut.bt notes.bt missing.bt; do
  if "$AUVNAV" map info "$OUT/$bad" > /dev/null 2> "$OUT/err"; then
    echo "map info accepted $bad"; exit 1
  fi
  grep -q "$OUT/$bad" "$OUT/err" || { echo "the error does not name $bad:"; cat "$OUT/err"; exit 1; }
done
# Another extension: refused before anything is built, naming the path and the extensions.
if "$AUVNAV" map build "$MISSION" --out "$OUT/x.txt" > /dev/null 2> "$OUT/err"; then
  echo "map build wrote a .txt"; exit 1
fi
grep -Fq "$OUT/x.txt: unknown map file extension '.txt' (expected .bt" "$OUT/err" ||
  { echo "the error does not name x.txt and its extension:"; cat "$OUT/err"; exit 1; }
test ! -e "$OUT/x.txt"

# A 11 x 11 grid, 2 m apart, elevation -15 m (15 m deep) everywhere: 20 x 20 m of seabed, 1 m thick.
/usr/bin/python3 -c '
import sys
with open(sys.argv[1], "w") as f:
    f.write("easting,northing,elevation\n")
    for i in range(11):
        for j in range(11):
            f.write("%d,%d,-15\n" % (2 * i, 2 * j))
' "$OUT/grid.csv"
"$AUVNAV" map import "$OUT/grid.csv" --grid --up --thickness 1 --resolution 0.5 \
  --out "$OUT/seabed.bt" | tee "$OUT/import.txt"
grep -q "^read 121 points from $OUT/grid.csv$" "$OUT/import.txt"
# 0 to 20 m in x and y: 41 cell columns of 0.5 m (the cells centred on 0 and 20 included), 15 to
# 16 m deep: two or three cells a column as the surface falls on a cell face.
"$AUVNAV" map info "$OUT/seabed.bt" --json > "$OUT/seabed.json"
/usr/bin/python3 -c '
import json, sys
info = json.load(open(sys.argv[1]))
assert info["resolution_m"] == 0.5, info
assert 41 * 41 * 2 <= info["occupied_cells"] <= 41 * 41 * 3, info["occupied_cells"]
lo, hi = info["occupied_min_m"], info["occupied_max_m"]
assert lo[2] >= 14.5 and hi[2] <= 16.5 and lo[2] <= 15 and hi[2] >= 16, (lo, hi)
assert lo[0] <= 0 and hi[0] >= 20 and lo[1] <= 0 and hi[1] >= 20, (lo, hi)
print("map import: %d cells, %s to %s" % (info["occupied_cells"], lo, hi))
' "$OUT/seabed.json"
printf "0 0 5\n0 1 five\n" > "$OUT/bad.xyz"
if "$AUVNAV" map import "$OUT/bad.xyz" --out "$OUT/bad.bt" > /dev/null 2> "$OUT/err"; then
  echo "map import accepted a bad line"; exit 1
fi
grep -Fq "$OUT/bad.xyz:2: expected three numbers" "$OUT/err" ||
  { echo "the error does not name bad.xyz:2:"; cat "$OUT/err"; exit 1; }
test ! -e "$OUT/bad.bt"
# A resolution outside a mission world's (0.01 to 10 m) is refused naming the option and the range
# (1e-9 m wrote a tree of no cell); a point beyond what the tree's cells reach (a UTM easting),
# which OctoMap drops without a word, is refused naming its line, the reach and the count.
printf "0 0 5\n" > "$OUT/one.xyz"
for bad in 1e-9 0.001 11 nan; do
  if "$AUVNAV" map import "$OUT/one.xyz" --resolution "$bad" --out "$OUT/res.bt" > /dev/null 2> "$OUT/err"; then
    echo "map import accepted --resolution $bad"; exit 1
  fi
  grep -Fq -- "--resolution: Value $bad not in range 0.01 to 10" "$OUT/err" ||
    { echo "the error does not name --resolution $bad and its range:"; cat "$OUT/err"; exit 1; }
done
test ! -e "$OUT/res.bt"
printf "easting,northing,depth\n10,20,30\n500000.5,4000000,30\n500001.5,4000000,30\n" > "$OUT/utm.csv"
if "$AUVNAV" map import "$OUT/utm.csv" --out "$OUT/utm.bt" > /dev/null 2> "$OUT/err"; then
  echo "map import accepted points beyond the tree"; exit 1
fi
grep -Fq "$OUT/utm.csv:3: the point (500000.5, 4000000, 30) m NED is outside what an OcTree of 0.25 m cells holds: -8192 to 8192 m from the origin on each axis (2 of 3 points are outside it" "$OUT/err" ||
  { echo "the error does not name utm.csv:3: and the tree's reach:"; cat "$OUT/err"; exit 1; }
test ! -e "$OUT/utm.bt"
echo "map build/import/info: checked"
