#!/usr/bin/env bash
# Dry collapse in one command: generates the column if missing (runs/column_generation/),
# runs the collapse in runs/dry_collapse_a<a>_W<W>/ (git-ignored) and plots the front.
# Usage: cases/dry_collapse/run.sh [a] [W_D] [extra -var NAME VALUE ...]
# Environment: NP (ranks, default 2), LIGGGHTS (executable; see ../common/liggghts_exe.sh).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/liggghts_exe.sh"
# Default W = 2.1 D: at 2 D double contacts across the periodic z boundary can
# create energy (../README.md, "Periodic width").
a=${1:-0.5}; W_D=${2:-2.1}; shift $(( $# < 2 ? $# : 2 ))
column=$(column_for "$a" "$W_D")
out="$runs/dry_collapse_a${a}_W${W_D}"
mkdir -p "$out" && cd "$out"
echo "dry collapse a = $a, W = $W_D D with $LIGGGHTS on $NP ranks, in $out"
start=$(date +%s)
run_liggghts -in "$here/dry_collapse.in" -var cases "$repo/cases" -var column "$column" \
  -var a "$a" -var W_D "$W_D" -log log.liggghts -echo none "$@" \
  | grep -a -E "^(column|collapse)|^ +[0-9]+ +[0-9.e+-]+ +[0-9.e+-]+ +[0-9.e+-]+ +[0-9.e+-]+ *$|ERROR"
echo "wall time $(( $(date +%s) - start )) s"
/usr/bin/python3 "$here/plot_front.py" . -o front.png --label "dry, a = $a, W = $W_D D"
