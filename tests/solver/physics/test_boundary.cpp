#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "solver/physics/boundary.hpp"
#include "solver/physics/flux.hpp"
#include "solver/physics/gas.hpp"
#include "tests/solver/physics/physics_test_states.hpp"
#include "tests/solver/physics/state_expectations.hpp"

namespace vft::solver {
namespace {

constexpr BoundaryKind all_kinds[] = {
    BoundaryKind::slip_wall,         BoundaryKind::symmetry,
    BoundaryKind::farfield,          BoundaryKind::subsonic_inflow,
    BoundaryKind::subsonic_outflow,  BoundaryKind::supersonic_inflow,
    BoundaryKind::supersonic_outflow};

// The size of the Riemann invariants of the states below (|u.n| + 2c/(gamma-1) ~ 2000 m/s), for
// round-off tolerances.
constexpr double riemann_scale = 2000.0;

double riemann_plus(const Primitive& w, const Vector3& nh, const Gas& gas) {
  return dot(w.velocity, nh) + 2 * sound_speed(w, gas) / (gas.gamma - 1);
}
double riemann_minus(const Primitive& w, const Vector3& nh, const Gas& gas) {
  return dot(w.velocity, nh) - 2 * sound_speed(w, gas) / (gas.gamma - 1);
}
double entropy(const Primitive& w, const Gas& gas) {
  return w.pressure / std::pow(w.rho, gas.gamma);
}
Vector3 unit(const Vector3& v) {
  const double n = std::sqrt(dot(v, v));
  return {v[0] / n, v[1] / n, v[2] / n};
}

// A nozzle-exit style inflow data set: p0, T0 from a reference state with Mach 0.4 along d.
BoundaryData inflow_data(const Gas& gas, const Vector3& direction) {
  BoundaryData data;
  const Primitive ref = test::air(0.4, direction, 1.1, 9e4);
  const double m2 = 0.16;
  const double g = gas.gamma;
  data.total_temperature = temperature(ref, gas) * (1 + 0.5 * (g - 1) * m2);
  data.total_pressure = ref.pressure * std::pow(1 + 0.5 * (g - 1) * m2, g / (g - 1));
  data.flow_direction = direction;
  return data;
}

TEST(Boundary, WallsCarryPressureOnly) {
  const Gas gas;
  const Vector3 n{0.2, -0.5, 0.1};
  // An interior velocity that is not tangent to the wall: still no mass or energy leaves.
  const Primitive w = test::air(0.7, {1, 0.4, 0.3});
  const State u = to_conservative(w, gas);
  for (BoundaryKind kind : {BoundaryKind::slip_wall, BoundaryKind::symmetry}) {
    const State f = boundary_flux(kind, BoundaryData{}, u, n, gas);
    EXPECT_EQ(f[0], 0.0);
    EXPECT_EQ(f[4], 0.0);
    // p from the conservative state: round-off of rho E - |m|^2 / (2 rho), ~ 1e-15 relative.
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(f[d + 1], w.pressure * n[d], 1e-12 * w.pressure);
  }
}

TEST(Boundary, FreeStreamPassesThroughTheFarFieldExactly) {
  const Gas gas;
  // Subsonic and supersonic free streams, through faces facing into and out of the flow.
  for (double mach : {0.3, 0.85, 1.8}) {
    BoundaryData data;
    data.freestream = test::air(mach, {1, 0.1, -0.05}, 0.9, 7e4);
    const State u = to_conservative(data.freestream, gas);
    for (const Vector3& n : {Vector3{1, 0.2, 0}, Vector3{-0.7, 0.1, 0.3}, Vector3{0, 0, 0.4}}) {
      const State f = boundary_flux(BoundaryKind::farfield, data, u, n, gas);
      // The Riemann invariants and entropy of a state rebuild that state: only the round-off of
      // pow() and sqrt(), ~ 1e-14 relative.
      expect_states_close(f, physical_flux(data.freestream, n, gas),
                          test::flux_scale(data.freestream, n), 1e-12, "far field");
    }
  }
}

TEST(Boundary, FarFieldTakesEachInvariantFromItsUpwindSide) {
  const Gas gas;
  BoundaryData data;
  data.freestream = test::air(0.6, {1, 0, 0});
  const Primitive interior{1.15, {190.0, 15.0, -8.0}, 9.6e4};
  const Vector3 n_out{0.8, 0.3, 0};  // outflow face
  const Vector3 n_in{-0.8, 0.3, 0};  // inflow face
  for (const Vector3& n : {n_out, n_in}) {
    const Vector3 nh = unit(n);
    const Primitive b = boundary_state(BoundaryKind::farfield, data, interior, n, gas);
    // Closed-form reconstruction from the invariants: round-off only (1e-12 relative).
    EXPECT_NEAR(riemann_plus(b, nh, gas), riemann_plus(interior, nh, gas), 1e-12 * riemann_scale);
    EXPECT_NEAR(riemann_minus(b, nh, gas), riemann_minus(data.freestream, nh, gas),
                1e-12 * riemann_scale);
    const bool outflow = dot(b.velocity, nh) > 0;
    const Primitive& upwind = outflow ? interior : data.freestream;
    EXPECT_NEAR(entropy(b, gas), entropy(upwind, gas), 1e-12 * entropy(upwind, gas));
    // Tangential velocity from the upwind side.
    for (int d = 0; d < 3; ++d) {
      const double t_b = b.velocity[d] - dot(b.velocity, nh) * nh[d];
      const double t_u = upwind.velocity[d] - dot(upwind.velocity, nh) * nh[d];
      EXPECT_NEAR(t_b, t_u, 1e-10);
    }
  }
  EXPECT_GT(dot(boundary_state(BoundaryKind::farfield, data, interior, n_out, gas).velocity, n_out),
            0);
  EXPECT_LT(dot(boundary_state(BoundaryKind::farfield, data, interior, n_in, gas).velocity, n_in),
            0);
}

TEST(Boundary, FarFieldSupersonicBranches) {
  const Gas gas;
  BoundaryData data;
  data.freestream = test::air(2.0, {1, 0, 0});
  const Primitive interior = test::air(2.2, {1, 0.1, 0}, 1.0, 8e4);
  const Vector3 n_in{-1, 0, 0};
  const Vector3 n_out{1, 0, 0};
  const State u = to_conservative(interior, gas);
  // Supersonic inflow: everything from outside; outflow: everything from inside. Exact copies.
  const State f_in = boundary_flux(BoundaryKind::farfield, data, u, n_in, gas);
  const State f_out = boundary_flux(BoundaryKind::farfield, data, u, n_out, gas);
  expect_states_close(f_in, physical_flux(data.freestream, n_in, gas),
                      test::flux_scale(data.freestream, n_in), 1e-15, "supersonic inflow");
  expect_states_close(f_out, physical_flux(u, n_out, gas), test::flux_scale(interior, n_out), 1e-15,
                      "supersonic outflow");
  expect_states_close(boundary_flux(BoundaryKind::supersonic_inflow, data, u, n_in, gas), f_in,
                      test::flux_scale(data.freestream, n_in), 1e-15, "supersonic_inflow kind");
  expect_states_close(boundary_flux(BoundaryKind::supersonic_outflow, data, u, n_out, gas), f_out,
                      test::flux_scale(interior, n_out), 1e-15, "supersonic_outflow kind");
}

TEST(Boundary, SubsonicInflowHoldsTotalConditionsAndDirection) {
  const Gas gas;
  const Vector3 d = unit({1, 0.3, -0.2});
  const BoundaryData data = inflow_data(gas, d);
  const Vector3 n{-0.9, 0.1, 0.2};  // outward normal of an inlet facing upstream
  const Primitive interior{1.05, {150.0, 20.0, -10.0}, 8.8e4};
  const Primitive b = boundary_state(BoundaryKind::subsonic_inflow, data, interior, n, gas);
  const double g = gas.gamma;
  const double m2 = dot(b.velocity, b.velocity) / std::pow(sound_speed(b, gas), 2);
  // Closed-form relations evaluated on the boundary state: round-off of pow(), 1e-12 relative.
  EXPECT_NEAR(temperature(b, gas) * (1 + 0.5 * (g - 1) * m2), data.total_temperature,
              1e-12 * data.total_temperature);
  EXPECT_NEAR(b.pressure * std::pow(1 + 0.5 * (g - 1) * m2, g / (g - 1)), data.total_pressure,
              1e-12 * data.total_pressure);
  const Vector3 dir = unit(b.velocity);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(dir[k], d[k], 1e-14);
  EXPECT_NEAR(riemann_plus(b, unit(n), gas), riemann_plus(interior, unit(n), gas),
              1e-12 * riemann_scale);
}

TEST(Boundary, SubsonicInflowReproducesAConsistentInterior) {
  const Gas gas;
  const Vector3 d = unit({1, 0.3, -0.2});
  const BoundaryData data = inflow_data(gas, d);
  const Primitive consistent = test::air(0.4, d, 1.1, 9e4);
  const Vector3 n{-0.9, 0.1, 0.2};
  const State u = to_conservative(consistent, gas);
  // The state that defines p0, T0 and d satisfies the boundary condition: it is returned.
  expect_states_close(boundary_flux(BoundaryKind::subsonic_inflow, data, u, n, gas),
                      physical_flux(consistent, n, gas), test::flux_scale(consistent, n), 1e-12,
                      "consistent inflow");
}

TEST(Boundary, SubsonicOutflowHoldsStaticPressure) {
  const Gas gas;
  BoundaryData data;
  data.static_pressure = 9.0e4;
  const Vector3 n{0.7, 0.2, 0.1};
  const Vector3 nh = unit(n);
  const Primitive interior{1.1, {160.0, -30.0, 12.0}, 9.5e4};
  const Primitive b = boundary_state(BoundaryKind::subsonic_outflow, data, interior, n, gas);
  EXPECT_EQ(b.pressure, data.static_pressure);
  // Entropy and R+ from the interior, tangential velocity extrapolated: closed form, round-off.
  EXPECT_NEAR(entropy(b, gas), entropy(interior, gas), 1e-12 * entropy(interior, gas));
  EXPECT_NEAR(riemann_plus(b, nh, gas), riemann_plus(interior, nh, gas), 1e-12 * riemann_scale);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.velocity[k] - dot(b.velocity, nh) * nh[k],
                interior.velocity[k] - dot(interior.velocity, nh) * nh[k], 1e-10);
  }
  // The pressure drop accelerates the flow out.
  EXPECT_GT(dot(b.velocity, nh), dot(interior.velocity, nh));
  // An interior at the set pressure is returned as it is.
  Primitive at_p = interior;
  at_p.pressure = data.static_pressure;
  const State u = to_conservative(at_p, gas);
  expect_states_close(boundary_flux(BoundaryKind::subsonic_outflow, data, u, n, gas),
                      physical_flux(at_p, n, gas), test::flux_scale(at_p, n), 1e-12,
                      "outflow at set pressure");
  // Supersonic outward interior: extrapolated whole, the set pressure ignored.
  const Primitive fast = test::air(1.5, nh, 1.0, 5e4);
  const State uf = to_conservative(fast, gas);
  expect_states_close(boundary_flux(BoundaryKind::subsonic_outflow, data, uf, n, gas),
                      physical_flux(fast, n, gas), test::flux_scale(fast, n), 1e-15,
                      "supersonic at outflow");
}

