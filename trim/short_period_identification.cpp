#include "trim/short_period_identification.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <stdexcept>

namespace vft::trim {

std::string ShortPeriodIdentification::describe() const {
  return fmt::format(
      "short period {:.4f} rad/s, damping ratio {:.4f} ({}; Z_alpha {:+.4f}, Z_q {:+.4f}, "
      "M_alpha {:+.4f}, M_q {:+.4f}, M_delta {:+.4f} /s; residual {:.2g} / {:.2g} of d_alpha / "
      "d_q, "
      "{} samples)",
      natural_frequency_rad_s, damping_ratio, oscillatory ? "oscillatory" : "two real roots",
      z_alpha, z_q, m_alpha, m_q, m_delta, alpha_relative_rms, q_relative_rms, samples);
}

ShortPeriodIdentification identify_short_period(std::span<const double> time_s,
                                                std::span<const double> alpha_rad,
                                                std::span<const double> q_rad_s,
                                                std::span<const double> elevator_rad,
                                                double t_begin_s, double t_end_s) {
  const std::size_t n = time_s.size();
  if (alpha_rad.size() != n || q_rad_s.size() != n || elevator_rad.size() != n) {
    throw std::invalid_argument(
        "short-period identification: time, alpha, q and elevator "
        "must have the same number of samples");
  }
  for (std::size_t k = 1; k < n; ++k) {
    if (!(time_s[k] > time_s[k - 1])) {
      throw std::invalid_argument(
          fmt::format("short-period identification: time must increase (sample {}: {} after {})", k,
                      time_s[k], time_s[k - 1]));
    }
  }
  std::size_t lo = 0;
  while (lo < n && time_s[lo] < t_begin_s) ++lo;
  std::size_t hi = lo;
  while (hi + 1 < n && time_s[hi + 1] <= t_end_s) ++hi;
  // 12: four parameters per equation, three times over, so that the residual means something.
  if (lo >= n || hi - lo + 1 < 12) {
    throw std::invalid_argument(fmt::format(
        "short-period identification: the window [{}, {}] s holds {} samples, expected >= 12",
        t_begin_s, t_end_s, lo >= n ? 0 : hi - lo + 1));
  }
  const std::size_t m = hi - lo + 1;
  // The equations integrated from the window's start (trapezoidal rule), so that no sample is
  // differentiated: x(t_k) - x(t_lo) = integral of the right-hand side. Differences of samples
  // amplify a CFD run's step-to-step noise and carry O(h) errors at the input's corners (the
  // actuator's rate jumps there); the integrals' error is O(h^2) everywhere.
  Eigen::MatrixXd x(static_cast<Eigen::Index>(m), 4);
  Eigen::VectorXd ya(static_cast<Eigen::Index>(m)), yq(static_cast<Eigen::Index>(m));
  double input_range = 0;
  std::array<double, 3> integral{0, 0, 0}, previous{0, 0, 0};
  for (std::size_t k = lo; k <= hi; ++k) {
    const auto i = static_cast<Eigen::Index>(k - lo);
    const std::array<double, 3> d{alpha_rad[k] - alpha_rad[lo], q_rad_s[k] - q_rad_s[lo],
                                  elevator_rad[k] - elevator_rad[lo]};
    if (k > lo) {
      const double h = time_s[k] - time_s[k - 1];
      for (int j = 0; j < 3; ++j) integral[j] += 0.5 * h * (d[j] + previous[j]);
    }
    previous = d;
    x(i, 0) = integral[0];
    x(i, 1) = integral[1];
    x(i, 2) = integral[2];
    x(i, 3) = time_s[k] - time_s[lo];
    input_range = std::max(input_range, std::abs(d[2]));
    ya(i) = d[0];
    yq(i) = d[1];
  }
  // 1e-6 rad (6e-5 deg): below it the input is round-off, and the regression has no input.
  if (input_range < 1e-6) {
    throw std::invalid_argument(
        "short-period identification: the elevator does not move in the window (expected a "
        "doublet or another pitch input)");
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < 4) {
    throw std::invalid_argument(
        "short-period identification: alpha, q and the elevator are linearly dependent in the "
        "window (no independent pitch motion to identify)");
  }
  const Eigen::VectorXd ca = qr.solve(ya), cq = qr.solve(yq);
  ShortPeriodIdentification r;
  r.samples = m;
  r.z_alpha = ca(0);
  r.z_q = ca(1);
  r.z_delta = ca(2);
  r.m_alpha = cq(0);
  r.m_q = cq(1);
  r.m_delta = cq(2);
  const auto relative = [](const Eigen::VectorXd& residual, const Eigen::VectorXd& y) {
    const double ny = y.norm();
    return ny > 0 ? residual.norm() / ny : 0.0;
  };
  r.alpha_relative_rms = relative(x * ca - ya, ya);
  r.q_relative_rms = relative(x * cq - yq, yq);
  const double trace = r.z_alpha + r.m_q;
  const double det = r.z_alpha * r.m_q - r.z_q * r.m_alpha;
  if (!(det > 0)) {
    throw std::invalid_argument(fmt::format(
        "short-period identification: det [[Z_alpha, Z_q], [M_alpha, M_q]] = {:.4g} <= 0 (a "
        "statically unstable airframe, or data that do not determine it): no short-period "
        "frequency",
        det));
  }
  r.natural_frequency_rad_s = std::sqrt(det);
  r.damping_ratio = -trace / (2.0 * r.natural_frequency_rad_s);
  const double disc = trace * trace / 4.0 - det;
  r.oscillatory = disc < 0;
  r.eigenvalue = r.oscillatory ? std::complex<double>(trace / 2.0, std::sqrt(-disc))
                               : std::complex<double>(trace / 2.0 + std::sqrt(disc), 0.0);
  return r;
}

}  // namespace vft::trim
