// A small 2-D case for the coupled-run tests: a NACA 0012 O-grid (n points around, `layers`
// geometric layers out to a circle `radius` chords from mid-chord, counter-clockwise
// quadrilaterals, markers "airfoil" and "farfield") and a case file at M 0.5, alpha 1 deg whose
// steady start converges 8 orders in about a hundred iterations: a coupled step costs
// milliseconds, so a test of tens of steps runs in seconds.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace vft::testing {

inline void write_coupling_ogrid(const std::filesystem::path& path, int n, int layers,
                                 double radius, double first_spacing) {
  const auto thickness = [](double x) {
    return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                  0.1036 * x * x * x * x);
  };
  // Growth g with first_spacing (g^layers - 1) / (g - 1) = radius, by bisection.
  double lo = 1.0 + 1e-9, hi = 2.0;
  for (int k = 0; k < 200; ++k) {
    const double g = 0.5 * (lo + hi);
    ((std::pow(g, layers) - 1.0) / (g - 1.0) < radius / first_spacing ? lo : hi) = g;
  }
  const double g = 0.5 * (lo + hi);
  const auto id = [n](int i, int j) { return j * n + (i % n); };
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
  for (int j = 0; j <= layers; ++j) {
    const double s =
        j == layers ? 1.0 : first_spacing * (std::pow(g, j) - 1.0) / (g - 1.0) / radius;
    for (int i = 0; i < n; ++i) {
      const double th = 2.0 * std::numbers::pi * i / n;
      const double x = 0.5 * (1.0 + std::cos(th));
      const double y = (i == 0 || 2 * i == n) ? 0.0 : std::copysign(thickness(x), std::sin(th));
      out << x + s * (0.5 + radius * std::cos(th) - x) << " " << y + s * (radius * std::sin(th) - y)
          << " " << id(i, j) << "\n";
    }
  }
  out << "NMARK= 2\n";
  for (const auto& [tag, j] : {std::pair{"airfoil", 0}, std::pair{"farfield", layers}}) {
    out << "MARKER_TAG= " << tag << "\nMARKER_ELEMS= " << n << "\n";
    for (int i = 0; i < n; ++i) out << "3 " << id(i, j) << " " << id(i + 1, j) << "\n";
  }
}

// The case file `dir/name.toml` (and its mesh); `extra` is appended (e.g. an [unsteady] table).
inline std::filesystem::path write_coupling_case(const std::filesystem::path& dir,
                                                 const std::string& name,
                                                 const std::string& extra = "") {
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".toml");
  const auto mesh = dir / (name + ".su2");
  write_coupling_ogrid(mesh, 32, 8, 8.0, 0.03);
  std::ofstream out(path);
  out << "[mesh]\nfile = \"" << mesh.string() << "\"\n"
      << "axes = \"x_aft_y_up\"\n"
      << "[flow]\nmach = 0.5\nalpha_deg = 1.0\n"
      << "[reference]\nmoment_reference_m = [0.25, 0.0, 0.0]\n"
      << "[boundaries]\nairfoil = \"slip_wall\"\nfarfield = \"farfield\"\n"
      << "[numerics]\nlimiter = \"none\"\ncfl_start = 10.0\ncfl_max = 1e4\n"
      << "first_order_iterations = 10\nlinear_tolerance = 0.01\nlinear_max_iterations = 60\n"
      << "[convergence]\nmax_iterations = 400\nresidual_drop_orders = 10.0\n"
      << "[output]\ndirectory = \"" << (dir / (name + "-out")).string() << "\"\n"
      << extra;
  return path;
}

}  // namespace vft::testing
