#!/usr/bin/env bash
# Builds and runs every benchmark. Installs Debian's python3-torch first: bench_learning runs the
# same SAC update in PyTorch beside auvnav's, in the same invocation.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh release >/dev/null
if ! dpkg-query -W -f='${db:Status-Status}' python3-torch 2>/dev/null | grep -q installed; then
  sudo_cmd=(); [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends python3-torch >/dev/null
fi
for b in bench_vehicle bench_maps bench_controllers bench_planners bench_learning; do
  echo "== $b"
  OPENBLAS_NUM_THREADS=1 "build/release/bin/$b" "$@"
done
