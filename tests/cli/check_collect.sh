#!/bin/sh
# auvnav collect in two shards, merged, equals one unsharded run; h5py reads the D4RL keys.
set -eu
AUVNAV=$1 SUITE=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
"$AUVNAV" collect --suite "$SUITE" --controllers pid_apf,los_pid --episodes 6 --out "$OUT/all.h5"
"$AUVNAV" collect --suite "$SUITE" --controllers pid_apf,los_pid --episodes 6 --shard 0/2 \
  --out "$OUT/s0.h5" > /dev/null
"$AUVNAV" collect --suite "$SUITE" --controllers pid_apf,los_pid --episodes 6 --shard 1/2 \
  --out "$OUT/s1.h5" > /dev/null
"$AUVNAV" dataset merge "$OUT/s1.h5" "$OUT/s0.h5" --out "$OUT/merged.h5" > /dev/null
# A shard that no task falls to is refused before anything is written.
if "$AUVNAV" collect --suite "$SUITE" --controllers los_pid --episodes 1 --shard 1/2 \
    --out "$OUT/empty.h5" 2> "$OUT/empty.err"; then
  echo "a shard of no task was collected"; exit 1
fi
grep -q -- "--shard 1/2: no task of the 1 falls to it" "$OUT/empty.err"
[ ! -e "$OUT/empty.h5" ]
"$AUVNAV" dataset info "$OUT/merged.h5" | cat > "$OUT/info.txt"
# Piped, the table is there once: one title, one header, one row per source.
[ "$(grep -c "12 episodes" "$OUT/info.txt")" = 1 ] || { echo "dataset info:"; cat "$OUT/info.txt"; exit 1; }
[ "$(grep -c "^  source " "$OUT/info.txt")" = 1 ] || { echo "dataset info:"; cat "$OUT/info.txt"; exit 1; }
[ "$(wc -l < "$OUT/info.txt")" = 4 ] || { echo "dataset info:"; cat "$OUT/info.txt"; exit 1; }
# One file twice, by two names, would double its episodes: refused, naming both.
if "$AUVNAV" dataset merge "$OUT/s0.h5" "$OUT/../collect/s0.h5" --out "$OUT/twice.h5" 2> "$OUT/err"; then
  echo "a file merged with itself was accepted"; exit 1
fi
grep -q "are the same file" "$OUT/err" || { echo "unclear refusal:"; cat "$OUT/err"; exit 1; }
test ! -e "$OUT/twice.h5"
if "$AUVNAV" collect --suite "$SUITE" --controllers pid_apf --shard 2/2 --out "$OUT/x.h5" 2> "$OUT/err"; then
  echo "a bad --shard was accepted"; exit 1
fi
grep -q "expected K/N" "$OUT/err"
# A controller with parameters is its own source, beside the same controller without them.
"$AUVNAV" collect --suite "$SUITE" --controllers pid_apf,pid_apf:influence=12 --episodes 2 \
  --out "$OUT/variants.h5" > /dev/null
"$AUVNAV" dataset info "$OUT/variants.h5" | grep -q "pid_apf:influence=12 .* 2 "
/usr/bin/python3 - "$OUT" <<'PY'
import json, sys
import h5py
import numpy as np
out = sys.argv[1]
with h5py.File(f"{out}/all.h5", "r") as a, h5py.File(f"{out}/merged.h5", "r") as m:
    n = a["rewards"].shape[0]
    assert n > 100, n
    assert a["observations"].shape == (n, 30) and a["observations"].dtype == np.float32
    assert a["next_observations"].shape == (n, 30)
    assert a["actions"].shape == (n, 3) and a["actions"].dtype == np.float32
    assert a["rewards"].dtype == np.float32
    assert a["terminals"].dtype == np.bool_ and a["timeouts"].dtype == np.bool_
    assert np.abs(a["actions"][()]).max() <= 1.0
    ends = a["terminals"][()] | a["timeouts"][()]
    assert ends.sum() == 12 == a["episodes/id"].shape[0], ends.sum()
    # Within an episode, a step's next observation is the next step's observation.
    ids = a["infos/episode_id"][()]
    same = ids[1:] == ids[:-1]
    assert np.array_equal(a["next_observations"][:-1][same], a["observations"][1:][same])
    meta = json.loads(a["metadata/auvnav"][()])
    assert meta["observation_layout"] == "auvnav-paper" and meta["observation_width"] == 30
    assert meta["controllers"] == ["pid_apf", "los_pid"] and "k1" in meta["reward"]
    for key in ("observations", "actions", "rewards", "next_observations", "terminals",
                "timeouts", "infos/episode_id", "infos/source", "episodes/return"):
        assert np.array_equal(a[key][()], m[key][()]), key
print("h5py: D4RL keys, shapes and dtypes as expected; merged shards equal the whole")
PY
