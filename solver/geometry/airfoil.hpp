#pragma once
// Airfoil sections for the parametric lifting surfaces: NACA 4-digit (mmpptt), NACA 5-digit of
// the 2x0 mean lines (210 .. 250), NACA 64A-series (64Actt, naca6a.hpp), or a coordinate file. A
// section is given by its upper and lower surfaces, both from the leading edge (0, 0) to a common
// sharp trailing edge, in chord units (x aft, z up). The 4- and 5-digit thickness uses the
// closed-trailing-edge coefficient (-0.1036).
#include <array>
#include <vector>

#include "core/aircraft.hpp"

namespace vft::solver::geometry {

struct AirfoilSection {
  std::vector<std::array<double, 2>> upper;  // (x, z) from LE to TE
  std::vector<std::array<double, 2>> lower;  // (x, z) from LE to TE

  // z of the upper / lower surface and of the mean line at chord fraction x (linear between
  // points; clamped to [0, 1]).
  [[nodiscard]] double upper_z(double x) const;
  [[nodiscard]] double lower_z(double x) const;
  [[nodiscard]] double mean_z(double x) const { return 0.5 * (upper_z(x) + lower_z(x)); }
  // Enclosed area / chord^2 (trapezoids).
  [[nodiscard]] double area() const;
};

// The NACA section at x = (1 - cos beta) / 2 for beta in [0, pi], upper surface (side +1) or
// lower (-1): the exact formula, for the analytic area of the parametric surfaces.
[[nodiscard]] std::array<double, 2> naca_point(const std::string& digits, double beta, int side);

// `points_per_side` points per surface (cosine spacing) for a NACA section; a coordinate file's
// own points (split at the smallest x; an open trailing edge is closed at its mid point).
// Throws std::invalid_argument for unknown digits, GeometryError for an unreadable file.
[[nodiscard]] AirfoilSection make_airfoil(const AirfoilSpec& spec, int points_per_side = 41);

}  // namespace vft::solver::geometry
