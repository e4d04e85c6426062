// The DAVE-ML adapters: DavemlAeroModel's unit conversions and airspeed choice on a small
// synthetic file whose outputs echo its inputs, the F-16 adapter's sign conventions, and the
// thrust model and Engine around NASA's F16_prop.dml.
#include <gtest/gtest.h>

#include <cmath>

#include "core/atmosphere.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "flightsim/daveml/daveml_aero_model.hpp"
#include "flightsim/daveml/daveml_thrust_model.hpp"
#include "tests/flightsim/test_daveml_support.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim::daveml {
namespace {

using testing::davefunc;
using testing::load_text;

// Inputs V (ft/s), alpha (deg), p (rad/s), el (deg); outputs
// cx = alpha, cy = V, cz = p b / 2V (b = 40 ft in the file), cl = el, cm = 0, cn = 0.
const char* kEcho = R"(
<variableDef name="V" varID="V" units="ft_s" minValue="0.1"><isInput/></variableDef>
<variableDef name="alpha" varID="alpha" units="deg"><isInput/></variableDef>
<variableDef name="p" varID="p" units="rad_s"><isInput/></variableDef>
<variableDef name="el" varID="el" units="deg"><isInput/></variableDef>
<variableDef name="span" varID="b" units="ft" initialValue="40"/>
<variableDef name="zero" varID="zero" units="nd" initialValue="0"/>
<variableDef name="phat" varID="phat" units="nd"><calculation><math><apply><divide/>
  <apply><times/><ci>p</ci><ci>b</ci></apply><apply><times/><cn>2</cn><ci>V</ci></apply>
</apply></math></calculation></variableDef>)";

DavemlAeroMapping echo_mapping() {
  DavemlAeroMapping m;
  m.inputs = {{"V", DavemlAeroQuantity::true_airspeed_m_s, 1.0 / units::ft},
              {"alpha", DavemlAeroQuantity::alpha_rad, 1.0 / units::deg},
              {"p", DavemlAeroQuantity::p_rad_s, 1.0},
              {"el", DavemlAeroQuantity::elevator_rad, 1.0 / units::deg}};
  m.coefficients = {"alpha", "V", "phat", "el", "zero", "zero"};
  m.area_m2 = {2.0, "", 1.0};
  m.span_m = {std::nullopt, "b", units::ft};
  m.chord_m = {0.5, "", 1.0};
  m.moment_reference_m = Eigen::Vector3d(0.1, 0, 0);
  return m;
}

// Unit conversions are a multiplication and a division by exact factors: round-off only.
constexpr ::vft::testing::Tolerance kAdapterRoundOff{1e-13, 1e-15};

TEST(DavemlAeroAdapter, ConvertsUnitsAndPassesTheNonDimensionalRatesThrough) {
  const DavemlAeroModel aero(load_text(davefunc(kEcho)), echo_mapping());
  const ReferenceGeometry ref = aero.reference();
  EXPECT_EQ(ref.area_m2, 2.0);
  EXPECT_EQ(ref.span_m, 40.0 * units::ft);  // read from the file's variable b
  EXPECT_EQ(ref.chord_m, 0.5);
  EXPECT_EQ(ref.moment_reference_m.x(), 0.1);

  AeroInput in;
  in.mach = 0.8;
  in.altitude_m = 5000;
  in.alpha_rad = 0.1;
  in.p_hat = 0.02;
  in.controls.elevator_rad = -0.05;
  const double V = 0.8 * standard_atmosphere(5000).speed_of_sound_m_s;
  EXPECT_CLOSE(aero.representative_airspeed_m_s(in), V, kAdapterRoundOff);
  const AeroCoefficients c = aero.evaluate(in);
  EXPECT_CLOSE(c.CX, units::to_deg(0.1), kAdapterRoundOff);
  EXPECT_CLOSE(c.CY, V / units::ft, kAdapterRoundOff);
  EXPECT_CLOSE(c.CZ, 0.02, kAdapterRoundOff);  // p b / 2V: the p_hat the adapter was given
  EXPECT_CLOSE(c.Cl, units::to_deg(-0.05), kAdapterRoundOff);
  EXPECT_EQ(c.reference.span_m, ref.span_m);

  in.mach = 0;  // the fallback airspeed; p_hat still comes through
  EXPECT_EQ(aero.representative_airspeed_m_s(in), 100.0);
  EXPECT_CLOSE(aero.evaluate(in).CZ, 0.02, kAdapterRoundOff);
  EXPECT_CLOSE(aero.evaluate(in).CY, 100.0 / units::ft, kAdapterRoundOff);
}

