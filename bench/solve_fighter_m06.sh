#!/usr/bin/env bash
# Convergence and cost of the coarse clean fighter at M 0.6, alpha 4 deg (issue 6's solver run,
# bench/RESULTS.md "Steady run on the coarse fighter"): runs examples/solver/fighter_coarse_m06.toml
# as committed on N ranks, with the case's linear operator or the one given, into OUT, and prints
# the outcome line (iterations, orders, coefficients, wall time) and the machine's load.
#   bench/solve_fighter_m06.sh [VFT] [RANKS] [OUT] [LINEAR_OPERATOR]
# The mesh and the case: bench/fighter_case_setup.sh (DRY_RUN=1 writes the case, runs nothing).
set -euo pipefail
source "$(dirname "$0")/fighter_case_setup.sh" bench_solve_fighter_m06 "$@"
operator="${4:-}"
if [[ -n "$operator" ]]; then fighter_case_set linear_operator "\"$operator\""; fi
fighter_launch_or_stop
mpirun -n "$ranks" "$vft" solve "$out/case.toml" | grep -v '^iter'
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
