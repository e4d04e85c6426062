// An O-grid around a symmetric NACA 00xx airfoil of unit chord, written as an SU2 file, for
// small solver cases that tests write themselves: n points around (cosine-clustered in x), `layers`
// geometric layers out to a circle `radius` chords from mid-chord, counter-clockwise
// quadrilaterals, markers "airfoil" and "farfield". Options: the aft part x > flap_hinge_x as its
// own marker "flap" (a control surface), and a flap rotated by flap_deflection_rad about
// (flap_hinge_x, 0) trailing edge down, the grid following with a weight that decays outwards
// (the re-meshed geometry that transpiration is compared with).
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace vft::testing {

struct NacaOgrid {
  int n = 32;
  int layers = 8;
  double radius = 8.0;
  double first_layer = 0.03;
  double thickness = 0.12;    // t/c
  double flap_hinge_x = 2.0;  // > 1: no flap marker
  double flap_deflection_rad = 0.0;
  double rotation_rad = 0.0;  // the whole grid rotated nose up about (0.25, 0)
};

inline void write_naca_ogrid(const std::filesystem::path& path, const NacaOgrid& g) {
  const double tc = g.thickness;
  const auto thickness = [tc](double x) {
    return 5.0 * tc *
           (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
            0.1036 * x * x * x * x);
  };
  const int n = g.n, layers = g.layers;
  double lo = 1.0 + 1e-9, hi = 2.0;  // growth q with d1 (q^layers - 1) / (q - 1) = radius
  for (int k = 0; k < 200; ++k) {
    const double q = 0.5 * (lo + hi);
    if ((std::pow(q, layers) - 1.0) / (q - 1.0) < g.radius / g.first_layer) {
      lo = q;
    } else {
      hi = q;
    }
  }
  const double q = 0.5 * (lo + hi);
  const auto id = [n](int i, int j) { return j * n + (i % n); };
  std::vector<std::pair<double, double>> wall(static_cast<std::size_t>(n));
  std::vector<std::pair<double, double>> shift(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double th = 2.0 * std::numbers::pi * i / n;
    const double x = 0.5 * (1.0 + std::cos(th));
    const double y = (i == 0 || 2 * i == n) ? 0.0 : std::copysign(thickness(x), std::sin(th));
    wall[static_cast<std::size_t>(i)] = {x, y};
    if (x > g.flap_hinge_x && g.flap_deflection_rad != 0.0) {  // trailing edge down
      const double c = std::cos(g.flap_deflection_rad), s = std::sin(g.flap_deflection_rad);
      const double dx = x - g.flap_hinge_x;
      shift[static_cast<std::size_t>(i)] = {g.flap_hinge_x + c * dx + s * y - x,
                                            -s * dx + c * y - y};
    }
  }
  std::ofstream out(path);
  out.precision(17);
  out << "NDIME= 2\nNELEM= " << n * layers << "\n";
  for (int j = 0; j < layers; ++j) {
    for (int i = 0; i < n; ++i) {
      out << "9 " << id(i, j + 1) << " " << id(i + 1, j + 1) << " " << id(i + 1, j) << " "
          << id(i, j) << " " << j * n + i << "\n";
    }
  }
  out << "NPOIN= " << n * (layers + 1) << "\n";
  const double cr = std::cos(g.rotation_rad), sr = std::sin(g.rotation_rad);
  for (int j = 0; j <= layers; ++j) {
    const double s =
        j == layers ? 1.0 : g.first_layer * (std::pow(q, j) - 1.0) / (q - 1.0) / g.radius;
    const double weight = std::pow(1.0 - s, 8.0);  // the flap's displacement, fading outwards
    for (int i = 0; i < n; ++i) {
      const double th = 2.0 * std::numbers::pi * i / n;
      const auto [xw, yw] = wall[static_cast<std::size_t>(i)];
      const auto [sx, sy] = shift[static_cast<std::size_t>(i)];
      const double x = xw + s * (0.5 + g.radius * std::cos(th) - xw) + weight * sx;
      const double y = yw + s * (g.radius * std::sin(th) - yw) + weight * sy;
      // Nose up about the quarter chord (mesh x aft, y up: clockwise).
      const double xr = 0.25 + cr * (x - 0.25) + sr * y;
      const double yr = -sr * (x - 0.25) + cr * y;
      out << xr << " " << yr << " " << id(i, j) << "\n";
    }
  }
  const bool flap = g.flap_hinge_x < 1.0;
  std::vector<int> airfoil_faces, flap_faces;
  for (int i = 0; i < n; ++i) {
    const double xm = 0.5 * (wall[static_cast<std::size_t>(i)].first +
                             wall[static_cast<std::size_t>((i + 1) % n)].first);
    (flap && xm > g.flap_hinge_x ? flap_faces : airfoil_faces).push_back(i);
  }
  out << "NMARK= " << (flap ? 3 : 2) << "\n";
  out << "MARKER_TAG= airfoil\nMARKER_ELEMS= " << airfoil_faces.size() << "\n";
  for (int i : airfoil_faces) out << "3 " << id(i, 0) << " " << id(i + 1, 0) << "\n";
  if (flap) {
    out << "MARKER_TAG= flap\nMARKER_ELEMS= " << flap_faces.size() << "\n";
    for (int i : flap_faces) out << "3 " << id(i, 0) << " " << id(i + 1, 0) << "\n";
  }
  out << "MARKER_TAG= farfield\nMARKER_ELEMS= " << n << "\n";
  for (int i = 0; i < n; ++i) out << "3 " << id(i, layers) << " " << id(i + 1, layers) << "\n";
}

}  // namespace vft::testing
