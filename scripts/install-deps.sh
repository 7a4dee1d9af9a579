#!/usr/bin/env bash
# Installs every Debian 12 package auvnav needs to build, test and run. Idempotent: packages
# already present are skipped, so a second run costs a dpkg query and nothing else.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config
  libeigen3-dev
  libompl-dev
  # OMPL's CMake config links these, but libompl-dev does not depend on their -dev packages.
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev
  liboctomap-dev libdynamicedt3d-dev
  libfcl-dev
  libtorch-dev
  # LibTorch links the generic libblas.so.3; without an optimized one it is the slow reference BLAS.
  libopenblas0-pthread
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libhdf5-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib python3-h5py
  # The TorchScript test scripts a tiny policy in Python, as users of other RL libraries would.
  python3-torch
  # Scale-out (optional in the build, used by the tests): collect, compare and sweep under mpirun.
  libopenmpi-dev openmpi-bin
  # ompl_benchmark_statistics, which turns OMPL benchmark logs into Planner Arena databases.
  ompl-demos
  # The HTML report: three.js built into auvnav, and the browser its test opens it in.
  libjs-three chromium
)

missing=()
for p in "${packages[@]}"; do
  [[ "$p" == \#* ]] && continue
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ "$status" == installed ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

echo "install-deps: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
