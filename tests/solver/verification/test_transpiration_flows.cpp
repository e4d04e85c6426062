// Verification of control-surface transpiration (solver/steady/control_surfaces.hpp) in flows:
// on a thin airfoil a transpired deflection gives the lift and moment of the geometry actually
// rotated (the whole airfoil about the quarter chord, a trailing-edge flap about its hinge with the
// O-grid re-meshed about the deflected flap, and a pitching airfoil against the rigidly moving
// mesh). Label verification: seconds at -O2, minutes each under the sanitizers' -O0.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <vector>

#include "solver/case/case_file.hpp"
#include "solver/physics/boundary.hpp"
#include "solver/physics/gas.hpp"
#include "solver/steady/control_surfaces.hpp"
#include "solver/steady/run_case.hpp"
#include "solver/steady/steady_solver.hpp"
#include "solver/unsteady/dual_time.hpp"
#include "tests/solver/naca_ogrid.hpp"

namespace vft::solver {
namespace {

constexpr double kTranspirationFlowDeg = std::numbers::pi / 180.0;

struct TranspirationLoads {
  double CL = 0, Cm = 0;
};

// A thin (4 %) airfoil at M 0.5, alpha 0 on a 96 x 24 O-grid: CL and Cm about the quarter chord,
// with the marker `surface` (if any) deflected by transpiration about `hinge`.
TranspirationLoads solve_thin_airfoil(const std::string& name, const vft::testing::NacaOgrid& grid,
                                      const std::string& surface, const HingeLine& hinge,
                                      double deflection_rad) {
  const auto dir = std::filesystem::path(VFT_BINARY_DIR) / "test-output" / "transpiration";
  std::filesystem::create_directories(dir);
  vft::testing::write_naca_ogrid(dir / (name + ".su2"), grid);
  const bool flap = grid.flap_hinge_x < 1.0;
  {
    std::ofstream out(dir / (name + ".toml"));
    out << "[mesh]\nfile = \"" << (dir / (name + ".su2")).string() << "\"\naxes = \"x_aft_y_up\"\n"
        << "[flow]\nmach = 0.5\nalpha_deg = 0.0\n"
        << "[reference]\nmoment_reference_m = [0.25, 0.0, 0.0]\n"
        << "[boundaries]\nairfoil = \"slip_wall\"\nfarfield = \"farfield\"\n"
        << (flap ? "flap = \"slip_wall\"\n" : "")
        << "[numerics]\nlimiter = \"none\"\ncfl_start = 10.0\ncfl_max = 1e4\n"
        << "first_order_iterations = 10\nlinear_tolerance = 0.01\nlinear_max_iterations = 60\n"
        << "[convergence]\nmax_iterations = 300\nresidual_drop_orders = 9.0\n"
        << "[output]\ndirectory = \"" << (dir / name).string() << "\"\n";
  }
  const auto c = read_case_file(dir / (name + ".toml"));
  const auto prepared = prepare_case(c, MPI_COMM_SELF, nullptr);
  PreparedCase& p = *prepared;
  SteadySolver solver(p.dual, p.gas, p.setups, c.numerics, c.convergence, p.parallel);
  std::optional<ControlSurfaceTranspiration> surfaces;
  if (!surface.empty()) {
    surfaces.emplace(p.dual, std::vector<ControlSurface>{ControlSurface{"cs", {surface}, hinge}});
    surfaces->set_deflection("cs", deflection_rad, 0.0);
    surfaces->update(p.dual);
    solver.discretization().set_transpiration(&surfaces->field());
  }
  solver.initialize_uniform(p.freestream);
  const auto steady = solver.run();
  // 300 iterations reach only 3 to 3.5 orders (the slow lift mode of the first-order Jacobian's
  // defect correction, docs/solver.md), but the lift is within about 1 % of its converged value
  // there (measured: 1,500 iterations, 6 orders, move CL by 1.1 % on the whole-airfoil case).
  EXPECT_GT(steady.residual_drop_orders, 2.8) << name;
  p.parallel.exchange_halo(solver.state(), 5);
  const auto loads = summarize_loads(p.solver_case, p.markers, p.is_wall,
                                     p.loads(solver.state(), {0.25, 0.0, 0.0}), p.freestream);
  return {loads.total.wind.CL, loads.total.body.Cm};
}

vft::testing::NacaOgrid thin_grid(double thickness) {
  vft::testing::NacaOgrid g;
  g.n = 96;
  g.layers = 24;
  g.radius = 15.0;
  g.first_layer = 0.01;
  g.thickness = thickness;
  return g;
}

// Nose up and trailing edge down are right-handed about -z in these mesh axes (x aft, y up).
constexpr Vector3 kTranspirationAxis{0.0, 0.0, -1.0};

TEST(Transpiration, WholeAirfoilMatchesTheRotatedGeometry) {
  // A 1.5 % airfoil: transpiration linearizes the deflected surface about the undeflected one,
  // and where the surface is steep (the leading edge, whose normals turn through 180 degrees) a
  // rotated normal is not a small change of the flow's direction. The error grows with
  // thickness: measured (1 deg, converged 5 to 6 orders) CL +3.5 % of the rotated geometry's at
  // 1.5 % thickness and +9.9 % at 4 %. A trailing-edge flap (next test) has no leading edge in
  // the transpired part and matches far better at 4 %.
  const double delta = 1.0 * kTranspirationFlowDeg;
  auto rotated = thin_grid(0.015);
  rotated.rotation_rad = delta;
  const auto geometry = solve_thin_airfoil("rotated", rotated, "", {}, 0.0);
  const auto transpired = solve_thin_airfoil("transpired", thin_grid(0.015), "airfoil",
                                             {{0.25, 0, 0}, kTranspirationAxis}, delta);
  std::cout << "whole airfoil 1 deg: CL " << transpired.CL << " (rotated geometry " << geometry.CL
            << "), Cm " << transpired.Cm << " (" << geometry.Cm << ")\n";
  EXPECT_GT(geometry.CL, 0.1);  // 2 pi / beta per rad: 0.127
  EXPECT_NEAR(transpired.CL / geometry.CL, 1.0, 0.05);
  // Cm about the quarter chord is nearly zero for both; bound: the lift acting 1 % of the chord
  // away from the other's centre of pressure.
  EXPECT_NEAR(transpired.Cm, geometry.Cm, 0.01 * geometry.CL);
}

TEST(Transpiration, TrailingEdgeFlapMatchesTheRemeshedFlap) {
  const double delta = 2.0 * kTranspirationFlowDeg;
  auto plain = thin_grid(0.04);
  plain.flap_hinge_x = 0.75;
  auto deflected = plain;
  deflected.flap_deflection_rad = delta;
  const auto base = solve_thin_airfoil("flap-plain", plain, "", {}, 0.0);
  const auto geometry = solve_thin_airfoil("flap-remeshed", deflected, "", {}, 0.0);
  const auto transpired = solve_thin_airfoil("flap-transpired", plain, "flap",
                                             {{0.75, 0, 0}, kTranspirationAxis}, delta);
  const double dcl_g = geometry.CL - base.CL, dcm_g = geometry.Cm - base.Cm;
  const double dcl_t = transpired.CL - base.CL, dcm_t = transpired.Cm - base.Cm;
  std::cout << "flap 2 deg: dCL " << dcl_t << " (re-meshed " << dcl_g << "), dCm " << dcm_t << " ("
            << dcm_g << ")\n";
  EXPECT_GT(dcl_g, 0.05);
  EXPECT_LT(dcm_g, 0.0);  // a trailing-edge flap pitches nose down
  // Measured: dCL +1.7 %, dCm +3.3 % of the re-meshed flap's (and dCL / delta = 4.42 per rad,
  // thin-airfoil theory's 2 (pi - theta_h + sin theta_h) / beta for a 25 % flap: 4.42). The
  // bound, 5 %, leaves room for the 1 % that the unconverged slow lift mode can move each result.
  EXPECT_NEAR(dcl_t / dcl_g, 1.0, 0.05);
  EXPECT_NEAR(dcm_t / dcm_g, 1.0, 0.05);
}

// CL per step of the 1.5 % airfoil pitching 1 deg about the quarter chord at k = 0.2 for one
// period of 16 BDF steps from the steady state: the mesh rotated rigidly (ALE) or the airfoil
// transpired with the same deflection and rate through DualTimeStepper::set_control_surfaces.
std::vector<double> pitching_lift(bool transpired) {
  const auto dir = std::filesystem::path(VFT_BINARY_DIR) / "test-output" / "transpiration";
  std::filesystem::create_directories(dir);
  const std::string name = transpired ? "pitch-transpired" : "pitch-ale";
  auto grid = thin_grid(0.015);
  grid.n = 64;
  grid.layers = 16;
  grid.radius = 10.0;
  vft::testing::write_naca_ogrid(dir / (name + ".su2"), grid);
  {
    std::ofstream out(dir / (name + ".toml"));
    out << "[mesh]\nfile = \"" << (dir / (name + ".su2")).string() << "\"\naxes = \"x_aft_y_up\"\n"
        << "[flow]\nmach = 0.5\nalpha_deg = 0.0\n"
        << "[reference]\nmoment_reference_m = [0.25, 0.0, 0.0]\n"
        << "[boundaries]\nairfoil = \"slip_wall\"\nfarfield = \"farfield\"\n"
        << "[numerics]\nlimiter = \"none\"\ncfl_start = 10.0\ncfl_max = 1e4\n"
        << "first_order_iterations = 10\nlinear_tolerance = 0.01\nlinear_max_iterations = 60\n"
        << "[convergence]\nmax_iterations = 100\nresidual_drop_orders = 9.0\n"
        << "[output]\ndirectory = \"" << (dir / name).string() << "\"\n";
  }
  const auto c = read_case_file(dir / (name + ".toml"));
  const auto prepared = prepare_case(c, MPI_COMM_SELF, nullptr);
  PreparedCase& p = *prepared;
  SteadySolver solver(p.dual, p.gas, p.setups, c.numerics, c.convergence, p.parallel);
  solver.initialize_uniform(p.freestream);
  (void)solver.run();  // symmetric at alpha 0: the free stream is nearly the answer
  const auto& v = p.freestream.velocity;
  const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double omega = 2.0 * 0.2 * speed, amplitude = 1.0 * kTranspirationFlowDeg;
  const Eigen::Vector3d axis(0.0, 0.0, -1.0), pivot(0.25, 0.0, 0.0);
  DualTimeSpec spec;
  spec.time_step_s = 2.0 * std::numbers::pi / omega / 16.0;
  spec.max_inner_iterations = 40;
  spec.inner_drop_orders = 4.0;
  DualTimeStepper stepper(
      solver, p.dual, spec, c.numerics,
      transpired ? RigidMotionLaw{} : harmonic_rotation(axis, pivot, amplitude, omega));
  ControlSurfaceTranspiration surfaces(
      p.dual, {ControlSurface{"airfoil", {"airfoil"}, {{0.25, 0, 0}, kTranspirationAxis}}});
  if (transpired) stepper.set_control_surfaces(&surfaces);
  std::vector<double> cl;
  for (int k = 0; k < 16; ++k) {
    const double t = spec.time_step_s * (k + 1);
    surfaces.set_deflection("airfoil", amplitude * std::sin(omega * t),
                            amplitude * omega * std::cos(omega * t));
    (void)stepper.step();
    p.parallel.exchange_halo(solver.state(), 5);
    const auto loads =
        summarize_loads(p.solver_case, p.markers, p.is_wall,
                        p.loads(solver.state(), stepper.pose().apply(pivot)), p.freestream);
    cl.push_back(loads.total.wind.CL);
  }
  return cl;
}

TEST(Transpiration, PitchingAirfoilMatchesTheMovingMesh) {
  // The surface velocity of the deflection rate is what makes the transpired wall act as a
  // moving one: without it the out-of-phase (rate) part of the lift would be missing.
  const auto ale = pitching_lift(false);
  const auto transpired = pitching_lift(true);
  double range = 0, worst = 0;
  for (std::size_t k = 0; k < ale.size(); ++k) {
    range = std::max(range, std::abs(ale[k]));
    worst = std::max(worst, std::abs(transpired[k] - ale[k]));
    std::cout << "step " << k + 1 << ": CL " << transpired[k] << " (moving mesh " << ale[k]
              << ")\n";
  }
  EXPECT_GT(range, 0.05);
  // As the steady whole-airfoil case (+2.4 % at this thickness), plus the inner iterations'
  // limit (40) on both: 5 % of the largest |CL|.
  EXPECT_LT(worst, 0.05 * range);
}

}  // namespace
}  // namespace vft::solver
