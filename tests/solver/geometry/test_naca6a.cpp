// NACA 64A-series sections (solver/geometry/naca6a.hpp): the embedded 64A010 thickness form
// against the mesh it was taken from and against Abbott & von Doenhoff's table, the a = 0.8 mean
// line against thin-airfoil theory, the sections the aircraft file accepts, and a 64A204 wing
// meshed within 1 % of its parametric area.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/aircraft_file.hpp"
#include "core/error.hpp"
#include "core/toml_reader.hpp"
#include "solver/geometry/aircraft_mesh.hpp"
#include "solver/geometry/airfoil.hpp"
#include "solver/geometry/naca6a.hpp"
#include "solver/geometry/surface_measures.hpp"
#include "solver/mesh/read_su2.hpp"
#include "tests/solver/geometry/aircraft_text.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::solver::geometry {
namespace {

TEST(Naca64A, ThicknessFormIsTheUpperSurfaceOfTheNaca64a010Mesh) {
  // Every node of the mesh's airfoil marker on the upper surface lies on the embedded form: the
  // table is those nodes rounded to 1e-10 chord, and linear interpolation between them is exact
  // at the nodes themselves (the rounding of x moves y by its slope, at most ~8, times 5e-11).
  const Mesh mesh = read_su2(std::string(VFT_SOURCE_DIR) +
                             "/data/meshes/naca64a010_pitching/mesh_NACA64A010_inv.su2");
  const BoundaryMarker& airfoil = mesh.markers.at(0);
  ASSERT_EQ(airfoil.name, "airfoil");
  int checked = 0;
  for (const NodeIndex n : airfoil.face_nodes) {
    const auto& p = mesh.nodes[static_cast<std::size_t>(n)];
    if (p[1] < 0) continue;
    EXPECT_NEAR(naca_64a_half_thickness(0.10, p[0]), p[1], 1e-9) << "x = " << p[0];
    ++checked;
  }
  EXPECT_GE(checked, 2 * 99);  // interior nodes appear in two faces each
}

TEST(Naca64A, ThicknessFormMatchesAbbottAndVonDoenhoffsNaca64a010Table) {
  // Theory of Wing Sections, appendix I, NACA 64A010 (percent of chord). The tolerance, 0.02 %
  // of the chord, is the linear interpolation between the mesh's 101 points near the maximum
  // thickness (the worst station, x = 0.40: 4.980 here) plus the table's last digit.
  const std::array<std::array<double, 2>, 12> abbott{{{0.5, 0.804},
                                                      {1.25, 1.225},
                                                      {2.5, 1.688},
                                                      {5, 2.327},
                                                      {10, 3.199},
                                                      {20, 4.272},
                                                      {30, 4.837},
                                                      {40, 4.995},
                                                      {50, 4.684},
                                                      {70, 3.127},
                                                      {90, 1.062},
                                                      {95, 0.541}}};
  for (const auto& [x, y] : abbott) {
    EXPECT_NEAR(100 * naca_64a_half_thickness(0.10, x / 100), y, 0.02) << "x = " << x << " %";
  }
  // The other thicknesses of the family are the form scaled: 64A204 is 4 % thick.
  EXPECT_DOUBLE_EQ(naca_64a_half_thickness(0.04, 0.3), 0.4 * naca_64a_half_thickness(0.10, 0.3));
}

TEST(Naca64A, MeanLineCarriesItsDesignLiftInThinAirfoilTheory) {
  // Thin-airfoil theory at the ideal angle (no leading-edge singularity): c_l = 2 int_0^pi
  // (dz/dx) cos(theta) dtheta with x = (1 - cos theta) / 2. The midpoint rule on 200,000 panels
  // integrates the logarithmic slope singularities at x = 0 and x = a to ~1e-5 of c_li.
  for (const double a : {0.5, 0.8}) {
    for (const double c_li : {0.2, 1.0}) {
      const int n = 200000;
      double lift = 0;
      for (int i = 0; i < n; ++i) {
        const double theta = std::numbers::pi * (i + 0.5) / n;
        const double x = 0.5 * (1 - std::cos(theta));
        lift += 2 * a_series_mean_line(a, c_li, x)[1] * std::cos(theta) * std::numbers::pi / n;
      }
      EXPECT_NEAR(lift, c_li, 1e-4 * c_li) << "a = " << a << ", c_li = " << c_li;
      // The chord line joins the ends of the mean line.
      EXPECT_NEAR(a_series_mean_line(a, c_li, 0.0)[0], 0.0, 1e-15);
      EXPECT_NEAR(a_series_mean_line(a, c_li, 1.0)[0], 0.0, 1e-15);
    }
  }
}

TEST(Naca64A, MeanLineSlopeIsTheDerivativeOfItsOrdinate) {
  // Central differences with h = 1e-6: truncation ~h^2 z''' and round-off ~1e-16 / h, both
  // below 1e-8 away from the logarithmic points 0 and a.
  for (const double x : {0.05, 0.3, 0.6, 0.79, 0.81, 0.95}) {
    const double h = 1e-6;
    const double fd =
        (a_series_mean_line(0.8, 0.2, x + h)[0] - a_series_mean_line(0.8, 0.2, x - h)[0]) / (2 * h);
    EXPECT_NEAR(a_series_mean_line(0.8, 0.2, x)[1], fd, 1e-8) << "x = " << x;
  }
}

TEST(Naca64A, SectionOfTheDigitsCombinesThicknessAndMeanLine) {
  const AirfoilSection s = make_airfoil({"64A204", {}}, 201);
  double max_t = 0, at = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double x = i / 1000.0;
    if (s.upper_z(x) - s.lower_z(x) > max_t) {
      max_t = s.upper_z(x) - s.lower_z(x);
      at = x;
    }
  }
  // 4 % thick near 40 % chord (sampled: 201 cosine-spaced points, the thickness measured
  // vertically on a cambered section).
  EXPECT_NEAR(max_t, 0.04, 2e-4);
  EXPECT_NEAR(at, 0.40, 0.03);
  // Its mean line is the a = 0.8 line for c_li = 0.2.
  EXPECT_NEAR(s.mean_z(0.5), a_series_mean_line(0.8, 0.2, 0.5)[0], 1e-5);
  EXPECT_GT(s.mean_z(0.5), 0.0);
  EXPECT_TRUE(is_naca_64a("64A010"));
  EXPECT_FALSE(is_naca_64a("64A000"));  // no thickness
  EXPECT_FALSE(is_naca_64a("65A010"));  // another thickness family
  EXPECT_THROW((void)make_airfoil({"65A010", {}}), std::invalid_argument);
}

