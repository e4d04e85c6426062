// The F-16 models by name, as users choose them on the command line and in files:
//   aero:   stevens_lewis (default; the book's 3rd-edition tables, reproduces Table 3.5-2),
//           stevens_lewis_daveml (the NASA DAVE-ML / Morelli-corrected cells),
//           morelli (Morelli's 1998 global polynomials), hifi_tp1538 (NASA TP-1538, alpha to
//           90 deg with LEF effects), daveml (NASA's F16_aero.dml through the DAVE-ML reader)
//   engine: stevens_lewis (default; F100 with power lag), daveml (F16_prop.dml), none
// and the Stevens & Lewis F-16's rigid-body data in SI.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/aero_model.hpp"
#include "core/mass_properties.hpp"
#include "flightsim/propulsion/engine.hpp"
#include "flightsim/rigid_body/equations_of_motion.hpp"
#include "flightsim/vehicle/aircraft_model.hpp"

namespace vft::flightsim {

const std::vector<std::string>& f16_aero_model_names();
const std::vector<std::string>& f16_engine_names();

// std::invalid_argument listing the choices for an unknown name.
std::shared_ptr<const AeroModel> make_f16_aero(const std::string& name);
std::shared_ptr<const Engine> make_f16_engine(const std::string& name);  // nullptr for "none"

// Stevens & Lewis F-16 mass properties (W = 20,500 lbf; Jxx 9496, Jyy 55814, Jzz 63100,
// Jxz 982 slug ft^2) in SI, with the cg at `xcg` (fraction of the mean chord; the aero
// reference and datum are at 0.35): cg_m = (-(xcg - 0.35) cbar, 0, 0).
MassProperties f16_mass_properties(double xcg = 0.35);
// x position of the cg for a cg at `xcg` of the mean chord (datum at 0.35 cbar).
double f16_cg_x_m(double xcg);

// The rigid-body constants with which Stevens & Lewis computed their published check case and
// trims: 1/m = 1.57e-3 1/slug, g = 32.17 ft/s^2, rounded inertia constants c1..c9.
RigidBodyParameters stevens_lewis_checkcase_rigid_body(
    AttitudeRepresentation attitude = AttitudeRepresentation::euler);

// The F-16 as the simulator flies it by default: the named aero and engine models, F-16
// actuators, US Standard Atmosphere, Stevens & Lewis mass properties at `xcg`.
AircraftModel make_f16_aircraft(const std::string& aero = "stevens_lewis",
                                const std::string& engine = "stevens_lewis", double xcg = 0.35);
// The same with any aero model (e.g. a surrogate of another airframe flown with the F-16's mass,
// actuators and engine: the coupled run's fast model, sweeps/coupled_run.hpp).
AircraftModel make_f16_aircraft(std::shared_ptr<const AeroModel> aero, const std::string& engine,
                                double xcg);

}  // namespace vft::flightsim