TEST(DavemlAeroAdapter, MappingNamesThatAreNotInTheModelAreErrors) {
  DavemlAeroMapping not_an_input = echo_mapping();
  not_an_input.inputs[0].var_id = "phat";
  EXPECT_THROW(DavemlAeroModel(load_text(davefunc(kEcho)), not_an_input), InputError);
  DavemlAeroMapping no_output = echo_mapping();
  no_output.coefficients[2] = "cz";
  EXPECT_THROW(DavemlAeroModel(load_text(davefunc(kEcho)), no_output), InputError);
  DavemlAeroMapping no_span = echo_mapping();
  no_span.span_m.var_id = "bspan";
  EXPECT_THROW(DavemlAeroModel(load_text(davefunc(kEcho)), no_span), InputError);
}

TEST(DavemlAeroAdapter, F16SignConventionsAreThoseOfAeroModel) {
  // core/aero_model.hpp: elevator + TE down gives a nose-down moment, aileron + a left-wing-down
  // rolling moment, rudder + (TE left) a nose-left yawing moment. Finite differences of 1e-4 rad
  // on multilinear tables: the signs are unambiguous.
  const DavemlAeroModel aero = make_f16_daveml_aero_model();
  EXPECT_NE(aero.name().find("F-16"), std::string::npos);
  AeroInput in;
  in.mach = 0.5;
  in.altitude_m = 3000;
  in.alpha_rad = units::to_rad(5);
  const AeroJacobian J = aero.jacobian(in);
  const auto col = [](AeroVariable v) { return static_cast<int>(v); };
  EXPECT_LT(J(4, col(AeroVariable::elevator)), 0);  // dCm/d(elevator)
  EXPECT_LT(J(3, col(AeroVariable::aileron)), 0);   // dCl/d(aileron)
  EXPECT_LT(J(5, col(AeroVariable::rudder)), 0);    // dCn/d(rudder)
  EXPECT_LT(J(3, col(AeroVariable::p_hat)), 0);     // roll damping Clp
  EXPECT_LT(J(4, col(AeroVariable::q_hat)), 0);     // pitch damping Cmq
  EXPECT_GT(J(5, col(AeroVariable::beta)), 0);      // weathercock stability Cn_beta at 5 deg
}

TEST(DavemlThrust, F16ThrustInSIAndTheEngineAroundIt) {
  const DavemlThrustModel thrust = make_f16_daveml_thrust_model();
  // Table corners (the file's own check values), converted exactly from lbf to N.
  EXPECT_DOUBLE_EQ(thrust.thrust_N(0, 0, 0), 1060.0 * units::lbf);
  EXPECT_DOUBLE_EQ(thrust.thrust_N(50, 0, 0), 12680.0 * units::lbf);
  EXPECT_DOUBLE_EQ(thrust.thrust_N(100, 1.0, 50000 * units::ft), 5057.0 * units::lbf);
  // Halfway between idle and military at sea level, Mach 0: the file's linear blend.
  EXPECT_NEAR(thrust.thrust_N(25, 0, 0), 0.5 * (1060.0 + 12680.0) * units::lbf, 1e-9);

  const DavemlEngine engine(make_f16_daveml_thrust_model());
  EXPECT_NE(engine.name().find("propulsion"), std::string::npos);
  EXPECT_EQ(engine.commanded_power(0.5), 50.0);
  EXPECT_EQ(engine.commanded_power(1.7), 100.0);
  EXPECT_EQ(engine.commanded_power(-0.2), 0.0);
  EXPECT_EQ(engine.time_constant_s(), 0.05);
  EXPECT_DOUBLE_EQ(engine.power_rate(40.0, 50.0), 200.0);  // 10 % error / 0.05 s
  EXPECT_EQ(engine.power_rate(50.0, 50.0), 0.0);
  EXPECT_EQ(engine.angular_momentum_kg_m2_s(), 0.0);
  EXPECT_EQ(engine.thrust_N(50, 0, 0), thrust.thrust_N(50, 0, 0));
  EXPECT_THROW(DavemlEngine(make_f16_daveml_thrust_model(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace vft::flightsim::daveml
