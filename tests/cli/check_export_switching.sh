#!/bin/sh
# A switching policy (actor heads, the critics choosing) exported with `auvnav export` decides as
# `select` flies it: select_decisions flies MISSION once with select:model=MODEL, writes each
# decision (observation, action, head, values) and replays them through the module in LibTorch;
# here Python's torch.jit.load runs the module over the same observations, in order, with its
# kept head and, in one batch, without state. Flown by the torchscript controller (which holds
# each action for the module's action_repeat steps and calls its reset() each mission), the
# module flies select's episodes. A head exported alone is the module's proposal; a switch among
# a controller is refused.
set -eu
AUVNAV=$1 DECISIONS=$2 MODEL=$3 MISSION=$4 SUITE=$5 OUT=$6
rm -rf "$OUT" && mkdir -p "$OUT"
"$AUVNAV" export "$MODEL" --out "$OUT/switch.pt" > "$OUT/export.txt"
grep -q "a switch of 2 heads" "$OUT/export.txt"
"$DECISIONS" "$MODEL" "$MISSION" "$OUT/decisions.csv" "$OUT/switch.pt"
"$AUVNAV" export "$MODEL/head-1" --out "$OUT/head1.pt" > /dev/null
# The torchscript controller flies select's episodes: same outcomes, steps and paths.
"$AUVNAV" compare --suite "$SUITE" --episodes 6 --threads 1 \
  --controllers "select:model=$MODEL,torchscript:model=$OUT/switch.pt" --out "$OUT/compare" \
  > /dev/null
/usr/bin/python3 - "$OUT" <<'PY'
import csv, json, sys
import torch
out = sys.argv[1]
m = torch.jit.load(f"{out}/switch.pt")
assert m.observation_layout == "auvnav-paper" and m.observation_width == 30
assert m.heads == 2 and m.among == "head-0+head-1" and m.margin == 1.0, (m.among, m.margin)
assert m.action_repeat == 5 and json.loads(m.auvnav_metadata)["select"]["margin"] == 1.0
with open(f"{out}/decisions.csv") as f:
    rows = list(csv.DictReader(f))
obs = torch.tensor([[float(r[f"o{i}"]) for i in range(30)] for r in rows])
want = torch.tensor([[float(r[f"a{i}"]) for i in range(3)] for r in rows])
want_values = torch.tensor([[float(r[f"q{k}"]) for k in range(2)] for r in rows])
heads = torch.tensor([int(r["head"]) for r in rows])
# The flight exercises the rule: the head changes, and a head keeps the vehicle though the
# other is valued higher (by less than the margin).
kept = int((want_values.gather(1, heads.unsqueeze(1)).squeeze(1) < want_values.max(1)[0]).sum())
assert len(rows) > 100 and int((heads[1:] != heads[:-1]).sum()) > 0 and kept > 0
# With state, one decision at a time, as a flight calls it (reset() before the episode).
with torch.no_grad():
    m.reset()
    got, got_heads = [], []
    for i in range(len(rows)):
        got.append(m(obs[i:i + 1]))
        got_heads.append(int(m.head[0]))
    got = torch.cat(got)
    # Without state, every decision in one batch, each given the head select flew before it.
    previous = torch.cat([torch.tensor([-1]), heads[:-1]])
    batch, batch_heads, values = m.decide(obs, previous)
diff = float((got - want).abs().max())
batch_diff = float((batch - want).abs().max())
value_diff = float(((values - want_values).abs() / want_values.abs().clamp(min=1)).max())
wrong = int((torch.tensor(got_heads) != heads).sum())
print(f"Python: {len(rows)} decisions, max |action - select's| {diff:.3g} (batch {batch_diff:.3g}), "
      f"heads differing {wrong} (batch {int((batch_heads != heads).sum())}), "
      f"max value difference {value_diff:.3g} relative")
# Values: float32 rounding, about 3e-6 in an action (select's heads run in Eigen), times the
# critics' slope.
assert diff <= 1e-5 and batch_diff <= 1e-5 and value_diff <= 1e-4, (diff, batch_diff, value_diff)
assert wrong == 0 and bool((batch_heads == heads).all())
# A head exported alone is the switch's proposal of that head.
head1 = torch.jit.load(f"{out}/head1.pt")
with torch.no_grad():
    assert float((head1(obs) - m.proposals(obs)[:, 1]).abs().max()) <= 1e-6
# A batch of another size than the kept heads' is refused until reset().
try:
    m(obs[:3])
    raise SystemExit("a batch of another size was accepted")
except torch.jit.Error as e:
    assert "reset() first" in str(e), e
m.reset()
assert m(obs[:3]).shape == (3, 3)
# The torchscript controller flies select's episodes: same outcomes, steps and paths.
flights = list(csv.DictReader(open(f"{out}/compare/episodes.csv")))
select_flights = {r["task"]: r for r in flights if r["controller"].startswith("select:")}
script = {r["task"]: r for r in flights if r["controller"].startswith("torchscript:")}
assert len(select_flights) == len(script) == 6, flights
for task, s in select_flights.items():
    t = script[task]
    assert (s["status"], s["steps"]) == (t["status"], t["steps"]), (task, s, t)
    assert abs(float(s["path_length_m"]) - float(t["path_length_m"])) < 1e-3, (task, s, t)
print("the torchscript controller flies select's 6 episodes")
PY
# A switch whose member is a controller has no TorchScript form.
mkdir -p "$OUT/with_controller"
for f in actor.json critics.pt head-0; do ln -s "$MODEL/$f" "$OUT/with_controller/$f"; done
echo '{"among": "head-0+pid_apf"}' > "$OUT/with_controller/select.json"
if "$AUVNAV" export "$OUT/with_controller" --out "$OUT/refused.pt" 2> "$OUT/refused.txt"; then
  echo "a switch among a controller was exported"; exit 1
fi
grep -q 'member "pid_apf" is no policy folder' "$OUT/refused.txt"
