// Stevens & Lewis Table 3.6-3 trims, reproduced by vft's trim (NLopt + Newton polish) on the
// Stevens-Lewis F-16 as the book computed it: 3rd-edition tables, the book's air-data routine,
// 1/m = 1.57e-3 1/slug, g = 32.17 ft/s^2, rounded inertia constants, xcg = 0.35.
// Data: ../shared/validation/f16/stevens_lewis/trim_cases_table_3_6_3.json.
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.hpp"
#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "flightsim/f16_models.hpp"
#include "flightsim/propulsion/stevens_lewis_engine.hpp"
#include "flightsim/vehicle/trim_adapter.hpp"
#include "trim/trim_solver.hpp"

namespace vft::flightsim {
namespace {

using units::deg;
using units::ft;

AircraftModel book_trim_f16() {
  AircraftParts parts;
  parts.aero = std::make_shared<StevensLewisAero>();
  parts.engine = std::make_shared<StevensLewisEngine>();
  parts.atmosphere = std::make_shared<StevensLewisAtmosphere>();
  parts.actuators = ActuatorSet::ideal();
  return AircraftModel(parts, stevens_lewis_checkcase_rigid_body(),
                       Eigen::Vector3d(f16_cg_x_m(0.35), 0, 0));
}

// "To the printed 4 digits": the table prints throttle 0.1385, elevator -0.7588 deg, alpha
// 0.03691 rad; agreement to half a unit in the last printed digit.
void expect_printed(double value, double printed, double half_unit, const char* what) {
  EXPECT_NEAR(value, printed, half_unit) << what;
}

TEST(StevensLewisTrim, LevelFlight502FtPerSecondSeaLevel) {
  const AircraftModel f16 = book_trim_f16();
  const TrimmableAircraftModel plant(f16);
  trim::TrimTarget t;
  t.kind = trim::TrimKind::wings_level;
  t.airspeed_m_s = 502.0 * ft;
  t.altitude_m = 0.0;
  const trim::TrimResult r = trim::solve_trim(plant, t);
  ASSERT_TRUE(r.success) << r.report();
  expect_printed(r.controls.throttle, 0.1385, 0.5e-4, "throttle");
  expect_printed(r.controls.elevator_rad / deg, -0.7588, 0.5e-4, "elevator_deg");
  expect_printed(r.state.alpha_rad, 0.03691, 0.5e-5, "alpha");
  expect_printed(r.state.theta_rad, 0.03691, 0.5e-5, "theta");
  // The acceptance bar: the trimmed derivative vector's norm below 1e-8 in SI.
  EXPECT_LT(r.derivative_norm, 1e-8) << r.report();
}

TEST(StevensLewisTrim, CoordinatedTurnPoint3RadPerSecond) {
  const AircraftModel f16 = book_trim_f16();
  const TrimmableAircraftModel plant(f16);
  trim::TrimTarget t;
  t.kind = trim::TrimKind::coordinated_turn;
  t.airspeed_m_s = 502.0 * ft;
  t.altitude_m = 0.0;
  t.turn_rate_rad_s = 0.3;
  const trim::TrimResult r = trim::solve_trim(plant, t);
  ASSERT_TRUE(r.success) << r.report();
  // Published (7 digits): throttle 0.8349601, elevator -1.481766 deg, aileron 0.09553108 deg,
  // rudder -0.4118124 deg, alpha 0.2392628, beta 0.0005061803, phi 1.366289, theta 0.05000808,
  // P -0.01499617, Q 0.2933811, R 0.06084932. Checked to 4 significant digits as the issue asks.
  const auto four = [](double v, double p, const char* what) {
    EXPECT_NEAR(v, p, 0.5e-3 * std::fabs(p)) << what;
  };
  four(r.controls.throttle, 0.8349601, "throttle");
  four(r.controls.elevator_rad / deg, -1.481766, "elevator_deg");
  four(r.controls.aileron_rad / deg, 0.09553108, "aileron_deg");
  four(r.controls.rudder_rad / deg, -0.4118124, "rudder_deg");
  four(r.state.alpha_rad, 0.2392628, "alpha");
  four(r.state.beta_rad, 0.0005061803, "beta");
  four(r.state.phi_rad, 1.366289, "phi");
  four(r.state.theta_rad, 0.05000808, "theta");
  four(r.state.p_rad_s, -0.01499617, "P");
  four(r.state.q_rad_s, 0.2933811, "Q");
  four(r.state.r_rad_s, 0.06084932, "R");
  four(r.state.engine_power, 64.12363, "pow");
  EXPECT_LT(r.derivative_norm, 1e-8) << r.report();
}

TEST(StevensLewisTrim, ImpossibleTrimFailsClearly) {
  const AircraftModel f16 = book_trim_f16();
  const TrimmableAircraftModel plant(f16);
  trim::TrimTarget t;
  t.airspeed_m_s = 30.0;  // far below the F-16's stall speed
  const trim::TrimResult r = trim::solve_trim(plant, t);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("no trim exists for wings-level flight at V = 30.0 m/s"),
            std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("below stall speed"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace vft::flightsim
