// The table interpolation of Stevens, Lewis & Johnson's F-16 model (Aircraft Control and
// Simulation, 3rd ed., App. A), reproduced operation for operation, so that the model gives the
// book's numbers (its Table 3.5-2 check case) and not merely the same interpolant.
//
// All of the book's tables have uniformly spaced breakpoints x_i = step * i with x = 0 a
// breakpoint (alpha: i = -2..9 for -10..45 deg; elevator -2..2; |beta| 0..6; beta -3..3; in the
// engine altitude 0..5 and Mach 0..5). The aero routines (CX, CM, CL, DLDA, DAMP, ...) locate x as
//     S = x / step;  K = INT(S) (truncation toward zero), clamped to [first + 1, last - 1];
//     DA = S - K;    L = K + INT(SIGN(1.1, DA))   (the neighbour on DA's side)
//     value = A(K) + |DA| (A(L) - A(K))
// and in two dimensions V = T + |DA| (A(L,M) - T), W = U + |DA| (A(L,N) - U) with T = A(K,M),
// U = A(K,N), value = V + (W - V) |DB|. (The book writes S as 0.2*ALPHA, EL/12.0, 0.1*BETA;
// x / step is the same to within one rounding of S.) The clamping of K makes the routine
// extrapolate linearly beyond both ends with the end interval's slope; inside, it is ordinary
// linear interpolation. The engine's THRUST routine instead takes I = INT(x / step) <= last - 1 as
// the lower node and DH = S - I, value = A(I) (1 - DH) + A(I+1) DH.
//
// Header-only: these run a dozen times per aerodynamic evaluation in the 6-DoF's inner loop and
// must inline. No allocation, no branches beyond the clamping.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace vft::flightsim {

// A uniformly spaced book axis: breakpoint book index i is at x = step * i, for i = first..last.
// Storage index s = i - first (0-based, as the CSV and the arrays hold them).
struct BookAxis {
  double step;
  int first;
  int last;

  constexpr int size() const { return last - first + 1; }
  constexpr double breakpoint(int storage_index) const { return step * (first + storage_index); }
};

// Where x falls on a BookAxis, as the aero routines see it.
struct BookPoint {
  int anchor;       // storage index of the book's K
  int neighbour;    // storage index of L = K +- 1
  double weight;    // |DA|; > 1 when x is beyond the end breakpoint (extrapolation)
  double d_weight;  // d|DA|/dx = +-1/step: the slope, per table unit, of the interval used
};

// Where x falls as the engine's THRUST routine sees it.
struct LowerPoint {
  int lower;        // storage index of I
  double fraction;  // DH = S - I; < 0 or > 1 when extrapolating
};

namespace detail {
// INT(S) of the book, made total: |S| >= 2^30 (far beyond any table, where the cast would be
// undefined) goes to the nearest end, and NaN to the first interval with a NaN fraction so
// that NaN propagates into the result instead of into an index.
inline int truncate_index(double s, int first, int last) {
  if (std::fabs(s) < 1073741824.0) return static_cast<int>(s);
  return s > 0 ? last : first;
}
}  // namespace detail

// The aero routines' K, L, |DA|. At a breakpoint (DA = 0) the neighbour is K + 1 (Fortran's
// SIGN(1.1, 0) = +1.1; -0.0 is taken as +0), so d_weight is then the slope of the interval
// above the breakpoint, except at the last breakpoint, which is the far end of the clamped
// interval below it. locate_scaled takes s = x / step already formed (the fused F-16 step forms
// it as x times a precomputed 1/step, which differs from the division by one rounding of s).
inline BookPoint locate_scaled(const BookAxis& axis, double s) {
  const int k =
      std::clamp(detail::truncate_index(s, axis.first, axis.last), axis.first + 1, axis.last - 1);
  const double d = s - k;
  const bool up = !(d < 0);  // NaN goes up: any neighbour will do, the weight is NaN
  return {k - axis.first, (up ? k + 1 : k - 1) - axis.first, std::fabs(d),
          (up ? 1.0 : -1.0) / axis.step};
}

inline BookPoint locate(const BookAxis& axis, double x) {
  return locate_scaled(axis, x / axis.step);
}

// THRUST's I and DH. The book clamps I only from above (I <= 4); below the first breakpoint
// (negative altitude or Mach) it would index outside its arrays once S < -1. The lower clamp
// here gives the linear extrapolation of the first interval there, and changes nothing where
// the book is defined. locate_lower_scaled takes s = x / step already formed.
inline LowerPoint locate_lower_scaled(const BookAxis& axis, double s) {
  const int i =
      std::clamp(detail::truncate_index(s, axis.first, axis.last), axis.first, axis.last - 1);
  return {i - axis.first, s - i};
}

