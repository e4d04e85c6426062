// What the screening finds, per loadout and per flight condition.
#pragma once

#include <string>
#include <vector>

#include "core/aircraft.hpp"
#include "core/mass_properties.hpp"
#include "flightsim/criteria/departure.hpp"
#include "flightsim/screening/criterion.hpp"
#include "flightsim/screening/maneuver_checks.hpp"
#include "trim/flying_qualities.hpp"
#include "trim/modes.hpp"

namespace vft::flightsim::screening {

struct ManeuverOutcome {
  std::string label, name;
  double duration_s = 0;
  ManeuverSummary summary;
  double risk = 0;      // the largest of its criteria
  double severity = 0;  // likewise (criterion.hpp): ranks equal risks
};

struct ConditionResult {
  std::size_t loadout = 0, condition = 0;  // indices into the spec
  double mach = 0, altitude_m = 0, airspeed_m_s = 0;
  bool trimmed = false;
  std::string trim_message;
  double trim_alpha_rad = 0, trim_elevator_rad = 0, trim_aileron_rad = 0, trim_rudder_rad = 0;
  double trim_throttle = 0;
  std::vector<trim::Mode> modes;               // bare airframe, longitudinal then lateral
  trim::FlyingQualities flying_qualities;      // bare airframe (informational)
  std::vector<DepartureParameters> departure;  // over the spec's alpha sweep
  double maneuver_alpha_min_rad = 0, maneuver_alpha_max_rad = 0;  // range the criteria cover
  std::vector<ManeuverOutcome> maneuvers;
  std::vector<CriterionResult> criteria;  // condition and maneuver criteria together
  double risk = 0;                        // max of the criteria's risks
  double severity = 0;                    // max of the criteria's severities (ranks equal risks)
  std::size_t worst = 0;                  // index of the most severe criterion (its risk: risk)
  bool flagged = false;
  std::string flag_reason;  // "threshold", "top_n"
};

struct LoadoutSummary {
  Loadout loadout;
  MassProperties mass;
  Eigen::Vector3d cg_shift_m = Eigen::Vector3d::Zero();  // from the clean aircraft's cg
  InertiaComponents inertia_change;                      // minus the clean aircraft's
  double lateral_cg_m = 0;                               // cg y: lateral asymmetry
  std::string increment_basis;                           // clean, given, measured, estimated, none
  std::vector<std::string> increment_missing;
};

struct ScreeningResults {
  std::vector<LoadoutSummary> loadouts;
  std::vector<ConditionResult> conditions;  // loadout-major: index = loadout * nc + condition
};

}  // namespace vft::flightsim::screening
