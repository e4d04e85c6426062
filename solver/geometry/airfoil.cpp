#include "solver/geometry/airfoil.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "solver/geometry/geometry_error.hpp"
#include "solver/geometry/naca6a.hpp"

namespace vft::solver::geometry {
namespace {

double digit(const std::string& s, std::size_t i) { return s[i] - '0'; }

// Half thickness at x for thickness ratio t, closed trailing edge (last coefficient -0.1036).
double naca_thickness(double t, double x) {
  return 5 * t *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
          0.1036 * x * x * x * x);
}

// The 6A-series sections' mean line (naca6a.hpp).
constexpr double kSixASeriesMeanLineA = 0.8;

// Half thickness at x for the section `d` of thickness ratio t.
double section_half_thickness(const std::string& d, double t, double x) {
  return is_naca_64a(d) ? naca_64a_half_thickness(t, x) : naca_thickness(t, x);
}

// Mean line z and slope dz/dx.
std::array<double, 2> naca_camber(const std::string& d, double x) {
  if (is_naca_64a(d)) return a_series_mean_line(kSixASeriesMeanLineA, digit(d, 3) / 10, x);
  if (d.size() == 4) {
    const double m = digit(d, 0) / 100;
    const double p = digit(d, 1) / 10;
    if (m == 0 || p == 0) return {0, 0};
    if (x < p) return {m / (p * p) * (2 * p * x - x * x), 2 * m / (p * p) * (p - x)};
    const double q = (1 - p) * (1 - p);
    return {m / q * (1 - 2 * p + 2 * p * x - x * x), 2 * m / q * (p - x)};
  }
  // 5-digit 2P0TT: design lift coefficient 0.3, maximum camber at P/20 of the chord; the mean
  // line constants m and k1 of Abbott & von Doenhoff (Theory of Wing Sections, sec. 6.5).
  static constexpr std::array<std::array<double, 2>, 5> kMk1{
      {{0.0580, 361.400}, {0.1260, 51.640}, {0.2025, 15.957}, {0.2900, 6.643}, {0.3910, 3.230}}};
  const auto [m, k1] = kMk1[static_cast<std::size_t>(digit(d, 1)) - 1];
  if (x < m) {
    return {k1 / 6 * (x * x * x - 3 * m * x * x + m * m * (3 - m) * x),
            k1 / 6 * (3 * x * x - 6 * m * x + m * m * (3 - m))};
  }
  return {k1 * m * m * m / 6 * (1 - x), -k1 * m * m * m / 6};
}

double interpolate(const std::vector<std::array<double, 2>>& pts, double x) {
  x = std::clamp(x, pts.front()[0], pts.back()[0]);
  const auto it = std::lower_bound(
      pts.begin(), pts.end(), x, [](const std::array<double, 2>& p, double v) { return p[0] < v; });
  if (it == pts.begin()) return pts.front()[1];
  if (it == pts.end()) return pts.back()[1];
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double w = b[0] > a[0] ? (x - a[0]) / (b[0] - a[0]) : 0;
  return a[1] + w * (b[1] - a[1]);
}

void check_digits(const std::string& d) {
  if (is_naca_64a(d)) return;
  const bool ok = (d.size() == 4 ||
                   (d.size() == 5 && d[0] == '2' && d[2] == '0' && d[1] >= '1' && d[1] <= '5')) &&
                  d.find_first_not_of("0123456789") == std::string::npos;
  if (!ok || std::stoi(d.substr(d.size() - 2)) == 0) {
    throw std::invalid_argument(
        "airfoil: expected NACA 4-digit, 2x0TT 5-digit or 64ACTT digits, got '" + d + "'");
  }
}

AirfoilSection read_coordinates(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw GeometryError(file.string() + ": cannot read the airfoil coordinate file");
  std::vector<std::array<double, 2>> pts;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream row(line);
    double x = 0, z = 0;
    if (!(row >> x >> z)) continue;  // a title or a blank line
    if (!(x >= -1e-9 && x <= 1 + 1e-9)) {
      throw GeometryError(
          fmt::format("{}:{}: x = {} outside the unit chord", file.string(), number, x));
    }
    pts.push_back({x, z});
  }
  if (pts.size() < 7) throw GeometryError(file.string() + ": fewer than 7 airfoil points");
  const auto le = static_cast<std::size_t>(
      std::min_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a[0] < b[0]; }) -
      pts.begin());
  if (le == 0 || le + 1 == pts.size()) {
    throw GeometryError(
        file.string() +
        ": expected trailing edge (upper) -> leading edge -> trailing edge (lower)");
  }
  AirfoilSection s;
  for (std::size_t i = le + 1; i-- > 0;) s.upper.push_back(pts[i]);
  for (std::size_t i = le; i < pts.size(); ++i) s.lower.push_back(pts[i]);
  if (s.upper.back()[1] < s.lower.back()[1]) std::swap(s.upper, s.lower);
  const double z_te = 0.5 * (s.upper.back()[1] + s.lower.back()[1]);
  s.upper.back() = {1.0, z_te};
  s.lower.back() = {1.0, z_te};
  return s;
}

}  // namespace

std::array<double, 2> naca_point(const std::string& digits, double beta, int side) {
  const double x = 0.5 * (1 - std::cos(beta));
  const double t = std::stoi(digits.substr(digits.size() - 2)) / 100.0;
  const double yt = section_half_thickness(digits, t, x);
  const auto [zc, slope] = naca_camber(digits, x);
  const double theta = std::atan(slope);
  return {x - side * yt * std::sin(theta), zc + side * yt * std::cos(theta)};
}

AirfoilSection make_airfoil(const AirfoilSpec& spec, int points_per_side) {
  if (spec.naca.empty()) return read_coordinates(spec.coordinate_file);
  check_digits(spec.naca);
  AirfoilSection s;
  for (int i = 0; i < points_per_side; ++i) {
    const double beta = std::numbers::pi * i / (points_per_side - 1);
    s.upper.push_back(naca_point(spec.naca, beta, 1));
    s.lower.push_back(naca_point(spec.naca, beta, -1));
  }
  // Exactly a common leading edge and a sharp trailing edge on the mean line.
  s.lower.front() = s.upper.front();
  const double z_te = naca_camber(spec.naca, 1.0)[0];
  s.upper.back() = {1.0, z_te};
  s.lower.back() = {1.0, z_te};
  return s;
}

double AirfoilSection::upper_z(double x) const { return interpolate(upper, x); }
double AirfoilSection::lower_z(double x) const { return interpolate(lower, x); }

double AirfoilSection::area() const {
  auto integral = [](const std::vector<std::array<double, 2>>& p) {
    double a = 0;
    for (std::size_t i = 1; i < p.size(); ++i)
      a += 0.5 * (p[i][1] + p[i - 1][1]) * (p[i][0] - p[i - 1][0]);
    return a;
  };
  return integral(upper) - integral(lower);
}

}  // namespace vft::solver::geometry
