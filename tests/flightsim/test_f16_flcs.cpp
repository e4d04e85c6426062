// Open-loop checks of the F-16 FLCS law: trim initialization, the sign of every channel, the AoA
// limiter, the LEF schedule, the state vector, and the gains file's error reporting.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/units.hpp"
#include "flightsim/data_paths.hpp"
#include "flightsim/flcs/f16_flcs.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim {
namespace {

using units::deg;

std::filesystem::path gains_file() { return f16_data_dir() / "flcs" / "f16_flcs.toml"; }
F16Flcs book_flcs() { return F16Flcs(F16FlcsGains::load(gains_file())); }

// Level flight at 10,000 ft, Mach 0.7: static pressure 69,682 Pa (USSA76), qbar = (gamma/2)
// p M^2 = 23,900 Pa (499 psf), q/p = 0.343 (F3 = 0.996, F7 = 0.166, F8 = 0.5).
FlcsSensors cruise(double alpha_deg = 3.0) {
  FlcsSensors s;
  s.alpha_rad = alpha_deg * deg;
  s.theta_rad = alpha_deg * deg;
  s.nz_g = 1.0;
  s.static_pressure_Pa = 69682.0;
  s.dynamic_pressure_Pa = 0.7 * 0.7 * 0.7 * s.static_pressure_Pa;
  s.mach = 0.7;
  s.airspeed_m_s = 228.0;
  s.altitude_m = 3048.0;
  return s;
}

// The LEF schedule in steady state, deg (TP-1538 p.34, the LeadLag's DC gain is 1).
double lef_schedule_deg(const FlcsSensors& s) {
  const double q_over_p = s.dynamic_pressure_Pa / s.static_pressure_Pa;
  return std::clamp(1.38 * s.alpha_rad / deg - 9.05 * q_over_p + 1.45, 0.0, 25.0);
}

SurfaceCommands trimmed_surfaces(const FlcsSensors& s) {
  SurfaceCommands u;
  u.elevator_rad = -2.0 * deg;
  u.leading_edge_flap_rad = lef_schedule_deg(s) * deg;
  return u;
}

SurfaceCommands run(F16Flcs& flcs, const FlcsSensors& s, const PilotInputs& pilot, double t_s) {
  SurfaceCommands u;
  const int n = static_cast<int>(std::lround(t_s * flcs.sample_rate_hz()));
  for (int k = 0; k < n; ++k) u = flcs.update(s, pilot);
  return u;
}

TEST(F16Flcs, CommandsStayAtTrimAfterInitialization) {
  F16Flcs flcs = book_flcs();
  const FlcsSensors s = cruise();
  const SurfaceCommands trim = trimmed_surfaces(s);
  const F16FlcsTrimResidual res = flcs.initialize_for_trim(s, trim);
  // Wings level, 1 g, alpha below the SCA bias: every channel matches exactly.
  EXPECT_NEAR(res.elevator_rad, 0, 1e-15);
  EXPECT_NEAR(res.aileron_rad, 0, 1e-15);
  EXPECT_NEAR(res.rudder_rad, 0, 1e-15);
  EXPECT_NEAR(res.leading_edge_flap_rad, 0, 1e-15);
  EXPECT_NEAR(res.pitch_integrator_rate_rad_s, 0, 1e-15);
  EXPECT_NEAR(res.stick_pitch_to_hold, 0, 1e-15);
  for (int k = 0; k < 64 * 20; ++k) {
    const SurfaceCommands u = flcs.update(s, PilotInputs{});
    // Round-off only: each filter sits at a fixed point of its recursion.
    ASSERT_NEAR(u.elevator_rad, trim.elevator_rad, 1e-12) << k;
    ASSERT_NEAR(u.aileron_rad, 0, 1e-12) << k;
    ASSERT_NEAR(u.rudder_rad, 0, 1e-12) << k;
    ASSERT_NEAR(u.leading_edge_flap_rad, trim.leading_edge_flap_rad, 1e-12) << k;
  }
}

TEST(F16Flcs, TrimResidualsNameWhatCannotBeMatched) {
  F16Flcs flcs = book_flcs();
  FlcsSensors s = cruise();
  SurfaceCommands trim = trimmed_surfaces(s);
  trim.aileron_rad = 1.0 * deg;   // roll has no integrator: the law commands 0.12 * p = 0
  trim.rudder_rad = -0.5 * deg;   // yaw neither: ny = 0 and no aileron, so 0
  trim.elevator_rad = -40 * deg;  // beyond reach: the integrator is held to +-25 deg
  const F16FlcsTrimResidual res = flcs.initialize_for_trim(s, trim);
  EXPECT_NEAR(res.aileron_rad, 1.0 * deg, 1e-15);
  EXPECT_NEAR(res.rudder_rad, -0.5 * deg, 1e-15);
  // Commanded: integrator -25 deg plus the alpha feedback 0.38 * 3 deg.
  EXPECT_NEAR(res.elevator_rad, (-40 - (-25 + 0.38 * 3)) * deg, 1e-12);

  // A 2 g pull: the SCA feedback 0.5*(nz - 1) is not zero, so the pitch trim takes a 1 g
  // stick-g bias (0.5 g of SCA feedback over the in-air g-command gain 0.5) and zero stick
  // holds it with no drift.
  s.nz_g = 2.0;
  const F16FlcsTrimResidual pull = flcs.initialize_for_trim(s, trimmed_surfaces(s));
  EXPECT_NEAR(pull.elevator_rad, 0, 1e-15);
  EXPECT_NEAR(pull.pitch_integrator_rate_rad_s, 0, 1e-15);
  EXPECT_NEAR(pull.stick_pitch_to_hold, 0, 1e-15);
  EXPECT_NEAR(flcs.internal_state()[F16Flcs::kStateSize - 1], 1.0, 1e-12);  // pitch.trim_g
  PilotInputs hold;
  const double e0 = flcs.update(s, hold).elevator_rad;
  EXPECT_NEAR(e0, trimmed_surfaces(s).elevator_rad, 1e-12);
  run(flcs, s, hold, 10.0);
  const double e1 = flcs.update(s, hold).elevator_rad;
  EXPECT_NEAR(e1, e0, 1e-9);  // no drift
}

TEST(F16Flcs, AftStickGivesNoseUpElevatorTrend) {
  F16Flcs flcs = book_flcs();
  const FlcsSensors s = cruise();
  const SurfaceCommands trim = trimmed_surfaces(s);
  flcs.initialize_for_trim(s, trim);
  PilotInputs aft;
  aft.stick_pitch = 0.5;  // 4 g increment; sensors held: the integrator keeps pulling
  const double e_half = run(flcs, s, aft, 0.5).elevator_rad;
  const double e_one = run(flcs, s, aft, 0.5).elevator_rad;
  EXPECT_LT(e_half, trim.elevator_rad);  // TE up, negative
  EXPECT_LT(e_one, e_half);
  EXPECT_GT(flcs.signals().g_command_g, 3.9);
  // Forward stick the other way.
  flcs.initialize_for_trim(s, trim);
  PilotInputs fwd;
  fwd.stick_pitch = -0.5;
  EXPECT_GT(run(flcs, s, fwd, 0.5).elevator_rad, trim.elevator_rad);
}

TEST(F16Flcs, RightRollStickGivesRightWingDownAileron) {
  F16Flcs flcs = book_flcs();
  const FlcsSensors s = cruise();
  flcs.initialize_for_trim(s, trimmed_surfaces(s));
  PilotInputs right;
  right.stick_roll = 0.5;
  const SurfaceCommands u = run(flcs, s, right, 0.5);
  EXPECT_LT(u.aileron_rad, 0);                             // core: + aileron is left wing down
  EXPECT_GT(flcs.signals().roll_rate_command_deg_s, 100);  // toward 154 deg/s
  PilotInputs left;
  left.stick_roll = -0.5;
  flcs.initialize_for_trim(s, trimmed_surfaces(s));
  EXPECT_GT(run(flcs, s, left, 0.5).aileron_rad, 0);
}

TEST(F16Flcs, RollCommandShapingIsTheTustinImageOfTheContinuousLoop) {
  // With one sign of command the shaping loop is linear: Lag(1/10) with 6s/(s+20) feedback is
  // (s + 20)/(0.1 s^2 + 9 s + 20). The bilinear map is a substitution, so it commutes with the
  // feedback interconnection: the exact per-sample solve must equal Tustin of the closed loop
  // (after the Lag(1/60) stick prefilter), to round-off.
  const double dt = 1.0 / 64;
  for (double stick : {0.7, -0.4}) {
    F16Flcs flcs = book_flcs();
    TustinFilter prefilter = TustinFilter::lag(1.0 / 60, dt);
    TustinFilter loop = TustinFilter::from_continuous({0, 1, 20}, {0.1, 9, 20}, dt);
    PilotInputs p;
    p.stick_roll = stick;
    for (int k = 0; k < 128; ++k) {
      flcs.update(cruise(), p);
      const double expected = loop.update(prefilter.update(stick * 308.0));
      ASSERT_NEAR(flcs.signals().roll_rate_command_deg_s, expected, 1e-9 * 308) << k;
    }
    EXPECT_NEAR(flcs.signals().roll_rate_command_deg_s, stick * 308.0, 0.05 * 308);
  }
}

TEST(F16Flcs, FeedbackSignsDampTheMotion) {
  const FlcsSensors base = cruise();
  auto after = [&](FlcsSensors s) {
    F16Flcs flcs = book_flcs();
    flcs.initialize_for_trim(base, trimmed_surfaces(base));
    return run(flcs, s, PilotInputs{}, 0.25);
  };
  const SurfaceCommands trim = after(base);
  FlcsSensors s = base;
  s.q_rad_s = 10 * deg;  // nose-up rate: elevator TE down
  EXPECT_GT(after(s).elevator_rad, trim.elevator_rad);
  s = base;
  s.p_rad_s = 30 * deg;  // right roll rate: left-wing-down aileron
  EXPECT_GT(after(s).aileron_rad, 0);
  s = base;
  s.r_rad_s = 10 * deg;  // nose-right yaw rate: rudder TE left (+)
  EXPECT_GT(after(s).rudder_rad, 0);
  s = base;
  s.ny_g = 0.2;  // side force to the right (beta < 0): rudder TE left, nose left, into the wind
  EXPECT_GT(after(s).rudder_rad, 0);
  F16Flcs flcs = book_flcs();
  flcs.initialize_for_trim(base, trimmed_surfaces(base));
  PilotInputs pedal;
  pedal.pedal = 1.0;  // right pedal: nose right, TE right (-)
  EXPECT_LT(run(flcs, base, pedal, 0.5).rudder_rad, -20 * deg);
}

TEST(F16Flcs, AriCoordinatesARightRollWithNoseRightRudder) {
  // q/p = 1.0: F7 = (1 - 0.187)/(1.129 - 0.187) = 0.863; alpha 5 deg: fade 0.5.
  FlcsSensors s = cruise(5.0);
  s.dynamic_pressure_Pa = s.static_pressure_Pa;
  F16Flcs flcs = book_flcs();
  flcs.initialize_for_trim(s, trimmed_surfaces(s));
  PilotInputs right;
  right.stick_roll = 0.2;
  const SurfaceCommands u = run(flcs, s, right, 1.0);
  ASSERT_LT(u.aileron_rad, 0);
  EXPECT_LT(u.rudder_rad, 0);
  const double expected =
      -0.65 * 0.5 * 5.0 * (1 - 0.187) / (1.129 - 0.187) * (-u.aileron_rad / deg);
  EXPECT_CLOSE(flcs.signals().ari_rudder_deg, expected, (testing::Tolerance{1e-9, 1e-12}));
}

TEST(F16Flcs, AoaLimiterReducesTheCommandedG) {
  PilotInputs full_aft;
  full_aft.stick_pitch = 1.0;
  auto settled = [&](double alpha_deg) {
    F16Flcs flcs = book_flcs();
    run(flcs, cruise(alpha_deg), full_aft, 5.0);  // alpha lag (0.1 s) and g lag settled
    return flcs.signals();
  };
  // Below the 20.4 deg onset the limiter is silent and full aft stick asks for +8 g.
  EXPECT_NEAR(settled(15.0).aoa_limiter, 0, 1e-12);
  EXPECT_NEAR(settled(15.0).net_g_command_g, 8.0, 1e-9);
  EXPECT_NEAR(settled(20.0).aoa_limiter, 0, 1e-12);
  // Above it each degree takes 0.5 from the filtered command (x0.5), i.e. 1 g of nz - 1.
  EXPECT_NEAR(settled(22.0).aoa_limiter, 0.5 * 1.6, 1e-9);
  EXPECT_NEAR(settled(22.0).net_g_command_g, 8.0 - 1.6, 1e-9);
  EXPECT_NEAR(settled(25.0).net_g_command_g, 8.0 - 4.6, 1e-9);
  // A nose-up pitch rate brings the limiter in earlier (0.7 F3 q_f anticipation).
  FlcsSensors s = cruise(19.5);
  F16Flcs flcs = book_flcs();
  run(flcs, s, full_aft, 5.0);
  s.q_rad_s = 20 * deg;
  run(flcs, s, full_aft, 0.2);
  EXPECT_GT(flcs.signals().aoa_limiter, 0);
}

TEST(F16Flcs, LefFollowsItsScheduleWithinLimits) {
  for (double alpha : {-5.0, 0.0, 4.0, 8.0, 12.0, 20.0, 30.0}) {
    F16Flcs flcs = book_flcs();
    const FlcsSensors s = cruise(alpha);
    const SurfaceCommands u = run(flcs, s, PilotInputs{}, 5.0);  // LeadLag pole 7.25 rad/s
    EXPECT_NEAR(u.leading_edge_flap_rad / deg, lef_schedule_deg(s), 1e-9) << alpha;
    EXPECT_GE(u.leading_edge_flap_rad, 0.0);
    EXPECT_LE(u.leading_edge_flap_rad, 25.0 * deg + 1e-15);
  }
  // The lead (2s + 7.25)/(s + 7.25) doubles a fast alpha change at first.
  F16Flcs flcs = book_flcs();
  flcs.initialize_for_trim(cruise(4.0), trimmed_surfaces(cruise(4.0)));
  const double lef0 = flcs.update(cruise(4.0), {}).leading_edge_flap_rad / deg;
  const double lef1 = flcs.update(cruise(6.0), {}).leading_edge_flap_rad / deg;
  EXPECT_GT(lef1 - lef0, 1.38 * 2.0 * 1.5);
}

TEST(F16Flcs, InternalStateRoundTrip) {
  F16Flcs a = book_flcs();
  EXPECT_EQ(F16Flcs::state_names().size(), static_cast<std::size_t>(F16Flcs::kStateSize));
  FlcsSensors s = cruise();
  auto excite = [&](int k, FlcsSensors& x, PilotInputs& p) {
    x.alpha_rad = (4 + 3 * std::sin(0.3 * k)) * deg;
    x.p_rad_s = 0.5 * std::sin(0.2 * k);
    x.q_rad_s = 0.1 * std::cos(0.25 * k);
    x.r_rad_s = 0.05 * std::sin(0.15 * k);
    x.nz_g = 1 + std::sin(0.1 * k);
    x.ny_g = 0.1 * std::cos(0.1 * k);
    p.stick_pitch = 0.4 * std::sin(0.05 * k);
    p.stick_roll = 0.8 * std::sin(0.07 * k);
    p.pedal = 0.3 * std::cos(0.09 * k);
  };
  PilotInputs p;
  for (int k = 0; k < 300; ++k) {
    excite(k, s, p);
    a.update(s, p);
  }
  const Eigen::VectorXd x = a.internal_state();
  ASSERT_EQ(x.size(), F16Flcs::kStateSize);
  EXPECT_GT(x.norm(), 0.0);
  F16Flcs b = book_flcs();
  b.set_internal_state(x);
  EXPECT_EQ(b.internal_state(), x);
  for (int k = 300; k < 400; ++k) {
    excite(k, s, p);
    const SurfaceCommands ua = a.update(s, p), ub = b.update(s, p);
    ASSERT_EQ(ua.elevator_rad, ub.elevator_rad) << k;
    ASSERT_EQ(ua.aileron_rad, ub.aileron_rad) << k;
    ASSERT_EQ(ua.rudder_rad, ub.rudder_rad) << k;
    ASSERT_EQ(ua.leading_edge_flap_rad, ub.leading_edge_flap_rad) << k;
  }
  EXPECT_THROW(b.set_internal_state(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  b.reset();
  EXPECT_EQ(b.internal_state(), Eigen::VectorXd::Zero(F16Flcs::kStateSize));
}

std::string file_text() {
  std::ifstream in(gains_file());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

InputError error_of(const std::string& text) {
  try {
    F16FlcsGains::from_toml(TomlDocument::parse_string(text, "bad.toml"));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError({}, "none");
}

TEST(F16FlcsGains, BadFilesGiveInputErrorsWithLineAndKey) {
  const std::string good = file_text();
  ASSERT_FALSE(good.empty());
  EXPECT_NO_THROW(F16FlcsGains::from_toml(TomlDocument::parse_string(good, "good.toml")));

  std::string unknown = good;
  unknown.insert(unknown.find("[roll]\n") + 7, "forward_gian = 0.12\n");
  InputError e = error_of(unknown);
  EXPECT_EQ(e.where().key, "roll.forward_gian");
  EXPECT_EQ(e.where().line, line_of(unknown, "forward_gian"));
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();

  std::string wrong_type = good;
  wrong_type.replace(wrong_type.find("forward_gain = 0.12"), 19, "forward_gain = \"0.12\"");
  e = error_of(wrong_type);
  EXPECT_EQ(e.where().key, "roll.forward_gain");
  EXPECT_EQ(e.where().line, line_of(wrong_type, "forward_gain = \"0.12\""));
  EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos) << e.what();

  std::string unstable = good;
  unstable.replace(unstable.find("[1.0, 0.0, 1225.0, 1.0, 70.0, 1225.0]"), 37,
                   "[1.0, 0.0, 1225.0, 1.0, -70.0, 1225.0]");
  e = error_of(unstable);
  EXPECT_EQ(e.where().key, "yaw.rudder_filter2");
  EXPECT_NE(std::string(e.what()).find("stable Filter2"), std::string::npos) << e.what();

  std::string negative = good;
  negative.replace(negative.find("sample_rate_hz = 64.0"), 21, "sample_rate_hz = -64.0");
  e = error_of(negative);
  EXPECT_EQ(e.where().key, "sample_rate_hz");
  EXPECT_EQ(e.where().line, line_of(negative, "sample_rate_hz = -64.0"));
}

}  // namespace
}  // namespace vft::flightsim
