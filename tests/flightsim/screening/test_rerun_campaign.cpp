// Which flagged results and maneuvers go into the rerun campaign, on hand-made results: a
// maneuver over the threshold; a departure flag reruns the maneuvers whose alpha range holds the
// alpha of the lowest value; a top-N flag the worst maneuver; no trim, no rerun (a comment).
#include <gtest/gtest.h>

#include <limits>

#include "flightsim/screening/rerun_campaign.hpp"
#include "screening_test_support.hpp"

namespace vft::flightsim::screening {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;

ScreeningSpec three_maneuvers() {
  // The support file's maneuvers: pitch_doublet, roll_360, wind_up_turn.
  return testing::parse(testing::matrix_text("list = [ { stores = [] } ]\n"));
}

ConditionResult flown(double alpha_max_deg[3], double risk[3]) {
  ConditionResult r;
  r.trimmed = true;
  r.trim_alpha_rad = 3 * kDegree;
  r.trim_throttle = 0.3;
  r.flagged = true;
  for (int m = 0; m < 3; ++m) {
    ManeuverOutcome o;
    o.summary.alpha_min_rad = 2 * kDegree;
    o.summary.alpha_max_rad = alpha_max_deg[m] * kDegree;
    o.risk = risk[m];
    r.maneuvers.push_back(o);
  }
  r.criteria.push_back(make_criterion("alpha_limit", "x", 0, 0, 1, 5, "deg"));
  return r;
}

TEST(RerunCampaign, ChoosesTheManeuversThatFlagged) {
  const ScreeningSpec spec = three_maneuvers();
  ScreeningResults res;
  res.loadouts.resize(1);
  double alpha[3] = {8, 5, 27};
  {  // maneuver 1 over the threshold
    double risk[3] = {0.1, 1.4, 0.3};
    res.conditions.push_back(flown(alpha, risk));
  }
  {  // a departure flag at alpha 20 deg: only the wind-up turn reached it
    double risk[3] = {0.1, 0.2, 0.3};
    ConditionResult r = flown(alpha, risk);
    CriterionResult c = make_criterion("cn_beta_dyn", "", -0.001, 0, -0.001, 0.002, "1/deg");
    c.at_alpha_rad = 20 * kDegree;
    r.criteria.push_back(c);
    res.conditions.push_back(r);
  }
  {  // top-N: nothing over the threshold, the worst maneuver (the roll)
    double risk[3] = {0.1, 0.6, 0.3};
    ConditionResult r = flown(alpha, risk);
    r.flag_reason = "top_n";
    res.conditions.push_back(r);
  }
  {  // not trimmed
    ConditionResult r;
    r.flagged = true;
    r.trim_message = "too slow";
    r.criteria.push_back(make_criterion("trim", "", 0, 0, -1e300, 1, "1"));
    res.conditions.push_back(r);
  }
  const auto cases = rerun_cases(spec, res);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[0].maneuvers, std::vector<std::size_t>{1});
  EXPECT_EQ(cases[1].maneuvers, std::vector<std::size_t>{2});
  EXPECT_EQ(cases[2].maneuvers, std::vector<std::size_t>{1});

  ScreeningSpec with_mesh = spec;
  with_mesh.rerun.mesh_file = "/tmp/mesh.su2";
  const std::string text = rerun_campaign_text(with_mesh, res, "/tmp/work");
  EXPECT_NE(text.find("maneuver = \"roll_360\""), std::string::npos);
  EXPECT_NE(text.find("maneuver = \"wind_up_turn\""), std::string::npos);
  EXPECT_EQ(text.find("maneuver = \"pitch_doublet\""), std::string::npos);
  EXPECT_NE(text.find("maneuver_parameters = { ramp_s = 3.0 }"), std::string::npos) << text;
  EXPECT_NE(text.find("# not rerun:"), std::string::npos);
  EXPECT_NE(text.find("alpha_deg = 3.0"), std::string::npos) << text;
  // No [rerun] database: the campaign's database goes with the outputs (work_dir's folder), not
  // beside the loadout matrix file; a given one is used as it is.
  EXPECT_NE(text.find("database = \"/tmp/" + spec.name + ".db\""), std::string::npos) << text;
  with_mesh.rerun.database = "/data/rerun.db";
  EXPECT_NE(rerun_campaign_text(with_mesh, res, "/tmp/work").find("database = \"/data/rerun.db\""),
            std::string::npos);
  EXPECT_THROW((void)rerun_campaign_text(spec, res, "/tmp/work"), std::invalid_argument);
}

