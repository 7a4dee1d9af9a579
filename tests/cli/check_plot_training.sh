#!/bin/sh
# auvnav plot on a training run draws its curves (from the shipped SAC policy's logs).
set -eu
AUVNAV=$1 LOGS=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
cp "$LOGS/train.csv" "$LOGS/eval.csv" "$OUT/"
"$AUVNAV" plot "$OUT"
head -c 8 "$OUT/training.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || { echo "not a PNG"; exit 1; }
[ "$(stat -c %s "$OUT/training.png")" -gt 20000 ] || { echo "training.png is suspiciously small"; exit 1; }
grep -q "<svg" "$OUT/training.svg"
