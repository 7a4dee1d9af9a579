#!/bin/bash
# collect, compare and sweep across MPI ranks: the merged results equal a single-process run;
# a failed or killed rank leaves parts that --resume completes without flying them again; a part
# cut short is never taken as complete. Run with `mpirun -n 2 --oversubscribe`.
set -euo pipefail
AUVNAV=$1 SUITE=$2 TINY_SAC=$3 OUT=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI machines run as root
export OMPI_MCA_rmaps_base_oversubscribe=1
MPIRUN=(mpirun -n 2 --oversubscribe)
rm -rf "$OUT" && mkdir -p "$OUT" && cd "$OUT"
COLLECT=(collect --suite "$SUITE" --controllers pid_apf,los_pid --episodes 12 --threads 1)

same_h5() {  # every D4RL array and every episode row equal, bit for bit
  /usr/bin/python3 - "$1" "$2" <<'PY'
import sys
import h5py
import numpy as np
with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "r") as b:
    keys = ["observations", "actions", "rewards", "next_observations", "terminals", "timeouts",
            "infos/episode_id", "infos/source", "episodes/id", "episodes/return", "episodes/steps"]
    for k in keys:
        assert np.array_equal(a[k][()], b[k][()]), f"{k} differs: {sys.argv[1]} vs {sys.argv[2]}"
    assert a["rewards"].shape[0] > 1000
PY
}
same_tables() {  # episodes.csv without the two wall-clock compute columns
  diff <(cut -d, -f1-11 "$1/episodes.csv") <(cut -d, -f1-11 "$2/episodes.csv")
  [ "$(wc -l < "$1/episodes.csv")" -gt 10 ]
}

# One process, no MPI: the reference.
"$AUVNAV" "${COLLECT[@]}" --out serial.h5 > /dev/null
# One process in parts (no launcher), and two ranks in 2 and in 5 parts: all the same file.
"$AUVNAV" "${COLLECT[@]}" --parts 3 --out parts3.h5 > /dev/null
same_h5 serial.h5 parts3.h5
"${MPIRUN[@]}" "$AUVNAV" "${COLLECT[@]}" --out mpi.h5 > mpi.log
grep -q "2 ranks x 1 threads, 2 parts" mpi.log
same_h5 serial.h5 mpi.h5
"${MPIRUN[@]}" "$AUVNAV" "${COLLECT[@]}" --parts 5 --out mpi5.h5 > /dev/null
same_h5 serial.h5 mpi5.h5
[ ! -e mpi5.h5.parts ]  # the parts are removed once merged
# dataset info and merge are rank 0's alone: one table on the pipe, not one per rank.
"${MPIRUN[@]}" "$AUVNAV" dataset info serial.h5 > info.log
[ "$(grep -c "^  source " info.log)" = 1 ] || { echo "dataset info under mpirun:"; cat info.log; exit 1; }
"${MPIRUN[@]}" "$AUVNAV" dataset merge serial.h5 --out info_merged.h5 > merge.log
[ "$(grep -c "^  source " merge.log)" = 1 ] || { echo "dataset merge under mpirun:"; cat merge.log; exit 1; }

# A part that cannot be written fails its rank's part; the others are kept, and --resume flies
# only the missing one. A file cut short is flown again, never merged.
mkdir -p res.h5.parts/part-0002-of-0004.h5  # a folder where a part file should go
if "${MPIRUN[@]}" "$AUVNAV" "${COLLECT[@]}" --parts 4 --out res.h5 > res1.log 2> res1.err; then
  echo "a failed part was not reported"; exit 1
fi
grep -q "part-0002-of-0004 failed" res1.err
grep -q "re-run with --resume" res1.err
[ ! -e res.h5 ]
rmdir res.h5.parts/part-0002-of-0004.h5
head -c 1000 res.h5.parts/part-0001-of-0004.h5 > cut && mv cut res.h5.parts/part-0001-of-0004.h5
"${MPIRUN[@]}" "$AUVNAV" "${COLLECT[@]}" --parts 4 --resume --out res.h5 > res2.log 2> res2.err
[ "$(grep -c "already complete, kept" res2.log)" = 2 ]   # parts 0 and 3
grep -q "part-0001-of-0004.h5 is not a complete part" res2.err
same_h5 serial.h5 res.h5

