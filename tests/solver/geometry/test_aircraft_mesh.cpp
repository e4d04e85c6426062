// The parametric aircraft (solver/geometry/aircraft_mesh.hpp): airfoil sections, the analytic
// area of a lifting surface against its quadrature and its mesh, the refusals before meshing,
// and the example fighter's coarse mesh as the solver reads it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/aircraft_file.hpp"
#include "solver/dual/build_dual_mesh.hpp"
#include "solver/dual/closure.hpp"
#include "solver/geometry/aircraft_mesh.hpp"
#include "solver/geometry/airfoil.hpp"
#include "solver/geometry/geometry_error.hpp"
#include "solver/geometry/surface_measures.hpp"
#include "solver/mesh/cell_geometry.hpp"
#include "tests/solver/geometry/aircraft_text.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::solver::geometry {
namespace {

const std::string kFighter =
    std::string(VFT_SOURCE_DIR) + "/examples/aircraft/generic_fighter.toml";

// The message of the GeometryError `f` throws ("" when it throws nothing).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

TEST(Airfoil, Naca4DigitThicknessAndCamber) {
  // NACA 0012: the thickness ratio 0.12 at x = 0.3 (where the series has its maximum; the
  // closed-trailing-edge coefficient changes it by 2e-5 there).
  const AirfoilSection s = make_airfoil({"0012", {}}, 201);
  double max_t = 0;
  for (const auto& p : s.upper) max_t = std::max(max_t, s.upper_z(p[0]) - s.lower_z(p[0]));
  EXPECT_NEAR(max_t, 0.12, 2e-4);  // sampled on 201 cosine-spaced points
  // NACA 2412: mean line 0.02 high at 0.4 chord.
  const AirfoilSection c = make_airfoil({"2412", {}}, 201);
  EXPECT_NEAR(c.mean_z(0.4), 0.02, 2e-4);
  EXPECT_DOUBLE_EQ(c.upper.back()[1], 0.0);  // sharp trailing edge on the chord line
  EXPECT_THROW((void)make_airfoil({"2400", {}}), std::invalid_argument);  // no thickness
}

TEST(Airfoil, Naca5DigitMeanLineMaximumNearItsDesignPosition) {
  // 23012: maximum camber 1.8 % at 0.15 chord (Abbott & von Doenhoff table: 1.84 % at 15 %).
  const AirfoilSection s = make_airfoil({"23012", {}}, 401);
  double best_x = 0, best_z = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double x = i / 1000.0;
    if (s.mean_z(x) > best_z) {
      best_z = s.mean_z(x);
      best_x = x;
    }
  }
  EXPECT_NEAR(best_x, 0.15, 0.01);
  EXPECT_NEAR(best_z, 0.0184, 5e-4);
}

LiftingSurfaceSpec rectangle() {
  LiftingSurfaceSpec s;
  s.name = "wing";
  s.root_chord_m = 2.0;
  s.tip_chord_m = 2.0;
  s.span_m = 3.0;
  s.airfoil.naca = "0010";
  return s;
}

TEST(LiftingSurfaceArea, RectangularWingIsSpanTimesPerimeterPlusTwoSections) {
  // Untapered, untwisted: the ruled surface is a prism, area = span * chord * perimeter of the
  // unit section + 2 chord^2 * section area; the perimeter from 20001 points (error ~1e-9).
  const LiftingSurfaceSpec s = rectangle();
  const AirfoilSection dense = make_airfoil(s.airfoil, 20001);
  double perimeter = 0;
  for (const auto* side : {&dense.upper, &dense.lower}) {
    for (std::size_t i = 1; i < side->size(); ++i) {
      perimeter += std::hypot((*side)[i][0] - (*side)[i - 1][0], (*side)[i][1] - (*side)[i - 1][1]);
    }
  }
  const double expected = 3.0 * 2.0 * perimeter + 2 * 4.0 * dense.area();
  // Quadrature of the exact parametric surface vs the polygon: both converged to ~1e-7.
  EXPECT_CLOSE(lifting_surface_panel_area(s), expected, (testing::Tolerance{1e-6, 0}));
}

TEST(LiftingSurfaceMesh, WingWettedAreaWithinOnePercentOfTheParametricSurface) {
  const AircraftDefinition a = read_aircraft_file(kFighter);
  ASSERT_TRUE(a.geometry);
  const LiftingSurfaceSpec& wing = a.geometry->surfaces.at(0);
  ASSERT_EQ(wing.name, "wing");
  const MeshResult r = make_lifting_surface_mesh(wing, MeshLevel::coarse);
  const double analytic = lifting_surface_panel_area(wing);
  // The issue's 1 %: the triangulation of the curved leading edge and the spline fit of the
  // section through 41 points per side are each well below it.
  EXPECT_CLOSE(marker_area(r.mesh, "surface"), analytic, (testing::Tolerance{0.01, 0}));
  // OpenCASCADE's exact area of the lofted faces against the quadrature: the spline fit alone.
  EXPECT_CLOSE(r.exact_area_m2.at("surface"), analytic, (testing::Tolerance{2e-3, 0}));
}

