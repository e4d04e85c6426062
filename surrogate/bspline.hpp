// Cubic B-spline bases on a breakpoint grid: the building block of the surrogate's tensor-product
// coefficient models. The basis on breakpoints t_0 < ... < t_{m-1} is the clamped cubic one
// (knot vector t_0 four times, the interior breakpoints once, t_{m-1} four times): m + 2 basis
// functions, C2 across every interior breakpoint, and at any x exactly four of them nonzero.
#pragma once

#include <array>
#include <vector>

namespace vft::surrogate {

// The four nonzero basis functions at a point and their first derivatives.
// Left uninitialized on construction (evaluate() sets every member): the model's evaluation keeps
// one per axis on the stack and zero-filling them cost more than the arithmetic.
struct BasisAt {
  int first;  // index of the first nonzero basis function
  std::array<double, 4> value;
  std::array<double, 4> derivative;  // d/dx
};

class CubicBsplineBasis {
 public:
  CubicBsplineBasis() = default;
  // At least two strictly increasing breakpoints (std::invalid_argument otherwise).
  explicit CubicBsplineBasis(std::vector<double> breakpoints);

  const std::vector<double>& breakpoints() const { return breakpoints_; }
  int size() const { return static_cast<int>(breakpoints_.size()) + 2; }  // basis functions
  double lower() const { return breakpoints_.front(); }
  double upper() const { return breakpoints_.back(); }

  // x must lie in [lower(), upper()] (the caller clamps; outside, the end interval's polynomials
  // are used, which is extrapolation).
  BasisAt evaluate(double x) const;

  // Where each basis function's coefficient sits: (t_{j+1} + t_{j+2} + t_{j+3}) / 3 on the full
  // knot vector. A linear function x has coefficients equal to these.
  std::vector<double> greville_abscissae() const;

  // Basis j mirrored about the middle of a grid symmetric about 0: B_j(-x) = B_{size()-1-j}(x).
  bool symmetric_about_zero(double tolerance = 1e-12) const;

 private:
  std::vector<double> breakpoints_;
  std::vector<double> knots_;  // the full clamped knot vector, size() + 4 values
};

}  // namespace vft::surrogate
