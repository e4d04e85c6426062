// Control-surface transpiration (solver/steady/control_surfaces.hpp, physics/boundary.hpp
// transpiration_wall_flux), the unit level: the undeflected flux is the slip wall's exactly, the
// deflected moving wall is tangent to the flow, bad surfaces and histories are refused. The flows
// (a transpired deflection against the geometry actually rotated) are in
// tests/solver/verification/test_transpiration_flows.cpp: minutes each under the sanitizers.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "solver/case/case_file.hpp"
#include "solver/physics/boundary.hpp"
#include "solver/physics/gas.hpp"
#include "solver/steady/control_surfaces.hpp"
#include "solver/steady/run_case.hpp"
#include "solver/steady/steady_solver.hpp"
#include "solver/unsteady/dual_time.hpp"

namespace vft::solver {
namespace {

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

}  // namespace
}  // namespace vft::solver
