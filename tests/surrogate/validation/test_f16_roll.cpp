// Issue 9 acceptance: trim and a 360-degree roll of the F-16 (F-16 FLCS, Stevens-Lewis engine,
// USSA76) flown on the surrogate fitted to the Stevens-Lewis tables, against the same maneuver
// flown on the tables: alpha, beta and roll-rate histories within 2 % of their ranges.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "flightsim/f16_models.hpp"
#include "flightsim/flcs/flcs_factory.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/simulation/simulator.hpp"
#include "flightsim/simulation/trimmed_start.hpp"
#include "flightsim/vehicle/atmosphere_model.hpp"
#include "tests/surrogate/f16_data.hpp"

namespace vft::surrogate {
namespace {

using namespace vft::surrogate::testing;

std::vector<double> range_deg(double lo, double step, double hi) {
  std::vector<double> v;
  for (double x = lo; x <= hi + 1e-9; x += step) v.push_back(x * units::deg);
  return v;
}

// The surrogate of the Stevens-Lewis tables for flight: knots every 2.5 deg in alpha and in beta
// (half the tables' 5-deg spacing: with knots on the 5-deg breakpoints the cubic cannot follow
// the tables' straight segments between kinks - roll rate missed by 5.3 % of its range with
// 5-deg alpha knots, alpha and beta by 3.4 % and 2.2 % with 5-deg beta knots), on the table
// breakpoints in elevator (12 deg, ends at the actuator limits +-25 deg, where the tables
// extrapolate); data at the knots and, in alpha, half-way between them (the tables interpolate
// linearly there; the cubic follows in the least-squares sense).
//
// Fitted as an asymmetric configuration: the tables are not mirror-symmetric. Their aileron and
// rudder tables (DLDA, DNDA, DLDR, DNDR) are functions of signed beta and not mirror images of
// themselves (DNDA at alpha 0: -0.006, -0.010, -0.014 at beta -10, 0, 10 deg), so Cl and Cn
// with a deflection are not odd in beta. A symmetric fit keeps only the even part of Cn_da(beta)
// and departs from the tables by 7 % of the alpha history (measured: alpha 7.5 %, beta 4.5 %
// with 5-deg beta knots, 5.2 % and 3.3 % with 2.5-deg ones); the test checks that the data show
// the asymmetry (surrogate::mirror_asymmetry).
std::shared_ptr<const AeroModel> fitted_stevens_lewis(const AeroModel& sl) {
  Grid knots;
  knots.alpha = range_deg(-10, 2.5, 45);
  knots.beta = range_deg(-30, 2.5, 30);
  knots.elevator = deg({-25, -12, 0, 12, 25});
  Grid data = knots;
  data.alpha = range_deg(-10, 1.25, 45);
  data.elevator = deg({-25, -18, -12, -6, 0, 6, 12, 18, 25});
  Dataset d;
  d.points = static_points(sl, data, [](double, double) { return true; });
  d.derivatives = derivative_points(sl, data.alpha);
  // The asymmetry, on the fit's points and their mirror images' deflections (the fit's aileron
  // and rudder points are at +20 and +30 deg only).
  Grid mirrored = data;
  mirrored.aileron = -data.aileron;
  mirrored.rudder = -data.rudder;
  std::vector<StaticPoint> check = d.points;
  for (const StaticPoint& p : static_points(sl, mirrored, [](double, double) { return true; })) {
    if (p.input.controls.aileron_rad != 0 || p.input.controls.rudder_rad != 0) check.push_back(p);
  }
  const MirrorAsymmetry mirror = mirror_asymmetry(check);
  std::cout << fmt::format("mirror pairs {}, asymmetry Cl {:.3f} %, Cn {:.3f} % of range\n",
                           mirror.pairs, mirror.percent_of_range(3), mirror.percent_of_range(5));
  EXPECT_GT(mirror.percent_of_range(5), 1.0);
  FitOptions opt;
  opt.loss = RobustLoss::none;  // table data: no outliers to down-weight
  ModelSpec spec = f16_spec(knots);
  spec.symmetric_configuration = false;
  FitSummary fs;
  auto model = fit_model(spec, d, opt, &fs);
  std::cout << "fit " << d.points.size() << " points in " << fs.seconds << " s\n";
  return std::make_shared<SurrogateAeroModel>(model, sl.reference(), "surrogate of Stevens-Lewis");
}

struct Flight {
  flightsim::TimeHistory history{{}};
  trim::TrimResult trim;
};

Flight fly(std::shared_ptr<const AeroModel> aero) {
  flightsim::AircraftParts parts;
  parts.aero = std::move(aero);
  parts.engine = flightsim::make_f16_engine("stevens_lewis");
  parts.atmosphere = flightsim::make_atmosphere("ussa1976");
  parts.actuators = flightsim::ActuatorSet::f16();
  const flightsim::AircraftModel aircraft(parts, flightsim::f16_mass_properties(0.35));
  auto flcs = flightsim::make_flcs("f16", "");
  trim::TrimTarget target;
  target.airspeed_m_s = 180;
  target.altitude_m = 3000;
  const flightsim::TrimmedStart start = flightsim::trimmed_start(aircraft, *flcs, target);
  auto pilot = flightsim::make_maneuver("roll_360", {}, start.pilot);
  flightsim::SimulationOptions so;
  so.duration_s = 6.0;
  flightsim::Simulator sim(aircraft, *flcs, *pilot, so);
  return {sim.run(start.state).history, start.trim};
}

TEST(SurrogateFlight, TrimAndFullRollMatchTheStevensLewisTables) {
  const auto sl = std::make_shared<flightsim::StevensLewisAero>();
  const Flight ref = fly(sl);
  const Flight sur = fly(fitted_stevens_lewis(*sl));
  std::cout << fmt::format(
      "trim on tables:    alpha {:.4f} deg, elevator {:.4f} deg, throttle {:.5f}\n"
      "trim on surrogate: alpha {:.4f} deg, elevator {:.4f} deg, throttle {:.5f}\n",
      ref.trim.state.alpha_rad / units::deg, ref.trim.controls.elevator_rad / units::deg,
      ref.trim.controls.throttle, sur.trim.state.alpha_rad / units::deg,
      sur.trim.controls.elevator_rad / units::deg, sur.trim.controls.throttle);
  ASSERT_EQ(ref.history.rows(), sur.history.rows());
  for (const std::string col : {"alpha_rad", "beta_rad", "p_rad_s"}) {
    const auto a = ref.history.column(col), b = sur.history.column(col);
    double lo = INFINITY, hi = -INFINITY, worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      lo = std::min(lo, a[i]);
      hi = std::max(hi, a[i]);
      worst = std::max(worst, std::fabs(a[i] - b[i]));
    }
    std::cout << fmt::format("{:<10} range {:.5f}, worst difference {:.5f} = {:.3f} % of range\n",
                             col, hi - lo, worst, 100 * worst / (hi - lo));
    // The bar: 2 % of each history's range over the whole maneuver (measured: alpha
    // 0.93 %, beta 0.82 %, roll rate 0.11 %).
    EXPECT_LE(worst, 0.02 * (hi - lo)) << col;
  }
  // The roll happened (the stick is released after 340 deg): roll rate well above 1 rad/s.
  const auto p = ref.history.column("p_rad_s");
  EXPECT_GT(*std::max_element(p.begin(), p.end()), 1.0);
}

}  // namespace
}  // namespace vft::surrogate
