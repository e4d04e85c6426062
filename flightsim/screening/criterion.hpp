// One screening criterion evaluated for a loadout at a flight condition (and, for maneuver
// criteria, in one maneuver): the measured value, its limit, the margin to it and the risk.
//
// Risk (docs/screening.md): r = clamp(1 - margin / scale, 0, 2). A margin of at least `scale`
// (comfortably inside) gives 0, a margin of 0 (on the limit) 1, a violation by `scale` or more
// 2. A failed trim or a non-finite state has margin -infinity and risk 2.
//
// Severity: the same 1 - margin / scale unclamped (+infinity for a non-finite margin). Results of
// equal risk, above all the many at 2, are ranked by it: a sideslip limit exceeded by 7 deg before
// one exceeded by 1 deg, not in the order the screening flew them.
#pragma once

#include <string>

namespace vft::flightsim::screening {

struct CriterionResult {
  std::string name;      // "alpha_limit", "cn_beta_dyn", ... (docs/screening.md)
  std::string maneuver;  // the maneuver's label; empty for condition criteria (trim, departure)
  double value = 0;      // what was measured, in `unit`
  double limit = 0;      // in `unit`
  double margin = 0;     // inside (+) or beyond (-) the limit, in `unit`
  double scale = 1;      // margin at which the risk reaches 0, in `unit`
  double risk = 0;
  double severity = 0;      // 1 - margin / scale, unclamped
  std::string unit;         // "deg", "g", "deg/s", "1/deg", "m/s", "1"
  std::string note;         // e.g. the alpha where a departure parameter was lowest
  double at_alpha_rad = 0;  // departure criteria: the alpha of the lowest value
};

double risk_of_margin(double margin, double scale);
double severity_of_margin(double margin, double scale);

// The ranking every ordered output uses: the higher risk first, equal risks by severity.
inline bool ranks_above(double risk_a, double severity_a, double risk_b, double severity_b) {
  if (risk_a != risk_b) return risk_a > risk_b;
  return severity_a > severity_b;
}

// A criterion with its risk filled in.
CriterionResult make_criterion(std::string name, std::string maneuver, double value, double limit,
                               double margin, double scale, std::string unit,
                               std::string note = {});

}  // namespace vft::flightsim::screening
