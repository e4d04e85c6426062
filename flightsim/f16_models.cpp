#include "flightsim/f16_models.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "core/units.hpp"
#include "flightsim/aero/hifi_tp1538_aero.hpp"
#include "flightsim/aero/morelli_aero.hpp"
#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "flightsim/daveml/daveml_aero_model.hpp"
#include "flightsim/daveml/daveml_thrust_model.hpp"
#include "flightsim/propulsion/stevens_lewis_engine.hpp"

namespace vft::flightsim {

namespace {
constexpr double kCbar_ft = 11.32;
constexpr double kXcgReference = 0.35;
}  // namespace

const std::vector<std::string>& f16_aero_model_names() {
  static const std::vector<std::string> names = {"stevens_lewis", "stevens_lewis_daveml", "morelli",
                                                 "hifi_tp1538", "daveml"};
  return names;
}

const std::vector<std::string>& f16_engine_names() {
  static const std::vector<std::string> names = {"stevens_lewis", "daveml", "none"};
  return names;
}

std::shared_ptr<const AeroModel> make_f16_aero(const std::string& name) {
  if (name == "stevens_lewis") return std::make_shared<StevensLewisAero>();
  if (name == "stevens_lewis_daveml") {
    return std::make_shared<StevensLewisAero>(StevensLewisTables::daveml_morelli);
  }
  if (name == "morelli") return std::make_shared<MorelliAero>();
  if (name == "hifi_tp1538") return std::make_shared<HifiTp1538Aero>();
  if (name == "daveml") return std::make_shared<DavemlAeroModel>(make_f16_daveml_aero_model());
  throw std::invalid_argument(fmt::format("unknown aero model '{}' (expected one of: {})", name,
                                          fmt::join(f16_aero_model_names(), ", ")));
}

std::shared_ptr<const Engine> make_f16_engine(const std::string& name) {
  if (name == "stevens_lewis") return std::make_shared<StevensLewisEngine>();
  if (name == "daveml") return std::make_shared<DavemlEngine>(make_f16_daveml_thrust_model());
  if (name == "none") return nullptr;
  throw std::invalid_argument(fmt::format("unknown engine '{}' (expected one of: {})", name,
                                          fmt::join(f16_engine_names(), ", ")));
}

double f16_cg_x_m(double xcg) { return -(xcg - kXcgReference) * kCbar_ft * units::ft; }

MassProperties f16_mass_properties(double xcg) {
  MassProperties m;
  m.mass_kg = 20500.0 * units::lbm;  // weight 20,500 lbf at standard gravity
  m.cg_m = {f16_cg_x_m(xcg), 0.0, 0.0};
  m.inertia_kg_m2 =
      MassProperties::tensor({9496.0 * units::slug_ft2, 55814.0 * units::slug_ft2,
                              63100.0 * units::slug_ft2, 0.0, 982.0 * units::slug_ft2, 0.0});
  return m;
}

RigidBodyParameters stevens_lewis_checkcase_rigid_body(AttitudeRepresentation attitude) {
  // c1..c9 as printed (model_constants.json); their units are those of 1/(slug ft^2) for the
  // c3, c4, c7, c9 terms and dimensionless for the rest. In SI a moment in N m needs
  // 1/(kg m^2): divide those four by units::slug_ft2.
  const double k = 1.0 / units::slug_ft2;
  const double c[9] = {-0.770,  0.02755,      1.055e-4 * k, 1.642e-6 * k, 0.9604,
                       0.01759, 1.792e-5 * k, -0.7336,      1.587e-5 * k};
  RigidBodyParameters p;
  p.mass_kg = units::slug / 1.57e-3;
  p.moment = MomentEquation::from_stevens_lewis_constants(c);
  p.gravity_m_s2 = 32.17 * units::ft;
  p.attitude = attitude;
  return p;
}

AircraftModel make_f16_aircraft(const std::string& aero, const std::string& engine, double xcg) {
  return make_f16_aircraft(make_f16_aero(aero), engine, xcg);
}

AircraftModel make_f16_aircraft(std::shared_ptr<const AeroModel> aero, const std::string& engine,
                                double xcg) {
  AircraftParts parts;
  parts.aero = std::move(aero);
  parts.engine = make_f16_engine(engine);
  parts.actuators = ActuatorSet::f16();
  return AircraftModel(parts, f16_mass_properties(xcg));
}

}  // namespace vft::flightsim
