// Verification of the prescribed-maneuver replay (sweeps/maneuver_replay.hpp) against the forced
// oscillation (sweeps/forced_oscillation.hpp): a harmonic pitch written as a time-history file
// and replayed must give the forced oscillation's coefficients, step by step: to round-off when
// the file's rows are the physical steps' times, and to the linear interpolation's error when
// they are not.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>

#include "solver/case/case_file.hpp"
#include "sweeps/forced_oscillation.hpp"
#include "sweeps/maneuver_replay.hpp"
#include "tests/sweeps/pitching_example_case.hpp"

namespace vft::sweeps {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// The NACA 0012 pitching example (M 0.2, about the quarter chord) on a small O-grid, 1 deg at
// k = 0.1, 16 steps per period, 2 cycles of 12 inner iterations: seconds, not accuracy.
solver::SolverCase small_pitching_case(const fs::path& dir) {
  vft::testing::NacaOgrid grid;
  grid.n = 48;
  grid.layers = 16;
  grid.radius = 20.0;
  grid.first_layer = 0.02;
  auto c = vft::testing::pitching_example_on(dir, grid);
  c.convergence.max_iterations = 150;
  c.motion->amplitude_deg = 1.0;
  c.motion->min_cycles = 2;
  c.motion->max_cycles = 2;
  c.unsteady->steps_per_period = 16;
  c.unsteady->max_inner_iterations = 12;
  c.unsteady->inner_drop_orders = 8.0;  // never reached: every step takes all 12, in both runs
  return c;
}

// The harmonic pitch as a `vft sim`-style history (degrees), rows at t = k h for k = 0..rows-1.
fs::path write_pitch_history(const fs::path& file, double amplitude_deg, double omega, double h,
                             int rows) {
  std::ofstream out(file);
  out << "time_s,alpha_deg,beta_deg,phi_deg,theta_deg,psi_deg,p_deg_s,q_deg_s,r_deg_s\n";
  for (int k = 0; k < rows; ++k) {
    const double t = k * h;
    const double a = amplitude_deg * std::sin(omega * t);
    out << fmt::format("{:.17g},{:.17g},0,0,{:.17g},0,0,{:.17g},0\n", t, a, a,
                       amplitude_deg * omega * std::cos(omega * t));
  }
  return file;
}

TEST(ManeuverReplay, HarmonicPitchHistoryReproducesTheForcedOscillation) {
  const fs::path dir = fs::path(VFT_BINARY_DIR) / "test-output" / "maneuver-replay";
  const auto c = small_pitching_case(dir / "forced");
  const auto forced = run_forced_oscillation(c, MPI_COMM_WORLD, nullptr);
  const int steps = static_cast<int>(forced.history.size());
  ASSERT_EQ(steps, 32);
  const double dt = forced.time_step_s, omega = forced.omega_rad_s;

  auto replay_case = c;
  replay_case.motion.reset();  // the replay's motion is the file's
  ManeuverSpec spec;
  spec.time_step_s = dt;
  spec.max_inner_iterations = c.unsteady->max_inner_iterations;
  spec.inner_drop_orders = c.unsteady->inner_drop_orders;
  double cl_range = 0;
  for (const auto& s : forced.history) cl_range = std::max(cl_range, std::abs(s.CL));

  // 1. Rows at the physical steps' times: the same poses, the same flow, to round-off.
  spec.history = write_pitch_history(dir / "steps.csv", 1.0, omega, dt, steps + 1);
  replay_case.output.directory = dir / "replay-steps";
  const auto same = run_maneuver_replay(replay_case, spec, MPI_COMM_WORLD, nullptr);
  ASSERT_EQ(same.history.size(), forced.history.size());
  double worst_cl = 0, worst_cm = 0;
  for (int k = 0; k < steps; ++k) {
    EXPECT_NEAR(same.history[k].time_s, forced.history[k].time_s, 1e-12);
    EXPECT_EQ(same.history[k].inner_iterations, forced.history[k].inner_iterations);
    worst_cl = std::max(worst_cl, std::abs(same.history[k].CL - forced.history[k].CL));
    worst_cm = std::max(worst_cm, std::abs(same.history[k].Cm - forced.history[k].Cm));
  }
  std::cout << "rows at the steps: max |dCL| " << worst_cl << ", max |dCm| " << worst_cm
            << " (max |CL| " << cl_range << ")\n";
  // The poses agree to ~1e-16 (Euler angles -> slerp at the rows vs the angle-axis rotation; a
  // translation rate of ~1e-16 |U|); 32 steps of 12 inexact inner iterations each carry such
  // differences along without growth beyond ~1e-12. 1e-9 of a 0.1 lift is far below any modelling
  // difference and far above round-off.
  EXPECT_LT(worst_cl, 1e-9);
  EXPECT_LT(worst_cm, 1e-9);
  ASSERT_EQ(same.outputs.size(), 2u);
  EXPECT_TRUE(fs::exists(same.outputs[0]));

  // 2. Rows 24 per period, not on the steps: the motion between rows is the linear
  // interpolation's (slerp of the attitude), off the harmonic by at most
  // A (omega h)^2 / 8 = 0.86 % of the amplitude, the rate likewise. The flow is linear in so small
  // a motion, so its coefficients are off by about that fraction of their amplitude; bound 2 %
  // of max |CL| (twice, for the angle's and the rate's errors adding).
  const double h = 2.0 * kPi / omega / 24.0;
  const double eps = std::pow(omega * h, 2) / 8.0;
  spec.history = write_pitch_history(dir / "rows24.csv", 1.0, omega, h, 2 * 24 + 2);
  spec.end_time_s = steps * dt;
  replay_case.output.directory = dir / "replay-rows24";
  const auto near = run_maneuver_replay(replay_case, spec, MPI_COMM_WORLD, nullptr);
  ASSERT_EQ(near.history.size(), forced.history.size());
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    worst = std::max(worst, std::abs(near.history[k].CL - forced.history[k].CL));
  }
  std::cout << "rows 24 per period: max |dCL| " << worst << " = " << worst / cl_range
            << " of max |CL| (interpolation error of the motion " << eps << ")\n";
  EXPECT_LT(worst, 2.0 * eps * cl_range);
  // And it is an interpolation error, not zero (the rows really were off the steps).
  EXPECT_GT(worst, 1e-6 * cl_range);
}

TEST(ManeuverReplay, HistoryOutOfThePlaneOfA2DMeshIsRejected) {
  const fs::path dir = fs::path(VFT_BINARY_DIR) / "test-output" / "maneuver-replay-2d";
  auto c = small_pitching_case(dir);
  c.motion.reset();
  const fs::path csv = dir / "roll.csv";
  std::ofstream(csv) << "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s\n0,0,0,5,0,0\n1,0,0,5,"
                        "0,0\n";
  ManeuverSpec spec;
  spec.history = csv;
  spec.time_step_s = 0.1;
  try {
    (void)run_maneuver_replay(c, spec, MPI_COMM_WORLD, nullptr);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must stay in its plane"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vft::sweeps
