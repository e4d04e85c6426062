#include "surrogate/bspline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vft::surrogate {

CubicBsplineBasis::CubicBsplineBasis(std::vector<double> breakpoints)
    : breakpoints_(std::move(breakpoints)) {
  if (breakpoints_.size() < 2) {
    throw std::invalid_argument("B-spline basis: need at least two breakpoints");
  }
  for (std::size_t i = 0; i + 1 < breakpoints_.size(); ++i) {
    if (!(breakpoints_[i + 1] > breakpoints_[i]) || !std::isfinite(breakpoints_[i + 1])) {
      throw std::invalid_argument("B-spline basis: breakpoints must be finite and increase");
    }
  }
  knots_.assign(3, breakpoints_.front());
  knots_.insert(knots_.end(), breakpoints_.begin(), breakpoints_.end());
  knots_.insert(knots_.end(), 3, breakpoints_.back());
}

BasisAt CubicBsplineBasis::evaluate(double x) const {
  // Interval [t_k, t_{k+1}) of the breakpoints (the last one closed); knot span i = k + 3.
  const auto n_intervals = static_cast<int>(breakpoints_.size()) - 1;
  int k = static_cast<int>(std::upper_bound(breakpoints_.begin(), breakpoints_.end(), x) -
                           breakpoints_.begin()) -
          1;
  k = std::clamp(k, 0, n_intervals - 1);
  const int i = k + 3;
  const double* U = knots_.data();
  // Cox-de Boor triangle (Piegl & Tiller A2.2), keeping the degree-2 values for the derivative.
  double N[4] = {1, 0, 0, 0};
  double left[4] = {0, 0, 0, 0}, right[4] = {0, 0, 0, 0};
  double N2[3] = {0, 0, 0};
  for (int j = 1; j <= 3; ++j) {
    left[j] = x - U[i + 1 - j];
    right[j] = U[i + j] - x;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double temp = N[r] / (right[r + 1] + left[j - r]);
      N[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j] = saved;
    if (j == 2) {
      N2[0] = N[0];
      N2[1] = N[1];
      N2[2] = N[2];
    }
  }
  BasisAt b;
  b.first = i - 3;
  // d/dx N_{q,3} = 3 (N_{q,2} / (U[q+3] - U[q]) - N_{q+1,2} / (U[q+4] - U[q+1])), with the
  // degree-2 functions nonzero here being q = i-2 .. i (N2[0..2]).
  for (int a = 0; a < 4; ++a) {
    const int q = i - 3 + a;
    const double lo = a >= 1 ? N2[a - 1] : 0.0;  // N_{q,2}
    const double hi = a <= 2 ? N2[a] : 0.0;      // N_{q+1,2}
    const double d1 = U[q + 3] - U[q];
    const double d2 = U[q + 4] - U[q + 1];
    b.value[static_cast<std::size_t>(a)] = N[a];
    b.derivative[static_cast<std::size_t>(a)] =
        3.0 * ((d1 > 0 ? lo / d1 : 0.0) - (d2 > 0 ? hi / d2 : 0.0));
  }
  return b;
}

std::vector<double> CubicBsplineBasis::greville_abscissae() const {
  std::vector<double> g(static_cast<std::size_t>(size()));
  for (std::size_t j = 0; j < g.size(); ++j) {
    g[j] = (knots_[j + 1] + knots_[j + 2] + knots_[j + 3]) / 3.0;
  }
  return g;
}

bool CubicBsplineBasis::symmetric_about_zero(double tolerance) const {
  const std::size_t m = breakpoints_.size();
  const double scale = std::max(std::fabs(breakpoints_.front()), std::fabs(breakpoints_.back()));
  for (std::size_t i = 0; i < m; ++i) {
    if (std::fabs(breakpoints_[i] + breakpoints_[m - 1 - i]) > tolerance * scale) return false;
  }
  return true;
}

}  // namespace vft::surrogate
