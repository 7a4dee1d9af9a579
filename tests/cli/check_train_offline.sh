#!/bin/sh
# The offline trainers from the command line: one algorithm per command (train-offline
# --algorithm, train-cql, train-iql, train-bc), the config's base: chain, --seed and --set, and
# refusals that name the key.
set -eu
AUVNAV=$1 SUITE=$2 OUT=$3 CONFIG=$4
rm -rf "$OUT" && mkdir -p "$OUT"
"$AUVNAV" collect --suite "$SUITE" --controllers pid_apf --episodes 2 --out "$OUT/data.h5" > /dev/null
for algorithm in cql iql bc; do
  # null removes a key: the base's cql section is CQL's alone.
  drop=""; [ $algorithm = cql ] || drop="--set cql=null"
  "$AUVNAV" train-offline --algorithm $algorithm --dataset "$OUT/data.h5" --config "$CONFIG" \
    $drop --out "$OUT/$algorithm" > "$OUT/$algorithm.log" 2>&1 || {
    cat "$OUT/$algorithm.log"; exit 1; }
  grep -q "train-$algorithm: 40 updates" "$OUT/$algorithm.log"
  grep -q "\"algorithm\": \"$algorithm\"" "$OUT/$algorithm/policy/actor.json"
  grep -q '"policy_format": 2' "$OUT/$algorithm/policy/actor.json"
done
grep -q "value_loss" "$OUT/iql/train.csv"
test ! -e "$OUT/bc/policy/critics.pt"
# train-cql is train-offline --algorithm cql; the same seed gives the same rows, another seed others.
"$AUVNAV" train-cql --dataset "$OUT/data.h5" --config "$CONFIG" --out "$OUT/cql_again" > /dev/null 2>&1
cmp "$OUT/cql/policy/actor.pt" "$OUT/cql_again/policy/actor.pt"
"$AUVNAV" train-cql --dataset "$OUT/data.h5" --config "$CONFIG" --seed 9 --out "$OUT/seed9" > /dev/null 2>&1
grep -q '"seed": 9' "$OUT/seed9/policy/actor.json"
if cmp -s "$OUT/cql/policy/actor.pt" "$OUT/seed9/policy/actor.pt"; then
  echo "--seed 9 changed nothing"; exit 1
fi
# --set reaches a nested key; a bad one is refused naming it, before anything is written.
"$AUVNAV" train-bc --dataset "$OUT/data.h5" --config "$CONFIG" --set cql=null \
  --set total_updates=20 --out "$OUT/bc20" | grep -q "train-bc: 20 updates"
if "$AUVNAV" train-bc --dataset "$OUT/data.h5" --config "$CONFIG" --set cql=null \
    --set sac.hiden=3 --out "$OUT/bad" 2> "$OUT/err"; then
  echo "a misspelt --set key was accepted"; exit 1
fi
grep -q "sac.hiden: unknown key" "$OUT/err"
test ! -e "$OUT/bad/train.csv"
if "$AUVNAV" train-iql --dataset "$OUT/data.h5" --config "$CONFIG" --out "$OUT/bad" 2> "$OUT/err"; then
  echo "a cql section was accepted by train-iql"; exit 1
fi
grep -q "cql: a section of cql, which this run (iql) does not train" "$OUT/err"
# A checkpoint of one algorithm does not resume another.
if "$AUVNAV" train-iql --dataset "$OUT/data.h5" --config "$CONFIG" --set cql=null --out "$OUT/cql" \
    --resume 2> "$OUT/err"; then
  echo "an iql run resumed a cql checkpoint"; exit 1
fi
grep -q 'algorithm "iql", but the checkpoint was trained with "cql"' "$OUT/err"
echo ok
