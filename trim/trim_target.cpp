#include "trim/trim_target.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/units.hpp"

namespace vft::trim {

std::string to_string(TrimKind k) {
  switch (k) {
    case TrimKind::wings_level:
      return "wings_level";
    case TrimKind::coordinated_turn:
      return "coordinated_turn";
    case TrimKind::pull_up:
      return "pull_up";
    case TrimKind::steady_roll:
      return "steady_roll";
    case TrimKind::steady_heading_sideslip:
      return "steady_heading_sideslip";
  }
  return "?";
}

TrimKind trim_kind_from_string(const std::string& s) {
  for (auto k : {TrimKind::wings_level, TrimKind::coordinated_turn, TrimKind::pull_up,
                 TrimKind::steady_roll, TrimKind::steady_heading_sideslip}) {
    if (to_string(k) == s) return k;
  }
  throw std::invalid_argument(
      fmt::format("unknown trim target '{}' (expected one of: "
                  "wings_level, coordinated_turn, pull_up, steady_roll, "
                  "steady_heading_sideslip)",
                  s));
}

double TrimTarget::turn_rate_for_load_factor(double n, double airspeed_m_s, double gravity_m_s2) {
  if (!(n >= 1.0)) throw std::invalid_argument(fmt::format("load factor {} < 1 g", n));
  return gravity_m_s2 * std::sqrt(n * n - 1.0) / airspeed_m_s;
}

std::string TrimTarget::describe() const {
  std::string what;
  switch (kind) {
    case TrimKind::wings_level:
      what = "wings-level flight";
      break;
    case TrimKind::coordinated_turn:
      what = fmt::format("a coordinated turn at {:.4g} rad/s", turn_rate_rad_s);
      break;
    case TrimKind::pull_up:
      what = fmt::format("a pull-up at q = {:.4g} rad/s", pitch_rate_rad_s);
      break;
    case TrimKind::steady_roll:
      what = fmt::format("a steady roll at {:.4g} rad/s", roll_rate_rad_s);
      break;
    case TrimKind::steady_heading_sideslip:
      what =
          fmt::format("a steady-heading sideslip at beta = {:.3g} deg", sideslip_rad / units::deg);
      break;
  }
  return fmt::format("{} at V = {:.1f} m/s, h = {:.0f} m, gamma = {:.2f} deg", what, airspeed_m_s,
                     altitude_m, flight_path_angle_rad / units::deg);
}

const std::array<const char*, kTrimFreeCount>& free_variable_names(TrimKind k) {
  static const std::array<const char*, kTrimFreeCount> with_beta = {
      "throttle", "elevator_rad", "aileron_rad", "rudder_rad", "alpha_rad", "beta_rad"};
  static const std::array<const char*, kTrimFreeCount> with_phi = {
      "throttle", "elevator_rad", "aileron_rad", "rudder_rad", "alpha_rad", "phi_rad"};
  return k == TrimKind::steady_heading_sideslip ? with_phi : with_beta;
}

double theta_for_flight_path(double alpha, double beta, double phi, double gamma) {
  const double a = std::cos(alpha) * std::cos(beta);
  const double b =
      std::sin(phi) * std::sin(beta) + std::cos(phi) * std::sin(alpha) * std::cos(beta);
  const double sg = std::sin(gamma);
  if (sg == 0.0) return std::atan2(b, a);  // level: tan(theta) = b / a
  const double num = a * b + sg * std::sqrt(a * a - sg * sg + b * b);
  return std::atan(num / (a * a - sg * sg));
}

double phi_for_coordinated_turn(double turn_rate, double airspeed, double gravity, double alpha,
                                double beta, double gamma) {
  const double G = turn_rate * airspeed / gravity;
  if (G == 0.0) return 0.0;
  const double ta = std::tan(alpha), cb = std::cos(beta), sb = std::sin(beta);
  const double a = 1.0 - G * ta * sb;
  const double b = std::sin(gamma) / cb;
  const double c = 1.0 + G * G * cb * cb;
  const double num = (a - b * b) + b * ta * std::sqrt(c * (1.0 - b * b) + G * G * sb * sb);
  const double den = a * a - b * b * (1.0 + c * ta * ta);
  return std::atan(G * cb / std::cos(alpha) * num / den);
}

void assemble(const TrimTarget& t, const FreeVector& f, const TrimmableAircraft& aircraft,
              TrimState& x, TrimControls& u) {
  u = {f[0], f[1], f[2], f[3]};
  x = TrimState{};
  x.airspeed_m_s = t.airspeed_m_s;
  x.altitude_m = t.altitude_m;
  x.psi_rad = t.heading_rad;
  x.alpha_rad = f[4];
  x.engine_power = aircraft.equilibrium_engine_power(u.throttle);
  const double gamma = t.flight_path_angle_rad;
  if (t.kind == TrimKind::steady_heading_sideslip) {
    x.beta_rad = t.sideslip_rad;
    x.phi_rad = f[5];
  } else {
    x.beta_rad = f[5];
  }
  if (t.kind == TrimKind::coordinated_turn) {
    x.phi_rad = phi_for_coordinated_turn(t.turn_rate_rad_s, t.airspeed_m_s, aircraft.gravity_m_s2(),
                                         x.alpha_rad, x.beta_rad, gamma);
  }
  x.theta_rad = theta_for_flight_path(x.alpha_rad, x.beta_rad, x.phi_rad, gamma);
  switch (t.kind) {
    case TrimKind::coordinated_turn: {
      // Body rates of a steady turn at psi_dot about the vertical (Stevens & Lewis 3.6-4).
      const double w = t.turn_rate_rad_s;
      x.p_rad_s = -w * std::sin(x.theta_rad);
      x.q_rad_s = w * std::sin(x.phi_rad) * std::cos(x.theta_rad);
      x.r_rad_s = w * std::cos(x.phi_rad) * std::cos(x.theta_rad);
      break;
    }
    case TrimKind::pull_up:
      x.q_rad_s = t.pitch_rate_rad_s;
      break;
    case TrimKind::steady_roll: {
      // Rotation about the velocity vector: body rates W^T (w, 0, 0).
      const double w = t.roll_rate_rad_s;
      x.p_rad_s = w * std::cos(x.alpha_rad) * std::cos(x.beta_rad);
      x.q_rad_s = w * std::sin(x.beta_rad);
      x.r_rad_s = w * std::sin(x.alpha_rad) * std::cos(x.beta_rad);
      break;
    }
    default:
      break;
  }
}

std::array<double, 6> residuals(const TrimTarget& t, const TrimDerivative& d) {
  return {d.airspeed_dot / t.airspeed_m_s, d.alpha_dot, d.beta_dot, d.p_dot, d.q_dot, d.r_dot};
}

}  // namespace vft::trim
