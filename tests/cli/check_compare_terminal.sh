#!/usr/bin/env bash
# compare's terminal tables of ten controllers (scripts/main.sh's, one of them a model behind a
# long path) fit 120 columns: labels for the paired view's columns, long names shortened, and a
# legend that gives every label's full spec; the written files keep the full specs.
set -euo pipefail
auvnav=$1 suite=$2 models=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
ln -s "$models" models
long=trained/policies/of/the/second/seed/of/the/heads/recipe
mkdir -p "$long" && ln -s "$models/cql_heads_seed2" "$long/cql_heads_seed2"
specs=(pid_apf sac cql select:model=models/cql_heads "select:model=$long/cql_heads_seed2" iql select
       select:model=models/offline_select ompl_los los_pid)
list=$(IFS=,; echo "${specs[*]}")
"$auvnav" compare --suite "$suite" --episodes 2 --controllers "$list" --out cmp > out.txt
cat out.txt
awk 'length($0) > 120 { print "line " NR " is " length($0) " columns: " $0; bad = 1 } END { exit bad }' out.txt
labels=(A B C D E F G H I J)
legend=$(sed -n '/^legend: /,$p' out.txt | tr '\n' ' ')
for k in "${!specs[@]}"; do
  grep -q "^${labels[$k]}  " out.txt || { echo "no row labelled ${labels[$k]}"; exit 1; }
  case "$legend" in
    *"${labels[$k]} = ${specs[$k]}"*) ;;
    *) echo "the legend does not give ${labels[$k]} = ${specs[$k]}: $legend"; exit 1 ;;
  esac
  grep -q "^${specs[$k]}," cmp/summary.csv || { echo "summary.csv lacks ${specs[$k]}"; exit 1; }
done
grep -q "^ *A *B *C *D *E *F *G *H *I *J$" out.txt || { echo "no paired header A..J"; exit 1; }
echo "compare's terminal tables fit 120 columns, the legend names all ${#specs[@]} specs"
