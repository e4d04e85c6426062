#pragma once
// NACA 6A-series sections (the 64A-series of fighter wings and tails, e.g. the F-16's 64A204):
// the 64A010 thickness form scaled to the thickness ratio, on the a = 0.8 mean line scaled to the
// design lift coefficient. Written "64Actt": c the design lift coefficient in tenths, tt the
// thickness in percent of the chord (64A204: c_li = 0.2, t/c = 0.04).
//
// Two approximations, both the usual ones outside the NACA reports' own tables:
// - Thickness: the 64A010 ordinates (embedded, see naca6a.cpp for their source) scaled linearly
//   by t/0.10. Abbott & von Doenhoff tabulate each thickness of a family separately; they differ
//   from the scaled 64A010 by a fraction of a percent of the local thickness, far below what the
//   coarse and medium meshes resolve. The trailing edge is sharp (the tables' 0.021 % c base is
//   closed, as the solver's sections all are).
// - Mean line: the analytic a = 0.8 line of thin-airfoil theory (uniform chordwise loading to
//   x = a, falling linearly to zero at the trailing edge), not the "a = 0.8 (modified)" tabulated
//   line of NACA Report 903, whose ordinates differ by a few percent near the trailing edge.
#include <array>
#include <string>

namespace vft::solver::geometry {

// True when `digits` has the 64Actt form (c, tt digits, tt > 0).
[[nodiscard]] bool is_naca_64a(const std::string& digits) noexcept;

// Half thickness at chord fraction x in [0, 1] for thickness ratio t (0.10: the 64A010 itself).
[[nodiscard]] double naca_64a_half_thickness(double t, double x);

// The a-series mean line (0 < a < 1) for design lift coefficient c_li: ordinate z/c and slope
// dz/dx at x in [0, 1]. The slope is logarithmically infinite at x = 0 and at x = a; it is
// evaluated a tiny distance away from those points.
[[nodiscard]] std::array<double, 2> a_series_mean_line(double a, double c_li, double x);

}  // namespace vft::solver::geometry
