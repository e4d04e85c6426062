// The fast simulator's speed: the F-16 (Stevens-Lewis aero, F100 engine, F-16 actuators, F-16
// FLCS at 64 Hz, US Standard Atmosphere) flying a pitch doublet from a trim, RK4 at 1/200 s.
// Reported as simulated seconds per wall second ("x real time"), with and without recording
// every step, and the cost of one derivative evaluation for comparison. The F-16 flies the fused
// step (vehicle/fused_f16_step.hpp), as `vft sim` does; the GenericStep run flies the same with
// AircraftModel's generic step.
#include <benchmark/benchmark.h>

#include "flightsim/f16_models.hpp"
#include "flightsim/flcs/flcs_factory.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/simulation/simulator.hpp"
#include "flightsim/simulation/trimmed_start.hpp"

namespace {

using namespace vft::flightsim;

// generic: AircraftModel's generic RK4 step instead of the fused F-16 step that make_f16_aircraft
// selects by itself (vehicle/fused_f16_step.hpp), for comparison in the same run.
void run_sim(benchmark::State& state, int record_every, bool generic = false) {
  const AircraftModel ac = generic ? make_f16_aircraft().with_generic_step() : make_f16_aircraft();
  auto flcs = make_flcs("f16");
  vft::trim::TrimTarget target;
  target.airspeed_m_s = 180.0;
  target.altitude_m = 3000.0;
  const TrimmedStart start = trimmed_start(ac, *flcs, target);
  const Eigen::VectorXd flcs0 = flcs->internal_state();
  const double duration = 10.0;
  double simulated = 0;
  for (auto _ : state) {
    flcs->set_internal_state(flcs0);
    auto pilot = make_maneuver("pitch_doublet", {{"amplitude", 0.2}}, start.pilot);
    SimulationOptions opt;
    opt.duration_s = duration;
    opt.record_every = record_every;
    Simulator sim(ac, *flcs, *pilot, opt);
    const SimulationResult r = sim.run(start.state);
    benchmark::DoNotOptimize(r.final_state);
    simulated += duration;
  }
  state.counters["x_real_time"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["steps_per_s"] =
      benchmark::Counter(simulated * 200.0, benchmark::Counter::kIsRate);
}

void BM_F16Sim_RecordEveryStep(benchmark::State& state) { run_sim(state, 1); }
void BM_F16Sim_RecordEvery20Steps(benchmark::State& state) { run_sim(state, 20); }
// Only the first and last instants recorded: the simulation alone (screening keeps end states).
void BM_F16Sim_RecordEndsOnly(benchmark::State& state) { run_sim(state, 1 << 30); }
BENCHMARK(BM_F16Sim_RecordEveryStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_F16Sim_RecordEvery20Steps)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_F16Sim_RecordEndsOnly)->Unit(benchmark::kMillisecond);
void BM_F16Sim_GenericStep_RecordEndsOnly(benchmark::State& state) {
  run_sim(state, 1 << 30, true);
}
BENCHMARK(BM_F16Sim_GenericStep_RecordEndsOnly)->Unit(benchmark::kMillisecond);

void BM_F16Derivative(benchmark::State& state) {
  const AircraftModel ac = make_f16_aircraft();
  AircraftState x;
  x.body.velocity_body_m_s = {180.0, 0.0, 6.0};
  x.body.position_ned_m = {0, 0, -3000};
  x.engine_power_percent = 20;
  SurfaceCommands u;
  u.throttle = 0.2;
  for (auto _ : state) {
    x.body.omega_body_rad_s.y() += 1e-12;  // defeat caching of identical inputs
    benchmark::DoNotOptimize(ac.derivative(x, u));
  }
}
BENCHMARK(BM_F16Derivative);

}  // namespace
