#!/usr/bin/env bash
# Cost of one forced pitch oscillation on the coarse example fighter (issue 10's benchmark,
# bench/RESULTS.md "Forced oscillation on the coarse fighter"): cycles to periodic, inner
# iterations, wall time on N ranks. Its case (in OUT) is examples/solver/fighter_coarse_m06.toml
# with the first-order operator (the defect correction RESULTS.md measured; the Newton-Krylov
# operator came after), plus [unsteady] and [motion]; runs `vft solve` on it and prints the
# figures from result.json and the machine's load.
#   bench/forced_oscillation_fighter.sh [VFT] [RANKS] [OUT]
# The mesh and the case: bench/fighter_case_setup.sh (DRY_RUN=1 writes the case, runs nothing).
set -euo pipefail
source "$(dirname "$0")/fighter_case_setup.sh" bench_forced_oscillation_fighter "$@"
steps="${STEPS_PER_PERIOD:-16}"
inner="${INNER_ITERATIONS:-10}"
cycles="${MAX_CYCLES:-6}"
fighter_case_set linear_operator '"first_order"'
fighter_case_set max_iterations "${STEADY_ITERATIONS:-300}"
# No surface files: only the loops are wanted, and 16 x 6 steps of fields would be large.
sed -i '/^directory = /a surface_vtu = false\nhdf5_fields = false' "$out/case.toml"
cat >> "$out/case.toml" <<TOML

# Added by bench/forced_oscillation_fighter.sh: pitch 1 deg about the moment reference at
# k = 0.1, mean alpha 4 deg, M 0.6, $steps steps per period, $inner inner iterations.
[unsteady]
time_scheme = "bdf2"
steps_per_period = $steps
max_inner_iterations = $inner
inner_drop_orders = 3.0
[motion]
kind = "pitch"
amplitude_deg = 1.0
reduced_frequency = 0.1
min_cycles = 2
max_cycles = $cycles
periodic_tolerance = 0.01
TOML
fighter_launch_or_stop
start=$(date +%s.%N)
/usr/bin/time -f "cpu user %U s, system %S s (all ranks), max rss %M kB" \
  mpiexec -n "$ranks" "$vft" solve "$out/case.toml" > "$out/solve.log" 2> "$out/time.log" || {
  tail -5 "$out/solve.log" "$out/time.log" >&2; exit 1; }
end=$(date +%s.%N)
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
grep -E "^steady start|^cycle|oscillation after" "$out/solve.log"
cat "$out/time.log"
python3 - "$out/result.json" "$start" "$end" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"cycles {r['cycles']} periodic {r['periodic']} steady iterations {r['steady_iterations']} "
      f"inner iterations {r['inner_iterations']} wall {float(sys.argv[3]) - float(sys.argv[2]):.1f} s "
      f"(solver {r['wall_s']:.1f} s) on {r['ranks']} ranks")
print("derivatives per rad:", {k: round(v, 4) for k, v in r["derivatives_per_rad"].items()})
PY
