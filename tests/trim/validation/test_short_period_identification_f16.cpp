// The short-period identification (trim/short_period_identification.hpp) on the nonlinear
// Stevens & Lewis F-16 flown through a pitch doublet with the stick straight on the elevator
// (FLCS "none"): the mode it finds against the eigenvalues of the same aircraft's linear model
// at the same trim (trim/linearize.hpp, trim/modes.hpp). The identification is what `vft
// compare` applies to a coupled run and its fast simulation; this is its check on an aircraft
// whose linear model is known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/units.hpp"
#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "flightsim/f16_models.hpp"
#include "flightsim/flcs/flcs_factory.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/propulsion/stevens_lewis_engine.hpp"
#include "flightsim/simulation/simulator.hpp"
#include "flightsim/simulation/trimmed_start.hpp"
#include "flightsim/vehicle/trim_adapter.hpp"
#include "trim/linearize.hpp"
#include "trim/modes.hpp"
#include "trim/short_period_identification.hpp"

namespace vft::flightsim {
namespace {

TEST(ShortPeriodIdentificationF16, DoubletGivesTheLinearModelsShortPeriod) {
  // xcg 0.30: the book F-16 is statically stable there and its short period a complex pair
  // (test_f16_linear_model.cpp); 502 ft/s at sea level, its trim.
  AircraftParts parts;
  parts.aero = std::make_shared<StevensLewisAero>();
  parts.engine = std::make_shared<StevensLewisEngine>();
  parts.actuators = ActuatorSet::f16();
  const AircraftModel f16(parts, f16_mass_properties(0.30));
  auto flcs = make_flcs("none");
  trim::TrimTarget target;
  target.airspeed_m_s = 502.0 * units::ft;
  target.altitude_m = 0.0;
  const TrimmedStart start = trimmed_start(f16, *flcs, target);

  const TrimmableAircraftModel plant(f16);
  const trim::LinearModel lon =
      trim::linearize(plant, start.trim.state, start.trim.controls).longitudinal();
  const trim::ModeSet modes = trim::longitudinal_modes(lon);
  const trim::Mode* sp = modes.first(trim::ModeKind::short_period);
  ASSERT_TRUE(sp && sp->oscillatory) << modes.report();

  // A doublet of 0.04 stick (1 deg of elevator), 0.3 s each way from 0.5 s; 4 s.
  auto pilot = make_maneuver(
      "pitch_doublet", {{"start_s", 0.5}, {"pulse_s", 0.3}, {"amplitude", 0.04}}, start.pilot);
  SimulationOptions options;
  options.step_s = 0.005;
  options.duration_s = 4.0;
  Simulator sim(f16, *flcs, *pilot, options);
  const TimeHistory h = sim.run(start.state).history;
  const auto r =
      trim::identify_short_period(h.column("time_s"), h.column("alpha_rad"), h.column("q_rad_s"),
                                  h.column("elevator_rad"), 0.0, options.duration_s);
  std::printf("linear model: short period %.4f rad/s, damping ratio %.4f\nidentified:   %s\n",
              sp->natural_frequency_rad_s, sp->damping_ratio, r.describe().c_str());
  // The identification fits the two-state short-period equations; the linear model's mode also
  // has the speed and attitude coupling (the two-state approximation is within 1 % of it at
  // xcg 0.30, test_f16_linear_model.cpp), and the doublet's 1 deg of elevator keeps alpha within
  // a degree of trim, where the tables are nearly linear. Measured: 0.06 % on the frequency,
  // 0.25 % on the damping ratio. 1 % and 2 % bound the approximation's error with margin; the
  // consistency loop asks 10 % and 20 % (issue 12), so the method adds little to what it measures.
  EXPECT_NEAR(r.natural_frequency_rad_s, sp->natural_frequency_rad_s,
              0.01 * sp->natural_frequency_rad_s);
  EXPECT_NEAR(r.damping_ratio, sp->damping_ratio, 0.02 * sp->damping_ratio);
  EXPECT_TRUE(r.oscillatory);
}

}  // namespace
}  // namespace vft::flightsim
