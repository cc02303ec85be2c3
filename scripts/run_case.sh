#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs a case.
#   scripts/run_case.sh                 the reduced wet collapse (cases/reduced_collapse:
#                                       pour, collapse in the fluid to rest, figures, report)
#   scripts/run_case.sh CASE.in [N]     a fluid-solver input (e.g. cases/lid_driven_cavity/cavity.in)
#                                       on N ranks (default 2), then its plot if the case has one
# Environment: NP (ranks of the collapse, default 2).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build"
if [[ $# -eq 0 ]]; then
  exec "$here/cases/reduced_collapse/run.sh"
fi
input=$1
ranks=${2:-2}
cd "$(dirname "$input")"
mpirun --oversubscribe --allow-run-as-root -np "$ranks" "$here/build/fluid_solver/fluid_solver" "$(basename "$input")"
if [ -f plot_centrelines.py ]; then /usr/bin/python3 plot_centrelines.py; fi
