#!/usr/bin/env bash
# Stokes drag of simple cubic arrays at D/dx = 10 and 16 (the same two solid
# fractions), error against wall time. About 10 minutes on 2 ranks.
# Usage: scripts/ibm_drag_resolution.sh [build folder] [ranks]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
np=${2:-2}
cmake --build "$build" -j2 --target ibm_sc_array > /dev/null
echo "machine: $(nproc) cores,$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2), load $(cut -d' ' -f1 /proc/loadavg); ranks $np"
run() { mpirun --oversubscribe --allow-run-as-root -np "$np" "$build/scripts/ibm_sc_array" "$@"; }
run 10 27; run 16 43   # c = 0.027
run 10 16; run 16 26   # c = 0.13
