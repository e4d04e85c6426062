#include "flightsim/screening/maneuver_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/units.hpp"

namespace vft::flightsim::screening {

namespace {
constexpr double kInfiniteMargin = std::numeric_limits<double>::infinity();
}  // namespace

ManeuverSummary summarize(const TimeHistory& h, const CriteriaLimits& limits) {
  ManeuverSummary s;
  const std::size_t it = h.column_index("time_s"), ia = h.column_index("alpha_rad"),
                    ib = h.column_index("beta_rad"), ip = h.column_index("p_rad_s"),
                    ir = h.column_index("r_rad_s"), inz = h.column_index("nz_g"),
                    iv = h.column_index("airspeed_m_s");
  const std::size_t n = h.rows();
  if (n == 0) {
    s.finite = false;
    return s;
  }
  const double t_end = h.at(n - 1, it);
  // When the pilot's inputs ended: the last row whose stick or pedal differs from the first's.
  const std::size_t inputs[] = {h.column_index("stick_pitch"), h.column_index("stick_roll"),
                                h.column_index("pedal")};
  for (std::size_t i = n; i-- > 0;) {
    bool moved = false;
    for (const std::size_t c : inputs) moved = moved || std::fabs(h.at(i, c) - h.at(0, c)) > 1e-12;
    if (moved) {
      s.inputs_end_s = h.at(std::min(i + 1, n - 1), it);
      break;
    }
  }
  s.tail_evaluated = t_end - s.inputs_end_s >= 0.5;
  const double tail_from = std::max(s.inputs_end_s, t_end - limits.tail_s);
  s.alpha_min_rad = kInfiniteMargin;
  s.alpha_max_rad = -kInfiniteMargin;
  s.nz_min_g = kInfiniteMargin;
  s.nz_max_g = -kInfiniteMargin;
  s.airspeed_min_m_s = kInfiniteMargin;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = h.at(i, ia), b = h.at(i, ib), p = h.at(i, ip), r = h.at(i, ir);
    const double nz = h.at(i, inz), v = h.at(i, iv);
    if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(p) || !std::isfinite(r) ||
        !std::isfinite(nz) || !std::isfinite(v)) {
      s.finite = false;
      break;
    }
    s.alpha_min_rad = std::min(s.alpha_min_rad, a);
    s.alpha_max_rad = std::max(s.alpha_max_rad, a);
    s.beta_max_abs_rad = std::max(s.beta_max_abs_rad, std::fabs(b));
    s.p_max_abs_rad_s = std::max(s.p_max_abs_rad_s, std::fabs(p));
    s.r_max_abs_rad_s = std::max(s.r_max_abs_rad_s, std::fabs(r));
    if (h.at(i, it) >= tail_from) {
      s.r_tail_max_abs_rad_s = std::max(s.r_tail_max_abs_rad_s, std::fabs(r));
    }
    if (a > limits.spin_alpha_rad) {
      s.r_max_abs_at_high_alpha_rad_s = std::max(s.r_max_abs_at_high_alpha_rad_s, std::fabs(r));
    }
    s.nz_min_g = std::min(s.nz_min_g, nz);
    s.nz_max_g = std::max(s.nz_max_g, nz);
    s.airspeed_min_m_s = std::min(s.airspeed_min_m_s, v);
  }
  return s;
}

bool commands_lateral(const std::string& name) {
  return name != "pitch_doublet" && name != "max_g_pullup";
}

std::vector<CriterionResult> maneuver_criteria(const ManeuverSummary& s, const CriteriaLimits& L,
                                               const ManeuverSpec& m) {
  std::vector<CriterionResult> out;
  const std::string& who = m.label;
  if (!s.finite) {
    out.push_back(make_criterion("loss_of_control", who, std::nan(""),
                                 L.departure_alpha_rad / units::deg, -kInfiniteMargin, 10.0, "deg",
                                 "non-finite state: the run diverged"));
    return out;
  }
  const double d = 1.0 / units::deg;  // rad -> deg
  out.push_back(make_criterion("alpha_limit", who, s.alpha_max_rad * d, L.alpha_max_rad * d,
                               (L.alpha_max_rad - s.alpha_max_rad) * d, 5.0, "deg"));
  out.push_back(make_criterion("beta_limit", who, s.beta_max_abs_rad * d, L.beta_max_rad * d,
                               (L.beta_max_rad - s.beta_max_abs_rad) * d, 5.0, "deg"));
  const double hi = L.nz_max_g - s.nz_max_g, lo = s.nz_min_g - L.nz_min_g;
  out.push_back(make_criterion("nz_limit", who, hi <= lo ? s.nz_max_g : s.nz_min_g,
                               hi <= lo ? L.nz_max_g : L.nz_min_g, std::min(hi, lo), 1.0, "g"));
  if (!commands_lateral(m.name)) {
    const double rate = std::max(s.p_max_abs_rad_s, s.r_max_abs_rad_s);
    out.push_back(
        make_criterion("uncommanded_rate", who, rate * d, L.uncommanded_rate_rad_s * d,
                       (L.uncommanded_rate_rad_s - rate) * d, 10.0, "deg/s",
                       s.p_max_abs_rad_s >= s.r_max_abs_rad_s ? "roll rate" : "yaw rate"));
  }
  if (s.tail_evaluated) {
    out.push_back(make_criterion(
        "yaw_divergence", who, s.r_tail_max_abs_rad_s * d, L.yaw_divergence_rate_rad_s * d,
        (L.yaw_divergence_rate_rad_s - s.r_tail_max_abs_rad_s) * d, 10.0, "deg/s",
        fmt::format("|r| after the inputs ended at {:.2f} s, at most the last {:g} s",
                    s.inputs_end_s, L.tail_s)));
  }
  out.push_back(
      make_criterion("spin", who, s.r_max_abs_at_high_alpha_rad_s * d, L.spin_yaw_rate_rad_s * d,
                     (L.spin_yaw_rate_rad_s - s.r_max_abs_at_high_alpha_rad_s) * d, 10.0, "deg/s",
                     fmt::format("|r| above alpha {:g} deg", L.spin_alpha_rad * d)));
  const double alpha_peak = std::max(s.alpha_max_rad, -s.alpha_min_rad);
  if (s.airspeed_min_m_s < L.min_airspeed_m_s) {
    out.push_back(make_criterion("loss_of_control", who, s.airspeed_min_m_s, L.min_airspeed_m_s,
                                 -kInfiniteMargin, 10.0, "m/s", "airspeed below the minimum"));
  } else {
    out.push_back(make_criterion("loss_of_control", who, alpha_peak * d, L.departure_alpha_rad * d,
                                 (L.departure_alpha_rad - alpha_peak) * d, 10.0, "deg",
                                 "peak |alpha| against the departure alpha"));
  }
  return out;
}

}  // namespace vft::flightsim::screening
