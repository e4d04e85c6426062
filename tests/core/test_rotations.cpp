#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "core/rotations.hpp"
#include "core/units.hpp"

namespace vft {
namespace {

using units::to_rad;

// Round-off tolerances. Matrix entries are O(1) and a few flops deep: errors are a few eps
// (2.2e-16), so 1e-14 leaves ~50x margin. Angles from atan2 are amplified by 1/cos(theta), up to
// ~60 at the |theta| = 89 deg of the grid, hence the looser angle tolerance (the brief's 1e-12).
constexpr double kMatrixTol = 1e-14;
constexpr double kRotationAngleTol = 1e-12;
// Central differences with step h: truncation h^2/6 |f'''| ~ 2e-11 for the O(1 rad/s) rates used,
// round-off eps |f| / h ~ 1e-10 for O(1) angles; 1e-8 leaves ~100x margin over both.
constexpr double kRotationFdStep = 1e-5;
constexpr double kRotationFdTol = 1e-8;

double angle_diff(double a, double b) { return std::remainder(a - b, 2.0 * units::pi); }

// Grid in degrees, including negative angles, +-180 and values just short of it.
const std::vector<double> kRollYawDeg = {-180.0, -179.999, -179.0, -135.0,  -90.0,
                                         -45.0,  -10.0,    0.0,    10.0,    45.0,
                                         90.0,   135.0,    179.0,  179.999, 180.0};
const std::vector<double> kPitchDeg = {-89.0, -60.0, -30.0, -5.0, 0.0, 5.0, 30.0, 60.0, 89.0};

std::vector<EulerAngles> euler_grid() {
  std::vector<EulerAngles> g;
  for (double phi : kRollYawDeg)
    for (double theta : kPitchDeg)
      for (double psi : kRollYawDeg) g.push_back({to_rad(phi), to_rad(theta), to_rad(psi)});
  return g;
}

void expect_same_angles(const EulerAngles& a, const EulerAngles& b) {
  EXPECT_NEAR(angle_diff(a.phi, b.phi), 0.0, kRotationAngleTol);
  EXPECT_NEAR(a.theta, b.theta, kRotationAngleTol);
  EXPECT_NEAR(angle_diff(a.psi, b.psi), 0.0, kRotationAngleTol);
}

// A quaternion and its negative are the same rotation; compare on the sign that aligns them.
void expect_same_rotation(const Quaternion& a, const Quaternion& b, double tol) {
  const double s = a.vector().dot(b.vector()) < 0.0 ? -1.0 : 1.0;
  EXPECT_LT((a.vector() - s * b.vector()).norm(), tol);
}

TEST(EulerRotation, DcmRoundTripOverGrid) {
  for (const EulerAngles& e : euler_grid()) {
    const EulerAngles back = euler_from_dcm(dcm_from_euler(e));
    expect_same_angles(e, back);
    EXPECT_GT(back.phi, -units::pi);
    EXPECT_LE(back.phi, units::pi);
    EXPECT_GT(back.psi, -units::pi);
    EXPECT_LE(back.psi, units::pi);
  }
}

TEST(EulerRotation, DcmIsOrthonormalWithUnitDeterminant) {
  for (const EulerAngles& e : euler_grid()) {
    const Eigen::Matrix3d B = dcm_from_euler(e);
    EXPECT_LT((B * B.transpose() - Eigen::Matrix3d::Identity()).norm(), kMatrixTol);
    EXPECT_NEAR(B.determinant(), 1.0, kMatrixTol);
  }
}

TEST(EulerRotation, QuaternionRoundTripOverGrid) {
  for (const EulerAngles& e : euler_grid()) {
    const Quaternion q = quaternion_from_euler(e);
    EXPECT_NEAR(q.norm(), 1.0, kMatrixTol);
    EXPECT_GE(q.q0, 0.0);
    expect_same_angles(e, euler_from_quaternion(q));
  }
}

TEST(QuaternionRotation, DcmRoundTripsOverGrid) {
  for (const EulerAngles& e : euler_grid()) {
    const Eigen::Matrix3d B = dcm_from_euler(e);
    const Quaternion q = quaternion_from_dcm(B);
    EXPECT_GE(q.q0, 0.0);
    EXPECT_NEAR(q.norm(), 1.0, kMatrixTol);
    EXPECT_LT((dcm_from_quaternion(q) - B).norm(), kMatrixTol);
    // Both conversions return the canonical sign, so the components agree directly where q0 is
    // not at round-off level (there, q and -q are equally canonical).
    const Quaternion qe = quaternion_from_euler(e);
    if (qe.q0 > 1e-6) {
      EXPECT_LT((q.vector() - qe.vector()).norm(), kMatrixTol);
    } else {
      expect_same_rotation(q, qe, kMatrixTol);
    }
  }
}

TEST(QuaternionRotation, ShepperdBranchesOnRandomAndHalfTurnRotations) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Quaternion> qs;
  for (int i = 0; i < 2000; ++i) qs.push_back(normalized({n01(rng), n01(rng), n01(rng), n01(rng)}));
  // Half turns (q0 = 0) about each axis and a skew axis: trace = -1, the q0 branch is unusable.
  qs.push_back({0, 1, 0, 0});
  qs.push_back({0, 0, 1, 0});
  qs.push_back({0, 0, 0, 1});
  qs.push_back(normalized({0, 1, -2, 3}));
  for (const Quaternion& q : qs) {
    const Eigen::Matrix3d B = dcm_from_quaternion(q);
    EXPECT_LT((B * B.transpose() - Eigen::Matrix3d::Identity()).norm(), kMatrixTol);
    EXPECT_NEAR(B.determinant(), 1.0, kMatrixTol);
    const Quaternion back = quaternion_from_dcm(B);
    EXPECT_GE(back.q0, 0.0);
    expect_same_rotation(q, back, kMatrixTol);
  }
}

TEST(QuaternionRotation, DcmOfNonUnitQuaternionIsStillARotation) {
  const Quaternion q = normalized({0.3, -0.2, 0.9, 0.1});
  const Eigen::Matrix3d B = dcm_from_quaternion(q);
  EXPECT_LT((dcm_from_quaternion(1.001 * q) - B).norm(), kMatrixTol);
  EXPECT_EQ(normalized({0, 0, 0, 0}).q0, 1.0);
}

TEST(QuaternionRotation, MatchesEigenConvention) {
  // The documented relation: Eigen's active rotation of the same components is B^T (body -> NED).
  const Quaternion q = quaternion_from_euler({to_rad(20), to_rad(-35), to_rad(110)});
  const Eigen::Matrix3d R = Eigen::Quaterniond(q.q0, q.q1, q.q2, q.q3).toRotationMatrix();
  EXPECT_LT((R - dcm_from_quaternion(q).transpose()).norm(), kMatrixTol);
}

// Hand-computed cases, B = R1(phi) R2(theta) R3(psi), v_B = B v_NED.
TEST(EulerRotation, HandComputedCases) {
  const Eigen::Vector3d north(1, 0, 0), east(0, 1, 0), down(0, 0, 1);
  // Yaw 90 deg: the nose points east, so east is body +x and north is on the left, body -y.
  const Eigen::Matrix3d Y = dcm_from_euler({0, 0, to_rad(90)});
  EXPECT_LT((Y * north - Eigen::Vector3d(0, -1, 0)).norm(), kMatrixTol);
  EXPECT_LT((Y * east - Eigen::Vector3d(1, 0, 0)).norm(), kMatrixTol);
  EXPECT_LT((Y * down - down).norm(), kMatrixTol);
  // Pitch 90 deg (nose up): down is behind the aircraft, body -x; north is under the belly, +z.
  const Eigen::Matrix3d P = dcm_from_euler({0, to_rad(90), 0});
  EXPECT_LT((P * down - Eigen::Vector3d(-1, 0, 0)).norm(), kMatrixTol);
  EXPECT_LT((P * north - Eigen::Vector3d(0, 0, 1)).norm(), kMatrixTol);
  // Roll 90 deg (right wing down): down is along the right wing, +y; the belly faces west, so
  // east is body -z.
  const Eigen::Matrix3d R = dcm_from_euler({to_rad(90), 0, 0});
  EXPECT_LT((R * down - Eigen::Vector3d(0, 1, 0)).norm(), kMatrixTol);
  EXPECT_LT((R * east - Eigen::Vector3d(0, 0, -1)).norm(), kMatrixTol);
  // Gravity in body axes at any attitude: g_B = g (-sin theta, sin phi cos theta, cos phi cos t).
  const double phi = to_rad(25), theta = to_rad(-12);
  const Eigen::Vector3d g_B = dcm_from_euler({phi, theta, to_rad(-70)}) * down;
  EXPECT_LT((g_B - Eigen::Vector3d(-std::sin(theta), std::sin(phi) * std::cos(theta),
                                   std::cos(phi) * std::cos(theta)))
                .norm(),
            kMatrixTol);
  // Yaw 90 deg as a quaternion: a quarter turn about z_NED, (cos 45, 0, 0, sin 45).
  const Quaternion qy = quaternion_from_euler({0, 0, to_rad(90)});
  const double h = std::sqrt(0.5);
  EXPECT_LT((qy.vector() - Eigen::Vector4d(h, 0, 0, h)).norm(), kMatrixTol);
  EXPECT_LT((dcm_from_quaternion(qy) - Y).norm(), kMatrixTol);
}

TEST(EulerRotation, GimbalLockReproducesDcm) {
  for (double theta_deg : {90.0, -90.0}) {
    for (double phi : kRollYawDeg) {
      for (double psi : kRollYawDeg) {
        const EulerAngles e{to_rad(phi), to_rad(theta_deg), to_rad(psi)};
        const Eigen::Matrix3d B = dcm_from_euler(e);
        const EulerAngles back = euler_from_dcm(B);
        EXPECT_LT((dcm_from_euler(back) - B).norm(), kMatrixTol);
        EXPECT_LT((dcm_from_euler(euler_from_quaternion(quaternion_from_euler(e))) - B).norm(),
                  kMatrixTol);
        // Documented choice: psi = 0, the rotation about the vertical goes into phi.
        EXPECT_EQ(back.psi, 0.0);
        const double expected_phi = theta_deg > 0 ? e.phi - e.psi : e.phi + e.psi;
        EXPECT_NEAR(angle_diff(back.phi, expected_phi), 0.0, kRotationAngleTol);
        EXPECT_NEAR(back.theta, e.theta, kRotationAngleTol);
      }
    }
  }
}

TEST(EulerRotation, NearGimbalLockReproducesDcm) {
  // phi and psi are individually ill conditioned here; the DCM they give must still be exact.
  // The DCM from a quaternion (what a 6-DoF integrator holds) carries independent round-off in
  // each element, so the textbook phi = atan2(B23, B33) would be off by ~eps / cos(theta): a DCM
  // error of ~3e-5 at cos(theta) = 1e-12. The combination form stays at round-off.
  for (double offset : {1e-15, 1e-13, 1e-12, 1e-9, 1e-6, 1e-3}) {
    for (double sign : {1.0, -1.0}) {
      const EulerAngles e{to_rad(37), sign * (units::pi / 2 - offset), to_rad(-123)};
      for (const Eigen::Matrix3d& B :
           {Eigen::Matrix3d(dcm_from_euler(e)), dcm_from_quaternion(quaternion_from_euler(e))}) {
        EXPECT_LT((dcm_from_euler(euler_from_dcm(B)) - B).norm(), kMatrixTol) << offset;
      }
    }
  }
}

// Exact frame rotation over dt at constant body rate: Bdot = -[omega x] B, so
// B(t + dt) = exp(-[omega x] dt) B(t).
Eigen::Matrix3d propagate(const Eigen::Matrix3d& B, const Eigen::Vector3d& omega, double dt) {
  const double rate = omega.norm();
  if (rate == 0.0) return B;
  return Eigen::AngleAxisd(-rate * dt, omega / rate).toRotationMatrix() * B;
}

Eigen::Vector3d body_rate(double t) {
  return {0.8 * std::sin(t), 0.5 + 0.3 * std::cos(2.0 * t), -0.4 + 0.2 * t};
}

TEST(EulerRotation, RateMatrixMatchesFiniteDifferenceAlongTrajectory) {
  // Integrate a manoeuvre with small exact steps; at points along it, difference the Euler angles
  // over +-h under the local body rate and compare with E(Phi) omega.
  Eigen::Matrix3d B = dcm_from_euler({to_rad(10), to_rad(5), to_rad(-30)});
  const double dt = 1e-3;
  int checked = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * dt;
    const Eigen::Vector3d omega = body_rate(t);
    if (i % 200 == 0) {
      const EulerAngles e = euler_from_dcm(B);
      ASSERT_LT(std::abs(e.theta), to_rad(70));  // keep E well conditioned
      const EulerAngles ep = euler_from_dcm(propagate(B, omega, kRotationFdStep));
      const EulerAngles em = euler_from_dcm(propagate(B, omega, -kRotationFdStep));
      Eigen::Vector3d fd;
      fd << angle_diff(ep.phi, em.phi), ep.theta - em.theta, angle_diff(ep.psi, em.psi);
      fd /= 2.0 * kRotationFdStep;
      EXPECT_LT((fd - euler_rate_matrix(e) * omega).norm(), kRotationFdTol) << "t = " << t;
      ++checked;
    }
    B = propagate(B, omega, dt);
  }
  EXPECT_EQ(checked, 11);
}

TEST(QuaternionRotation, DerivativeMatchesFiniteDifference) {
  Eigen::Matrix3d B = dcm_from_euler({to_rad(-40), to_rad(25), to_rad(150)});
  const double dt = 1e-3;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * dt;
    const Eigen::Vector3d omega = body_rate(t);
    if (i % 250 == 0) {
      const Quaternion q = quaternion_from_dcm(B);
      const Quaternion qp = quaternion_from_dcm(propagate(B, omega, kRotationFdStep));
      const Quaternion qm = quaternion_from_dcm(propagate(B, omega, -kRotationFdStep));
      ASSERT_GT(q.q0, 0.1);  // away from the sign flip of the canonical form
      const Eigen::Vector4d fd = (qp.vector() - qm.vector()) / (2.0 * kRotationFdStep);
      const Quaternion qdot = quaternion_derivative(q, omega);
      EXPECT_LT((fd - qdot.vector()).norm(), kRotationFdTol) << "t = " << t;
      // The derivative is tangent to the unit sphere: |q| is preserved.
      EXPECT_NEAR(q.vector().dot(qdot.vector()), 0.0, kMatrixTol);
    }
    B = propagate(B, omega, dt);
  }
}

}  // namespace
}  // namespace vft
