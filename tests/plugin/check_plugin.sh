#!/usr/bin/env bash
# Builds examples/plugin against an installed auvnav (its controllers component only), loads it
# with --plugin and flies a mission with its controller.
set -euo pipefail
build_dir=$1 source_dir=$2 auvnav=$3 work=$4
rm -rf "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/examples/plugin" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
# find_package(auvnav COMPONENTS controllers) looked for no dependency of the layers above.
for above in Torch_DIR yaml-cpp_DIR AUVNAV_HDF5_FOUND; do
  if grep -q "^$above" "$work/build/CMakeCache.txt"; then
    echo "the plugin's configure looked for $above"; exit 1
  fi
done
"$auvnav" run "$source_dir/tests/plugin/open_water.yaml" --plugin "$work/build/libcarrot_plugin.so" \
  --controller carrot --out "$work/run"
grep -q '"status": "success"' "$work/run/summary.json"
grep -q '"controller": "carrot"' "$work/run/summary.json"
