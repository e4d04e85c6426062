// Limit checks and departure/spin detection on a flown maneuver's time history:
//   alpha_limit        max alpha against the alpha limit (deg)
//   beta_limit         max |beta| against the sideslip limit (deg)
//   nz_limit           load factor inside [nz_min, nz_max] (g; the smaller of the two margins)
//   uncommanded_rate   max |p| and |r| in a maneuver that commands neither (pitch doublet,
//                      max-g pull-up) (deg/s)
//   yaw_divergence     max |r| over the last tail_s of the run after the pilot's inputs have
//                      ended (the last change of stick or pedal in the history): a yaw rate that
//                      persists or grows with the controls at trim is a directional divergence
//                      (deg/s); not evaluated when the inputs last until less than 0.5 s before
//                      the end (the wind-up turn holds its inputs to the end)
//   spin               max |r| while alpha is above the spin alpha (deg/s)
//   loss_of_control    alpha beyond the departure alpha, airspeed below the minimum, or a
//                      non-finite state (margin in deg of alpha to the departure alpha; -inf for
//                      the other two)
#pragma once

#include <string>
#include <vector>

#include "flightsim/screening/criterion.hpp"
#include "flightsim/screening/screening_spec.hpp"
#include "flightsim/simulation/time_history.hpp"

namespace vft::flightsim::screening {

struct ManeuverSummary {
  double alpha_min_rad = 0, alpha_max_rad = 0, beta_max_abs_rad = 0;
  double p_max_abs_rad_s = 0, r_max_abs_rad_s = 0, r_tail_max_abs_rad_s = 0;
  double r_max_abs_at_high_alpha_rad_s = 0;  // |r| while alpha > spin alpha
  double nz_min_g = 1, nz_max_g = 1, airspeed_min_m_s = 0;
  double inputs_end_s = 0;      // last instant at which a pilot input differed from the start's
  bool tail_evaluated = false;  // the run went on at least 0.5 s after the inputs ended
  bool finite = true;
};

ManeuverSummary summarize(const TimeHistory& history, const CriteriaLimits& limits);

// Whether a built-in maneuver commands roll or yaw (its uncommanded-rate check is then off).
bool commands_lateral(const std::string& maneuver_name);

std::vector<CriterionResult> maneuver_criteria(const ManeuverSummary& s,
                                               const CriteriaLimits& limits,
                                               const ManeuverSpec& maneuver);

}  // namespace vft::flightsim::screening
