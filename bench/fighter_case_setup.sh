# Sourced (not run) by the benchmarks on the coarse clean example fighter,
# bench/solve_fighter_m06.sh and bench/forced_oscillation_fighter.sh: their shared set-up.
#   source "$(dirname "$0")/fighter_case_setup.sh" DEFAULT_OUT "$@"
# with the benchmark's own arguments [VFT] [RANKS] [OUT] after DEFAULT_OUT (a folder under
# demo-output/). Sets root, vft, ranks, out and mesh; stops with exit 2 when the mesh is missing;
# writes $out/case.toml: examples/solver/fighter_coarse_m06.toml as committed, with absolute paths
# (its own are relative to examples/solver/), so that both benchmarks run the same case;
# exports the MPI-as-root variables. With DRY_RUN=1 in the environment, fighter_launch_or_stop
# ends the benchmark with the case written and nothing solved (to check the set-up cheaply).
# The mesh first: vft mesh examples/aircraft/generic_fighter.toml --config clean --level coarse \
#                   -o demo-output/fighter/fighter_clean_coarse.msh
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
vft="${2:-$root/build/cli/vft}"
ranks="${3:-2}"
out="${4:-$root/demo-output/$1}"
mesh="$root/demo-output/fighter/fighter_clean_coarse.su2"
[[ -f "$mesh" ]] || { echo "missing $mesh: make it with vft mesh (see the header)" >&2; exit 2; }
mkdir -p "$out"
sed -e "s#^file = .*#file = \"$mesh\"#" -e "s#^directory = .*#directory = \"$out\"#" \
  "$root/examples/solver/fighter_coarse_m06.toml" > "$out/case.toml"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

# Sets KEY's value in the case (a key the example has, at the start of its line).
fighter_case_set() {
  grep -q "^$1 = " "$out/case.toml" || { echo "$out/case.toml has no key $1" >&2; exit 2; }
  sed -i "s#^$1 = .*#$1 = $2#" "$out/case.toml"
}

# Prints the machine's load (the figures are taken on a shared machine), or ends a dry run.
fighter_launch_or_stop() {
  if [[ "${DRY_RUN:-}" == 1 ]]; then
    echo "dry run: $out/case.toml written, $vft not run on $ranks ranks"
    exit 0
  fi
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
}
