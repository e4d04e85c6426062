// Coupled sweeps (the reruns `vft screen` writes): reading, validation of the maneuver
// parameters and the trim in CFD, expansion into cases whose ids depend on them only when given.
#include <gtest/gtest.h>

#include "campaign_test_support.hpp"
#include "campaigns/campaign_file.hpp"
#include "campaigns/case_expansion.hpp"
#include "campaigns/cost_model.hpp"
#include "core/error.hpp"

namespace vft::campaigns {
namespace {

using testing::campaign_text;
using testing::ScratchDir;

std::string coupled_text(const std::string& extra) {
  return campaign_text(R"(
[[configurations]]
name = "centre tank"
stores = ["5=tank_300gal@1"]

[[sweeps]]
kind = "coupled"
mach = [0.5, 0.6]
altitude_m = 3000.0
maneuver = "loaded_roll"
throttle = 0.4
duration_s = 9.0
alpha_deg = 4.5
)" + extra);
}

CampaignSpec read_coupled(const ScratchDir& dir, const std::string& text) {
  dir.write("mesh.su2", testing::kTestMesh);
  return read_campaign_string(text, "coupled.toml", dir.path());
}

TEST(CoupledSweep, ReadsAndExpandsWithParameters) {
  ScratchDir dir("coupled");
  const CampaignSpec spec =
      read_coupled(dir, coupled_text("maneuver_parameters = { load_factor_g = 6.0 }\n"));
  ASSERT_EQ(spec.sweeps.size(), 1u);
  const Sweep& s = spec.sweeps[0];
  EXPECT_EQ(s.kind, SweepKind::coupled);
  EXPECT_EQ(s.maneuver, "loaded_roll");
  EXPECT_EQ(s.flcs, "f16");
  EXPECT_DOUBLE_EQ(s.throttle, 0.4);
  EXPECT_EQ(s.maneuver_parameters.at("load_factor_g"), 6.0);
  const CampaignPlan plan = expand_campaign(spec);
  ASSERT_EQ(plan.cases.size(), 2u);  // two Mach numbers
  EXPECT_EQ(plan.cases[0].shard_case.kind, db::CaseKind::coupled);
  EXPECT_EQ(plan.cases[0].shard_case.motion.at("parameters").at("load_factor_g"), 6.0);
  EXPECT_EQ(plan.cases[0].shard_case.motion.at("maneuver"), "loaded_roll");
  EXPECT_EQ(plan.tasks.size(), 2u);  // unsteady: one case per task
}

TEST(CoupledSweep, ParametersChangeTheIdOnlyWhenGiven) {
  ScratchDir dir("ids");
  const auto plain = expand_campaign(read_coupled(dir, coupled_text("")));
  const auto four = expand_campaign(
      read_coupled(dir, coupled_text("maneuver_parameters = { load_factor_g = 4.0 }\n")));
  const auto six = expand_campaign(
      read_coupled(dir, coupled_text("maneuver_parameters = { load_factor_g = 6.0 }\n")));
  EXPECT_FALSE(plain.cases[0].shard_case.motion.contains("parameters"));
  EXPECT_NE(plain.cases[0].id, four.cases[0].id);
  EXPECT_NE(four.cases[0].id, six.cases[0].id);
  EXPECT_EQ(six.cases[0].id,
            expand_campaign(
                read_coupled(dir, coupled_text("maneuver_parameters = { load_factor_g = 6.0 }\n")))
                .cases[0]
                .id);
}

// The trim in CFD ([cfd_trim] of the coupled-run file the task writes): another start, so
// another id, but only when asked for; it costs the plan its steady solutions.
TEST(CoupledSweep, CfdTrimChangesTheIdAndTheCostOnlyWhenGiven) {
  ScratchDir dir("cfd-trim");
  const auto plain_spec = read_coupled(dir, coupled_text(""));
  const auto trimmed_spec = read_coupled(dir, coupled_text("cfd_trim_max_iterations = 4\n"));
  EXPECT_EQ(plain_spec.sweeps[0].cfd_trim_max_iterations, 0);
  EXPECT_EQ(trimmed_spec.sweeps[0].cfd_trim_max_iterations, 4);
  const auto plain = expand_campaign(plain_spec), trimmed = expand_campaign(trimmed_spec);
  EXPECT_FALSE(plain.cases[0].shard_case.motion.contains("cfd_trim_max_iterations"));
  EXPECT_EQ(trimmed.cases[0].shard_case.motion.at("cfd_trim_max_iterations"), 4);
  EXPECT_NE(plain.cases[0].id, trimmed.cases[0].id);
  EXPECT_EQ(plain.cases[0].id,
            expand_campaign(read_coupled(dir, coupled_text("cfd_trim_max_iterations = 0\n")))
                .cases[0]
                .id);
  // Four warm-started steady solutions on top of the flight.
  const CostModel plain_cost(plain_spec), trimmed_cost(trimmed_spec);
  EXPECT_GT(trimmed_cost.core_seconds(trimmed.cases[0], false),
            plain_cost.core_seconds(plain.cases[0], false));
  try {
    (void)read_coupled(dir, coupled_text("cfd_trim_max_iterations = 51\n"));
    FAIL() << "accepted 51 trim solutions";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "sweeps[0].cfd_trim_max_iterations");
  }
}

// The held limiter of the steps: in the motion (so the id) only when set, for each unsteady kind.
TEST(CoupledSweep, HeldLimiterEntersTheIdOnlyWhenSet) {
  ScratchDir dir("limiter-hold");
  const auto plain = expand_campaign(read_coupled(dir, coupled_text("")));
  const auto held =
      expand_campaign(read_coupled(dir, coupled_text("inner_freeze_limiter_after = 10\n")));
  EXPECT_FALSE(plain.cases[0].shard_case.motion.contains("inner_freeze_limiter_after"));
  EXPECT_EQ(held.cases[0].shard_case.motion.at("inner_freeze_limiter_after"), 10);
  EXPECT_NE(plain.cases[0].id, held.cases[0].id);
  EXPECT_EQ(plain.cases[0].id,
            expand_campaign(read_coupled(dir, coupled_text("inner_freeze_limiter_after = -1\n")))
                .cases[0]
                .id);
  const auto oscillation = [&](const std::string& extra) {
    return expand_campaign(read_campaign_string(campaign_text(R"(
[[configurations]]
name = "clean"

[[sweeps]]
kind = "forced_oscillation"
mach = 0.6
axis = "pitch"
amplitude_deg = 1.0
reduced_frequency = 0.1
)" + extra),
                                                "oscillation.toml", dir.path()));
  };
  EXPECT_FALSE(oscillation("").cases[0].shard_case.motion.contains("inner_freeze_limiter_after"));
  EXPECT_EQ(oscillation("inner_freeze_limiter_after = 8\n")
                .cases[0]
                .shard_case.motion.at("inner_freeze_limiter_after"),
            8);
  try {
    (void)oscillation("inner_freeze_limiter_after = -2\n");
    FAIL() << "accepted a hold of -2";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "sweeps[0].inner_freeze_limiter_after");
  }
}

TEST(CoupledSweep, BadParameterIsAnInputErrorNamingTheKey) {
  ScratchDir dir("bad");
  try {
    (void)read_coupled(dir, coupled_text("maneuver_parameters = { load_factor_g = \"six\" }\n"));
    FAIL() << "accepted a string parameter";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "sweeps[0].maneuver_parameters.load_factor_g");
    EXPECT_TRUE(e.where().line.has_value());
  }
}

}  // namespace
}  // namespace vft::campaigns