TEST(AircraftFile, ExampleFighterHasItsGeometry) {
  const AircraftDefinition a = read_aircraft_file(kFighter);
  ASSERT_TRUE(a.geometry);
  const auto& g = *a.geometry;
  ASSERT_EQ(g.surfaces.size(), 3u);
  EXPECT_EQ(g.surfaces[0].control_surfaces.size(), 2u);
  EXPECT_TRUE(g.surfaces[1].all_moving);
  EXPECT_EQ(g.surfaces[2].control_surfaces.at(0).name, "rudder");
  // The wing is the reference planform: S = b (c_root + c_tip) / 2 with b = 2 panel spans.
  const auto& w = g.surfaces[0];
  EXPECT_CLOSE(w.span_m * (w.root_chord_m + w.tip_chord_m), a.reference.area_m2,
               (testing::Tolerance{0.005, 0}));  // the file's rounding of the chords
  EXPECT_CLOSE(2 * w.span_m, a.reference.span_m, (testing::Tolerance{1e-12, 0}));
}

TEST(AircraftFile, ControlSurfaceWithoutHingeLineIsRefused) {
  const std::string text = aircraft_with_wing(R"(root_leading_edge_m = [0.0, 0.0, 0.0]
root_chord_m = 1.0
tip_chord_m = 0.5
span_m = 2.0
airfoil = "NACA 0006"
[geometry.wing.control_surfaces.flaperon]
span_fraction = [0.2, 0.8]
)");
  const TomlDocument doc = TomlDocument::parse_string(text, "nohinge.toml");
  try {
    (void)read_aircraft(doc.root());
    FAIL() << "a control surface without hinge line was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("nohinge.toml:20"), std::string::npos) << m;
    EXPECT_NE(m.find("geometry.wing.control_surfaces.flaperon"), std::string::npos) << m;
    EXPECT_NE(m.find("control surface 'flaperon' has no hinge line"), std::string::npos) << m;
  }
}

TEST(AircraftConfiguration, ControlSurfaceWithoutHingeLineIsRefusedBeforeMeshing) {
  AircraftDefinition a = read_aircraft_file(kFighter);
  a.geometry->surfaces[2].control_surfaces[0].hinge_chord_fraction.reset();
  const std::string m = refusal([&] { check_aircraft_configuration(a, {}); });
  EXPECT_NE(m.find("control surface 'rudder' of the vtail has no hinge line"), std::string::npos)
      << m;
}

TEST(AircraftConfiguration, OverlappingStoresAreRefused) {
  AircraftDefinition a = read_aircraft_file(kFighter);
  // Station 3 moved next to station 4: its missile's axis 0.3 m from the tank's.
  for (auto& s : a.stations) {
    if (s.name == "3") s.position_m = {0.10, -1.95 - 0.3, 0.85};
  }
  a.loadouts["crowded"] = {"crowded", {{"3", "aim9", 1}, {"4", "tank_370gal", 1}}};
  AircraftMeshRequest r;
  r.loadout = "crowded";
  const std::string m = refusal([&] { check_aircraft_configuration(a, r); });
  EXPECT_NE(m.find("generic_fighter.toml: loadout 'crowded': the stores at stations 3 (aim9) and "
                   "4 (tank_370gal) overlap"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("refused before meshing"), std::string::npos) << m;
}

TEST(AircraftConfiguration, StoreThroughTheWingIsRefused) {
  AircraftDefinition a = read_aircraft_file(kFighter);
  for (auto& s : a.stations) {
    if (s.name == "4") s.position_m.z() = -0.45;  // the tank's axis on the wing's chord plane
  }
  AircraftMeshRequest r;
  r.loadout = "two_tanks";
  const std::string m = refusal([&] { check_aircraft_configuration(a, r); });
  EXPECT_NE(m.find("the store at station 4 (tank_370gal) intersects the wing (wing_left)"),
            std::string::npos)
      << m;
}

TEST(AircraftConfiguration, ExampleLoadoutsAndDeflectionsPass) {
  const AircraftDefinition a = read_aircraft_file(kFighter);
  for (const auto& [name, loadout] : a.loadouts) {
    AircraftMeshRequest r;
    r.loadout = name;
    EXPECT_NO_THROW(check_aircraft_configuration(a, r)) << name;
  }
  AircraftMeshRequest r;
  r.deflections_deg = {{"flaperon_left", 10}, {"htail", -5}, {"rudder", 5}};
  EXPECT_NO_THROW(check_aircraft_configuration(a, r));
  r.deflections_deg = {{"aileron", 10}};
  EXPECT_NE(refusal([&] {
              check_aircraft_configuration(a, r);
            }).find("deflection of 'aileron': no such movable surface"),
            std::string::npos);
}

TEST(AircraftConfiguration, InputHashFollowsTheConfiguration) {
  const AircraftDefinition a = read_aircraft_file(kFighter);
  AircraftMeshRequest r;
  const std::string clean = aircraft_mesh_input_hash(a, r);
  EXPECT_EQ(clean, aircraft_mesh_input_hash(a, r));
  r.loadout = "two_tanks";
  EXPECT_NE(aircraft_mesh_input_hash(a, r), clean);
  r.loadout = "clean";
  r.deflections_deg = {{"flaperon", 5}};
  EXPECT_NE(aircraft_mesh_input_hash(a, r), clean);
  r.deflections_deg.clear();
  r.level = MeshLevel::medium;
  EXPECT_NE(aircraft_mesh_input_hash(a, r), clean);
}

}  // namespace
}  // namespace vft::solver::geometry
