// Validation of a transonic forced pitch oscillation: the NACA 64A010 at M 0.796 pitching 1.01 deg
// about 0.248 c at omega 106.7 rad/s (k = 0.197), examples/sweeps/naca64a010_pitching.toml on
// SU2's inviscid mesh (8,606 nodes). The full study (25 vs 50 steps per period, 5 cycles, each
// step's inner iterations to 4 orders) takes about 2 and 3 minutes on this machine and is
// recorded in docs/validation.md ("Pitching NACA 64A010") with its command; CI runs this
// shorter check.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>

#include "solver/case/case_file.hpp"
#include "sweeps/forced_oscillation.hpp"
#include "tests/sweeps/possio_lift.hpp"

namespace vft::sweeps {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// 2 cycles of 20 steps with at most 30 inner iterations each (the case's Newton-Krylov steps take
// 13-18): the first cycle carries the start transient
// (loop change 0.35 in the full runs), so this checks the flow the case sets up and the response
// of the second cycle against linear theory and the full study, not periodicity.
TEST(PitchingNaca64a010, TransonicLiftAndMomentLoopsAtACoarseSetting) {
  auto c = solver::read_case_file(std::filesystem::path(VFT_SOURCE_DIR) /
                                  "examples/sweeps/naca64a010_pitching.toml");
  const auto dir = std::filesystem::path(VFT_BINARY_DIR) / "test-output" / "pitching-naca64a010";
  c.output.directory = dir;
  c.unsteady->steps_per_period = 20;
  c.unsteady->max_inner_iterations = 30;
  c.motion->min_cycles = 2;
  c.motion->max_cycles = 2;
  const auto r = run_forced_oscillation(c, MPI_COMM_WORLD, nullptr);
  const auto& cl = r.harmonics.at("CL");
  const double amplitude = std::hypot(cl.in_phase, cl.out_of_phase) / r.amplitude_rad;
  const double phase = std::atan2(cl.out_of_phase, cl.in_phase) / kDegree;
  const auto possio = testing::possio_lift(r.reduced_frequency, c.flow.mach, (0.248 - 0.5) / 0.5);
  std::cout << "NACA 64A010 M 0.796 k " << r.reduced_frequency << ": |CL|/alpha " << amplitude
            << " (Possio " << std::abs(possio) << "), phase " << phase << " deg ("
            << std::arg(possio) / kDegree << "); loop change " << r.cycle_change.back() << "; "
            << r.inner_iterations << " inner iterations, " << r.wall_s << " s\n";
  for (const auto& [name, value] : r.derivatives) std::cout << "  " << name << " " << value << "\n";

  EXPECT_NEAR(r.reduced_frequency, 0.197, 0.001);  // the case's omega at its free stream
  // Linear theory for a flat plate (Possio, M 0.796, k 0.197, pivot 0.248 c) gives 5.713 /rad at
  // -10.1 deg. The inviscid transonic airfoil's shocks move with the pitch and add lift that lags
  // the motion, so the Euler phase lies beyond linear theory's (the full study: -21.1 deg); the
  // amplitude stays near it (+4 %): bounds 15 % and a lag of 5 to 20 deg beyond Possio's.
  EXPECT_NEAR(amplitude / std::abs(possio), 1.0, 0.15);
  const double extra_lag = std::arg(possio) / kDegree - phase;
  EXPECT_GT(extra_lag, 5.0);
  EXPECT_LT(extra_lag, 20.0);
  // The moment about 0.248 c: the transonic aerodynamic centre lies aft of the pivot (stable
  // Cm_alpha < 0) and the pitch damping is positive (Cm_q + Cm_alphadot < 0).
  EXPECT_LT(r.derivatives.at("Cm_alpha"), 0.0);
  EXPECT_LT(r.derivatives.at("Cm_q+Cm_alphadot"), 0.0);
  // Against the full study (50 steps per period, 5 cycles; docs/validation.md). This setting
  // measured (2026-12-22, the case's held limiter and Newton-Krylov steps): CL_alpha 5.601,
  // CL_q + CL_alphadot -10.908, Cm_alpha -0.5446, Cm_q + Cm_alphadot -2.345 /rad; |CL|/alpha
  // 5.999 at -21.0 deg; loop change of cycle 2 0.34; 581 inner iterations, 56 s on the idle
  // machine. Its differences from the full study, +0.9 %, -0.5 %, +4.2 %, +1.5 %, are the coarser
  // time step and the shorter start; the bounds are about twice them,
  // so that the check fails when the flow changes (a different shock position moves Cm_alpha by far
  // more) but not for this setting's own error.
  const std::map<std::string, std::pair<double, double>> full = {
      {"CL_alpha", {5.552, 0.02}},
      {"CL_q+CL_alphadot", {-10.965, 0.02}},
      {"Cm_alpha", {-0.5227, 0.08}},
      {"Cm_q+Cm_alphadot", {-2.310, 0.04}}};
  for (const auto& [name, reference] : full) {
    const double value = r.derivatives.at(name);
    EXPECT_NEAR(value / reference.first, 1.0, reference.second) << name << " " << value;
  }
}

}  // namespace
}  // namespace vft::sweeps
