// Adaptive sampling: the suggested cases lie where the data leave the model unsure (outside the
// data's alpha range first), spread out, avoid the data's conditions; the campaign text has one
// single-point static sweep per case.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/units.hpp"
#include "surrogate/suggest.hpp"

namespace vft::surrogate {
namespace {

// Smooth aerodynamics in alpha (deg), beta, Mach, and the structure S(alpha, beta, Mach).
Dataset sug_test_data() {
  Dataset d;
  for (double m : {0.4, 0.6, 0.8}) {
    for (double a = -4; a <= 12; a += 4) {
      for (double b : {-4.0, 0.0, 4.0}) {
        StaticPoint p;
        p.input.alpha_rad = a * units::deg;
        p.input.beta_rad = b * units::deg;
        p.input.mach = m;
        p.value = {-0.02 + 0.0004 * a * a,
                   -0.015 * b,
                   -0.08 * a - 0.2 * m,
                   -0.002 * b * (1 + 0.05 * a),
                   0.01 - 0.012 * a + 0.03 * m * m,
                   0.003 * b};
        d.points.push_back(p);
      }
    }
  }
  return d;
}

ModelSpec sug_test_spec() {
  ModelSpec s;
  s.axes = {
      {AeroVariable::alpha,
       {-4 * units::deg, 0, 4 * units::deg, 8 * units::deg, 12 * units::deg, 20 * units::deg}},
      {AeroVariable::beta, {-4 * units::deg, 0, 4 * units::deg}},
      {AeroVariable::mach, {0.4, 0.6, 0.8}}};
  for (int c = 0; c < kCoefficientCount; ++c) {
    s.terms.push_back(
        {c, {AeroVariable::alpha, AeroVariable::beta, AeroVariable::mach}, std::nullopt});
  }
  return s;
}

void expect_spread_and_new(const std::vector<SuggestedCase>& cases, const Dataset& d) {
  std::set<std::tuple<long, long, long>> seen;
  for (const SuggestedCase& c : cases) {
    EXPECT_TRUE(
        seen.insert({std::lround(c.alpha_rad / units::deg * 1000),
                     std::lround(c.beta_rad / units::deg * 1000), std::lround(c.mach * 1000)})
            .second);
    for (const StaticPoint& p : d.points) {
      EXPECT_FALSE(std::fabs(p.input.alpha_rad - c.alpha_rad) < 1e-9 &&
                   std::fabs(p.input.beta_rad - c.beta_rad) < 1e-9 &&
                   std::fabs(p.input.mach - c.mach) < 1e-9);
    }
  }
}

TEST(SurrogateSuggest, GpVarianceAndCrossValidationPickNewCasesWhereTheDataEnd) {
  const Dataset d = sug_test_data();
  Envelope env;
  env.alpha = {-4 * units::deg, 20 * units::deg};  // the data end at 12 deg
  env.beta = {-4 * units::deg, 4 * units::deg};
  env.mach = {0.4, 0.8};
  for (SuggestMethod method : {SuggestMethod::gp_variance, SuggestMethod::cross_validation}) {
    SuggestOptions o;
    o.method = method;
    o.count = 4;
    o.grid = 7;
    o.folds = 3;
    const auto cases = suggest_cases(sug_test_spec(), d, FitOptions{}, env, o);
    ASSERT_EQ(cases.size(), 4u);
    expect_spread_and_new(cases, d);
    // The first case is beyond the data's alpha range (extrapolation is where the model is
    // least sure) and the scores do not grow as cases are chosen.
    EXPECT_GT(cases[0].alpha_rad, 12.5 * units::deg) << static_cast<int>(method);
    for (std::size_t i = 1; i < cases.size(); ++i) {
      EXPECT_LE(cases[i].score, cases[i - 1].score * (1 + 1e-12)) << i;
    }
  }
  Envelope tiny = env;
  tiny.alpha = {0, 0};
  tiny.beta = {0, 0};
  tiny.mach = {0.6, 0.6};  // one condition, already computed
  SuggestOptions o;
  EXPECT_THROW(suggest_cases(sug_test_spec(), d, FitOptions{}, tiny, o), std::invalid_argument);
}

TEST(SurrogateSuggest, CampaignTextHasOneStaticSweepPerCase) {
  CampaignTemplate t;
  t.name = "next \"cases\"";
  t.aircraft = "/a/b/aircraft.toml";
  t.database = "/a/aero.db";
  t.mesh_file = "/a/b/mesh.su2";
  t.markers = {{"wall", "slip_wall"}, {"far", "farfield"}};
  const std::vector<SuggestedCase> cases = {{2 * units::deg, 0, 0.6, 0.3},
                                            {-1.5 * units::deg, 3 * units::deg, 0.7, 0.2}};
  const std::string text = suggestion_campaign_text(t, cases, "two cases\nof a test", "/a/b");
  EXPECT_NE(text.find("# two cases\n# of a test\n"), std::string::npos) << text;
  EXPECT_NE(text.find("name = \"next \\\"cases\\\"\""), std::string::npos) << text;
  EXPECT_NE(text.find("aircraft = \"aircraft.toml\""), std::string::npos) << text;
  EXPECT_NE(text.find("database = \"../aero.db\""), std::string::npos) << text;
  EXPECT_NE(text.find("markers = { \"wall\" = \"slip_wall\", \"far\" = \"farfield\" }"),
            std::string::npos)
      << text;
  std::size_t sweeps = 0;
  for (std::size_t p = text.find("[[sweeps]]"); p != std::string::npos;
       p = text.find("[[sweeps]]", p + 1)) {
    ++sweeps;
  }
  EXPECT_EQ(sweeps, 2u);
  EXPECT_NE(text.find("mach = 0.7\nalpha_deg = -1.5\nbeta_deg = 3.0\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace vft::surrogate
