#include "flightsim/screening/criterion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vft::flightsim::screening {

double risk_of_margin(double margin, double scale) {
  if (std::isnan(margin)) return 2.0;
  return std::clamp(1.0 - margin / scale, 0.0, 2.0);
}

double severity_of_margin(double margin, double scale) {
  if (!std::isfinite(margin) && !(margin > 0)) return std::numeric_limits<double>::infinity();
  return 1.0 - margin / scale;
}

CriterionResult make_criterion(std::string name, std::string maneuver, double value, double limit,
                               double margin, double scale, std::string unit, std::string note) {
  CriterionResult c;
  c.name = std::move(name);
  c.maneuver = std::move(maneuver);
  c.value = value;
  c.limit = limit;
  c.margin = margin;
  c.scale = scale;
  c.risk = risk_of_margin(margin, scale);
  c.severity = severity_of_margin(margin, scale);
  c.unit = std::move(unit);
  c.note = std::move(note);
  return c;
}

}  // namespace vft::flightsim::screening
