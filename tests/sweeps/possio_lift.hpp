// Linear compressible (Possio) and incompressible (Theodorsen) lift of a flat plate pitching
// harmonically in subsonic flow: the references of the forced-oscillation validation
// (tests/sweeps/validation/test_pitching_naca0012.cpp).
//
// Possio: the acceleration potential (the pressure) of the linearized Euler equations satisfies
// (ik + d/dx)^2 P M^2 = P_xx + P_yy (lengths in half chords b, k = omega b / V, time factor
// e^(i omega t)); P = Q e^(i mu x), mu = k M^2 / beta^2, turns it into the Helmholtz equation
// Q_XX + Q_yy + kappa^2 Q = 0 in X = x / beta, kappa = k M / beta, whose outgoing Green's function
// is (i/4) H0^(2)(kappa r). The plate carries a pressure-doublet sheet of strength dP(x) (lower
// minus upper over rho V^2); the y-momentum equation (ik + d/dx) v = -P_y integrated from far
// upstream gives the upwash
//   v(x) / V = integral over the plate of dP(xi) K(x - xi) dxi,
//   K(x0) = -e^(-i k x0) FP integral from -inf to x0 of e^(i (k + mu) u) (i kappa / 4)
//           H1^(2)(kappa |u| / beta) / |u| du,
// the finite part taken at u = 0 (Hadamard; it makes K ~ -beta / (2 pi x0), a Cauchy kernel).
// The 1/u^2 part is integrated in closed form with the sine and cosine integrals, the rest
// (logarithmic at 0, decaying as |u|^-3/2) by Gauss-Legendre quadrature to 4,000 half chords
// upstream. dP is expanded in the Glauert series a0 cot(theta/2) + sum a_n sin(n theta),
// x = -cos(theta) (the Kutta condition holds term by term), collocated at N Chebyshev points
// against the plate's upwash for pitch about x = a: v / V = -alpha (1 + i k (x - a)); the Cauchy
// part of each basis function is integrated exactly (Glauert's integrals), the remainder with
// graded Gauss-Legendre quadrature split at the collocation point. CL / alpha = pi a0 + pi a1 / 2.
// Checks (tests/sweeps/test_possio_lift.cpp): at M = 0 it is Theodorsen's function to 1e-6, for
// k -> 0 it tends to 2 pi / beta, and it does not change from N = 16 to N = 24.
#pragma once

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace vft::sweeps::testing {

// Theodorsen: CL / alpha = pi (i k + a k^2) + 2 pi C(k) (1 + i k (1/2 - a)), pivot at x = a half
// chords from mid-chord (a = -1/2: the quarter chord), C(k) = H1(k) / (H1(k) + i H0(k)).
inline std::complex<double> theodorsen_lift(double k, double a) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  const std::complex<double> h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  const std::complex<double> c = h1 / (h1 + i * h0);
  return std::numbers::pi * (i * k + a * k * k) +
         2.0 * std::numbers::pi * c * (1.0 + i * k * (0.5 - a));
}

namespace possio_detail {

using complex = std::complex<double>;
constexpr double kEulerGamma = 0.57721566490153286;

inline void gauss_legendre_01(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(static_cast<std::size_t>(n));
  w.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p1 = 1.0, p2 = 0.0;
      for (int j = 1; j <= n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
      }
      dp = n * (z * p1 - p2) / (z * z - 1.0);
      const double z1 = z;
      z = z1 - p1 / dp;
      if (std::abs(z - z1) < 1e-15) break;
    }
    x[static_cast<std::size_t>(i)] = 0.5 * (1.0 - z);
    w[static_cast<std::size_t>(i)] = 1.0 / ((1.0 - z * z) * dp * dp);
  }
}

// Series, for the small arguments used here (|z| < 8).
inline double sine_integral(double z) {
  double s = 0.0, t = z;
  for (int n = 0; n < 60; ++n) {
    s += t / (2 * n + 1);
    t *= -z * z / ((2.0 * n + 2.0) * (2.0 * n + 3.0));
  }
  return s;
}
inline double cosine_integral(double z) {
  double s = kEulerGamma + std::log(z), t = -z * z / 2.0;
  for (int n = 1; n < 60; ++n) {
    s += t / (2 * n);
    t *= -z * z / ((2.0 * n + 1.0) * (2.0 * n + 2.0));
  }
  return s;
}

struct Kernel {
  double k, beta, kappa, nu;
  std::vector<double> gx, gw;
  complex upstream;  // the regular part's integral from -inf to 0

