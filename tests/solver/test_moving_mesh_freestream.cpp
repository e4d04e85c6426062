// Verification of the rigid-body ALE discretization: the face moments close per control volume
// (the geometric conservation law of rigid motion), and a uniform free stream stays uniform to
// round-off on a pitching (rotating and translating) mesh through BDF1 and BDF2 dual-time steps,
// at first and second order, with both numerical fluxes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "solver/mesh/box_mesh.hpp"
#include "solver/motion/rigid_motion.hpp"
#include "solver/physics/flux.hpp"
#include "solver/physics/gas.hpp"
#include "solver/unsteady/dual_time.hpp"
#include "solver_test_support.hpp"

namespace vft::solver {
namespace {

using testing::freestream_at;
using testing::serial_context;
using testing::setups_for;

Mesh test_mesh(int dimension, int variant) {
  if (dimension == 2) {
    RectangleMeshOptions o;
    o.cells = {7, 6};
    o.lower = {-1.5, -0.5};
    o.upper = {2.0, 1.5};
    o.kind = variant == 0 ? RectangleCells::triangles : RectangleCells::mixed;
    o.jitter = 0.25;
    o.seed = 3;
    return make_rectangle_mesh(o);
  }
  BoxMeshOptions o;
  o.cells = {5, 4, 4};
  o.lower = {-1.0, -0.5, 0.2};
  o.upper = {2.0, 1.5, 1.7};
  o.kind = variant == 0 ? BoxCells::tetrahedra : BoxCells::mixed;
  o.jitter = 0.25;
  o.seed = 11;
  return make_box_mesh(o);
}

Vector3 add(const Vector3& a, const Vector3& b, double s) {
  return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]};
}

double norm(const Vector3& v) { return std::sqrt(dot(v, v)); }

struct Case {
  int dimension;
  int variant;
  FluxScheme flux;
};

class MovingFreeStream : public ::testing::TestWithParam<Case> {};

// The first moments of the dual faces close like the normals: for each node the signed sum of
// its edge moments plus its boundary moments vanishes. Scale: |x| |n| of the largest face; the
// tolerance has the round-off margin of test_freestream_preservation.cpp.
TEST_P(MovingFreeStream, FaceMomentsClosePerControlVolume) {
  const DualMesh dual = build_dual_mesh(test_mesh(GetParam().dimension, GetParam().variant));
  ASSERT_EQ(dual.edge_moments.size(), dual.edges.size());
  std::vector<Vector3> sum(static_cast<std::size_t>(dual.node_count()), Vector3{0, 0, 0});
  double scale = 0;
  for (std::size_t e = 0; e < dual.edges.size(); ++e) {
    const auto [i, j] = dual.edges[e];
    sum[static_cast<std::size_t>(i)] =
        add(sum[static_cast<std::size_t>(i)], dual.edge_moments[e], 1);
    sum[static_cast<std::size_t>(j)] =
        add(sum[static_cast<std::size_t>(j)], dual.edge_moments[e], -1);
    scale = std::max(scale, norm(dual.edge_moments[e]));
  }
  for (const auto& b : dual.boundaries) {
    for (std::size_t k = 0; k < b.nodes.size(); ++k) {
      auto& s = sum[static_cast<std::size_t>(b.nodes[k])];
      s = add(s, b.moments[k], 1);
    }
  }
  double worst = 0;
  for (const auto& s : sum) worst = std::max(worst, norm(s));
  EXPECT_LT(worst / scale, 1e-12);
  // Not trivially zero: a face moment is of the size of its normal times its distance.
  EXPECT_GT(scale, 1e-3);
}

