// The short-period mode identified from a pitch maneuver's time histories (alpha, q and the
// elevator), as flight test does it: the equation-error method, in its integral form. Over the
// chosen window the short-period equations about the window's start,
//   alpha_dot = Z_alpha d_alpha + Z_q d_q + Z_delta d_delta + b_alpha
//   q_dot     = M_alpha d_alpha + M_q d_q + M_delta d_delta + b_q
// (d_x = x - x(t_begin); the biases take up the rates at t_begin, gravity, thrust and the slow
// speed change), are integrated from t_begin and fitted by least squares to the measured
// d_alpha(t) and d_q(t): no sample is differentiated. The short period is the pair of
// eigenvalues of [[Z_alpha, Z_q], [M_alpha, M_q]]. The same estimator on two histories (a coupled
// CFD run and the fast simulation of the same maneuver, `vft compare`) compares their aircraft,
// not two methods.
#pragma once

#include <complex>
#include <span>
#include <string>

namespace vft::trim {

struct ShortPeriodIdentification {
  // Derivatives per second (alpha and delta in rad, q in rad/s).
  double z_alpha = 0, z_q = 0, z_delta = 0, m_alpha = 0, m_q = 0, m_delta = 0;
  std::complex<double> eigenvalue;  // the root with Im >= 0 (the larger real part if both real)
  bool oscillatory = false;
  double natural_frequency_rad_s = 0;  // sqrt(det A): |lambda| of a pair
  double damping_ratio = 0;            // -trace(A) / (2 sqrt(det A)); > 1 when the roots are real
  // Fit quality: RMS residual of each integrated equation over the RMS of the measured change of
  // alpha and of q in the window (0 = exact).
  double alpha_relative_rms = 0, q_relative_rms = 0;
  std::size_t samples = 0;
  std::string describe() const;  // one line
};

// Samples of time_s (strictly increasing), alpha_rad, q_rad_s and elevator_rad (equal lengths);
// the window [t_begin_s, t_end_s] must hold at least 12 samples and the input must move in it
// (a doublet), else std::invalid_argument saying which. det A <= 0 (a statically unstable
// airframe) also throws: there is no short-period frequency to give.
ShortPeriodIdentification identify_short_period(std::span<const double> time_s,
                                                std::span<const double> alpha_rad,
                                                std::span<const double> q_rad_s,
                                                std::span<const double> elevator_rad,
                                                double t_begin_s, double t_end_s);

}  // namespace vft::trim
