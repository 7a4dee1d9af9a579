#!/usr/bin/env bash
# The test command of the README: set-up, build, and the whole test suite.
#   scripts/test.sh          Release build, every test
#   scripts/test.sh asan     Debug build with AddressSanitizer and UBSan, every test
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
./scripts/build.sh "$preset"
ctest --preset "$preset" -j "$(nproc)"