// A uniform flow through a mesh rotating by up to 12 degrees about a skewed axis (in-plane in
// 2-D) through an off-centre pivot while translating. Residual and state change are measured
// against the free stream's face-flux scale, with the 1e-12 round-off bound of the fixed-mesh test,
// per equation (an unclosed grid flux, e.g. the grid velocity at edge midpoints times the normal,
// leaves O(1e-4) or more here). Grid speeds reach 0.2 to 0.3 of the flow speed at every step
// (rotation and plunge).
TEST_P(MovingFreeStream, UniformFlowStaysUniformOnPitchingMesh) {
  const auto [dimension, variant, flux] = GetParam();
  DualMesh dual = build_dual_mesh(test_mesh(dimension, variant));
  const Primitive w = freestream_at(0.7, 4.0, dimension == 2 ? 0.0 : 2.0);
  const Gas gas;
  NumericsSpec numerics;
  numerics.flux = flux == FluxScheme::hllc ? "hllc" : "roe";
  numerics.limiter = "venkatakrishnan";
  SteadySolver solver(dual, gas, setups_for(dual, w, {}), numerics, ConvergenceSpec{},
                      serial_context());
  solver.initialize_uniform(w);

  const double speed = std::sqrt(dot(w.velocity, w.velocity));
  const double omega = 1.5 * speed;  // rad/s, for lengths of order 1 m
  const Eigen::Vector3d axis =
      dimension == 2 ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d pivot(0.25, 0.1, dimension == 2 ? 0.0 : 0.4);
  const auto rotation = harmonic_rotation(axis, pivot, 12.0 * std::numbers::pi / 180.0, omega);
  const Eigen::Vector3d plunge_direction =
      dimension == 2 ? Eigen::Vector3d(0.2, 1.0, 0.0) : Eigen::Vector3d(0.2, 1.0, -0.4);
  const RigidMotionLaw law = [&](double t) {
    RigidPose p = rotation(t);
    p.translation = 0.3 * std::sin(1.3 * omega * t) * plunge_direction;
    p.velocity = 0.3 * 1.3 * omega * std::cos(1.3 * omega * t) * plunge_direction;
    return p;
  };

  DualTimeSpec spec;
  spec.time_step_s = 2.0 * std::numbers::pi / omega / 12.0;
  spec.max_inner_iterations = 2;
  DualTimeStepper stepper(solver, dual, spec, numerics, law);

  const std::vector<double> initial(solver.state().begin(), solver.state().end());
  std::vector<double> r(static_cast<std::size_t>(dual.owned_count) * 5);
  GridFluxes grid;
  RigidMeshMotion motion(dual);
  for (int s = 0; s < 4; ++s) {
    stepper.step();
    // The residual of the moved mesh with its grid fluxes, both orders.
    DualMesh moved = dual;
    motion.move(law(stepper.time()), moved, grid);
    double largest_grid = 0;
    for (std::size_t e = 0; e < grid.edges.size(); ++e)
      largest_grid = std::max(largest_grid, std::abs(grid.edges[e]) / norm(moved.edge_normals[e]));
    EXPECT_GT(largest_grid, 0.2 * speed) << "the mesh must move";
    // The scale of each equation: its largest face flux |F(U).n| + |w U| at the free stream.
    const State u_inf = to_conservative(w, gas);
    std::array<double, 5> scale{};
    for (std::size_t e = 0; e < grid.edges.size(); ++e) {
      const State f = physical_flux(w, moved.edge_normals[e], gas);
      for (std::size_t k = 0; k < 5; ++k)
        scale[k] = std::max(scale[k], std::abs(f[k]) + std::abs(grid.edges[e] * u_inf[k]));
    }
    for (bool second_order : {false, true}) {
      EulerResidual residual(moved, gas, setups_for(moved, w, {}),
                             DiscretizationOptions{.flux = flux}, serial_context());
      residual.set_grid_fluxes(&grid);
      residual.residual(solver.state(), r, second_order);
      double worst = 0;
      for (std::size_t k = 0; k < r.size(); ++k)
        worst = std::max(worst, std::abs(r[k]) / scale[k % 5]);
      EXPECT_LT(worst, 1e-12) << "step " << s << (second_order ? " second" : " first");
    }
  }
  double change = 0;
  for (std::size_t i = 0; i < initial.size(); ++i) {
    change = std::max(
        change, std::abs(solver.state()[i] - initial[i]) / (std::abs(initial[i]) + w.rho * speed));
  }
  EXPECT_LT(change, 1e-12);
  // The mesh did rotate: the first node is elsewhere now.
  EXPECT_GT(std::abs(stepper.pose().rotation(0, 0) - 1.0) + stepper.pose().translation.norm(),
            1e-3);
}

INSTANTIATE_TEST_SUITE_P(Meshes, MovingFreeStream,
                         ::testing::Values(Case{2, 0, FluxScheme::roe},
                                           Case{2, 1, FluxScheme::hllc},
                                           Case{3, 0, FluxScheme::roe},
                                           Case{3, 1, FluxScheme::hllc}));

}  // namespace
}  // namespace vft::solver
