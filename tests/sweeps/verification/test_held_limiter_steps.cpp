// Verification of the held limiter in dual-time steps ([unsteady] inner_freeze_limiter_after):
// a limited transonic pitching case whose steps stall with the limiter recomputed is converged
// step by step by Newton-Krylov once the step's limiter is held, to nearly the same loads
// whether it is held after 8 or 16 iterations; and the cycle-to-cycle harmonic change that
// `periodic_measure = "harmonics"` uses is the change of the first-harmonic fit of the history's
// last two cycles.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "solver/case/case_file.hpp"
#include "sweeps/forced_oscillation.hpp"
#include "sweeps/fourier.hpp"
#include "tests/sweeps/pitching_example_case.hpp"

namespace vft::sweeps {
namespace {

namespace fs = std::filesystem;

// The NACA 0012 pitching example moved to M 0.75 (a weak shock on each surface, so the
// Venkatakrishnan limiter acts) on a small O-grid: 1 deg at k = 0.1, 8 steps per period.
solver::SolverCase transonic_pitching_case(const std::string& name) {
  vft::testing::NacaOgrid grid;
  grid.n = 48;
  grid.layers = 16;
  grid.radius = 20.0;
  grid.first_layer = 0.02;
  auto c = vft::testing::pitching_example_on(
      fs::path(VFT_BINARY_DIR) / "test-output" / "held-limiter" / name, grid);
  c.flow.mach = 0.75;
  c.numerics.limiter = "venkatakrishnan";
  c.numerics.cfl_max = 200.0;
  c.convergence.max_iterations = 400;
  c.convergence.residual_drop_orders = 8.0;
  c.motion->amplitude_deg = 1.0;
  c.motion->min_cycles = 2;
  c.motion->max_cycles = 2;
  c.unsteady->steps_per_period = 8;
  c.unsteady->inner_drop_orders = 6.0;
  return c;
}

ForcedOscillationResult run(const solver::SolverCase& c) {
  return run_forced_oscillation(c, MPI_COMM_WORLD, nullptr);
}

struct LoadDifference {
  double cl = 0, cm = 0;
};

LoadDifference largest_load_difference(const ForcedOscillationResult& a,
                                       const ForcedOscillationResult& b) {
  LoadDifference d;
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    d.cl = std::max(d.cl, std::abs(a.history[k].CL - b.history[k].CL));
    d.cm = std::max(d.cm, std::abs(a.history[k].Cm - b.history[k].Cm));
  }
  return d;
}

ForcedOscillationResult run_held(int after) {
  auto c = transonic_pitching_case("held-after-" + std::to_string(after));
  c.numerics.linear_operator = "newton_krylov";
  c.unsteady->max_inner_iterations = 60;
  c.unsteady->inner_freeze_limiter_after = after;
  return run(c);
}

TEST(HeldLimiterSteps, NewtonKrylovConvergesEachStepToTheSameLoads) {
  // The limiter recomputed in every inner iteration, as before the key (so the first-order
  // operator throughout): its chatter at the shocks stalls the steps about 2 orders down
  // (measured 2026-12-22: 1.6-2.1 orders after 400 iterations a step).
  auto recomputed_case = transonic_pitching_case("recomputed");
  recomputed_case.unsteady->max_inner_iterations = 100;
  const auto recomputed = run(recomputed_case);
  // Held after 8 and after 16 iterations of each step, the rest Newton-Krylov.
  const auto held = run_held(8), later = run_held(16);

  ASSERT_EQ(recomputed.history.size(), 16u);
  ASSERT_EQ(held.history.size(), 16u);
  ASSERT_EQ(later.history.size(), 16u);
  double cl_range = 0, cm_range = 0;
  for (std::size_t k = 0; k < held.history.size(); ++k) {
    for (const auto* r : {&held, &later}) {
      const auto& s = r->history[k];
      EXPECT_TRUE(s.inner_converged) << "step " << k + 1 << ": " << s.inner_iterations
                                     << " iterations, " << s.inner_drop_orders << " orders";
    }
    cl_range = std::max(cl_range, std::abs(held.history[k].CL - held.history[0].CL));
    cm_range = std::max(cm_range, std::abs(held.history[k].Cm - held.history[0].Cm));
  }
  const LoadDifference hold = largest_load_difference(held, later);
  const LoadDifference chatter = largest_load_difference(held, recomputed);
  std::cout << "inner iterations: recomputed " << recomputed.inner_iterations << ", held after 8 "
            << held.inner_iterations << ", after 16 " << later.inner_iterations
            << "; held after 8 against 16: CL " << hold.cl << ", Cm " << hold.cm
            << "; against recomputed: CL " << chatter.cl << ", Cm " << chatter.cm << " (ranges CL "
            << cl_range << ", Cm " << cm_range << ")\n";
  EXPECT_GT(cl_range, 0.03);  // it did pitch
  // Held, each step converges to the discrete solution of the limiter of its 8th (16th)
  // iteration instead of its own: the two differ where the state still moved after those
  // iterations, the shock's cells. Both converge; their loads differ by the hold's effect, which
  // a later hold does not remove entirely (the limiter is never the converged state's), but it
  // is small against a loop (measured 2026-12-22: CL 4.4e-4 of a 0.197 range, 0.22 %; Cm 7.7e-5
  // of 0.0093, 0.83 %): bounds 0.5 % of the lift's range and 2 % of the moment's (the
  // quarter-chord moment is the small difference of the shock's lift ahead of and behind the
  // pivot, so it carries the shock cells' difference in a small range; the 64A010 study's 25
  // and 50 steps per period differ by up to 1.4 %).
  EXPECT_LT(hold.cl, 0.005 * cl_range);
  EXPECT_LT(hold.cm, 0.02 * cm_range);
  // The stalled recomputed steps end near the same loads (measured 2026-12-22, 100 iterations a
  // step: CL 1.9e-4 of the 0.197 range, Cm 1.3e-4 of 0.0093): the same flow, not another solution.
  // Bounds 1 % and 2 % of the ranges, as above.
  EXPECT_LT(chatter.cl, 0.01 * cl_range);
  EXPECT_LT(chatter.cm, 0.02 * cm_range);
  // And at a fraction of the cost: a step in 20-odd iterations against the recomputed limit.
  EXPECT_LT(held.inner_iterations, recomputed.inner_iterations / 2);

  // The harmonic change of cycle 2 is the first-harmonic fit's change between the two cycles.
  ASSERT_EQ(held.cycle_harmonic_change.size(), 1u);
  ASSERT_EQ(held.cycle_change.size(), 1u);
  const auto fit = [&](std::size_t first, bool lift) {
    std::vector<double> values, phases;
    for (std::size_t k = first; k < first + 8; ++k) {
      values.push_back(lift ? held.history[k].CL : held.history[k].Cm);
      phases.push_back(held.omega_rad_s * held.history[k].time_s);
    }
    return fit_first_harmonic(values, phases);
  };
  double expected = 0;
  for (const bool lift : {true, false}) {
    const auto one = fit(0, lift), two = fit(8, lift);
    const double change =
        std::max(std::abs(two.mean - one.mean),
                 std::hypot(two.in_phase - one.in_phase, two.out_of_phase - one.out_of_phase));
    expected = std::max(expected, change / std::hypot(two.in_phase, two.out_of_phase));
  }
  EXPECT_NEAR(held.cycle_harmonic_change[0], expected, 1e-12 * expected);
  EXPECT_GT(expected, 0.0);
}

}  // namespace
}  // namespace vft::sweeps
