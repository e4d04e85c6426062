// trim/short_period_identification: the equation-error estimate on histories of a linear
// short-period model whose derivatives are known (verification), and its refusals.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "trim/short_period_identification.hpp"

namespace vft::trim {
namespace {

struct Linear {
  double za, zq, zd, ma, mq, md, ba, bq;
};

struct History {
  std::vector<double> t, alpha, q, elevator;
};

// x' = A x + B delta + b, with delta a first-order lag (20 rad/s, the F-16 elevator actuator's)
// of a doublet command of `amplitude` starting at 0.5 s, 0.4 s each way; RK4 at 1e-4 s, sampled
// every `sample_s` from t = 0 (the trim, x = 0) to `duration_s`.
History simulate(const Linear& m, double amplitude, double sample_s, double duration_s) {
  const auto command = [amplitude](double t) {
    if (t >= 0.5 && t < 0.9) return amplitude;
    if (t >= 0.9 && t < 1.3) return -amplitude;
    return 0.0;
  };
  const auto rate = [&](double t, const std::array<double, 3>& x) {
    return std::array<double, 3>{m.za * x[0] + m.zq * x[1] + m.zd * x[2] + m.ba,
                                 m.ma * x[0] + m.mq * x[1] + m.md * x[2] + m.bq,
                                 20.0 * (command(t) - x[2])};
  };
  History h;
  std::array<double, 3> x{0, 0, 0};
  const double dt = 1e-4;
  const int per_sample = static_cast<int>(std::lround(sample_s / dt));
  const int samples = static_cast<int>(std::lround(duration_s / sample_s));
  for (int s = 0; s <= samples; ++s) {
    const double t = s * sample_s;
    h.t.push_back(t);
    h.alpha.push_back(x[0] + 0.04);  // a trim alpha and elevator: the fit works about them
    h.q.push_back(x[1]);
    h.elevator.push_back(x[2] - 0.03);
    for (int k = 0; k < per_sample; ++k) {
      const double tk = t + k * dt;
      const auto add = [](const std::array<double, 3>& a, const std::array<double, 3>& b,
                          double f) {
        return std::array<double, 3>{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2]};
      };
      const auto k1 = rate(tk, x);
      const auto k2 = rate(tk + dt / 2, add(x, k1, dt / 2));
      const auto k3 = rate(tk + dt / 2, add(x, k2, dt / 2));
      const auto k4 = rate(tk + dt, add(x, k3, dt));
      for (int i = 0; i < 3; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
  }
  return h;
}

// About the generic fighter at M 0.6 (docs/validation.md): omega_n^2 = Z_a M_q - Z_q M_a = 14.4,
// 2 zeta omega_n = 4.2: omega_n 3.80 rad/s, zeta 0.553.
constexpr Linear kFighter{-1.08, 1.0, -0.12, -10.5, -3.12, -14.0, 0.0, 0.0};

TEST(ShortPeriodIdentification, RecoversTheDerivativesOfALinearModel) {
  const History h = simulate(kFighter, 0.035, 0.01, 3.0);
  const auto r = identify_short_period(h.t, h.alpha, h.q, h.elevator, 0.0, 3.0);
  std::printf("%s\n", r.describe().c_str());
  const double w = std::sqrt(kFighter.za * kFighter.mq - kFighter.zq * kFighter.ma);
  const double zeta = -(kFighter.za + kFighter.mq) / (2 * w);
  // The integrals of the samples (trapezoidal rule, 0.01 s apart) are second-order accurate and
  // the regression passes their error to the derivatives: 1.5e-3 relative at most here (M_q),
  // 5e-4 on the frequency, 7e-4 on the damping ratio. 2e-3 bounds them; a wrong sign, a missing
  // bias or an off-by-one row is far outside. The order itself is checked below.
  const auto near = [](double value, double expected, double relative) {
    EXPECT_NEAR(value, expected, relative * std::abs(expected));
  };
  near(r.z_alpha, kFighter.za, 2e-3);
  near(r.z_q, kFighter.zq, 2e-3);
  near(r.m_alpha, kFighter.ma, 2e-3);
  near(r.m_q, kFighter.mq, 2e-3);
  near(r.m_delta, kFighter.md, 2e-3);
  near(r.natural_frequency_rad_s, w, 2e-3);
  near(r.damping_ratio, zeta, 2e-3);
  EXPECT_TRUE(r.oscillatory);
  near(r.eigenvalue.real(), -zeta * w, 2e-3);
  near(r.eigenvalue.imag(), w * std::sqrt(1 - zeta * zeta), 2e-3);
  EXPECT_LT(r.q_relative_rms, 2e-3);
  // Observed order of the M_q error over samples 0.02, 0.01, 0.005 s apart: 2 (the trapezoidal
  // rule's); measured 2.00 and 2.00. 1.8-2.2 allows the ratio's round-off-free wobble.
  std::vector<double> errors;
  for (double h_s : {0.02, 0.01, 0.005}) {
    const History g = simulate(kFighter, 0.035, h_s, 3.0);
    errors.push_back(
        std::abs(identify_short_period(g.t, g.alpha, g.q, g.elevator, 0.0, 3.0).m_q - kFighter.mq));
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    std::printf("observed order of M_q, h %g -> %g s: %.3f\n", 0.02 / std::pow(2, i),
                0.01 / std::pow(2, i), order);
    EXPECT_GT(order, 1.8);
    EXPECT_LT(order, 2.2);
  }
  EXPECT_EQ(r.samples, 301u);
}

TEST(ShortPeriodIdentification, BiasesTakeUpConstantForcesAndTheWindowIsHonoured) {
  Linear m = kFighter;
  m.ba = 0.002;  // e.g. gravity's share of alpha_dot as the path bends
  m.bq = -0.01;
  const History h = simulate(m, 0.035, 0.01, 3.0);
  // From the doublet's start on: a window that does not begin at the trim.
  const auto r = identify_short_period(h.t, h.alpha, h.q, h.elevator, 0.6, 3.0);
  const double w = std::sqrt(m.za * m.mq - m.zq * m.ma);
  EXPECT_NEAR(r.natural_frequency_rad_s, w, 1e-3 * w);
  EXPECT_NEAR(r.damping_ratio, -(m.za + m.mq) / (2 * w), 1e-3);
  EXPECT_EQ(r.samples, 241u);  // 0.60, 0.61, ..., 3.00
}

TEST(ShortPeriodIdentification, RefusesWhatCannotBeIdentified) {
  const History h = simulate(kFighter, 0.035, 0.01, 3.0);
  const auto message = [&](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] {
              identify_short_period(h.t, h.alpha, h.q, h.elevator, 2.0, 2.05);
            }).find("holds 6 samples, expected >= 12"),
            std::string::npos);
  // Before the doublet the elevator stays at its trim.
  EXPECT_NE(message([&] {
              identify_short_period(h.t, h.alpha, h.q, h.elevator, 0.0, 0.45);
            }).find("the elevator does not move"),
            std::string::npos);
  std::vector<double> short_q(h.q.begin(), h.q.end() - 1);
  EXPECT_NE(message([&] {
              identify_short_period(h.t, h.alpha, short_q, h.elevator, 0, 3);
            }).find("same number of samples"),
            std::string::npos);
  Linear unstable = kFighter;
  unstable.ma = +10.5;  // nose-up moment with alpha: det < 0
  const History u = simulate(unstable, 0.002, 0.01, 2.0);
  EXPECT_NE(message([&] {
              identify_short_period(u.t, u.alpha, u.q, u.elevator, 0, 2);
            }).find("statically unstable"),
            std::string::npos);
}

}  // namespace
}  // namespace vft::trim
