#!/usr/bin/env bash
# All dense columns of Table 1 (sims 1-5), one after the other, into
# runs/column_generation/, with their packing fractions (packing_*.txt) and a
# summary table (table1_columns.txt). Extra arguments go to every run (-var ...).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/liggghts_exe.sh"
extra=("$@")
summary="$runs/column_generation/table1_columns.txt"
mkdir -p "$(dirname "$summary")"
echo "# a W/D N_g(paper) N_g phi_cv phi_column H_o/D wall_s ranks" > "$summary"
# Narrow periodic boxes (W = 2 D) pack denser: there the pour uses mu = 1.0
# (then mu_c), which brings phi_i to 0.60 (README.md, "Packing fraction").
for case in "0.5 2 327 1.0" "0.5 5 798 0.25" "1 2 665 1.0" "1.5 2 985 1.0"; do
  set -- $case
  start=$(date +%s)
  "$here/run.sh" "$1" "$2" -var mu_settle "$4" "${extra[@]}"
  wall=$(( $(date +%s) - start ))
  p="$runs/column_generation/packing_column_a${1}_W${2}.txt"
  echo "$1 $2 $3 $(awk '/grains N_g/{n=$3} /phi control volume  /{c=$4} /grain volume/{v=$8} /mean height/{h=$6} END{gsub(/\(/,"",h); print n, c, v, h}' "$p") $wall $NP" >> "$summary"
done
cat "$summary"
