// StevensLewisEngine: TGEAR, PDOT/RTAU regimes, thrust tables at and between nodes, the book's
// extrapolation, SI conversions and the idle-table listing.
#include <gtest/gtest.h>

#include "core/units.hpp"
#include "flightsim/propulsion/stevens_lewis_engine.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim {
namespace {

using E = StevensLewisEngine;

TEST(StevensLewisEngine, ThrottleGearingIsTheBooksTwoLines) {
  EXPECT_EQ(E::throttle_gearing(0.0), 0.0);
  EXPECT_DOUBLE_EQ(E::throttle_gearing(0.5), 64.94 * 0.5);
  EXPECT_DOUBLE_EQ(E::throttle_gearing(0.77), 64.94 * 0.77);
  EXPECT_DOUBLE_EQ(E::throttle_gearing(0.9), 217.38 * 0.9 - 117.38);
  EXPECT_NEAR(E::throttle_gearing(1.0), 100.0, 1e-12);
  const E engine;
  EXPECT_EQ(engine.commanded_power(0.3), E::throttle_gearing(0.3));
}

TEST(StevensLewisEngine, ThrottleGearingIsContinuousAtMilitaryPowerToThePrintedDigits) {
  // 64.94 * 0.77 = 50.0038 and 217.38 * 0.77 - 117.38 = 50.0026: the printed constants meet to
  // 1.2e-3 percent power (0.002 % of full scale), which is all they can; the model keeps them.
  const double below = E::throttle_gearing(0.77);
  const double above = E::throttle_gearing(0.77 + 1e-12);
  EXPECT_NEAR(below, 50.0038, 1e-9);
  EXPECT_NEAR(above, 50.0026, 1e-9);
  EXPECT_LT(std::fabs(above - below), 1.3e-3);
  // Monotonic over the whole travel.
  double previous = E::throttle_gearing(0.0);
  for (int i = 1; i <= 1000; ++i) {
    const double p = E::throttle_gearing(i / 1000.0);
    EXPECT_GT(p, previous) << i;  // the 1.2e-3 step down lies within 6e-6 above 0.77
    previous = p;
  }
}

TEST(StevensLewisEngine, ReciprocalTimeConstantIsContinuousPiecewiseLinear) {
  EXPECT_EQ(E::reciprocal_time_constant(-40.0), 1.0);
  EXPECT_EQ(E::reciprocal_time_constant(25.0), 1.0);
  EXPECT_DOUBLE_EQ(E::reciprocal_time_constant(25.0 + 1e-9), 1.0 - 0.036e-9);
  EXPECT_DOUBLE_EQ(E::reciprocal_time_constant(37.5), 1.9 - 0.036 * 37.5);
  EXPECT_NEAR(E::reciprocal_time_constant(50.0 - 1e-9), 0.1, 1e-9);
  EXPECT_EQ(E::reciprocal_time_constant(50.0), 0.1);
  EXPECT_EQ(E::reciprocal_time_constant(80.0), 0.1);
}

TEST(StevensLewisEngine, PowerDotRegimes) {
  // Command and state both in afterburner: 5 (Pc - P).
  EXPECT_DOUBLE_EQ(E::power_dot(60.0, 80.0), 5.0 * 20.0);
  // Afterburner commanded from below military: aims at 60 with RTAU(60 - P).
  EXPECT_DOUBLE_EQ(E::power_dot(30.0, 80.0), (1.9 - 0.036 * 30.0) * 30.0);
  EXPECT_DOUBLE_EQ(E::power_dot(45.0, 50.0), 1.0 * 15.0);
  // Below military commanded from afterburner: aims at 40 with 5 1/s.
  EXPECT_DOUBLE_EQ(E::power_dot(60.0, 30.0), 5.0 * (40.0 - 60.0));
  EXPECT_DOUBLE_EQ(E::power_dot(50.0, 49.0), 5.0 * (40.0 - 50.0));
  // Both below military: RTAU(Pc - P) (Pc - P), in both directions.
  EXPECT_DOUBLE_EQ(E::power_dot(20.0, 30.0), 10.0);
  EXPECT_DOUBLE_EQ(E::power_dot(10.0, 45.0), (1.9 - 0.036 * 35.0) * 35.0);
  EXPECT_DOUBLE_EQ(E::power_dot(40.0, 10.0), -30.0);
  EXPECT_EQ(E::power_dot(37.0, 37.0), 0.0);
  // The Table 3.5-2 check case: throttle 0.9 -> Pc = 78.262, P = 90: pow_dot = -58.69.
  const E engine;
  EXPECT_NEAR(engine.power_rate(90.0, engine.commanded_power(0.9)), -58.69, 1e-10);
}

class StevensLewisThrust : public ::testing::Test {
 protected:
  const E engine_;
  static double node(const E::ThrustTable& t, int mach, int alt) { return t[mach * 6 + alt]; }
};

TEST_F(StevensLewisThrust, TableNodesGiveTheTablesInNewtons) {
  // Altitude crosses the interface in metres: h_ft * 0.3048 / 0.3048 may be off by one ulp,
  // which moves thrust by ~1e-16 of a cell: 1e-12 relative is ample.
  constexpr testing::Tolerance kUnitRoundTrip{1e-12, 1e-9};
  for (int m = 0; m < 6; ++m) {
    for (int h = 0; h < 6; ++h) {
      const double mach = E::mach_axis.breakpoint(m);
      const double alt_m = E::altitude_ft_axis.breakpoint(h) * units::ft;
      EXPECT_CLOSE(engine_.thrust_N(0.0, mach, alt_m), node(engine_.idle_lbf(), m, h) * units::lbf,
                   kUnitRoundTrip);
      EXPECT_CLOSE(engine_.thrust_N(50.0, mach, alt_m), node(engine_.mil_lbf(), m, h) * units::lbf,
                   kUnitRoundTrip);
      EXPECT_CLOSE(engine_.thrust_N(100.0, mach, alt_m), node(engine_.max_lbf(), m, h) * units::lbf,
                   kUnitRoundTrip);
    }
  }
  EXPECT_DOUBLE_EQ(units::lbf, 4.4482216152605);
}

TEST_F(StevensLewisThrust, BlendsLinearlyInPowerAndBilinearlyBetweenNodes) {
  constexpr testing::Tolerance kEngineRoundOff{1e-13, 1e-9};
  const double idle = node(engine_.idle_lbf(), 2, 1), mil = node(engine_.mil_lbf(), 2, 1);
  const double max = node(engine_.max_lbf(), 2, 1);
  EXPECT_CLOSE(engine_.thrust_lbf(25.0, 0.4, 10000.0), 0.5 * (idle + mil), kEngineRoundOff);
  EXPECT_CLOSE(engine_.thrust_lbf(75.0, 0.4, 10000.0), 0.5 * (mil + max), kEngineRoundOff);
  // Centre of the cell Mach 0.4..0.6, 10,000..20,000 ft at military power.
  const double centre = 0.25 * (node(engine_.mil_lbf(), 2, 1) + node(engine_.mil_lbf(), 3, 1) +
                                node(engine_.mil_lbf(), 2, 2) + node(engine_.mil_lbf(), 3, 2));
  EXPECT_CLOSE(engine_.thrust_lbf(50.0, 0.5, 15000.0), centre, kEngineRoundOff);
}

TEST_F(StevensLewisThrust, ExtrapolatesLikeTheBook) {
  constexpr testing::Tolerance kEngineRoundOff{1e-13, 1e-9};
  // Mach 1.2 at sea level, military: M = 6 clamped to 4, DM = 2 -> A(4) + 2 (A(5) - A(4)).
  EXPECT_CLOSE(engine_.thrust_lbf(50.0, 1.2, 0.0),
               2 * node(engine_.mil_lbf(), 5, 0) - node(engine_.mil_lbf(), 4, 0), kEngineRoundOff);
  // 60,000 ft, Mach 0, max: I = 6 clamped to 4, DH = 2.
  EXPECT_CLOSE(engine_.thrust_lbf(100.0, 0.0, 60000.0),
               2 * node(engine_.max_lbf(), 0, 5) - node(engine_.max_lbf(), 0, 4), kEngineRoundOff);
  // -5,000 ft (the book's own arithmetic, I = INT(-0.5) = 0, DH = -0.5).
  EXPECT_CLOSE(engine_.thrust_lbf(0.0, 0.0, -5000.0),
               1.5 * node(engine_.idle_lbf(), 0, 0) - 0.5 * node(engine_.idle_lbf(), 0, 1),
               kEngineRoundOff);
}

TEST_F(StevensLewisThrust, AngularMomentumIs160SlugFt2PerSecond) {
  // 160 slug ft^2/s = 160 * 14.59390294 kg * 0.09290304 m^2 / s.
  EXPECT_NEAR(engine_.angular_momentum_kg_m2_s(), 216.93087173, 1e-7);
}

TEST(StevensLewisThrustListings, AerobenchIdleCellAndDavemlMaxCells) {
  const E book, aerobench(StevensLewisThrustTables::aerobenchvv);
  const E daveml(StevensLewisThrustTables::daveml_nasa);
  // Mach 0.6 (row 3), 10,000 ft (column 1).
  EXPECT_EQ(book.idle_lbf()[3 * 6 + 1], -710.0);
  EXPECT_EQ(aerobench.idle_lbf()[3 * 6 + 1], -170.0);
  EXPECT_EQ(book.max_lbf()[4 * 6 + 0], 26070.0);
  EXPECT_EQ(daveml.max_lbf()[4 * 6 + 0], 28070.0);
  EXPECT_EQ(daveml.max_lbf()[5 * 6 + 0], 28885.0);
  EXPECT_EQ(daveml.max_lbf()[3 * 6 + 5], 3215.3);
  int differences = 0;
  for (int i = 0; i < 36; ++i) {
    differences += book.idle_lbf()[i] != aerobench.idle_lbf()[i];
    differences += book.mil_lbf()[i] != aerobench.mil_lbf()[i];
    differences += book.max_lbf()[i] != aerobench.max_lbf()[i];
  }
  EXPECT_EQ(differences, 1);
  EXPECT_NE(book.name(), aerobench.name());
}

}  // namespace
}  // namespace vft::flightsim
