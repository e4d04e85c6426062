// Reading data/aircraft/f16/flcs/f16_flcs.toml into F16FlcsGains through the checked TOML
// reader: every key required and bounded, filters checked for stable denominators, schedules for
// increasing breakpoints, unknown keys rejected.
#include <algorithm>
#include <cstddef>
#include <string>

#include "flightsim/flcs/f16_flcs.hpp"

namespace vft::flightsim {

double GainSchedule::operator()(double v) const {
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), v);
  const auto i = static_cast<std::size_t>(it - x.begin());  // x[i-1] <= v < x[i]
  const double w = (v - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

namespace {

const NumberBounds kPositive = NumberBounds::positive();
const NumberBounds kNonnegative = NumberBounds::nonnegative();
const NumberBounds kAny = NumberBounds::any();

// A lag's break frequency 1/T (rad/s); the sample rate must resolve it (Tustin maps every
// frequency below Nyquist, but a lag far above it would be meaningless).
double break_frequency(const TomlTable& t, std::string_view key) {
  return t.number(key, NumberBounds{0.0, 1e4, true, false});
}

LeadLagCoeffs read_lead_lag(const TomlTable& t, std::string_view key) {
  const auto v = t.number_array(key, 4);
  // (a s + b)/(c s + d) is stable and has no pole at s = 0 when c and d are both > 0.
  if (!(v[2] > 0 && v[3] > 0)) {
    throw t.error(key, "expected a stable LeadLag [a, b, c, d] with c > 0 and d > 0");
  }
  return {v[0], v[1], v[2], v[3]};
}

Filter2Coeffs read_filter2(const TomlTable& t, std::string_view key) {
  const auto v = t.number_array(key, 6);
  // A second-order denominator d s^2 + e s + f is Hurwitz when d, e and f share a sign.
  if (!(v[3] > 0 && v[4] > 0 && v[5] > 0)) {
    throw t.error(key, "expected a stable Filter2 [a, b, c, d, e, f] with d, e, f > 0");
  }
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

GainSchedule schedule(const TomlTable& t, std::string_view x_key, std::string_view y_key,
                      const NumberBounds& y_bounds) {
  GainSchedule s{t.number_array(x_key, 0, kNonnegative), t.number_array(y_key, 0, y_bounds)};
  if (s.y.size() != s.x.size()) {
    throw t.error(y_key, "expected as many values as " + std::string(x_key) + " has (" +
                             std::to_string(s.x.size()) + "), got " + std::to_string(s.y.size()));
  }
  for (std::size_t i = 1; i < s.x.size(); ++i) {
    if (!(s.x[i] > s.x[i - 1])) throw t.error(x_key, "expected strictly increasing breakpoints");
  }
  return s;
}

void read_limits(const TomlTable& t, F16FlcsGains& g) {
  const NumberBounds deflection{0.0, 90.0, true, false};
  g.elevator_limit_deg = t.number("elevator_deg", deflection);
  g.aileron_limit_deg = t.number("aileron_deg", deflection);
  g.rudder_limit_deg = t.number("rudder_deg", deflection);
  g.lef_min_deg = t.number("lef_min_deg", NumberBounds::closed(-90, 90));
  g.lef_max_deg = t.number("lef_max_deg", NumberBounds::closed(-90, 90));
  if (!(g.lef_max_deg > g.lef_min_deg)) {
    throw t.error("lef_max_deg", "expected lef_max_deg > lef_min_deg");
  }
  g.g_command_min_g = t.number("g_command_min_g", NumberBounds{-20.0, 0.0, false, true});
  g.g_command_max_g = t.number("g_command_max_g", NumberBounds{0.0, 20.0, true, false});
}

void read_pitch(const TomlTable& t, F16FlcsGains& g) {
  g.pitch_stick_lag_rad_s = break_frequency(t, "stick_prefilter_lag_rad_s");
  g.g_command_lag_rad_s = break_frequency(t, "g_command_lag_rad_s");
  g.g_command_gain_air = t.number("g_command_gain_air", kPositive);
  g.g_command_gain_ground = t.number("g_command_gain_ground", kPositive);
  g.alpha_lag_rad_s = break_frequency(t, "alpha_lag_rad_s");
  const auto alpha_limits = t.number_array("alpha_feedback_limits_deg", 2);
  if (!(alpha_limits[1] > alpha_limits[0])) {
    throw t.error("alpha_feedback_limits_deg", "expected [min, max] with max > min");
  }
  g.alpha_feedback_min_deg = alpha_limits[0];
  g.alpha_feedback_max_deg = alpha_limits[1];
  g.q_lag_rad_s = break_frequency(t, "q_lag_rad_s");
  g.q_washout = read_lead_lag(t, "q_washout");
  g.nz_lag_rad_s = break_frequency(t, "nz_lag_rad_s");
  g.aoa_limiter_onset_deg = t.number("aoa_limiter_onset_deg", NumberBounds::closed(0, 90));
  g.aoa_limiter_gain = t.number("aoa_limiter_gain", kNonnegative);
  g.aoa_limiter_q_gain = t.number("aoa_limiter_q_gain", kNonnegative);
  g.sca_alpha_gain = t.number("sca_alpha_gain", kNonnegative);
  g.sca_q_gain_air = t.number("sca_q_gain_air", kNonnegative);
  g.sca_q_gain_ground = t.number("sca_q_gain_ground", kNonnegative);
  g.sca_nz_gain = t.number("sca_nz_gain", kPositive);
  g.sca_bias_base_deg = t.number("sca_bias_base_deg", kAny);
  g.sca_bias_air_deg = t.number("sca_bias_air_deg", kAny);
  g.sca_bias_air_lag_rad_s = break_frequency(t, "sca_bias_air_lag_rad_s");
  g.sca_bias_landing_deg = t.number("sca_bias_landing_deg", kAny);
  g.sca_bias_landing_lag_rad_s = break_frequency(t, "sca_bias_landing_lag_rad_s");
  g.sca_leadlag = read_lead_lag(t, "sca_leadlag");
  g.sca_filter2 = read_filter2(t, "sca_filter2");
  g.pitch_forward_gain = t.number("forward_gain", kPositive);
  g.integrator_gain = t.number("integrator_gain", kPositive);
  g.integrator_limit_feedback_gain = t.number("integrator_limit_feedback_gain", kNonnegative);
  g.integrator_ground_decay = t.number("integrator_ground_decay", kNonnegative);
  g.alpha_feedback_gain = t.number("alpha_feedback_gain", kAny);
  g.differential_tail_gain = t.number("differential_tail_gain", kNonnegative);
  g.command_feedforward_gain = t.number("command_feedforward_gain", NumberBounds::closed(0, 2));
  g.command_feedforward_min_airspeed_m_s =
      t.number("command_feedforward_min_airspeed_m_s", kPositive);
}

void read_roll(const TomlTable& t, F16FlcsGains& g) {
  g.roll_stick_lag_rad_s = break_frequency(t, "stick_prefilter_lag_rad_s");
  g.roll_landing_gain = t.number("landing_gain", kPositive);
  g.roll_command_lag_rad_s = break_frequency(t, "command_lag_rad_s");
  g.roll_command_feedback = read_lead_lag(t, "command_feedback");
  // The exact solve of the shaping loop (F16Flcs::solve_roll_command) needs a feedback whose
  // direct gain (a K + b)/(c K + d) is >= 0 at every sample rate.
  if (g.roll_command_feedback[0] < 0 || g.roll_command_feedback[1] < 0) {
    throw t.error("command_feedback", "expected a >= 0 and b >= 0 (the loop solve needs them)");
  }
  g.p_lag_rad_s = break_frequency(t, "p_lag_rad_s");
  g.p_filter2 = read_filter2(t, "p_filter2");
  g.roll_forward_gain = t.number("forward_gain", kPositive);
}

void read_yaw(const TomlTable& t, F16FlcsGains& g) {
  g.pedal_lag_rad_s = break_frequency(t, "pedal_prefilter_lag_rad_s");
  g.r_lag_rad_s = break_frequency(t, "r_lag_rad_s");
  g.yaw_p_filter2 = read_filter2(t, "p_filter2");
  g.yaw_washout_1 = read_lead_lag(t, "washout_1");
  g.yaw_washout_2 = read_lead_lag(t, "washout_2");
  g.lateral_accel_gain_deg_per_g = t.number("lateral_accel_gain_deg_per_g", kAny);
  g.ari_gain = t.number("ari_gain", kAny);
  g.ari_fade_alpha_deg = t.number("ari_fade_alpha_deg", kPositive);
  g.rudder_filter2 = read_filter2(t, "rudder_filter2");
}

}  // namespace

F16FlcsGains F16FlcsGains::from_toml(const TomlDocument& doc) {
  const TomlTable root = doc.root();
  F16FlcsGains g;
  g.sample_rate_hz = root.number("sample_rate_hz", NumberBounds::closed(1, 10000));
  read_limits(root.table("limits"), g);

  const TomlTable pilot = root.table("pilot");
  g.full_stick_roll_rate_deg_s = pilot.number("full_stick_roll_rate_deg_s", kPositive);
  g.full_pedal_rudder_deg = pilot.number("full_pedal_rudder_deg", kPositive);

  const TomlTable s = root.table("schedules");
  g.f3 = schedule(s, "f3_qbar_psf", "f3_gain", kNonnegative);
  g.f7 = schedule(s, "f7_q_over_p", "f7_gain", kNonnegative);
  g.f8 = schedule(s, "f8_q_over_p", "f8_gain", kNonnegative);
  g.f10 = schedule(s, "f10_q_over_p", "f10_gain", kNonnegative);
  g.negative_g_limit = schedule(s, "negative_g_limit_qbar_psf", "negative_g_limit_g",
                                NumberBounds{std::nullopt, 0.0, false, false});

  const TomlTable lef = root.table("lef");
  g.lef_alpha_leadlag = read_lead_lag(lef, "alpha_leadlag");
  g.lef_alpha_gain = lef.number("alpha_gain", kAny);
  g.lef_q_over_p_gain_deg = lef.number("q_over_p_gain_deg", kAny);
  g.lef_bias_deg = lef.number("bias_deg", kAny);

  read_pitch(root.table("pitch"), g);
  read_roll(root.table("roll"), g);
  read_yaw(root.table("yaw"), g);
  doc.reject_unknown_keys();
  return g;
}

F16FlcsGains F16FlcsGains::load(const std::filesystem::path& file) {
  return from_toml(TomlDocument::parse_file(file));
}

}  // namespace vft::flightsim
