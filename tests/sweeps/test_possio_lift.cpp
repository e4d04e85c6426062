// Checks of the linear references of the pitching validation (possio_lift.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "possio_lift.hpp"

namespace vft::sweeps::testing {
namespace {

TEST(PossioLift, IncompressibleLimitIsTheodorsen) {
  // The collocation solves the same linear problem as Theodorsen's closed form; 16 Glauert terms
  // resolve its smooth solution to round-off of the quadratures (measured 1e-6).
  for (const double k : {0.05, 0.1, 0.5}) {
    for (const double a : {-0.5, 0.0}) {
      const auto p = possio_lift(k, 0.0, a);
      const auto t = theodorsen_lift(k, a);
      EXPECT_NEAR(std::abs(p - t), 0.0, 1e-4 * std::abs(t)) << "k " << k << " a " << a;
    }
  }
}

TEST(PossioLift, QuasiSteadyLimitIsPrandtlGlauert) {
  // k -> 0: 2 pi / beta; at k = 0.001 the lift deficiency is still 0.2 % (Theodorsen's
  // |C(0.001)| = 0.998: the k ln k term), so the bound is 0.5 %.
  const double beta = std::sqrt(1.0 - 0.5 * 0.5);
  EXPECT_NEAR(std::abs(possio_lift(0.001, 0.5, -0.5)) / (2.0 * std::numbers::pi / beta), 1.0, 5e-3);
}

TEST(PossioLift, ConvergedInTheNumberOfTerms) {
  const auto a = possio_lift(0.1, 0.2, -0.5, 16);
  const auto b = possio_lift(0.1, 0.2, -0.5, 24);
  EXPECT_NEAR(std::abs(a - b), 0.0, 1e-5 * std::abs(b));
  // M 0.2, k 0.1 about the quarter chord: |CL|/alpha 5.396, phase -3.23 deg (Theodorsen / beta:
  // 5.435, -2.65 deg): compressibility adds 0.6 deg of lag at this point.
  EXPECT_NEAR(std::abs(b), 5.396, 0.002);
  EXPECT_NEAR(std::arg(b) * 180.0 / std::numbers::pi, -3.23, 0.01);
}

}  // namespace
}  // namespace vft::sweeps::testing