// [rerun] max_cases keeps the highest risks (the condition's, then the maneuver's); mesh_level
// gives each configuration its own mesh of its stores; max_duration_s cuts the maneuvers;
// ranks_per_case and [rerun.solver] reach the campaign's [resources] and [solver].
TEST(RerunCampaign, TopCasesOnTheirOwnMeshesCutShort) {
  ScreeningSpec spec = three_maneuvers();
  spec.loadouts.push_back(spec.loadouts.front());
  spec.loadouts.back().loadout.name = "4=tank_370gal@1";
  spec.loadouts.back().loadout.stores = {{"4", "tank_370gal", 1.0}};
  ScreeningResults res;
  res.loadouts.resize(2);
  double alpha[3] = {8, 5, 27};
  double low[3] = {1.1, 0.2, 0.3}, high[3] = {1.2, 1.5, 1.9};
  res.conditions.push_back(flown(alpha, low));  // clean: risk 1.1 (its doublet)
  res.conditions.back().risk = 1.1;
  res.conditions.push_back(flown(alpha, high));  // the tank: risk 1.9 (roll 1.5, turn 1.9)
  res.conditions.back().risk = 1.9;
  res.conditions.back().loadout = 1;
  spec.rerun.mesh_level = "coarse";
  spec.rerun.max_cases = 1;
  spec.rerun.max_duration_s = 0.3;
  spec.rerun.ranks_per_case = 2;
  spec.rerun.solver = {{"linear_operator", "\"newton_krylov\""}};

  const auto sweeps = rerun_sweeps(spec, res);
  ASSERT_EQ(sweeps.size(), 1u);
  EXPECT_EQ(sweeps[0].task, 1u);
  EXPECT_EQ(sweeps[0].maneuver, 2u);  // the wind-up turn, 1.9
  const auto meshes = rerun_meshes(spec, res, "/out/rerun.campaign");
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].configuration, "4=tank_370gal@1");
  EXPECT_EQ(meshes[0].stores, std::vector<std::string>{"4=tank_370gal@1"});
  EXPECT_EQ(meshes[0].file, "/out/rerun_meshes/4_tank_370gal_1_coarse.su2");

  const std::string text = rerun_campaign_text(spec, res, "/out/rerun.campaign");
  EXPECT_NE(text.find("[mesh]\nlevel = \"coarse\""), std::string::npos) << text;
  EXPECT_EQ(text.find("\nfile = "), std::string::npos) << text;  // no one mesh for all
  EXPECT_NE(text.find("mesh_file = \"/out/rerun_meshes/4_tank_370gal_1_coarse.su2\""),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("name = \"clean\""), std::string::npos) << text;  // not in the top 1
  EXPECT_NE(text.find("maneuver = \"wind_up_turn\""), std::string::npos);
  EXPECT_EQ(text.find("maneuver = \"roll_360\""), std::string::npos);
  EXPECT_NE(text.find("duration_s = 0.3\n"), std::string::npos) << text;  // 6 s cut to 0.3
  // Cut, the run keeps the pilot's first inputs: the turn starts at once, not after 1 s of trim.
  EXPECT_NE(text.find("maneuver_parameters = { ramp_s = 3.0, start_s = 0.0 }"), std::string::npos)
      << text;
  EXPECT_NE(text.find("[resources]\nranks_per_case = 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("[solver]\nlinear_operator = \"newton_krylov\"\n"), std::string::npos);

  // Without the limits every flagged case stays, each maneuver as long as it was screened.
  spec.rerun.max_cases = 0;
  spec.rerun.max_duration_s = 0;
  EXPECT_EQ(rerun_sweeps(spec, res).size(), 4u);  // clean's doublet, all three of the tank's
  EXPECT_EQ(rerun_meshes(spec, res, "/out/rerun.campaign").size(), 2u);
  const std::string full = rerun_campaign_text(spec, res, "/out/rerun.campaign");
  EXPECT_NE(full.find("duration_s = 6.0\n"), std::string::npos);
  EXPECT_EQ(full.find("start_s"), std::string::npos) << full;
}

// Risk is clamped at 2, so many flagged results tie there; severity, the unclamped 1 - margin /
// scale, ranks them: a sideslip limit exceeded by 7 deg goes before one exceeded by 1 deg, even
// when the screening flew the milder one first.
TEST(RerunCampaign, EqualRisksGoByHowFarBeyondTheLimit) {
  const CriterionResult mild = make_criterion("beta_limit", "x", 11, 10, -1, 1, "deg");
  const CriterionResult severe = make_criterion("beta_limit", "x", 17, 10, -7, 1, "deg");
  EXPECT_EQ(mild.risk, 2.0);
  EXPECT_EQ(severe.risk, 2.0);
  EXPECT_DOUBLE_EQ(mild.severity, 2.0);
  EXPECT_DOUBLE_EQ(severe.severity, 8.0);
  // A failed trim (margin -infinity) or a non-finite state outranks every finite exceedance.
  EXPECT_EQ(make_criterion("trim", "", 0, 0, -1e300 * 1e300, 1, "1").severity,
            std::numeric_limits<double>::infinity());

  ScreeningSpec spec = three_maneuvers();
  spec.rerun.mesh_file = "/tmp/mesh.su2";
  spec.rerun.max_cases = 1;
  ScreeningResults res;
  res.loadouts.resize(1);
  double alpha[3] = {8, 5, 27};
  double two[3] = {0.1, 2.0, 0.3};
  for (const double severity : {3.0, 8.0}) {  // the milder one first, as screened
    res.conditions.push_back(flown(alpha, two));
    res.conditions.back().risk = 2.0;
    res.conditions.back().severity = severity;
    res.conditions.back().maneuvers[1].severity = severity;
  }
  const auto sweeps = rerun_sweeps(spec, res);
  ASSERT_EQ(sweeps.size(), 1u);
  EXPECT_EQ(sweeps[0].task, 1u);  // the more severe, though screened second
}

}  // namespace
}  // namespace vft::flightsim::screening