  Kernel(double k_, double mach) : k(k_), beta(std::sqrt(1.0 - mach * mach)) {
    kappa = k * mach / beta;
    nu = k + k * mach * mach / (beta * beta);
    gauss_legendre_01(24, gx, gw);
    upstream = -regular_from_zero(-1.0);
    for (int m = 1; m < 4000; ++m) {
      const double a = -m - 1.0;
      for (std::size_t q = 0; q < gx.size(); ++q) upstream += gw[q] * regular(a + gx[q]);
    }
  }
  // e^(i nu u) [(i kappa/4) H1^(2)(kappa|u|/beta)/|u| + beta/(2 pi u^2)]: the integrand less its
  // 1/u^2 part (series for small arguments, where the two cancel).
  [[nodiscard]] complex regular(double u) const {
    if (kappa == 0.0) return 0.0;
    const complex i(0.0, 1.0);
    const double z = kappa * std::abs(u) / beta;
    complex bracket;
    if (z < 0.5) {
      double j1 = 0.0, s = 0.0, t = z / 2.0, psi1 = -kEulerGamma, psi2 = 1.0 - kEulerGamma;
      for (int m = 0; m < 30; ++m) {
        j1 += t;
        s += (psi1 + psi2) * t;
        t *= -z * z / 4.0 / ((m + 1.0) * (m + 2.0));
        psi1 += 1.0 / (m + 1.0);
        psi2 += 1.0 / (m + 2.0);
      }
      bracket =
          (i * kappa * kappa / (4.0 * beta * z)) *
          (j1 - (2.0 * i / std::numbers::pi) * j1 * std::log(z / 2.0) + (i / std::numbers::pi) * s);
    } else {
      const complex h1(std::cyl_bessel_j(1.0, z), -std::cyl_neumann(1.0, z));
      bracket =
          complex(0.0, kappa / 4.0) * h1 / std::abs(u) + beta / (2.0 * std::numbers::pi * u * u);
    }
    return std::exp(complex(0.0, nu * u)) * bracket;
  }
  [[nodiscard]] complex regular_from_zero(double x0) const {
    complex s = 0.0;
    for (std::size_t q = 0; q < gx.size(); ++q) {
      s += gw[q] * regular(x0 * gx[q] * gx[q]) * 2.0 * gx[q];
    }
    return s * x0;
  }
  // K(x0) + beta / (2 pi x0): K less its Cauchy part (logarithmic at 0).
  [[nodiscard]] complex remainder(double x0) const {
    const complex i(0.0, 1.0);
    const complex fp =
        -std::exp(i * nu * x0) / x0 + i * nu *
                                          (cosine_integral(nu * std::abs(x0)) +
                                           i * (std::numbers::pi / 2.0 + sine_integral(nu * x0)));
    return -std::exp(-i * k * x0) *
               (-(beta / (2.0 * std::numbers::pi)) * fp + upstream + regular_from_zero(x0)) +
           beta / (2.0 * std::numbers::pi * x0);
  }
};

}  // namespace possio_detail

// Possio's CL / alpha of a flat plate pitching about x = a half chords from mid-chord (a = -1/2:
// the quarter chord) at reduced frequency k = omega b / V and Mach number mach (0 <= mach < 1,
// 0 < k <= 2), with `terms` Glauert terms.
inline std::complex<double> possio_lift(double k, double mach, double a, int terms = 16) {
  using possio_detail::complex;
  const possio_detail::Kernel kernel(k, mach);
  const int n = terms;
  const double pi = std::numbers::pi;
  std::vector<std::vector<complex>> m(static_cast<std::size_t>(n),
                                      std::vector<complex>(static_cast<std::size_t>(n) + 1));
  for (int j = 0; j < n; ++j) {
    const double th = (j + 0.5) * pi / n, x = -std::cos(th);
    auto& row = m[static_cast<std::size_t>(j)];
    for (std::size_t q = 0; q < kernel.gx.size(); ++q) {
      const double s = kernel.gx[q];
      const double t1 = th * (1.0 - s * s), t2 = th + (pi - th) * s * s;
      const complex k1 = kernel.remainder(x + std::cos(t1)) * kernel.gw[q] * 2.0 * th * s;
      const complex k2 = kernel.remainder(x + std::cos(t2)) * kernel.gw[q] * 2.0 * (pi - th) * s;
      for (int b = 0; b < n; ++b) {
        const auto f = [b](double t) {
          return b == 0 ? 1.0 + std::cos(t) : std::sin(b * t) * std::sin(t);
        };
        row[static_cast<std::size_t>(b)] += f(t1) * k1 + f(t2) * k2;
      }
    }
    for (int b = 0; b < n; ++b) {  // Glauert: the Cauchy part of each basis function
      const double cauchy = b == 0 ? pi : -pi * std::cos(b * th);
      row[static_cast<std::size_t>(b)] -= kernel.beta / (2.0 * pi) * cauchy;
    }
    row[static_cast<std::size_t>(n)] = -(1.0 + complex(0.0, k) * (x - a));
  }
  for (int c = 0; c < n; ++c) {  // Gauss-Jordan with partial pivoting
    int best = c;
    for (int r = c + 1; r < n; ++r) {
      if (std::abs(m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]) >
          std::abs(m[static_cast<std::size_t>(best)][static_cast<std::size_t>(c)]))
        best = r;
    }
    std::swap(m[static_cast<std::size_t>(c)], m[static_cast<std::size_t>(best)]);
    const auto& pivot = m[static_cast<std::size_t>(c)];
    for (int r = 0; r < n; ++r) {
      if (r == c) continue;
      auto& row = m[static_cast<std::size_t>(r)];
      const complex f = row[static_cast<std::size_t>(c)] / pivot[static_cast<std::size_t>(c)];
      for (int q = c; q <= n; ++q)
        row[static_cast<std::size_t>(q)] -= f * pivot[static_cast<std::size_t>(q)];
    }
  }
  const complex a0 = m[0][static_cast<std::size_t>(n)] / m[0][0];
  const complex a1 = m[1][static_cast<std::size_t>(n)] / m[1][1];
  return pi * a0 + pi / 2.0 * a1;
}

}  // namespace vft::sweeps::testing
