#!/bin/sh
# Policies that travel, both ways: a policy scripted in Python (python3-torch, nothing trained)
# flies a mission through the torchscript controller; one of the wrong width is refused; an
# auvnav actor exported with `auvnav export` runs in Python's torch.jit.load.
set -eu
AUVNAV=$1 MISSION=$2 OUT=$3  # $4: a tiny training config
rm -rf "$OUT" && mkdir -p "$OUT"
/usr/bin/python3 - "$OUT" <<'PY'
import sys
import torch
out = sys.argv[1]
class Tiny(torch.nn.Module):
    def __init__(self, width):
        super().__init__()
        torch.manual_seed(0)
        self.net = torch.nn.Sequential(torch.nn.Linear(width, 16), torch.nn.ReLU(),
                                       torch.nn.Linear(16, 3))
    def forward(self, obs):
        return torch.tanh(self.net(obs))
# Traced, as d3rlpy's save_policy writes its policies.
torch.jit.trace(Tiny(30), torch.zeros(1, 30)).save(f"{out}/tiny.pt")
torch.jit.trace(Tiny(27), torch.zeros(1, 27)).save(f"{out}/wrong_width.pt")
PY
sed "s#^controller:.*#controller: {name: torchscript, parameters: {model: $OUT/tiny.pt}}#" \
  "$MISSION" > "$OUT/mission.yaml"
"$AUVNAV" run "$OUT/mission.yaml" --out "$OUT/run" > "$OUT/run.txt" || true
grep -q "steps" "$OUT/run.txt"
test -s "$OUT/run/trajectory.csv"
sed "s#^controller:.*#controller: {name: torchscript, parameters: {model: $OUT/wrong_width.pt}}#" \
  "$MISSION" > "$OUT/wrong.yaml"
if "$AUVNAV" run "$OUT/wrong.yaml" --out "$OUT/wrong" 2> "$OUT/wrong.txt"; then
  echo "a policy of the wrong width was accepted"; exit 1
fi
grep -q "does not map an observation of 30 numbers" "$OUT/wrong.txt"
# An auvnav actor from a few seconds of train-sac, exported.
"$AUVNAV" train-sac "$4" --out "$OUT/sac" > /dev/null
"$AUVNAV" export "$OUT/sac/policy" --out "$OUT/exported.pt"
/usr/bin/python3 - "$OUT" <<'PY'
import json, sys
import torch
m = torch.jit.load(f"{sys.argv[1]}/exported.pt")
assert m.observation_layout == "auvnav-paper" and m.observation_width == 30, m.observation_layout
obs = torch.randn(5, 30)
a = m(obs)
assert a.shape == (5, 3) and float(a.abs().max()) <= 1.0, a
json.loads(m.auvnav_metadata)
print("torch.jit.load runs the exported policy:", tuple(a.shape))
PY
# An --out that is a file of the folder being exported is refused, the folder left as it was.
cp "$OUT/sac/policy/actor.pt" "$OUT/actor.before"
if "$AUVNAV" export "$OUT/sac/policy" --out "$OUT/sac/policy/actor.pt" 2> "$OUT/over.txt"; then
  echo "export replaced the folder's actor.pt"; exit 1
fi
grep -q "a file of the policy folder being exported" "$OUT/over.txt"
cmp "$OUT/actor.before" "$OUT/sac/policy/actor.pt"
# Module attributes out of their range are refused by name: a decision held 0 steps, a NaN margin.
# (TorchScript compiles a class from its source file, so the script is written out first.)
cat > "$OUT/attributes.py" <<'PY'
import sys
import torch
out = sys.argv[1]
m = torch.jit.load(f"{out}/exported.pt")
m.action_repeat = 0
m.save(f"{out}/repeat0.pt")
class WithMargin(torch.nn.Module):
    def __init__(self, inner: torch.nn.Module, margin: float):
        super().__init__()
        self.inner = inner
        self.margin = margin
        self.observation_layout = "auvnav-paper"
        self.observation_version = 1
        self.observation_width = 30
    def forward(self, obs):
        return self.inner(obs)
torch.jit.script(WithMargin(torch.jit.load(f"{out}/exported.pt"), float("nan"))).save(
    f"{out}/margin_nan.pt")
PY
/usr/bin/python3 "$OUT/attributes.py" "$OUT"
for bad in repeat0:"action_repeat 0, expected a whole number 1 to 1000" \
           margin_nan:"margin nan, expected a finite number"; do
  name=${bad%%:*} words=${bad#*:}
  sed "s#^controller:.*#controller: {name: torchscript, parameters: {model: $OUT/$name.pt}}#" \
    "$MISSION" > "$OUT/$name.yaml"
  if "$AUVNAV" run "$OUT/$name.yaml" --out "$OUT/$name" 2> "$OUT/$name.txt"; then
    echo "a module with $name was accepted"; exit 1
  fi
  grep -q "$words" "$OUT/$name.txt" || { cat "$OUT/$name.txt"; exit 1; }
done
