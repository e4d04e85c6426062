// Validation of forced pitch oscillations of the NACA 0012 (examples/solver/
// naca0012_pitching_m020.toml): Theodorsen's unsteady thin-airfoil theory at k = 0.1, and the
// quasi-steady limit at k = 0.005 against the slope of a static sweep.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "solver/case/case_file.hpp"
#include "solver/steady/run_case.hpp"
#include "sweeps/forced_oscillation.hpp"
#include "tests/sweeps/pitching_example_case.hpp"
#include "tests/sweeps/possio_lift.hpp"

namespace vft::sweeps {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The example case (M 0.2, 0.5 deg about the quarter chord, k 0.1, BDF2 with 24 steps per
// period) on an O-grid written by the test: `n` points around, `layers` layers to 30 chords.
solver::SolverCase pitching_case(const std::string& name, int n, int layers) {
  vft::testing::NacaOgrid grid;
  grid.n = n;
  grid.layers = layers;
  grid.radius = 30.0;
  grid.first_layer = 0.01;
  return vft::testing::pitching_example_on(
      std::filesystem::path(VFT_BINARY_DIR) / "test-output" / name, grid);
}

// The inner iterations decide the phase. Each step's pseudo-time iteration (first-order Jacobian,
// defect correction of the second-order residual) converges the lift (circulation) mode slowly,
// and it starts from U^n, so a step ended early leaves the lift lagging behind the motion: the
// lag grows with the mesh (the rate falls with the node count) and falls with the iterations.
// Measured (RelWithDebInfo, 1 rank, loaded machine; cycle 3 unless said; Possio -3.23 deg):
//   SU2 regression mesh (5,233 nodes), 13-15 iterations (2.5 orders): -6.57 deg; 50: -6.18;
//   O-grid 128 x 48, 15 iterations: -6.17 deg;  64 x 24: 15 iterations -4.09, 80: -2.96 (|CL|
//   5.09: the coarse mesh's dissipation);  96 x 32, 60 iterations: -4.03 deg, |CL|/alpha 5.456.
// Every step of those runs used all its iterations: the relative drop asked for (2.5 orders of
// the step's first residual) is reached while the lift is still moving, so it is not the measure.
// The test takes the 96 x 32 grid (3,168 nodes) with 60 iterations per step: 81 s.
void check_theodorsen(const std::string& folder, const std::string& linear_operator) {
  auto c = pitching_case(folder, 96, 32);
  c.unsteady->max_inner_iterations = 60;
  c.unsteady->inner_drop_orders = 6.0;
  c.numerics.linear_operator = linear_operator;
  // Newton-Krylov's first-order ILU(0) preconditioner stagnates beyond a CFL of a few hundred on
  // these O-grids (docs/solver.md).
  if (linear_operator == "newton_krylov") c.numerics.cfl_max = 200.0;
  const auto r = run_forced_oscillation(c, MPI_COMM_WORLD, &std::cout);
  const auto& cl = r.harmonics.at("CL");
  const double amplitude = std::hypot(cl.in_phase, cl.out_of_phase) / r.amplitude_rad;
  const double phase = std::atan2(cl.out_of_phase, cl.in_phase) / kDeg;
  // The reference: Theodorsen with the Prandtl-Glauert factor (the compressible lift of
  // the same motion taken as 1/beta times the incompressible); and the linear compressible answer
  // itself, Possio's (tests/sweeps/possio_lift.hpp), which at M 0.2, k 0.1 lags Theodorsen/beta by
  // a further 0.6 deg (the wake's influence reaches the airfoil acoustically, not at once).
  const double beta = std::sqrt(1.0 - c.flow.mach * c.flow.mach);
  const auto theory = testing::theodorsen_lift(r.reduced_frequency, -0.5) / beta;
  const auto possio = testing::possio_lift(r.reduced_frequency, c.flow.mach, -0.5);
  std::cout << "NACA 0012 M 0.2 k " << r.reduced_frequency << ": |CL|/alpha " << amplitude
            << " (Theodorsen/beta " << std::abs(theory) << ", Possio " << std::abs(possio)
            << "), phase " << phase << " deg (" << std::arg(theory) / kDeg << ", "
            << std::arg(possio) / kDeg << "); " << r.cycles << " cycles, periodic " << r.periodic
            << ", " << r.inner_iterations << " inner iterations, " << r.wall_s << " s\n";
  for (const auto& [name, value] : r.derivatives) std::cout << "  " << name << " " << value << "\n";
  EXPECT_TRUE(r.periodic);
  // The bounds: amplitude within 5 %, phase within 3 deg. Thin-airfoil theory omits the
  // 12 % thickness, which raises the inviscid lift slope by several per cent, and the mesh's
  // numerical dissipation lowers it (64 x 24: -6 %); the remaining lag of the inner iterations
  // (above) and the 0.6 deg of compressibility that Theodorsen/beta leaves out are inside 3 deg.
  EXPECT_NEAR(amplitude / std::abs(theory), 1.0, 0.05);
  EXPECT_NEAR(phase, std::arg(theory) / kDeg, 3.0);
  EXPECT_NEAR(amplitude / std::abs(possio), 1.0, 0.05);
  EXPECT_NEAR(phase, std::arg(possio) / kDeg, 3.0);
}

TEST(PitchingNaca0012, TheodorsenLiftAmplitudeAndPhase) {
  check_theodorsen("pitching-theodorsen", "first_order");
}

// The same with the Newton-Krylov inner solver (numerics.linear_operator): does the phase move
// towards the references when the steps converge further? Measured 2026-12-22: no. Every step
// reached its 6 orders (45 inner iterations per step), |CL|/alpha 5.348, phase -4.95 deg (the
// first-order operator: 5.456, -4.03 deg); within the bounds. Disabled for its cost (435 s
// against 172 s for the first-order run beside it on a loaded machine); docs/validation.md.
TEST(PitchingNaca0012, DISABLED_TheodorsenWithNewtonKrylov) {
  check_theodorsen("pitching-theodorsen-nk", "newton_krylov");
}

// At k = 0.005 a step is 26 c/V long, the physical-time term is weak and each step is nearly a
// steady solve, whose lift mode the first-order operator's defect correction converges slowly:
// with it, 80 inner iterations per step left the loads far from each step's solution (measured
// 2026-12-21, 64 x 24 O-grid, 3 cycles, periodic: Cm_alpha 0.0915 /rad against the static
// 0.0608, bound 0.0024). The inner iterations here use the Jacobian-free Newton-Krylov operator
// (numerics.linear_operator, docs/solver.md), which reaches the 6 orders asked in 68-70
// iterations every step. The reference: the static slope is the central difference of two steady
// solutions at alpha = mean +- amplitude on the same mesh and numerics (no limiter, so the
// converged state does not depend on the iteration), both converged to the case's 8 orders;
// moments about the same quarter-chord point, in body axes (the oscillation's Cm is in the moving
// body axes about the moving reference point); nose-up pitch is +alpha in both. At k = 0.005 the
// in-phase part of a pitch oscillation about the quarter chord differs from the static slope
// by O(k^2) (thin-airfoil theory: Cm about c/4 has no circulatory part, the added-mass part is
// k^2-small; the lift's Theodorsen factor multiplies a moment arm that is zero at c/4).
// Passes (measured 2026-12-22, RelWithDebInfo, 1 rank, loaded machine): Cm_alpha 0.06138 /rad
// against the static 0.06070 (+1.1 %; bound 0.00246), CL_alpha 6.162; periodic after 2 cycles,
// 3,323 inner iterations (6.00-6.06 orders every step), 518 s. Disabled only for its cost, past
// the suite's budget; run it with --gtest_also_run_disabled_tests --gtest_filter='*QuasiSteady*'.
TEST(PitchingNaca0012, DISABLED_QuasiSteadyLimitMatchesStaticSlope) {
  auto c = pitching_case("pitching-quasi-steady", 64, 24);
  c.motion->reduced_frequency = 0.005;
  c.motion->amplitude_deg = 1.0;
  c.unsteady->steps_per_period = 24;
  c.unsteady->max_inner_iterations = 80;
  c.unsteady->inner_drop_orders = 6.0;
  // Newton-Krylov with the first-order operator's ILU(0) as the preconditioner: beyond a CFL of a
  // few hundred on this O-grid the preconditioned Krylov iteration stagnates (measured: relative
  // linear residual 0.9999 after 60 iterations at CFL 1700, the steady start then stuck 2.2 orders
  // down), at 200 the steady start falls 6.2 orders in 60 iterations (3.7 in 400 before).
  c.numerics.linear_operator = "newton_krylov";
  c.numerics.cfl_max = 200.0;
  const auto r = run_forced_oscillation(c, MPI_COMM_WORLD, &std::cout);

  // The static sweep: the steady Cm at alpha = +-1 deg about the same mean (0), central slope.
  double cm[2] = {0, 0};
  for (int s = 0; s < 2; ++s) {
    auto steady = pitching_case(s == 0 ? "static-minus" : "static-plus", 64, 24);
    steady.motion.reset();
    steady.unsteady.reset();
    steady.convergence.max_iterations = 1500;
    steady.flow.alpha_deg = s == 0 ? -1.0 : 1.0;
    steady.numerics.linear_operator = "newton_krylov";
    steady.numerics.cfl_max = 200.0;
    const auto run = solver::run_solver_case(steady, MPI_COMM_WORLD, nullptr);
    ASSERT_EQ(run.steady.reason, solver::StopReason::residual_drop);
    cm[s] = run.loads.total.body.Cm;
  }
  const double static_slope = (cm[1] - cm[0]) / (2.0 * kDeg);
  const double dynamic = r.derivatives.at("Cm_alpha");
  double least_drop = 1e9, mean_drop = 0;
  for (const auto& h : r.history) {
    least_drop = std::min(least_drop, h.inner_drop_orders);
    mean_drop += h.inner_drop_orders / static_cast<double>(r.history.size());
  }
  std::cout << "NACA 0012 M 0.2 k 0.005: Cm_alpha " << dynamic << " (static " << static_slope
            << "), CL_alpha " << r.derivatives.at("CL_alpha") << "; " << r.cycles << " cycles, "
            << r.inner_iterations << " inner iterations (drop per step: mean " << mean_drop
            << ", least " << least_drop << " orders), " << r.wall_s << " s\n";
  EXPECT_TRUE(r.periodic);
  // The bound: 2 % of the static slope. A NACA 0012 about its quarter chord has a small
  // Cm_alpha (the aerodynamic centre is near x/c = 0.25), so the bound is on the difference
  // relative to the larger of the slope and 2 % of CL_alpha, the size of a 0.005 c shift of the
  // aerodynamic centre, or a symmetric airfoil's near-zero Cm_alpha would demand an absolute
  // accuracy that neither run has.
  const double scale = std::max(std::abs(static_slope), 0.02 * r.derivatives.at("CL_alpha"));
  EXPECT_LT(std::abs(dynamic - static_slope), 0.02 * scale);
}

}  // namespace
}  // namespace vft::sweeps