std::string wing_file(const std::string& airfoil) {
  return aircraft_with_wing(R"(root_leading_edge_m = [0.0, 0.0, 0.0]
root_chord_m = 2.0
tip_chord_m = 0.8
span_m = 3.0
sweep_le_deg = 40.0
airfoil = ")" + airfoil + "\"\n");
}

TEST(Naca64A, AircraftFileAcceptsSixASectionsAndNamesTheExpectedForms) {
  const TomlDocument good = TomlDocument::parse_string(wing_file("NACA 64A204"), "w.toml");
  const AircraftDefinition a = read_aircraft(good.root());
  ASSERT_TRUE(a.geometry);
  EXPECT_EQ(a.geometry->surfaces.at(0).airfoil.naca, "64A204");
  const TomlDocument bad = TomlDocument::parse_string(wing_file("NACA 65A010"), "w.toml");
  try {
    (void)read_aircraft(bad.root());
    FAIL() << "NACA 65A010 was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("w.toml:20"), std::string::npos) << m;
    EXPECT_NE(m.find("\"NACA 64A204\""), std::string::npos) << m;
  }
}

TEST(Naca64A, WingWettedAreaWithinOnePercentOfTheParametricSurface) {
  const TomlDocument doc = TomlDocument::parse_string(wing_file("NACA 64A204"), "w.toml");
  const AircraftDefinition a = read_aircraft(doc.root());
  const LiftingSurfaceSpec& wing = a.geometry->surfaces.at(0);
  const MeshResult r = make_lifting_surface_mesh(wing, MeshLevel::coarse);
  const double analytic = lifting_surface_panel_area(wing);
  // The issue's 1 %, as for the 4-digit wing (test_aircraft_mesh.cpp).
  EXPECT_CLOSE(marker_area(r.mesh, "surface"), analytic, (testing::Tolerance{0.01, 0}));
}

}  // namespace
}  // namespace vft::solver::geometry
