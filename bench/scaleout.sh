#!/bin/bash
# Collection and comparison throughput with 1 and 2 MPI ranks (one thread each) beside one
# process with 1 and 2 threads, and the merge time of a large collection. Same work in every
# column; run on an otherwise idle machine.
#   bench/scaleout.sh [build/release/bin/auvnav] [episodes]
set -euo pipefail
AUVNAV=${1:-build/release/bin/auvnav}
EPISODES=${2:-400}
HERE=$(cd "$(dirname "$0")/.." && pwd)
SUITE=$HERE/examples/suites/dynamic100.yaml
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OPENBLAS_NUM_THREADS=1
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

rate() {  # the steps/s or episodes/s figure a collect or compare line printed
  grep -oE "\(([0-9.]+) (steps|episodes)/s" "$1" | head -1 | grep -oE "[0-9.]+" | head -1
}
run() {  # label, log, command...
  local log=$WORK/$2
  shift 2
  "$@" > "$log" 2>&1
}

COLLECT=(collect --suite "$SUITE" --controllers pid_apf,sac,los_pid --episodes "$EPISODES")
run c1 c_t1.log "$AUVNAV" "${COLLECT[@]}" --threads 1 --out "$WORK/a.h5"
run c2 c_t2.log "$AUVNAV" "${COLLECT[@]}" --threads 2 --out "$WORK/b.h5"
run c3 c_r1.log mpirun -n 1 "$AUVNAV" "${COLLECT[@]}" --threads 1 --parts 1 --out "$WORK/c.h5"
run c4 c_r2.log mpirun -n 2 "$AUVNAV" "${COLLECT[@]}" --threads 1 --parts 8 --out "$WORK/d.h5"

COMPARE=(compare --suite "$SUITE" --controllers pid_apf,sac,ompl_los,los_pid --episodes "$EPISODES")
run p1 p_t1.log "$AUVNAV" "${COMPARE[@]}" --threads 1 --out "$WORK/p1"
run p2 p_t2.log "$AUVNAV" "${COMPARE[@]}" --threads 2 --out "$WORK/p2"
run p3 p_r1.log mpirun -n 1 "$AUVNAV" "${COMPARE[@]}" --threads 1 --parts 1 --out "$WORK/p3"
run p4 p_r2.log mpirun -n 2 "$AUVNAV" "${COMPARE[@]}" --threads 1 --parts 8 --out "$WORK/p4"

printf "\n%-34s %14s %14s %14s %14s\n" "work ($EPISODES tasks of dynamic100)" "1 proc 1 thr" \
  "1 proc 2 thr" "MPI 1 rank" "MPI 2 ranks"
printf "%-34s %14s %14s %14s %14s\n" "collect pid_apf,sac,los_pid steps/s" \
  "$(rate "$WORK/c_t1.log")" "$(rate "$WORK/c_t2.log")" "$(rate "$WORK/c_r1.log")" \
  "$(rate "$WORK/c_r2.log")"
printf "%-34s %14s %14s %14s %14s\n" "compare 4 controllers episodes/s" \
  "$(rate "$WORK/p_t1.log")" "$(rate "$WORK/p_t2.log")" "$(rate "$WORK/p_r1.log")" \
  "$(rate "$WORK/p_r2.log")"

# Training sweeps: two SAC seeds, one after the other on one rank or side by side on two.
wall() {  # seconds the command took
  local t0
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'
}
S1=$(wall mpirun -n 1 "$AUVNAV" sweep "$HERE/bench/scaleout_sweep.yaml" --out "$WORK/s1")
S2=$(wall mpirun -n 2 "$AUVNAV" sweep "$HERE/bench/scaleout_sweep.yaml" --out "$WORK/s2")
printf "%-34s %14s %14s %14s %14s\n" "sweep 2 SAC seeds, wall s" "-" "-" "$S1" "$S2"
cmp "$WORK/s1/sweep.csv" "$WORK/s2/sweep.csv" > /dev/null 2>&1 ||
  diff <(cut -d, -f1-5,7- "$WORK/s1/sweep.csv") <(cut -d, -f1-5,7- "$WORK/s2/sweep.csv") > /dev/null &&
  echo "(the same two runs either way, wall-clock column aside)"

# The merge of a large collection: 1500 tasks of the training suite, two controllers, 16 parts.
mpirun -n 2 "$AUVNAV" collect --suite "$HERE/examples/suites/train.yaml" \
  --controllers pid_apf,los_pid --episodes 1500 --threads 1 --parts 16 --out "$WORK/big.h5" \
  > "$WORK/big.log" 2>&1
echo
grep -E "^collected" "$WORK/big.log" | sed 's/^/large run: /'
ls -l "$WORK/big.h5" | awk '{printf "large run: merged file %.0f MB\n", $5 / 1e6}'
