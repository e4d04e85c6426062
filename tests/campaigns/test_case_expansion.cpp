// Expansion into cases: ids are db's case keys and change exactly when something that determines
// the result changes; grids expand to exact values; static points sharing a mesh become
// warm-start chains in alpha order, split evenly at max_cases_per_task.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "campaign_test_support.hpp"
#include "campaigns/campaign_file.hpp"
#include "campaigns/case_expansion.hpp"
#include "core/error.hpp"
#include "db/result_shard.hpp"

namespace vft::campaigns {
namespace {

using testing::campaign_text;
using testing::kOneStaticSweep;
using testing::ScratchDir;

const std::string kAlphaRange = "alpha_deg = { start = -4.0, stop = 8.0, step = 2.0 }";

CampaignPlan plan_of(const ScratchDir& dir, const std::string& text,
                     const std::string& mesh = testing::kTestMesh) {
  dir.write("mesh.su2", mesh);
  return expand_campaign(read_campaign_file(dir.write("c.toml", text)));
}

std::vector<std::string> ids(const CampaignPlan& p) {
  std::vector<std::string> out;
  for (const auto& c : p.cases) out.push_back(c.id);
  return out;
}

TEST(CaseExpansion, IdIsDbCaseKeyAndStable) {
  ScratchDir dir("stable");
  const CampaignPlan a = plan_of(dir, campaign_text(kOneStaticSweep));
  const CampaignPlan b = plan_of(dir, campaign_text(kOneStaticSweep));
  ASSERT_EQ(a.cases.size(), 14u);  // 2 Mach x 7 alpha
  EXPECT_EQ(ids(a), ids(b));
  const auto a_ids = ids(a);
  const std::set<std::string> unique(a_ids.begin(), a_ids.end());
  EXPECT_EQ(unique.size(), a.cases.size());
  for (const auto& c : a.cases) {
    EXPECT_EQ(c.id, db::case_key(c.shard_case));
    EXPECT_EQ(c.id.size(), 64u);
  }
}

TEST(CaseExpansion, IdFollowsWhatDeterminesTheResultOnly) {
  ScratchDir dir("determines");
  const auto base = ids(plan_of(dir, campaign_text(kOneStaticSweep)));
  // Resources do not change a result (rank-count invariance): same ids.
  EXPECT_EQ(ids(plan_of(dir, campaign_text(std::string(kOneStaticSweep) +
                                           "\n[resources]\nranks_per_case = 8\n"))),
            base);
  // The mesh's bytes, a solver option and the altitude do: all ids change.
  auto all_differ = [&](const std::vector<std::string>& other) {
    ASSERT_EQ(other.size(), base.size());
    for (std::size_t i = 0; i < base.size(); ++i) EXPECT_NE(other[i], base[i]) << i;
  };
  all_differ(ids(plan_of(dir, campaign_text(kOneStaticSweep), "NDIME= 2\nNPOIN= 5\n")));
  all_differ(ids(
      plan_of(dir, campaign_text(std::string(kOneStaticSweep) + "\n[solver]\nflux = \"hllc\"\n"))));
  all_differ(
      ids(plan_of(dir, campaign_text(std::string(kOneStaticSweep) + "altitude_m = 1000\n"))));
  // The limiter freeze and the Newton-Krylov operator change the iteration, so the ids; given at
  // their defaults they leave the ids of campaigns written before the keys existed as they were.
  const std::string solver_table = std::string(kOneStaticSweep) + "\n[solver]\n";
  all_differ(ids(plan_of(dir, campaign_text(solver_table + "freeze_limiter_after = 60\n"))));
  all_differ(
      ids(plan_of(dir, campaign_text(solver_table + "linear_operator = \"newton_krylov\"\n"))));
  EXPECT_EQ(ids(plan_of(dir, campaign_text(solver_table + "freeze_limiter_after = -1\n"
                                                          "linear_operator = \"first_order\"\n"))),
            base);
  // Likewise the CFL ramp, the first-order start, the limiter's K, the Jacobian's lag and the
  // precision of the factors: each changes the ids, and at its default leaves them alone.
  for (const std::string line :
       {"cfl_ramp_factor = 1.2", "first_order_iterations = 10", "venkatakrishnan_k = 3.0",
        "jacobian_update_every = 3", "preconditioner_precision = \"single\""}) {
    all_differ(ids(plan_of(dir, campaign_text(solver_table + line + "\n"))));
  }
  EXPECT_EQ(ids(plan_of(dir, campaign_text(solver_table +
                                           "cfl_ramp_factor = 1.0\nfirst_order_iterations = 20\n"
                                           "venkatakrishnan_k = 5.0\njacobian_update_every = 1\n"
                                           "preconditioner_precision = \"double\"\n"))),
            base);
  // One alpha point changed: exactly one id changes.
  std::string text = campaign_text(kOneStaticSweep);
  text.replace(text.find(kAlphaRange), kAlphaRange.size(), "alpha_deg = [-4, -2, 0, 2, 4, 6, 9]");
  const auto changed = ids(plan_of(dir, text));
  std::size_t differing = 0;
  for (std::size_t i = 0; i < base.size(); ++i) differing += changed[i] != base[i] ? 1 : 0;
  EXPECT_EQ(differing, 2u);  // alpha 8 -> 9 at both Mach numbers
}

TEST(CaseExpansion, RangesExpandExactly) {
  ScratchDir dir("ranges");
  std::string text = campaign_text(kOneStaticSweep);
  text.replace(text.find("step = 2.0"), 10, "step = 0.1");
  const CampaignSpec spec = [&] {
    dir.write("mesh.su2", testing::kTestMesh);
    return read_campaign_file(dir.write("c.toml", text));
  }();
  const auto& alpha = spec.sweeps[0].alpha_deg;
  // -4 to 8 by 0.1: 121 points; each is start + i step (no accumulated rounding), so the
  // last is within one rounding of 8.
  ASSERT_EQ(alpha.size(), 121u);
  EXPECT_EQ(alpha.front(), -4.0);
  EXPECT_NEAR(alpha.back(), 8.0, 1e-12);
  EXPECT_EQ(alpha[40], -4.0 + 40 * 0.1);
}

TEST(CaseExpansion, StaticChainsAreAlphaOrderedAndSplitEvenly) {
  ScratchDir dir("chains");
  std::string text = campaign_text(kOneStaticSweep);
  text.replace(text.find(kAlphaRange), kAlphaRange.size(), "alpha_deg = [8, -4, 0, 2, -2, 6, 4]");
  const CampaignPlan p = plan_of(dir, text + "\n[resources]\nmax_cases_per_task = 4\n");
  // Two chains (one per Mach) of 7 points, each split into 3 + 4.
  ASSERT_EQ(p.tasks.size(), 4u);
  std::size_t covered = 0;
  for (const auto& t : p.tasks) {
    EXPECT_GE(t.cases.size(), 3u);
    EXPECT_LE(t.cases.size(), 4u);
    covered += t.cases.size();
    for (std::size_t k = 1; k < t.cases.size(); ++k) {
      const Case& prev = p.cases[t.cases[k - 1]];
      const Case& c = p.cases[t.cases[k]];
      EXPECT_LT(prev.alpha_deg, c.alpha_deg);
      EXPECT_EQ(prev.mach, c.mach);
    }
  }
  EXPECT_EQ(covered, p.cases.size());
}

TEST(CaseExpansion, NoWarmStartMeansOneCasePerTask) {
  ScratchDir dir("cold");
  const CampaignPlan p = plan_of(
      dir, campaign_text(std::string(kOneStaticSweep) + "\n[solver]\nwarm_start = false\n"));
  EXPECT_EQ(p.tasks.size(), p.cases.size());
}

TEST(CaseExpansion, SameComputationTwiceIsAnError) {
  ScratchDir dir("twice");
  const std::string text = campaign_text(std::string(kOneStaticSweep) + R"(
[[sweeps]]
kind = "static"
mach = 0.8
alpha_deg = 2.0
)");
  try {
    plan_of(dir, text);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "sweeps[1]");
  }
}

TEST(CaseExpansion, UnsteadyKindsStateTheirMotion) {
  const CampaignPlan p =
      expand_campaign(read_campaign_file(testing::example_campaigns() / "slurm_dynamic.toml"));
  // Pitch: 2 configurations x 2 Mach x 3 mean alpha x 2 frequencies; yaw 1; maneuver 1; coupled 1.
  std::map<std::size_t, std::size_t> per_sweep;
  for (const auto& c : p.cases) ++per_sweep[c.sweep];
  EXPECT_EQ(per_sweep[0], 24u);
  EXPECT_EQ(per_sweep[1], 1u);
  EXPECT_EQ(per_sweep[2], 1u);
  EXPECT_EQ(per_sweep[3], 1u);
  EXPECT_EQ(p.tasks.size(), p.cases.size());  // unsteady cases run one per task
  const Case& first = p.cases.front();
  EXPECT_EQ(first.shard_case.kind, db::CaseKind::forced_oscillation);
  EXPECT_EQ(first.shard_case.motion.at("axis"), "pitch");
  EXPECT_EQ(first.shard_case.mesh.level, 1);  // medium
}

}  // namespace
}  // namespace vft::campaigns