# A rank killed mid-run: mpirun stops the job; --resume completes it from the parts left.
BIG=(collect --suite "$SUITE" --controllers pid_apf,los_pid --episodes 60 --threads 1)
"$AUVNAV" "${BIG[@]}" --out big_serial.h5 > /dev/null
"${MPIRUN[@]}" "$AUVNAV" "${BIG[@]}" --parts 12 --out big.h5 > kill1.log 2>&1 &
job=$!
for _ in $(seq 200); do
  ls big.h5.parts/part-*.h5 > /dev/null 2>&1 && break
  sleep 0.05
done
victim=$(pgrep -f -n "auvnav.*--parts 12 --out big.h5" | head -1 || true)
[ -n "$victim" ] && kill -9 "$victim" 2> /dev/null || true
wait "$job" || true
"${MPIRUN[@]}" "$AUVNAV" "${BIG[@]}" --parts 12 --resume --out big.h5 > kill2.log 2>&1
same_h5 big_serial.h5 big.h5
echo "killed run: $(grep -c "already complete" kill2.log || true) of 12 parts kept"

# compare: two ranks give the single-process tables; --resume keeps finished parts.
CMP=(compare --suite "$SUITE" --controllers pid_apf,los_pid --episodes 12 --threads 1)
"$AUVNAV" "${CMP[@]}" --out cmp_serial > /dev/null
"${MPIRUN[@]}" "$AUVNAV" "${CMP[@]}" --parts 3 --out cmp_mpi > cmp.log
grep -q "merged 3 parts" cmp.log
same_tables cmp_serial cmp_mpi
mkdir -p cmp_res/parts && touch cmp_res/parts/part-0001-of-0002  # a file where part 1 goes
if "${MPIRUN[@]}" "$AUVNAV" "${CMP[@]}" --out cmp_res > /dev/null 2> cmp_res.err; then
  echo "a failed compare part was not reported"; exit 1
fi
grep -q "part-0001-of-0002 failed" cmp_res.err
rm cmp_res/parts/part-0001-of-0002
"${MPIRUN[@]}" "$AUVNAV" "${CMP[@]}" --resume --out cmp_res > cmp_res.log
[ "$(grep -c "already complete, kept" cmp_res.log)" = 1 ]
same_tables cmp_serial cmp_res

# sweep: 2 variants x 2 seeds of a tiny SAC over two ranks, one table; --resume keeps them all.
cat > sweep.yaml <<YAML
algorithm: sac
config: $TINY_SAC
seeds: [1, 2]
variants:
  - {name: base}
  - {name: fast, set: {sac.actor_lr: 3.0e-4}}
YAML
"${MPIRUN[@]}" "$AUVNAV" sweep sweep.yaml --out sweep > sweep.log
[ "$(wc -l < sweep/sweep.csv)" = 5 ]
grep -q "^fast,2," sweep/summary.csv
grep -q "actor_lr: 3.0e-4" sweep/fast-seed2/config.yaml
grep -q "seed: 2" sweep/fast-seed2/config.yaml
[ -f sweep/base-seed1/train/policy/actor.pt ]
"${MPIRUN[@]}" "$AUVNAV" sweep sweep.yaml --out sweep --resume > sweep2.log
[ "$(grep -c "already complete, kept" sweep2.log)" = 4 ]
# A run with one seed gives what train-sac gives with that config.
"$AUVNAV" train-sac sweep/base-seed1/config.yaml --out direct > /dev/null
diff <(cut -d, -f1-8 direct/eval.csv) <(cut -d, -f1-8 sweep/base-seed1/train/eval.csv)
cmp direct/policy/actor.pt sweep/base-seed1/train/policy/actor.pt
# A bad variant is refused before anything trains, naming the variant and the key.
sed 's/actor_lr/actor_lrr/' sweep.yaml > bad.yaml
if "${MPIRUN[@]}" "$AUVNAV" sweep bad.yaml --out badsweep > /dev/null 2> bad.err; then
  echo "a bad sweep variant was accepted"; exit 1
fi
grep -q "variant 'fast'" bad.err && grep -q "actor_lrr" bad.err
[ ! -e badsweep/base-seed1/train ]
echo "mpi checks passed"
