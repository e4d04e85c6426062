// How a flightsim coupled run's deflections act (sweeps/coupled_controls.hpp): transpiration on
// the mesh's control-surface markers where the aircraft file's surfaces are in the mesh, the fast
// model's increments otherwise; no increment for a control the flow sees (CoupledAero); the
// controller emitting each surface's own deflection and rate; the run file's keys and errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/aircraft_file.hpp"
#include "core/error.hpp"
#include "flightsim/f16_models.hpp"
#include "flightsim/flcs/flcs_factory.hpp"
#include "flightsim/simulation/trimmed_start.hpp"
#include "sweeps/coupled_compare.hpp"
#include "sweeps/coupled_controls.hpp"
#include "sweeps/coupled_flight.hpp"
#include "sweeps/coupled_run_file.hpp"

namespace vft::sweeps {
namespace {

std::vector<solver::ControlSurface> fighter_surfaces() {
  return aircraft_control_surfaces(read_aircraft_file(
      std::filesystem::path(VFT_SOURCE_DIR) / "examples" / "aircraft" / "generic_fighter.toml"));
}

// A case whose boundaries (the mesh's markers, as the solver checks) are `walls` as slip walls
// and a far field.
solver::SolverCase case_with(const std::vector<std::string>& walls) {
  solver::SolverCase c;
  c.source = "fighter_case.toml";
  c.mesh_file = "fighter.msh";
  for (const auto& w : walls) {
    solver::BoundarySpec b;
    b.marker = w;  // a slip wall by default
    c.boundaries.push_back(b);
  }
  solver::BoundarySpec far;
  far.marker = "farfield";
  far.kind = solver::BoundaryKindName::farfield;
  c.boundaries.push_back(far);
  return c;
}

const SourceLocation kWhere{"run.toml", std::nullopt, std::nullopt, "coupling.control_surfaces"};

std::vector<std::string> all_markers(const std::vector<solver::ControlSurface>& s) {
  std::vector<std::string> m{"fuselage", "wing_left", "wing_right"};
  for (const auto& x : s) m.insert(m.end(), x.markers.begin(), x.markers.end());
  return m;
}

TEST(CoupledControls, AutoTranspiresEverySurfaceTheMeshHas) {
  const auto surfaces = fighter_surfaces();
  const auto c = choose_coupled_controls("auto", true, surfaces, "fighter.toml",
                                         case_with(all_markers(surfaces)), kWhere);
  EXPECT_EQ(c.mode, "transpiration");
  EXPECT_EQ(c.surfaces.size(), surfaces.size());
  EXPECT_TRUE(c.in_flow.elevator && c.in_flow.aileron && c.in_flow.rudder &&
              c.in_flow.leading_edge_flap);
  EXPECT_NE(c.note.find("htail_left"), std::string::npos) << c.note;
  EXPECT_EQ(c.note.find("increments"), std::string::npos) << c.note;
}

// A control with a surface missing from the mesh is left to the increments whole (half an
// aileron in the flow would be neither model); the others still transpire.
TEST(CoupledControls, AutoLeavesAPartlyMeshedControlToTheIncrements) {
  const auto surfaces = fighter_surfaces();
  auto markers = all_markers(surfaces);
  std::erase(markers, "flaperon_left");
  const auto c =
      choose_coupled_controls("auto", true, surfaces, "fighter.toml", case_with(markers), kWhere);
  EXPECT_EQ(c.mode, "transpiration");
  EXPECT_TRUE(c.in_flow.elevator);
  EXPECT_FALSE(c.in_flow.aileron);
  for (const auto& s : c.surfaces) EXPECT_NE(s.name, "flaperon_right");
  EXPECT_EQ(c.surfaces.size(), surfaces.size() - 2);
  EXPECT_NE(c.note.find("aileron through the fast model's increments"), std::string::npos)
      << c.note;
}

TEST(CoupledControls, StandInMeshOrNoAircraftGivesIncrementsSaidInTheNote) {
  const auto surfaces = fighter_surfaces();
  const auto naca = case_with({"airfoil"});
  const auto a = choose_coupled_controls("auto", true, surfaces, "fighter.toml", naca, kWhere);
  EXPECT_EQ(a.mode, "increments");
  EXPECT_TRUE(a.surfaces.empty());
  EXPECT_FALSE(a.in_flow.any());
  EXPECT_NE(a.note.find("none of fighter.toml's control-surface markers"), std::string::npos)
      << a.note;
  const auto b = choose_coupled_controls("auto", true, {}, "", naca, kWhere);
  EXPECT_EQ(b.mode, "increments");
  EXPECT_NE(b.note.find("no aircraft file"), std::string::npos) << b.note;
  const auto r = choose_coupled_controls("auto", false, {}, "", naca, kWhere);
  EXPECT_EQ(r.mode, "recorded");
  EXPECT_NE(r.note.find("recorded only"), std::string::npos) << r.note;
  // Increments asked for explicitly: no transpiration even where the mesh has the surfaces.
  const auto i = choose_coupled_controls("increments", true, surfaces, "fighter.toml",
                                         case_with(all_markers(surfaces)), kWhere);
  EXPECT_EQ(i.mode, "increments");
  EXPECT_TRUE(i.surfaces.empty());
}

TEST(CoupledControls, ExplicitTranspirationNamesTheMissingMarker) {
  const auto surfaces = fighter_surfaces();
  auto markers = all_markers(surfaces);
  std::erase(markers, "rudder");
  try {
    (void)choose_coupled_controls("transpiration", true, surfaces, "fighter.toml",
                                  case_with(markers), kWhere);
    FAIL() << "a missing surface marker was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("run.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("coupling.control_surfaces"), std::string::npos) << m;
    EXPECT_NE(m.find("marker rudder"), std::string::npos) << m;
    EXPECT_NE(m.find("fighter.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("fighter.msh"), std::string::npos) << m;
  }
  EXPECT_THROW(
      (void)choose_coupled_controls("transpiration", true, {}, "", case_with(markers), kWhere),
      InputError);
  EXPECT_THROW((void)choose_coupled_controls("flow", true, surfaces, "fighter.toml",
                                             case_with(markers), kWhere),
               InputError);
}

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(VFT_BINARY_DIR) / "test-output" / "coupled-controls";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// The run file `file` with `text` is refused with an InputError whose message has every part.
void expect_run_file_error(const std::string& file, const std::string& text,
                           const std::vector<std::string>& parts) {
  try {
    (void)read_coupled_run_file(write_file(file, text));
    ADD_FAILURE() << file << " was accepted";
  } catch (const InputError& e) {
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

TEST(CoupledControls, RunFileKeysAndErrors) {
  write_file("plane.toml", "");  // must exist; read when the run starts
  const auto s = read_coupled_run_file(
      write_file("t.toml",
                 "[flight]\nmach = 0.6\naircraft = \"plane.toml\"\n[coupling]\ncontrol_surfaces = "
                 "\"transpiration\"\n"));
  EXPECT_EQ(s.control_mode, "transpiration");
  EXPECT_EQ(s.aircraft_file, write_file("plane.toml", "").lexically_normal());
  EXPECT_EQ(read_coupled_run_file(write_file("d.toml", "[flight]\nmach = 0.6\n")).control_mode,
            "auto");
  expect_run_file_error("mode.toml",
                        "[flight]\nmach = 0.6\n[coupling]\ncontrol_surfaces = \"flow\"\n",
                        {"mode.toml:4", "control_surfaces", "flow"});
  expect_run_file_error("noac.toml",
                        "[flight]\nmach = 0.6\n[coupling]\ncontrol_surfaces = \"transpiration\"\n",
                        {"noac.toml", "control_surfaces", "[flight] aircraft"});
  expect_run_file_error("missing.toml", "[flight]\nmach = 0.6\naircraft = \"nowhere.toml\"\n",
                        {"missing.toml:3", "aircraft", "nowhere.toml"});
}

// `[flight] aero_model`: a model file as the fast model (a surrogate of the meshed aircraft). The
// reader resolves and checks the path, refuses it beside `aero`; sweeps reads no model file, so
// fast_aircraft() refuses one not loaded, and flies the loaded model: here the Stevens-Lewis
// tables handed in as that model give the same fast simulation as `aero = "stevens_lewis"`, bit
// for bit (the same equations on the same numbers).
TEST(CoupledControls, AeroModelFileIsTheFastModelOnceLoaded) {
  write_file("model.json", "{}");  // must exist; its contents are the caller's to read
  const std::string doublet =
      "maneuver = \"pitch_doublet\"\nflcs = \"none\"\n[flight.maneuver_parameters]\n"
      "start_s = 0.1\npulse_s = 0.2\namplitude = 0.05\n[coupling]\nduration_s = 0.6\n";
  auto s = read_coupled_run_file(
      write_file("m.toml", "[flight]\nmach = 0.5\naero_model = \"model.json\"\n" + doublet));
  EXPECT_EQ(s.aero_model_file, write_file("model.json", "{}").lexically_normal());
  try {
    (void)fast_aircraft(s);
    ADD_FAILURE() << "an unloaded model file was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("was not loaded"), std::string::npos) << e.what();
  }
  s.aero_model = flightsim::make_f16_aero("stevens_lewis");
  const auto plain =
      read_coupled_run_file(write_file("p.toml", "[flight]\nmach = 0.5\n" + doublet));
  const auto a = fast_simulation(s), b = fast_simulation(plain);
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_GT(a.rows(), 100u);
  for (const char* q : {"alpha_rad", "q_rad_s", "nz_g", "elevator_rad"}) {
    EXPECT_EQ(a.column(q), b.column(q)) << q;
  }
  expect_run_file_error("both.toml",
                        "[flight]\nmach = 0.6\naero = \"morelli\"\naero_model = \"model.json\"\n",
                        {"both.toml:4", "aero_model", "not both"});
  expect_run_file_error("nomodel.toml", "[flight]\nmach = 0.6\naero_model = \"absent.json\"\n",
                        {"nomodel.toml:3", "aero_model", "absent.json"});
}

// No double counting: for a control in the flow CoupledAero adds no increment (exactly: the fast
// model is evaluated at the same input twice), for one that is not it adds the fast model's.
TEST(CoupledControls, NoIncrementForAControlTheFlowSees) {
  const auto fast = flightsim::make_f16_aircraft();
  ReferenceGeometry at_cg = fast.parts().aero->reference();
  at_cg.moment_reference_m = fast.cg_m();
  CoupledAero aero(fast.parts().aero, at_cg, true, ControlDeflections{});
  AeroCoefficients held;
  held.Cm = 0.01;
  aero.hold(held);
  AeroInput in;
  in.alpha_rad = 0.05;
  in.mach = 0.5;
  in.altitude_m = 3000.0;
  in.controls.elevator_rad = 5.0 * std::numbers::pi / 180.0;
  const double with_increment = aero.evaluate(in).Cm;
  EXPECT_GT(std::abs(with_increment - 0.01), 1e-3);  // the F-16's elevator: about -0.1 at 5 deg
  ControlsInFlow f;
  f.elevator = true;
  aero.set_controls_in_flow(f);
  EXPECT_EQ(aero.evaluate(in).Cm, 0.01);
  in.controls.aileron_rad = 0.1;  // not in the flow: its increment, not the elevator's
  const double aileron_only = aero.evaluate(in).Cl;
  EXPECT_GT(std::abs(aileron_only), 1e-3);
}

// The controller emits each transpiration surface's own deflection (elevator -> both tails,
// aileron -> flaperons antisymmetrically) and its rate over the step. Flown on zero CFD loads
// (held) with the fast model's increments: no CFD here.
TEST(CoupledControls, ControllerEmitsTheMappedSurfacesWithRates) {
  const auto fast = flightsim::make_f16_aircraft();
  auto flcs = flightsim::make_flcs("f16");
  trim::TrimTarget target;
  target.airspeed_m_s = 160.0;
  target.altitude_m = 3000.0;
  const auto trimmed = flightsim::trimmed_start(fast, *flcs, target);
  const CoupledAircraft coupled = coupled_aircraft(fast, true);
  const flightsim::AircraftModel& flown = coupled.model;
  const auto& aero = coupled.aero;
  CoupledFlightSpec spec;
  spec.freestream_dynamic_pressure_Pa = 1.0e4;
  spec.surfaces = fighter_surfaces();
  const flightsim::PilotInputs trim_pilot = trimmed.pilot;
  CoupledFlightController controller(
      flown, aero, *flcs,
      [trim_pilot] {
        return flightsim::make_maneuver("roll_360", {{"start_s", 0.0}}, trim_pilot);
      },
      trimmed.state, spec);
  solver::ControllerInput in;
  in.time_step_s = 0.02;
  in.pose = controller.initial_pose();
  std::map<std::string, double> was;
  double largest_aileron = 0;
  for (int k = 0; k < 10; ++k) {
    in.step = k;
    in.time_s = 0.02 * k;
    const auto out = controller.advance(in);
    in.pose = out.pose;
    const auto& d = out.deflections_rad;
    EXPECT_EQ(d.at("htail_left"), d.at("elevator"));
    EXPECT_EQ(d.at("htail_right"), d.at("elevator"));
    EXPECT_EQ(d.at("flaperon_right"), d.at("aileron"));
    EXPECT_EQ(d.at("flaperon_left"), -d.at("aileron"));
    EXPECT_EQ(d.at("lef_left"), d.at("leading_edge_flap"));
    if (k > 0) {
      for (const char* n : {"htail_left", "flaperon_left", "lef_right", "rudder"}) {
        EXPECT_NEAR(out.deflection_rates_rad_s.at(n), (d.at(n) - was.at(n)) / 0.02, 1e-9) << n;
      }
    }
    largest_aileron = std::max(largest_aileron, std::abs(d.at("aileron")));
    was = d;
  }
  EXPECT_GT(largest_aileron, 1e-2);  // the roll moved the flaperons
}

}  // namespace
}  // namespace vft::sweeps
