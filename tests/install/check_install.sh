#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then configures, builds and runs an outside
# project that finds it with find_package(auvnav REQUIRED) and links auvnav::auvnav. Then the
# prefix is moved elsewhere and its auvnav flies an installed example mission with the shipped
# cql, sac and iql from a folder that holds no models: the installed package finds its own data
# (share/auvnav), and no program, library or CMake file of it names the source or the build tree
# (the models' provenance records where they were trained, and stays).
set -euo pipefail
build_dir=$1 consumer_src=$2 work=$3 source_dir=$4
rm -rf "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$consumer_src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"

mv "$work/prefix" "$work/moved"
prefix=$work/moved
for tree in "$(realpath "$source_dir")" "$(realpath "$build_dir")"; do
  if grep -rlF "$tree" "$prefix/bin" "$prefix/lib" >"$work/naming" 2>/dev/null; then
    echo "installed files name $tree:"; cat "$work/naming"; exit 1
  fi
done
mkdir -p "$work/elsewhere"
cd "$work/elsewhere"
for controller in cql sac iql; do
  env -u AUVNAV_MODELS "$prefix/bin/auvnav" run "$prefix/share/auvnav/examples/missions/fig10_dynamic.yaml" \
    --controller "$controller" --out "$work/run-$controller" >"$work/run-$controller.log"
  grep -q "with $controller: success" "$work/run-$controller.log" || {
    cat "$work/run-$controller.log"; exit 1; }
done
env -u AUVNAV_MODELS "$prefix/bin/auvnav" controllers | grep -q "model: $prefix/share/auvnav/models/cql_heads"
# AUVNAV_MODELS comes before the installed models: an empty folder there is looked at first.
mkdir -p "$work/models/sac"
if AUVNAV_MODELS="$work/models" "$prefix/bin/auvnav" run "$prefix/share/auvnav/examples/missions/fig10_dynamic.yaml" \
    --controller sac:model=nowhere --out "$work/run-nowhere" 2>"$work/nowhere.err"; then
  echo "a missing model flew"; exit 1
fi
grep -q "$work/models/nowhere" "$work/nowhere.err" && grep -q "$prefix/share/auvnav/models/nowhere" "$work/nowhere.err"
echo "installed auvnav flies cql, sac and iql from $prefix with no source tree"
