#!/bin/sh
# auvnav run writes scene.json beside trajectory.csv with the mission's obstacles (survey.yaml:
# boxes, cylinders, a moving sphere; counts against the mission file), and auvnav plot RUN_DIR
# draws trajectory.png over it. A mission with a map file (built here by auvnav map build) lists
# its cells as voxels standing for the file's occupied cells. A run folder without scene.json
# still plots; a broken scene.json is refused naming the file.
set -eu
AUVNAV=$1 MISSION=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"

is_png() {
  test -s "$1" || { echo "$1 is missing or empty"; exit 1; }
  head -c 8 "$1" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || { echo "$1 is not a PNG"; exit 1; }
}

# A mission's flight may fail (exit 4); the files are written either way.
fly() { "$AUVNAV" run "$@" --quiet || [ $? -eq 4 ]; }

fly "$MISSION" --controller los_pid --out "$OUT/run"
test -s "$OUT/run/trajectory.csv" && test -s "$OUT/run/scene.json"
/usr/bin/python3 - "$MISSION" "$OUT/run/scene.json" <<'PY'
import json, sys, yaml
mission, scene = yaml.safe_load(open(sys.argv[1])), json.load(open(sys.argv[2]))
obstacles = mission["world"].get("obstacles", [])
def count(kind):
    return sum(1 for o in obstacles if kind in o)
for kind, key in (("box", "boxes"), ("cylinder", "cylinders"), ("sphere", "spheres")):
    assert len(scene[key]) == count(kind), (key, len(scene[key]), count(kind))
assert count("box") > 0 and count("cylinder") > 0, "the mission should have boxes and cylinders"
assert len(scene["moving"]) == len(mission["world"].get("moving", [])), scene["moving"]
assert len(scene["targets"]) == len(mission["targets"]), scene["targets"]
for t, m in zip(scene["targets"], mission["targets"]):
    assert t[:3] == m["position"] and t[3] > 0, (t, m)
assert scene["start"] == mission["start"]["position"], scene["start"]
b = mission["world"]["obstacles"][0]["box"]
assert scene["boxes"][0]["center"] == b["center"] and scene["boxes"][0]["half_extents"] == b["half_extents"]
for m in scene["moving"]:
    assert len(m["track"]["t"]) == len(m["track"]["xyz"]) > 1, m
assert scene["voxels"] == [] and scene["voxel_cells"] == 0
PY
"$AUVNAV" plot "$OUT/run" > /dev/null
is_png "$OUT/run/trajectory.png"
grep -q "<svg" "$OUT/run/trajectory.svg"

# Without scene.json (as auvnav trial writes it): the track alone.
mkdir -p "$OUT/bare" && cp "$OUT/run/trajectory.csv" "$OUT/bare/"
"$AUVNAV" plot "$OUT/bare" > /dev/null
is_png "$OUT/bare/trajectory.png"

# A broken scene.json: refused, naming the file.
mkdir -p "$OUT/broken" && cp "$OUT/run/trajectory.csv" "$OUT/broken/"
echo '{"start": [0, 0' > "$OUT/broken/scene.json"
if "$AUVNAV" plot "$OUT/broken" > /dev/null 2> "$OUT/broken.err"; then
  echo "auvnav plot accepted a broken scene.json"; exit 1
fi
grep -q "$OUT/broken/scene.json" "$OUT/broken.err" ||
  { echo "the error does not name scene.json:"; cat "$OUT/broken.err"; exit 1; }

# Map-file cells: a wall with a door, a pile and a ball at 0.5 m as a .bt file, flown among.
cat > "$OUT/walls.yaml" <<'YAML'
name: walls
start: {position: [-15, 0, 5], heading_deg: 0, speed: 1.4}
targets:
  - {position: [15, 0, 5]}
world:
  bounds: {min: [-20, -20, -10], max: [20, 20, 20]}
  resolution: 0.5
  obstacles:
    - box: {center: [0, -10, 5], half_extents: [0.5, 7, 15]}
    - box: {center: [0, 11, 5], half_extents: [0.5, 8, 15]}
    - cylinder: {center: [8, 3, 5], radius: 1.5, half_length: 15}
    - sphere: {center: [-8, -3, 5], radius: 2}
YAML
"$AUVNAV" map build "$OUT/walls.yaml" --out "$OUT/walls.bt" > /dev/null
"$AUVNAV" map info "$OUT/walls.bt" --json > "$OUT/walls.json"
cat > "$OUT/mapped.yaml" <<'YAML'
name: mapped
start: {position: [-15, 0, 5], heading_deg: 0, speed: 1.4}
targets:
  - {position: [15, 0, 5]}
world:
  bounds: {min: [-20, -20, -10], max: [20, 20, 20]}
  resolution: 0.5
  map_files: [walls.bt]
  obstacles:
    - box: {center: [10, -8, 5], half_extents: [2, 1, 1], yaw_deg: 30}
controller: {name: pid_apf}
limits: {max_steps: 300}
YAML
fly "$OUT/mapped.yaml" --out "$OUT/mapped"
/usr/bin/python3 - "$OUT/mapped/scene.json" "$OUT/walls.json" <<'PY'
import json, sys
scene, info = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
v = scene["voxels"]
assert 0 < len(v) <= 20000, len(v)
assert scene["voxel_cells"] == info["occupied_cells"], (scene["voxel_cells"], info["occupied_cells"])
assert len(scene["map_files"]) == 1 and scene["map_files"][0].endswith("walls.bt"), scene["map_files"]
assert len(scene["boxes"]) == 1 and scene["cylinders"] == [] and scene["spheres"] == []
res = info["resolution_m"]
lo, hi = info["occupied_min_m"], info["occupied_max_m"]
volume = 0.0
for x, y, z, s in v:
    assert s >= res and abs(s / res - round(s / res)) < 1e-9, s
    for c, a, b in zip((x, y, z), lo, hi):
        assert a - 1e-9 <= c - s / 2 and c + s / 2 <= b + 1e-9, ((x, y, z, s), lo, hi)
    volume += s ** 3
# Cubes cover the occupied volume and, at this size (no merging), are exactly it.
assert abs(volume - info["occupied_cells"] * res ** 3) < 1e-6, (volume, info["occupied_cells"])
print("scene: %d voxels for %d cells" % (len(v), scene["voxel_cells"]))
PY
"$AUVNAV" plot "$OUT/mapped" > /dev/null
is_png "$OUT/mapped/trajectory.png"
# A mission with a sonar records its fan, the geometry of trajectory.csv's sonar_* ranges.
sonar_mission="$(dirname "$MISSION")/wall_window_sonar.yaml"
"$AUVNAV" run "$sonar_mission" --controller los_pid --out "$OUT/sonar" > /dev/null || true
/usr/bin/python3 - "$OUT/sonar" <<'PY'
import csv, json, sys
scene = json.load(open(sys.argv[1] + "/scene.json"))
fan = scene["sonar"]
assert (fan["horizontal_beams"], fan["vertical_beams"]) == (16, 8), fan
assert (fan["horizontal_fov_deg"], fan["vertical_fov_deg"], fan["max_range"]) == (120, 30, 40), fan
header = next(csv.reader(open(sys.argv[1] + "/trajectory.csv")))
assert sum(c.startswith("sonar_") for c in header) == 16 * 8, header
PY
"$AUVNAV" run "$MISSION" --out "$OUT/no_sonar" > /dev/null || true
/usr/bin/python3 -c "import json, sys; assert 'sonar' not in json.load(open(sys.argv[1]))" \
  "$OUT/no_sonar/scene.json"
echo "scene figures: checked"
