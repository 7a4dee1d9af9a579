#!/bin/sh
# auvnav sweep refuses, before any run is written, a sweep file whose variants set what the sweep
# would replace: a variant's `seed` (seeds: gives each run its own), a setting given twice or with
# a key inside it, a seed listed twice; each message names the file, the line, the variant and the
# key.
set -eu
AUVNAV=$1 EXAMPLES=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"

# refused NAME EXPECTED: sweep $OUT/NAME.yaml fails with EXPECTED in its message and writes no run.
refused() {
  if "$AUVNAV" sweep "$OUT/$1.yaml" --out "$OUT/$1" > /dev/null 2> "$OUT/$1.err"; then
    echo "sweep accepted $1.yaml"; exit 1
  fi
  grep -Fq -- "$2" "$OUT/$1.err" || { echo "$1.yaml: expected '$2' in:"; cat "$OUT/$1.err"; exit 1; }
  test ! -e "$OUT/$1"
}

# The shipped sweep with a variant that sets the seed (the sweep's seeds: replaced it silently).
cat > "$OUT/seed.yaml" <<YAML
algorithm: cql
config: $EXAMPLES/training/cql_heads.yaml
dataset: $OUT/not_read.h5
seeds: [1, 2, 3, 4]
variants:
  - {name: base}
  - name: seeded
    set: {cql.weight: 2.0, seed: 7}
YAML
refused seed "$OUT/seed.yaml:8: variants: 'seeded': set: seed: the sweep gives each run its seed from seeds:, which would replace this one (list the seeds in seeds: instead)"

cat > "$OUT/twice.yaml" <<YAML
algorithm: sac
config: $EXAMPLES/training/sac.yaml
seeds: [1]
variants:
  - name: lr
    set:
      sac: {actor_lr: 1.0e-4}
      sac.actor_lr: 3.0e-4
YAML
refused twice "$OUT/twice.yaml:8: variants: 'lr': set: sac.actor_lr: also set as sac on line 7 (expected each setting once"

cat > "$OUT/seeds.yaml" <<YAML
algorithm: sac
config: $EXAMPLES/training/sac.yaml
seeds: [1, 2, 1]
YAML
refused seeds "$OUT/seeds.yaml:3: seeds: 1 given twice (expected each once)"
# A path a variant sets is the sweep file's: a validation suite beside the sweep file in sub/ is
# looked for there, not beside the run's copy of the config.
mkdir -p "$OUT/sub"
cat > "$OUT/sub/path.yaml" <<YAML
algorithm: sac
config: $EXAMPLES/training/sac.yaml
seeds: [1]
variants:
  - name: elsewhere
    set: {validation.suite: no_such_suite.yaml}
YAML
if "$AUVNAV" sweep "$OUT/sub/path.yaml" --out "$OUT/path" > /dev/null 2> "$OUT/path.err"; then
  echo "sweep accepted a validation suite that does not exist"; exit 1
fi
grep -Fq -- "$OUT/sub/no_such_suite.yaml" "$OUT/path.err" ||
  { echo "the variant's path was not read from the sweep file's folder:"; cat "$OUT/path.err"; exit 1; }
echo "sweep: variant seeds and settings given twice refused by file, line, variant and key; a variant's path read from the sweep file's folder"
