#!/usr/bin/env bash
# Builds examples/plugin against an installed auvnav, loads it with --plugin and flies a mission
# with its controller.
set -euo pipefail
build_dir=$1 source_dir=$2 auvnav=$3 work=$4
rm -rf "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/examples/plugin" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$auvnav" run "$source_dir/tests/plugin/open_water.yaml" --plugin "$work/build/libcarrot_plugin.so" \
  --controller carrot --out "$work/run"
grep -q '"status": "success"' "$work/run/summary.json"
grep -q '"controller": "carrot"' "$work/run/summary.json"
