#!/usr/bin/env bash
# Installs the Debian packages if any are missing, then configures and builds one preset
# (release unless told otherwise). A second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
./scripts/install-deps.sh
if [[ ! -f build/$preset/CMakeCache.txt ]]; then
  cmake --preset "$preset" >/dev/null
fi
cmake --build --preset "$preset" -j "$(nproc)"
