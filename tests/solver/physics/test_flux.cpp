#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "solver/physics/flux.hpp"
#include "solver/physics/gas.hpp"
#include "tests/solver/physics/physics_test_states.hpp"
#include "tests/solver/physics/state_expectations.hpp"

namespace vft::solver {
namespace {

constexpr FluxScheme schemes[] = {FluxScheme::roe, FluxScheme::hllc};

Vector3 negate(const Vector3& n) { return {-n[0], -n[1], -n[2]}; }

// Downstream state of a normal shock (Rankine-Hugoniot) in the shock's frame, for a flow
// along +x with Mach m1 > 1, plus a tangential velocity that crosses the shock unchanged.
Primitive behind_normal_shock(const Primitive& w1, const Gas& gas) {
  const double g = gas.gamma;
  const double m1 = w1.velocity[0] / sound_speed(w1, gas);
  const double m2 = m1 * m1;
  const double rho_ratio = (g + 1) * m2 / ((g - 1) * m2 + 2);
  const double p_ratio = 1 + 2 * g / (g + 1) * (m2 - 1);
  return Primitive{w1.rho * rho_ratio,
                   {w1.velocity[0] / rho_ratio, w1.velocity[1], w1.velocity[2]},
                   w1.pressure * p_ratio};
}

TEST(Flux, ConsistentWithThePhysicalFlux) {
  const Gas gas;
  for (FluxScheme scheme : schemes) {
    for (const Primitive& w : test::sample_states()) {
      for (const Vector3& n : test::sample_normals()) {
        const State f = numerical_flux(scheme, w, w, n, gas);
        // Equal states: every wave strength is exactly 0 (Roe) or the flux is that of a single
        // star state equal to U (HLLC); what is left is round-off in the sums, ~ 1e-15 of the
        // component's scale, 1e-13 allows for the speed-of-sound square roots.
        expect_states_close(f, physical_flux(w, n, gas), test::flux_scale(w, n), 1e-13,
                            "F(U, U, n) vs F(U).n");
        // The conservative form gives the same flux.
        expect_states_close(physical_flux(to_conservative(w, gas), n, gas),
                            physical_flux(w, n, gas), test::flux_scale(w, n), 1e-14,
                            "F(U).n from conservative vs primitive");
      }
    }
  }
}

TEST(Flux, ConservativeUnderReversalOfTheFace) {
  const Gas gas;
  const auto states = test::sample_states();
  for (FluxScheme scheme : schemes) {
    for (std::size_t a = 0; a < states.size(); ++a) {
      for (std::size_t b = 0; b < states.size(); ++b) {
        for (const Vector3& n : test::sample_normals()) {
          const State f_lr = numerical_flux(scheme, states[a], states[b], n, gas);
          const State f_rl = numerical_flux(scheme, states[b], states[a], negate(n), gas);
          State minus{};
          for (int k = 0; k < 5; ++k) minus[k] = -f_rl[k];
          // Both fluxes are the same arithmetic up to the order of additions: round-off only.
          expect_states_close(
              f_lr, minus,
              test::max_scale(test::flux_scale(states[a], n), test::flux_scale(states[b], n)),
              1e-13, "F(L, R, n) vs -F(R, L, -n)");
        }
      }
    }
  }
}

TEST(Flux, SupersonicFacesAreFullyUpwind) {
  const Gas gas;
  // Both states supersonic along +n: all waves go right, the flux is the left physical flux
  // (Roe: |A| = A; HLLC: S_L > 0).
  const Vector3 n{0.6, 0.3, -0.2};
  const Primitive left = test::air(2.2, {0.6, 0.3, -0.2}, 1.0, 9e4);
  const Primitive right = test::air(2.0, {0.7, 0.2, -0.1}, 0.8, 7e4);
  for (FluxScheme scheme : schemes) {
    // Roe's flux reaches F_L through cancellation of O(1) terms: round-off 1e-13 of the scale.
    expect_states_close(numerical_flux(scheme, left, right, n, gas), physical_flux(left, n, gas),
                        test::flux_scale(left, n), 1e-13, "supersonic upwind");
  }
}

TEST(Flux, RoeCapturesAStationaryContactExactly) {
  const Gas gas;
  // Density and tangential velocity jump, no normal velocity, equal pressure: a stationary
  // contact / shear layer. The flux is (0, p n, 0) on both sides; Roe's entropy and shear waves
  // have eigenvalue u.n = 0 (not entropy-fixed), so the default fix keeps this exact.
  const Vector3 n{0.0, 0.5, 0.0};
  const Primitive left{1.4, {30.0, 0.0, -5.0}, 8e4};
  const Primitive right{0.6, {-12.0, 0.0, 20.0}, 8e4};
  const State expected{0, 0, 8e4 * 0.5, 0, 0};
  for (FluxScheme scheme : schemes) {
    const State f = numerical_flux(scheme, left, right, n, gas);
    // Exact up to round-off of the acoustic wave strengths, which cancel: 1e-13 of the scale.
    expect_states_close(f, expected, test::flux_scale(left, n), 1e-13, "stationary contact");
  }
}

TEST(Flux, RoeCapturesAStationaryShockExactly) {
  const Gas gas;
  // In the shock's frame the Rankine-Hugoniot states have F(U_L) = F(U_R), and U_R - U_L is an
  // eigenvector of Roe's matrix with eigenvalue 0 (Roe's property A(U_R - U_L) = F_R - F_L), so
  // the dissipation vanishes without the entropy fix (which, applied to that zero acoustic
  // eigenvalue, would smear the shock over a cell: the reason it is a parameter).
  const Primitive left{1.1, {2.0 * std::sqrt(1.4 * 9e4 / 1.1), 40.0, -25.0}, 9e4};
  const Primitive right = behind_normal_shock(left, gas);
  const Vector3 n{0.8, 0, 0};
  const State scale = test::flux_scale(left, n);
  // Rankine-Hugoniot itself, from the closed-form ratios: round-off only.
  expect_states_close(physical_flux(left, n, gas), physical_flux(right, n, gas), scale, 1e-14,
                      "Rankine-Hugoniot");
  const State f = roe_flux(left, right, n, gas, 0.0);
  expect_states_close(f, physical_flux(left, n, gas), scale, 1e-13, "Roe, stationary shock");
  expect_states_close(f, physical_flux(right, n, gas), scale, 1e-13, "Roe, stationary shock");
}

TEST(Flux, HllcResolvesAnIsolatedContactExactly) {
  const Gas gas;
  // A contact moving at 35 m/s along n with a shear jump: its star states are U_L and U_R
  // themselves, so the flux is the upwind (left) physical flux.
  const Vector3 n{0.0, 0.0, 1.3};
  const Primitive left{1.3, {10.0, -4.0, 35.0}, 6e4};
  const Primitive right{0.5, {-30.0, 12.0, 35.0}, 6e4};
  const State f = hllc_flux(left, right, n, gas);
  // The star-state construction reproduces U_L up to round-off: 1e-13 of the scale.
  expect_states_close(f, physical_flux(left, n, gas), test::flux_scale(left, n), 1e-13,
                      "HLLC, moving contact");
  // Moving the other way, the right state is upwind.
  Primitive l2 = left;
  Primitive r2 = right;
  l2.velocity[2] = r2.velocity[2] = -35.0;
  expect_states_close(hllc_flux(l2, r2, n, gas), physical_flux(r2, n, gas), test::flux_scale(r2, n),
                      1e-13, "HLLC, contact moving left");
}

TEST(Flux, EntropyFixActsOnlyNearSonicPoints) {
  const Gas gas;
  const Vector3 n{1, 0, 0};
  // Subsonic (M 0.5): |u.n -+ c| = 0.5 c and 1.5 c, far beyond 0.05 (|u.n| + c): no change.
  const Primitive l_sub = test::air(0.50, {1, 0, 0});
  const Primitive r_sub = test::air(0.55, {1, 0.1, 0}, 1.1, 9.5e4);
  const State f_fix = roe_flux(l_sub, r_sub, n, gas, default_entropy_fix);
  const State f_raw = roe_flux(l_sub, r_sub, n, gas, 0.0);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(f_fix[k], f_raw[k]) << k;
  // A sonic expansion (M 0.98 -> 1.02): the u.n - c eigenvalue is ~0 and the fix adds
  // dissipation in the mass flux of at least rho * (delta / 2) * (wave strength) ~ 1e-4 of it.
  const Primitive l_son = test::air(0.98, {1, 0, 0}, 1.22, 1.02e5);
  const Primitive r_son = test::air(1.02, {1, 0, 0}, 1.18, 0.98e5);
  const State s_fix = roe_flux(l_son, r_son, n, gas, default_entropy_fix);
  const State s_raw = roe_flux(l_son, r_son, n, gas, 0.0);
  EXPECT_GT(std::fabs(s_fix[0] - s_raw[0]), 1e-4 * std::fabs(s_raw[0]));
}

// Central differences of F(U).n with step 1e-6 of each variable's scale.
Block fd_jacobian(const State& u, const Vector3& n, const Gas& gas) {
  const Primitive w = to_primitive(u, gas);
  const double m = w.rho * (std::sqrt(dot(w.velocity, w.velocity)) + sound_speed(w, gas));
  const double scale[5] = {u[0], m, m, m, u[4]};
  Block j;
  for (int k = 0; k < 5; ++k) {
    const double h = 1e-6 * scale[k];
    State p = u;
    State q = u;
    p[k] += h;
    q[k] -= h;
    const State fp = physical_flux(p, n, gas);
    const State fq = physical_flux(q, n, gas);
    for (int i = 0; i < 5; ++i) j(i, k) = (fp[i] - fq[i]) / (2 * h);
  }
  return j;
}

TEST(Flux, ConvectiveJacobianMatchesFiniteDifferences) {
  const Gas gas;
  for (const Primitive& w : test::sample_states()) {
    for (const Vector3& n : test::sample_normals()) {
      const State u = to_conservative(w, gas);
      const Block exact = convective_jacobian(u, n, gas);
      const Block fd = fd_jacobian(u, n, gas);
      // Central differences: truncation h^2 ~ 1e-12 relative, round-off eps/h ~ 1e-10 relative
      // to the column's flux scale; 1e-7 of the largest entry covers both with margin and still
      // catches any wrong term (which would be O(1) relative).
      const double tol = 1e-7 * exact.cwiseAbs().maxCoeff();
      EXPECT_LT((exact - fd).cwiseAbs().maxCoeff(), tol) << "M " << mach_number(w, gas);
    }
  }
}

TEST(Flux, SpectralRadiusIsTheLargestEigenvalue) {
  const Gas gas;
  for (const Primitive& w : test::sample_states()) {
    for (const Vector3& n : test::sample_normals()) {
      const State u = to_conservative(w, gas);
      const Block a = convective_jacobian(u, n, gas);
      // u.n + c|n| is an eigenvalue: A r = lambda r for the acoustic eigenvector
      // r = (1, u + c n/|n|, H + c u.n/|n|), to round-off of A's entries (~ H |n|) times |r|.
      const double area = std::sqrt(dot(n, n));
      const double c = sound_speed(w, gas);
      const double vn = dot(w.velocity, n) / area;
      const double lambda = spectral_radius(u, n, gas);
      Eigen::Matrix<double, 5, 1> r;
      r << 1, w.velocity[0] + c * n[0] / area, w.velocity[1] + c * n[1] / area,
          w.velocity[2] + c * n[2] / area, total_enthalpy(w, gas) + c * vn;
      const double sign = vn >= 0 ? 1.0 : -1.0;  // the largest |eigenvalue| is u.n + sign c|n|
      if (sign < 0) {
        r << 1, w.velocity[0] - c * n[0] / area, w.velocity[1] - c * n[1] / area,
            w.velocity[2] - c * n[2] / area, total_enthalpy(w, gas) - c * vn;
      }
      const double residual = (a * r - sign * lambda * r).cwiseAbs().maxCoeff();
      EXPECT_LT(residual, 1e-14 * a.cwiseAbs().maxCoeff() * r.cwiseAbs().maxCoeff());
      // And none is larger. The general eigen-solver on this non-normal matrix (entries ~ H|n|,
      // far above the eigenvalues ~ c|n|, with a threefold eigenvalue u.n) is accurate to about
      // sqrt(eps) relative only, hence 1e-7.
      const Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(a);
      const double largest = es.eigenvalues().cwiseAbs().maxCoeff();
      EXPECT_NEAR(lambda, largest, 1e-7 * largest);
    }
  }
}

TEST(Flux, ApproximateJacobiansHaveTheUpwindSigns) {
  const Gas gas;
  const auto states = test::sample_states();
  for (FluxScheme scheme : schemes) {
    for (std::size_t a = 0; a < states.size(); ++a) {
      for (std::size_t b = 0; b < states.size(); ++b) {
        for (const Vector3& n : test::sample_normals()) {
          const State ul = to_conservative(states[a], gas);
          const State ur = to_conservative(states[b], gas);
          Block dl;
          Block dr;
          flux_jacobians(scheme, ul, ur, n, gas, dl, dr);
          const double lambda = std::max(spectral_radius(ul, n, gas), spectral_radius(ur, n, gas));
          const Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> el(dl);
          const Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> er(dr);
          // Eigenvalues 0.5 (lambda_i(A) +- lambda) with |lambda_i| <= lambda: the sonic
          // extreme is exactly 0, so allow the eigen-solver's 1e-9 relative error.
          const double tol = 1e-9 * lambda + 1e-12;
          EXPECT_GE(el.eigenvalues().real().minCoeff(), -tol);
          EXPECT_LE(er.eigenvalues().real().maxCoeff(), tol);
          EXPECT_LT(el.eigenvalues().imag().cwiseAbs().maxCoeff(), tol);
        }
      }
    }
  }
}

TEST(Flux, ApproximateJacobiansSumToTheExactOneForEqualStates) {
  const Gas gas;
  for (const Primitive& w : test::sample_states()) {
    for (const Vector3& n : test::sample_normals()) {
      const State u = to_conservative(w, gas);
      Block dl;
      Block dr;
      flux_jacobians(FluxScheme::roe, u, u, n, gas, dl, dr);
      const Block a = convective_jacobian(u, n, gas);
      // The +- lambda I terms cancel exactly up to round-off of the diagonal (~ lambda eps).
      EXPECT_LT((dl + dr - a).cwiseAbs().maxCoeff(), 1e-13 * a.cwiseAbs().maxCoeff());
    }
  }
}

}  // namespace
}  // namespace vft::solver