inline LowerPoint locate_lower(const BookAxis& axis, double x) {
  return locate_lower_scaled(axis, x / axis.step);
}

// 1-D book interpolation of a[anchor * stride] ... (stride > 1 reads one column of a row-major
// table, e.g. one damping derivative).
inline double interpolate(const double* a, int stride, const BookPoint& p) {
  const double t = a[p.anchor * stride];
  return t + p.weight * (a[p.neighbour * stride] - t);
}

// d/dx of interpolate(), per table unit of x: the slope of the interval used.
inline double slope(const double* a, int stride, const BookPoint& p) {
  return p.d_weight * (a[p.neighbour * stride] - a[p.anchor * stride]);
}

// 2-D book interpolation of a row-major table with `columns` columns; `row` locates the first
// argument (alpha in every aero table), `col` the second.
inline double interpolate(const double* a, int columns, const BookPoint& row,
                          const BookPoint& col) {
  const double t = a[row.anchor * columns + col.anchor];
  const double u = a[row.anchor * columns + col.neighbour];
  const double v = t + row.weight * (a[row.neighbour * columns + col.anchor] - t);
  const double w = u + row.weight * (a[row.neighbour * columns + col.neighbour] - u);
  return v + (w - v) * col.weight;
}

// interpolate() of N tables on the same axes at once, stored interleaved (cell i of table j at
// a[i][j]): one cell's corners of all N are adjacent, the index arithmetic is shared, and the
// loop over the tables vectorizes. Each value takes interpolate()'s operations, bit for bit.
template <std::size_t N>
inline std::array<double, N> interpolate_each(const std::array<double, N>* a, const BookPoint& p) {
  const std::array<double, N>& t = a[p.anchor];
  const std::array<double, N>& l = a[p.neighbour];
  std::array<double, N> out;
  for (std::size_t j = 0; j < N; ++j) out[j] = t[j] + p.weight * (l[j] - t[j]);
  return out;
}

template <std::size_t N>
inline std::array<double, N> interpolate_each(const std::array<double, N>* a, int columns,
                                              const BookPoint& row, const BookPoint& col) {
  const std::array<double, N>& t = a[row.anchor * columns + col.anchor];
  const std::array<double, N>& u = a[row.anchor * columns + col.neighbour];
  const std::array<double, N>& lt = a[row.neighbour * columns + col.anchor];
  const std::array<double, N>& lu = a[row.neighbour * columns + col.neighbour];
  std::array<double, N> out;
  for (std::size_t j = 0; j < N; ++j) {
    const double v = t[j] + row.weight * (lt[j] - t[j]);
    const double w = u[j] + row.weight * (lu[j] - u[j]);
    out[j] = v + (w - v) * col.weight;
  }
  return out;
}

struct ValueAndSlopes {
  double value;
  double d_row;  // per table unit of the row argument
  double d_col;  // per table unit of the column argument
};

// interpolate() with its two partial derivatives (same operations for the value).
inline ValueAndSlopes interpolate_with_slopes(const double* a, int columns, const BookPoint& row,
                                              const BookPoint& col) {
  const double t = a[row.anchor * columns + col.anchor];
  const double u = a[row.anchor * columns + col.neighbour];
  const double dv = a[row.neighbour * columns + col.anchor] - t;
  const double dw = a[row.neighbour * columns + col.neighbour] - u;
  const double v = t + row.weight * dv;
  const double w = u + row.weight * dw;
  return {v + (w - v) * col.weight, row.d_weight * (dv + (dw - dv) * col.weight),
          col.d_weight * (w - v)};
}

// THRUST's bilinear form on a row-major table with `columns` columns: interpolates along the
// column argument first, then the row argument, as the book's S, T, S + (T - S) DM.
inline double interpolate_lower(const double* a, int columns, const LowerPoint& row,
                                const LowerPoint& col) {
  const double c = 1.0 - col.fraction;
  const double* r0 = a + row.lower * columns + col.lower;
  const double* r1 = r0 + columns;
  const double s = r0[0] * c + r0[1] * col.fraction;
  const double t = r1[0] * c + r1[1] * col.fraction;
  return s + (t - s) * row.fraction;
}

}  // namespace vft::flightsim