// Central differences of boundary_flux with a step independent of the implementation's
// (1e-4 instead of 1e-5 of each variable's scale).
Block fd_boundary_jacobian(BoundaryKind kind, const BoundaryData& data, const State& u,
                           const Vector3& n, const Gas& gas) {
  const Primitive w = to_primitive(u, gas);
  const double m = w.rho * (std::sqrt(dot(w.velocity, w.velocity)) + sound_speed(w, gas));
  const double scale[5] = {u[0], m, m, m, u[4]};
  Block j;
  for (int k = 0; k < 5; ++k) {
    const double h = 1e-4 * scale[k];
    State p = u;
    State q = u;
    p[k] += h;
    q[k] -= h;
    const State fp = boundary_flux(kind, data, p, n, gas);
    const State fq = boundary_flux(kind, data, q, n, gas);
    for (int i = 0; i < 5; ++i) j(i, k) = (fp[i] - fq[i]) / (2 * h);
  }
  return j;
}

TEST(Boundary, JacobiansMatchFiniteDifferences) {
  const Gas gas;
  BoundaryData data = inflow_data(gas, unit({1, 0.3, -0.2}));
  data.freestream = test::air(0.6, {1, 0.05, 0});
  data.static_pressure = 9.0e4;
  const Vector3 n_out{0.7, 0.2, 0.1};
  const Vector3 n_in{-0.9, 0.1, 0.2};
  // Interior states away from the branch switches (|u.n| = c, u.n = 0 at the boundary).
  const Primitive interior{1.1, {160.0, -30.0, 12.0}, 9.5e4};
  const State u = to_conservative(interior, gas);
  for (BoundaryKind kind : all_kinds) {
    for (const Vector3& n : {n_out, n_in}) {
      if (kind == BoundaryKind::subsonic_inflow && dot(n, n_in) < 0) continue;
      if (kind == BoundaryKind::subsonic_outflow && dot(n, n_out) < 0) continue;
      Block j;
      boundary_flux_jacobian(kind, data, u, n, gas, j);
      const Block fd = fd_boundary_jacobian(kind, data, u, n, gas);
      // Truncation of the reference's step: (1e-4)^2 ~ 1e-8 of the entries; the
      // implementation's own error is far smaller. 1e-6 of the largest entry.
      const double tol = 1e-6 * std::max(1.0, fd.cwiseAbs().maxCoeff());
      EXPECT_LT((j - fd).cwiseAbs().maxCoeff(), tol) << "kind " << static_cast<int>(kind);
    }
  }
  // Independent exact results: extrapolation is the convective Jacobian, a fixed free stream
  // has none.
  Block j;
  boundary_flux_jacobian(BoundaryKind::supersonic_outflow, data, u, n_out, gas, j);
  const Block a = convective_jacobian(u, n_out, gas);
  // Central differences of the exact flux with step 1e-5: ~1e-10 relative error.
  EXPECT_LT((j - a).cwiseAbs().maxCoeff(), 1e-8 * a.cwiseAbs().maxCoeff());
  boundary_flux_jacobian(BoundaryKind::supersonic_inflow, data, u, n_in, gas, j);
  EXPECT_EQ(j.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Boundary, OutflowPressureFollowsTheMassFlowTarget) {
  EXPECT_EQ(update_outflow_pressure(9e4, 20.0, 20.0, 0.5), 9e4);
  // Too much mass flow: raise the back pressure, by the relaxed relative excess (5 %).
  EXPECT_NEAR(update_outflow_pressure(9e4, 22.0, 20.0, 0.5), 9e4 * 1.05, 1e-9);
  EXPECT_LT(update_outflow_pressure(9e4, 18.0, 20.0, 0.5), 9e4);
  // Change limited to a factor of two.
  EXPECT_EQ(update_outflow_pressure(9e4, 200.0, 20.0, 1.0), 1.8e5);
  EXPECT_EQ(update_outflow_pressure(9e4, -50.0, 20.0, 1.0), 4.5e4);
  EXPECT_THROW((void)update_outflow_pressure(9e4, 20.0, 0.0, 0.5), std::runtime_error);
  EXPECT_THROW((void)update_outflow_pressure(9e4, 20.0, 20.0, 0.0), std::runtime_error);
  EXPECT_THROW((void)update_outflow_pressure(-1.0, 20.0, 20.0, 0.5), std::runtime_error);
  EXPECT_THROW((void)update_outflow_pressure(9e4, std::nan(""), 20.0, 0.5), std::runtime_error);
}

}  // namespace
}  // namespace vft::solver
