// A symmetric configuration's data all at beta 0 (an alpha and elevator sweep, as the
// consistency loop's fighter database, examples/campaigns/fighter_consistency.toml): CY, Cl and
// Cn are odd in beta, so the automatic structure gives them no term and the model returns 0
// there, whatever small asymmetry the CFD data carry; asymmetric, or with data off beta 0, they
// are fitted as before.
#include <gtest/gtest.h>

#include "core/units.hpp"
#include "flightsim/daveml/check_case.hpp"
#include "flightsim/daveml/daveml_model.hpp"
#include "surrogate/daveml_export.hpp"
#include "surrogate/fit.hpp"
#include "tests/db/db_test_support.hpp"

namespace vft::surrogate {
namespace {

// Alpha -2..6 deg by 2, elevator -5, 0, 5 deg, M 0.6; the lateral values are the coarse fighter
// mesh's kind of asymmetry (Cn 0.001 at zero sideslip).
Dataset sweep(double beta_deg) {
  Dataset d;
  for (double a = -2; a <= 6; a += 2) {
    for (double e : {-5.0, 0.0, 5.0}) {
      StaticPoint p;
      p.input.alpha_rad = a * units::deg;
      p.input.beta_rad = beta_deg * units::deg;
      p.input.mach = 0.6;
      p.input.controls.elevator_rad = e * units::deg;
      p.value = {-0.02, 0.0006 + 1e-5 * a,      -0.07 * a - 0.01 * e,
                 2e-5,  -0.008 * a - 0.012 * e, 0.001 + 1e-5 * a};
      d.points.push_back(p);
    }
  }
  return d;
}

int term_count(const ModelSpec& s, int coefficient) {
  int n = 0;
  for (const TermSpec& t : s.terms) n += t.coefficient == coefficient ? 1 : 0;
  return n;
}

TEST(LateralZeroBySymmetry, SymmetricDataAtZeroSideslipGiveNoLateralTerm) {
  const Dataset d = sweep(0.0);
  const ModelSpec s = automatic_spec(d, {}, true);
  for (int c : {1, 3, 5}) EXPECT_EQ(term_count(s, c), 0) << coefficient_name(c);
  for (int c : {0, 2, 4}) EXPECT_EQ(term_count(s, c), 1) << coefficient_name(c);
  const SurrogateModel m = fit_model(s, d, FitOptions{});
  AeroInput in = d.points[4].input;  // alpha 0, elevator 0
  in.alpha_rad = 0.3 * units::deg;
  in.controls.elevator_rad = 1.0 * units::deg;
  const auto v = m.evaluate(in);
  // No term: exactly zero, not a small fitted number.
  EXPECT_EQ(v[1], 0.0);
  EXPECT_EQ(v[3], 0.0);
  EXPECT_EQ(v[5], 0.0);
  // The longitudinal coefficients are linear in alpha and elevator, inside the spline space, and
  // the smoothing penalty vanishes on linear functions: they come back to the solver's tolerance.
  EXPECT_NEAR(v[4], -0.008 * 0.3 - 0.012 * 1.0, 1e-6);
}

TEST(LateralZeroBySymmetry, AsymmetricOrOffZeroSideslipKeepsTheLateralTerms) {
  const ModelSpec asymmetric = automatic_spec(sweep(0.0), {}, false);
  for (int c : {1, 3, 5}) EXPECT_EQ(term_count(asymmetric, c), 1) << coefficient_name(c);
  const SurrogateModel m = fit_model(asymmetric, sweep(0.0), FitOptions{});
  AeroInput in = sweep(0.0).points[4].input;
  EXPECT_NEAR(m.evaluate(in)[5], 0.001 + 1e-5 * in.alpha_rad / units::deg, 1e-7);
  Dataset mixed = sweep(0.0);
  const Dataset side = sweep(4.0);
  mixed.points.insert(mixed.points.end(), side.points.begin(), side.points.end());
  const ModelSpec with_beta = automatic_spec(mixed, {}, true);
  for (int c : {1, 3, 5}) EXPECT_EQ(term_count(with_beta, c), 1) << coefficient_name(c);
}

TEST(LateralZeroBySymmetry, TheExportsCarryTheZeroCoefficients) {
  // A coefficient without a term still has its output in the DAVE-ML file (0), and the file's
  // checkData (taken from the model) pass in flightsim's reader.
  const Dataset d = sweep(0.0);
  ReferenceGeometry ref;
  ref.area_m2 = 27.87;
  ref.span_m = 9.144;
  ref.chord_m = 3.45;
  const SurrogateAeroModel m(fit_model(automatic_spec(d, {}, true), d, FitOptions{}), ref,
                             "lateral zero");
  db::test::ScratchFolder dir("lateral-zero");
  write_daveml(dir / "m.dml", m, {2, 8, 1e-9});
  const auto dml = flightsim::daveml::DavemlModel::load(dir / "m.dml");
  ASSERT_EQ(dml.check_cases().size(), 8u);
  int lateral = 0;
  for (const auto& c : dml.check_cases()) {
    for (const auto& cmp : flightsim::daveml::compare_outputs(dml, c)) {
      EXPECT_TRUE(cmp.passed()) << c.name << " " << cmp.signal << " expected " << cmp.expected
                                << " got " << cmp.actual;
      if (cmp.signal == "Cn" || cmp.signal == "CY" || cmp.signal == "Cl") {
        EXPECT_EQ(cmp.actual, 0.0) << cmp.signal;
        ++lateral;
      }
    }
  }
  EXPECT_EQ(lateral, 3 * 8) << "CY, Cl and Cn in every check case";
}

}  // namespace
}  // namespace vft::surrogate
