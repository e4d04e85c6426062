#!/usr/bin/env bash
# The quasi-steady limit on the coarse clean fighter (issue 10's acceptance, docs/validation.md
# "Forced pitch oscillations"): a pitch oscillation at k = 0.005 must give Cm_alpha within 2 % of
# the static slope at the same mean alpha. Runs, from examples/solver/fighter_coarse_m06.toml
# (M 0.6) on N ranks into OUT:
#   static_lo, static_hi  steady solutions at alpha = mean -+ amplitude, to 8 orders;
#   oscillation           the pitch oscillation about the moment reference at k = 0.005, BDF2,
#                         24 steps per period, inner iterations to 6 orders (at most 80);
# then prints the oscillation's CL_alpha and Cm_alpha against the central differences of the
# statics and exits 1 when Cm_alpha is off by 2 % or more.
#   bench/fighter_quasi_steady.sh [VFT] [RANKS] [OUT]     (MEAN_ALPHA=2 AMPLITUDE=1 K=0.005)
# No limiter: at M 0.6 the clean fighter's flow has no shock, so the unlimited second-order
# residual is smooth; its converged state does not depend on the iteration path (a frozen limiter
# would keep the values of the iteration it froze at), and every inner iteration of a step is a
# Newton-Krylov one. With the first-order operator's defect correction the steps of so slow a
# motion end far from their solutions (NACA 0012: +50 % on Cm_alpha at 80 inner iterations).
# The mesh and the case: bench/fighter_case_setup.sh (DRY_RUN=1 writes the cases, runs nothing).
set -euo pipefail
source "$(dirname "$0")/fighter_case_setup.sh" bench_fighter_quasi_steady "$@"
# As TOML floats (1.0, not 1).
float() { python3 -c "print(float($1))"; }
mean="$(float "${MEAN_ALPHA:-2}")"
amplitude="$(float "${AMPLITUDE:-1}")"
k="$(float "${K:-0.005}")"
fighter_case_set limiter '"none"'
fighter_case_set residual_drop_orders 8.0
sed -i '/^directory = /a surface_vtu = false\nhdf5_fields = false' "$out/case.toml"

# variant NAME ALPHA: the base case at ALPHA into $out/NAME (and $out/NAME.toml)
variant() {
  sed -e "s#^alpha_deg = .*#alpha_deg = $2#" -e "s#^directory = .*#directory = \"$out/$1\"#" \
    "$out/case.toml" > "$out/$1.toml"
}
variant static_lo "$(float "$mean - $amplitude")"
variant static_hi "$(float "$mean + $amplitude")"
variant oscillation "$mean"
cat >> "$out/oscillation.toml" <<TOML

# Added by bench/fighter_quasi_steady.sh: pitch $amplitude deg about the moment reference at
# k = $k about the mean alpha $mean deg.
[unsteady]
time_scheme = "bdf2"
steps_per_period = 24
max_inner_iterations = 80
inner_drop_orders = 6.0
[motion]
kind = "pitch"
amplitude_deg = $amplitude
reduced_frequency = $k
min_cycles = 2
max_cycles = 4
periodic_tolerance = 0.01
TOML
fighter_launch_or_stop
for name in static_lo static_hi oscillation; do
  /usr/bin/time -f "$name: wall %e s, cpu user %U s, system %S s (all ranks)" \
    mpiexec -n "$ranks" "$vft" solve "$out/$name.toml" > "$out/$name.log" 2> "$out/$name.time" || {
    tail -5 "$out/$name.log" "$out/$name.time" >&2; exit 1; }
  grep -E "^(residual_drop|max_iterations|steady start|cycle|pitch oscillation)" "$out/$name.log"
  cat "$out/$name.time"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out" "$amplitude" <<'PY'
import json, math, sys
out, amplitude = sys.argv[1], float(sys.argv[2])
lo = json.load(open(f"{out}/static_lo/result.json"))
hi = json.load(open(f"{out}/static_hi/result.json"))
osc = json.load(open(f"{out}/oscillation/result.json"))
def coefficient(r, name):
    return r["total"][name]
span = 2 * math.radians(amplitude)
worst = 0.0
for lift, name in (("CL", "CL_alpha"), ("Cm", "Cm_alpha")):
    static = (coefficient(hi, lift) - coefficient(lo, lift)) / span
    dynamic = osc["derivatives_per_rad"][name]
    off = dynamic / static - 1
    print(f"{name}: oscillation {dynamic:.5f} /rad, static slope {static:.5f} /rad ({100 * off:+.3f} %)")
    if name == "Cm_alpha":
        worst = abs(off)
print(f"oscillation: {osc['cycles']} cycles, periodic {osc['periodic']}, "
      f"{osc['inner_iterations']} inner iterations, {osc['wall_s']:.1f} s on {osc['ranks']} ranks")
sys.exit(0 if worst < 0.02 else 1)
PY
