// Loadout screening throughput: loadouts screened per minute (wall clock) on 2 threads, each
// loadout at 3 flight conditions with 6 maneuvers (the example file's matrix: trims, linear
// modes and flying qualities, departure sweep -5..45 deg, pitch doublet, 360-degree roll,
// loaded roll, max-g pull-up, rudder doublet, wind-up turn with the F-16 FLCS). The loadouts are
// every combination of the example's five stations (32, asymmetric ones included).
//   build-scr/bench/bench_screening --benchmark_min_time=20   (bench/RESULTS.md)
#include <benchmark/benchmark.h>

#include "flightsim/data_paths.hpp"
#include "flightsim/screening/loadout_enumeration.hpp"
#include "flightsim/screening/loadout_matrix_file.hpp"
#include "flightsim/screening/screening_runner.hpp"

namespace {

using namespace vft::flightsim::screening;

ScreeningSpec bench_spec() {
  // The source tree is data/'s parent (bench programs have no source-dir definition).
  ScreeningSpec spec = read_loadout_matrix_file(vft::flightsim::data_dir().parent_path() /
                                                "examples/screening/f16_stores.toml");
  EnumerationOptions o;
  o.stations = {{"1", {}}, {"4", {}}, {"5", {}}, {"6", {}}, {"9", {}}};
  spec.loadouts.clear();
  for (auto& l : enumerate_loadouts(spec.aircraft, o)) spec.loadouts.push_back({l});
  return spec;
}

void BM_ScreenLoadouts(benchmark::State& state) {
  const ScreeningSpec spec = bench_spec();
  const ScreeningModels models = table_models(spec);
  RunnerOptions opt;
  opt.threads = static_cast<unsigned>(state.range(0));
  double loadouts = 0;
  for (auto _ : state) {
    const ScreeningResults r = run_screening(spec, models, opt);
    benchmark::DoNotOptimize(r.conditions.data());
    loadouts += static_cast<double>(spec.loadouts.size());
  }
  state.counters["loadouts_per_min"] =
      benchmark::Counter(loadouts * 60.0, benchmark::Counter::kIsRate);
  state.counters["conditions"] = static_cast<double>(spec.conditions.size());
  state.counters["maneuvers"] = static_cast<double>(spec.maneuvers.size());
  state.counters["loadouts"] = static_cast<double>(spec.loadouts.size());
}
BENCHMARK(BM_ScreenLoadouts)->Arg(2)->Arg(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
