// The book's table interpolation (flightsim/aero/table_lookup.hpp): index arithmetic, clamping
// and extrapolation as the Fortran routines of Stevens & Lewis App. A do them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "flightsim/aero/table_lookup.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim {
namespace {

constexpr BookAxis kAlpha{5.0, -2, 9};   // -10 .. 45 deg
constexpr BookAxis kAbsBeta{5.0, 0, 6};  // 0 .. 30 deg
constexpr BookAxis kBeta{10.0, -3, 3};   // -30 .. 30 deg
constexpr BookAxis kElevator{12.0, -2, 2};

TEST(BookTableLookup, LocatesLikeTheFortranInsideTheTable) {
  // alpha = 12: S = 2.4, K = INT(S) = 2, DA = 0.4, L = 3 (storage = book index + 2).
  BookPoint p = locate(kAlpha, 12.0);
  EXPECT_EQ(p.anchor, 4);
  EXPECT_EQ(p.neighbour, 5);
  EXPECT_DOUBLE_EQ(p.weight, 0.4);
  EXPECT_DOUBLE_EQ(p.d_weight, 0.2);
  // alpha = -3: INT truncates toward zero, so K = 0 and DA = -0.6 with L = -1.
  p = locate(kAlpha, -3.0);
  EXPECT_EQ(p.anchor, 2);
  EXPECT_EQ(p.neighbour, 1);
  EXPECT_DOUBLE_EQ(p.weight, 0.6);
  EXPECT_DOUBLE_EQ(p.d_weight, -0.2);
  // On a breakpoint DA = 0 and SIGN(1.1, 0) = +1.1: the neighbour is the one above.
  p = locate(kAlpha, 15.0);
  EXPECT_EQ(p.anchor, 5);
  EXPECT_EQ(p.neighbour, 6);
  EXPECT_EQ(p.weight, 0.0);
  p = locate(kBeta, -0.0);
  EXPECT_EQ(p.anchor, 3);
  EXPECT_EQ(p.neighbour, 4);
}

TEST(BookTableLookup, ClampsTheAnchorSoThatTheEndIntervalsExtrapolate) {
  // alpha = 50: K = 10 clamped to 8, DA = 2, L = 9.
  BookPoint p = locate(kAlpha, 50.0);
  EXPECT_EQ(p.anchor, 10);
  EXPECT_EQ(p.neighbour, 11);
  EXPECT_DOUBLE_EQ(p.weight, 2.0);
  // alpha = -15: K = -3 clamped to -1, DA = -2, L = -2.
  p = locate(kAlpha, -15.0);
  EXPECT_EQ(p.anchor, 1);
  EXPECT_EQ(p.neighbour, 0);
  EXPECT_DOUBLE_EQ(p.weight, 2.0);
  // The last breakpoint is the far end of the clamped interval below it.
  p = locate(kAlpha, 45.0);
  EXPECT_EQ(p.anchor, 10);
  EXPECT_EQ(p.neighbour, 11);
  EXPECT_DOUBLE_EQ(p.weight, 1.0);
  // |beta| < 5: M = 0 becomes 1 (IF (M .EQ. 0) M = 1), DB = S - 1 < 0, N = 0.
  p = locate(kAbsBeta, 2.0);
  EXPECT_EQ(p.anchor, 1);
  EXPECT_EQ(p.neighbour, 0);
  EXPECT_DOUBLE_EQ(p.weight, 0.6);
  // beta = -45: M clamped to -2, DB = -2.5, N = -3.
  p = locate(kBeta, -45.0);
  EXPECT_EQ(p.anchor, 1);
  EXPECT_EQ(p.neighbour, 0);
  EXPECT_DOUBLE_EQ(p.weight, 2.5);
}

TEST(BookTableLookup, PropagatesNanAndSurvivesHugeArguments) {
  const std::array<double, 12> a = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  EXPECT_TRUE(std::isnan(interpolate(a.data(), 1, locate(kAlpha, std::nan("")))));
  const BookPoint far = locate(kAlpha, 1e300);
  EXPECT_EQ(far.anchor, 10);
  EXPECT_GT(interpolate(a.data(), 1, far), 1e290);
}

// Bilinear interpolation reproduces a bilinear function exactly, and the book's clamped end
// cells extend it exactly, so interpolation and extrapolation must both give f everywhere.
double bilinear(double x, double y) { return 0.25 + 0.02 * x - 0.03 * y + 0.001 * x * y; }

std::array<double, 12 * 5> bilinear_table() {
  std::array<double, 12 * 5> t{};
  for (int r = 0; r < kAlpha.size(); ++r) {
    for (int c = 0; c < kElevator.size(); ++c) {
      t[r * 5 + c] = bilinear(kAlpha.breakpoint(r), kElevator.breakpoint(c));
    }
  }
  return t;
}

TEST(BookTableLookup, TwoDimensionalInterpolationAndExtrapolationAreBilinear) {
  const auto t = bilinear_table();
  // Round-off of a few table-sized operations (values ~1, extrapolated up to 2 cells).
  constexpr testing::Tolerance kLookupRoundOff{1e-14, 1e-14};
  for (double x : {-17.0, -10.0, -7.5, -3.0, 0.0, 2.5, 12.0, 33.3, 45.0, 52.0}) {
    for (double y : {-31.0, -24.0, -6.0, 0.0, 5.0, 24.0, 29.0}) {
      const BookPoint r = locate(kAlpha, x);
      const BookPoint c = locate(kElevator, y);
      EXPECT_CLOSE(interpolate(t.data(), 5, r, c), bilinear(x, y), kLookupRoundOff)
          << x << ", " << y;
      const ValueAndSlopes v = interpolate_with_slopes(t.data(), 5, r, c);
      EXPECT_EQ(v.value, interpolate(t.data(), 5, r, c));
      EXPECT_CLOSE(v.d_row, 0.02 + 0.001 * y, kLookupRoundOff);
      EXPECT_CLOSE(v.d_col, -0.03 + 0.001 * x, kLookupRoundOff);
    }
  }
}

TEST(BookTableLookup, BreakpointsGiveTheTableCellsAndMidpointsTheAverages) {
  std::array<double, 12> a{};
  for (int i = 0; i < 12; ++i) a[i] = std::sin(1.0 + i);  // no structure to hide behind
  for (int i = 0; i < 12; ++i) {
    const double v = interpolate(a.data(), 1, locate(kAlpha, kAlpha.breakpoint(i)));
    // Inside, DA = 0 gives A(K) itself; at the last breakpoint the book's formula evaluates
    // A(8) + 1 * (A(9) - A(8)), which may differ from A(9) by one rounding.
    if (i < 11) {
      EXPECT_EQ(v, a[i]) << i;
    } else {
      EXPECT_DOUBLE_EQ(v, a[i]);
    }
  }
  for (int i = 0; i + 1 < 12; ++i) {
    const double x = kAlpha.breakpoint(i) + 2.5;
    // T + 0.5 (A(L) - T) against (a + b) / 2: the same up to two roundings of O(1) values.
    EXPECT_NEAR(interpolate(a.data(), 1, locate(kAlpha, x)), 0.5 * (a[i] + a[i + 1]), 1e-15) << x;
  }
}

TEST(BookTableLookup, SlopeIsThatOfTheIntervalUsed) {
  std::array<double, 12> a{};
  for (int i = 0; i < 12; ++i) a[i] = i * i;
  EXPECT_DOUBLE_EQ(slope(a.data(), 1, locate(kAlpha, 12.0)), (a[5] - a[4]) / 5.0);
  EXPECT_DOUBLE_EQ(slope(a.data(), 1, locate(kAlpha, -3.0)), (a[2] - a[1]) / 5.0);
  // At a breakpoint: the interval above; at the last one and beyond: the end interval.
  EXPECT_DOUBLE_EQ(slope(a.data(), 1, locate(kAlpha, 15.0)), (a[6] - a[5]) / 5.0);
  EXPECT_DOUBLE_EQ(slope(a.data(), 1, locate(kAlpha, 45.0)), (a[11] - a[10]) / 5.0);
  EXPECT_DOUBLE_EQ(slope(a.data(), 1, locate(kAlpha, -20.0)), (a[1] - a[0]) / 5.0);
}

TEST(BookTableLookup, ThrustFormUsesTheLowerNodeAndExtrapolates) {
  constexpr BookAxis kMach{0.2, 0, 5};
  constexpr BookAxis kAltitude{10000.0, 0, 5};
  LowerPoint p = locate_lower(kAltitude, 23507.0);
  EXPECT_EQ(p.lower, 2);
  EXPECT_DOUBLE_EQ(p.fraction, 0.3507);
  p = locate_lower(kAltitude, 62000.0);  // I = 6 clamped to 4, DH = 2.2
  EXPECT_EQ(p.lower, 4);
  EXPECT_DOUBLE_EQ(p.fraction, 2.2);
  p = locate_lower(kAltitude, -15000.0);  // below the book's range: first interval extended
  EXPECT_EQ(p.lower, 0);
  EXPECT_DOUBLE_EQ(p.fraction, -1.5);
  p = locate_lower(kMach, 1.0);  // M = 5 clamped to 4, DM = 1
  EXPECT_EQ(p.lower, 4);
  EXPECT_NEAR(p.fraction, 1.0, 1e-15);

  // Rows Mach, columns altitude; a bilinear function is reproduced everywhere.
  std::array<double, 36> t{};
  const auto f = [](double m, double h) { return 1000.0 - 300.0 * m + 0.02 * h + 0.01 * m * h; };
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) t[r * 6 + c] = f(kMach.breakpoint(r), kAltitude.breakpoint(c));
  }
  constexpr testing::Tolerance kLookupRoundOff{1e-13, 1e-10};
  for (double m : {0.0, 0.33, 0.8, 1.0, 1.3}) {
    for (double h : {-3000.0, 0.0, 23507.0, 50000.0, 57000.0}) {
      EXPECT_CLOSE(
          interpolate_lower(t.data(), 6, locate_lower(kMach, m), locate_lower(kAltitude, h)),
          f(m, h), kLookupRoundOff)
          << m << ", " << h;
    }
  }
}

}  // namespace
}  // namespace vft::flightsim
