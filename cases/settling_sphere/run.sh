#!/bin/bash
# The settling check at D/dx = 10 (terminal velocity within 5 % of a
# drag correlation with wall correction, rho_p/rho = 7.84 and 1.16), with
# nu dt/dx^2 = 0.36 in both. Usage: run.sh [build dir] [ranks]. ~5 min per
# ratio on one core of the development machine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
np=${2:-1}
check="/usr/bin/python3 $here/../../tests/coupling/check_settling.py --mpiexec mpirun --np $np
       --driver $build/liggghts_plugin/gibm_liggghts --input $here/settling_sphere.in --res 10 --nsub 10"
# rho_p/rho = 7.84, mu = 10 Pa s (Re 0.02): 0.04 s
$check --ratio 7.84 --mu 10 --dtf 3.6e-5 --fluid-steps 1110 --tolerance 0.05 --keep "$here/settle_7.84.dat"
# rho_p/rho = 1.16, mu = 1 Pa s (Re 0.05): 0.3 s
$check --ratio 1.16 --mu 1 --dtf 3.6e-4 --fluid-steps 840 --tolerance 0.05 --keep "$here/settle_1.16.dat"
