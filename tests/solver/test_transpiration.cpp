// Verification of control-surface transpiration (solver/steady/control_surfaces.hpp,
// physics/boundary.hpp transpiration_wall_flux): the undeflected flux is the slip wall's exactly,
// and on a thin airfoil a transpired deflection gives the lift and moment of the geometry actually
// rotated (the whole airfoil about the quarter chord, and a trailing-edge flap about its hinge,
// the O-grid re-meshed about the deflected flap).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <vector>

#include "naca_ogrid.hpp"
#include "solver/case/case_file.hpp"
#include "solver/physics/boundary.hpp"
#include "solver/physics/gas.hpp"
#include "solver/steady/control_surfaces.hpp"
#include "solver/steady/run_case.hpp"
#include "solver/steady/steady_solver.hpp"
#include "solver/unsteady/dual_time.hpp"

namespace vft::solver {
namespace {

constexpr double kTranspirationDeg = std::numbers::pi / 180.0;

TEST(TranspirationFlux, UndeflectedIsTheSlipWallExactly) {
  const Gas gas;
  const State u = to_conservative(Primitive{1.1, {120.0, -35.0, 12.0}, 9.1e4}, gas);
  const Vector3 n{0.3, -0.8, 0.2};
  const double a = std::sqrt(dot(n, n));
  const Vector3 m{n[0] / a, n[1] / a, n[2] / a};
  for (const double w : {0.0, 0.7, -1.3}) {
    const State wall = boundary_flux_ale(BoundaryKind::slip_wall, {}, u, n, w, gas);
    const State t = transpiration_wall_flux(u, n, w, m, {0.0, 0.0, 0.0}, gas);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(t[k], wall[k], 1e-9 * std::abs(wall[1])) << k;
  }
}

TEST(TranspirationFlux, FlowIsTangentToTheDeflectedMovingWall) {
  const Gas gas;
  const Primitive w{1.1, {120.0, -35.0, 12.0}, 9.1e4};
  const State u = to_conservative(w, gas);
  const Vector3 n{0.0, 0.5, 0.0};
  const Vector3 m{std::sin(0.1), std::cos(0.1), 0.0};  // rotated by 0.1 rad about z
  const Vector3 vs{0.0, 4.0, 0.0};
  const State f = transpiration_wall_flux(u, n, 0.0, m, vs, gas);
  // The boundary state: u_b = u - ((u - vs).m) m; the mass flux is rho u_b . n.
  const double vm = (w.velocity[0] - vs[0]) * m[0] + (w.velocity[1] - vs[1]) * m[1];
  const double ub_n = (w.velocity[1] - vm * m[1]) * n[1];
  EXPECT_NEAR(f[0], w.rho * ub_n, 1e-12 * std::abs(f[0]));
  EXPECT_GT(std::abs(f[0]), 1.0);  // a real transpiration flux
}

TEST(ControlSurfaceTranspiration, RejectsUnknownMarkersAndNames) {
  DualMesh mesh;
  mesh.boundaries.resize(1);
  mesh.boundaries[0].name = "wing";
  EXPECT_THROW(ControlSurfaceTranspiration(mesh, {ControlSurface{"flap", {"flapx"}, {}}}),
               std::invalid_argument);
  ControlSurfaceTranspiration t(mesh, {ControlSurface{"flap", {"wing"}, {}}});
  EXPECT_THROW(t.set_deflection("aileron", 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(t.set_deflection("flap", std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(DeflectionHistory({0.0, 0.0}, {0.0, 1.0}), std::invalid_argument);
  const DeflectionHistory h({0.0, 1.0, 2.0}, {0.0, 0.2, 0.1});
  EXPECT_DOUBLE_EQ(h.deflection_rad(0.5), 0.1);
  EXPECT_DOUBLE_EQ(h.rate_rad_s(1.5), -0.1);
  EXPECT_DOUBLE_EQ(h.rate_rad_s(3.0), 0.0);
}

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
  const double delta = 1.0 * kTranspirationDeg;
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
  const double delta = 2.0 * kTranspirationDeg;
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
  const double omega = 2.0 * 0.2 * speed, amplitude = 1.0 * kTranspirationDeg;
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
