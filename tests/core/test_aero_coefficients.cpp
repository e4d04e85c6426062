// Moment-reference transfer and (non-)dimensionalization of aero coefficients.
#include <gtest/gtest.h>

#include "core/aero_coefficients.hpp"
#include "tests/support/tolerance.hpp"

namespace vft {
namespace {

// A handful of products and sums of O(1) numbers: round-off only.
constexpr testing::Tolerance kCoefficientRoundOff{1e-13, 1e-14};

ReferenceGeometry f16_like() { return {27.87, 9.144, 3.45, {0.2, -0.1, 0.05}}; }

TEST(AeroCoefficients, TransferThereAndBackIsTheIdentity) {
  const AeroCoefficients c{-0.03, 0.02, -0.8, 0.004, -0.05, 0.003, f16_like()};
  const Eigen::Vector3d other(-1.3, 0.4, 0.7);
  const auto there = transfer_moment_reference(c, other);
  const auto back = transfer_moment_reference(there, c.reference.moment_reference_m);
  EXPECT_CLOSE(back.Cl, c.Cl, kCoefficientRoundOff);
  EXPECT_CLOSE(back.Cm, c.Cm, kCoefficientRoundOff);
  EXPECT_CLOSE(back.Cn, c.Cn, kCoefficientRoundOff);
  EXPECT_EQ(back.CX, c.CX);
  EXPECT_EQ(back.CZ, c.CZ);
  EXPECT_EQ(back.reference.moment_reference_m, c.reference.moment_reference_m);
}

TEST(AeroCoefficients, PureLiftAheadOfTheNewPointGivesNoseUp) {
  // Lift CZ = -1 acting at the old reference, 1 m ahead of the new one (x forward):
  // M = r x F with r = (1, 0, 0) m, F = (0, 0, -1) qS gives M_y = +1 qS m (nose up), so
  // Cm = 1 / c about the new point; no roll or yaw.
  ReferenceGeometry ref{2.0, 4.0, 0.5, {1.0, 0.0, 0.0}};
  const AeroCoefficients c{0, 0, -1.0, 0, 0, 0, ref};
  const auto t = transfer_moment_reference(c, Eigen::Vector3d::Zero());
  EXPECT_CLOSE(t.Cm, 1.0 / 0.5, kCoefficientRoundOff);
  EXPECT_CLOSE(t.Cl, 0.0, kCoefficientRoundOff);
  EXPECT_CLOSE(t.Cn, 0.0, kCoefficientRoundOff);
}

TEST(AeroCoefficients, SideForceBehindTheCgGivesYawAndRoll) {
  // CY = +1 (to the right) acting 2 m aft (x = -2) and 0.5 m above (z = -0.5) the new point:
  // M = r x F = (-2, 0, -0.5) x (0, 1, 0) = (0.5, 0, -2): right roll 0.5 / b, nose left -2 / b.
  ReferenceGeometry ref{1.0, 10.0, 1.0, {-2.0, 0.0, -0.5}};
  const AeroCoefficients c{0, 1.0, 0, 0, 0, 0, ref};
  const auto t = transfer_moment_reference(c, Eigen::Vector3d::Zero());
  EXPECT_CLOSE(t.Cl, 0.05, kCoefficientRoundOff);
  EXPECT_CLOSE(t.Cn, -0.2, kCoefficientRoundOff);
  EXPECT_CLOSE(t.Cm, 0.0, kCoefficientRoundOff);
}

TEST(AeroCoefficients, DimensionalizeRoundTrip) {
  const AeroCoefficients c{-0.03, 0.02, -0.8, 0.004, -0.05, 0.003, f16_like()};
  const double q = 12345.0;
  const auto fm = dimensionalize(c, q);
  EXPECT_CLOSE(fm.force_N.z(), -0.8 * q * 27.87, kCoefficientRoundOff);
  EXPECT_CLOSE(fm.moment_Nm.y(), -0.05 * q * 27.87 * 3.45, kCoefficientRoundOff);
  EXPECT_CLOSE(fm.moment_Nm.x(), 0.004 * q * 27.87 * 9.144, kCoefficientRoundOff);
  const auto back = nondimensionalize(fm, q, c.reference);
  EXPECT_CLOSE(back.Cn, c.Cn, kCoefficientRoundOff);
  EXPECT_CLOSE(back.CY, c.CY, kCoefficientRoundOff);
}

}  // namespace
}  // namespace vft
