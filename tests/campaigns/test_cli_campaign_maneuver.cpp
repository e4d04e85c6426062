// A prescribed-maneuver sweep through the whole path: campaign -> run-task -> `vft solve
// --maneuver` (sweeps/maneuver_replay.hpp) -> result shard with its recorded histories ->
// database.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "campaigns/work_dir.hpp"
#include "cli_campaign_support.hpp"
#include "db/result_shard.hpp"

namespace vft::campaigns {
namespace {

using namespace testing;
namespace fs = std::filesystem;

TEST(CampaignCli, PrescribedManeuverCaseLandsInTheDatabaseWithItsHistories) {
  ScratchDir dir("maneuver");
  // A 2-step pitch-up of the extruded NACA 0012 (a 2-D mesh pitches only: beta, p, r stay 0):
  // this checks the path and the records, not the replay's accuracy
  // (tests/sweeps/verification/test_maneuver_replay.cpp does that).
  dir.write("pitchup.csv",
            "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s\n0,2,0,0,20,0\n0.02,2.4,0,0,20,0\n");
  const auto file = write_naca0012_campaign(dir, "maneuver.toml", "replay", "replay.db",
                                            R"toml([[configurations]]
name = "clean"

[[sweeps]]
kind = "prescribed_maneuver"
mach = 0.5
time_history = "pitchup.csv"
time_step_s = 0.01
max_inner_iterations = 5

[solver]
max_iterations = 20
residual_drop_orders = 3.0
)toml");
  const CapturedRun run = vft({"campaign", "run", file.string()});
  ASSERT_EQ(run.status.code, 0) << run.output;

  const Loaded l = load(file);
  ASSERT_EQ(l.plan.cases.size(), 1u);
  const Case& c = l.plan.cases[0];
  const db::ResultShard shard = db::read_result_shard(WorkDir(l.spec.work_dir).shard(c.id));
  ASSERT_EQ(shard.run.status, db::RunStatus::ok) << shard.run.failure_reason;
  EXPECT_EQ(shard.case_info.kind, db::CaseKind::prescribed_maneuver);
  EXPECT_EQ(shard.case_info.key, c.id);  // the campaign's identity, not the solver's
  EXPECT_EQ(shard.run.convergence.at("steps").get<int>(), 2);
  EXPECT_EQ(shard.run.convergence.at("inner_iterations").get<int>(), 10);
  ASSERT_TRUE(shard.results.has_value());
  // The first step's lift at alpha ~2.2 deg, M 0.5 after a 20-iteration start: positive.
  EXPECT_GT(shard.results->total.CL, 0.0);
  ASSERT_EQ(shard.hdf5.size(), 14u);  // time, alpha, beta, p, q, r and the 8 coefficients
  EXPECT_EQ(shard.hdf5[0].role, "time_history");
  EXPECT_EQ(shard.hdf5[0].dataset, "/history/time");

  // In the database, and the integrity check opens every pointer.
  const fs::path db_file = dir.path() / "out" / "replay.db";
  const CapturedRun query = vft({"db", "query", "--db", db_file.string(), "--kind",
                                 "prescribed_maneuver", "--format", "csv"});
  ASSERT_TRUE(query.status.ok()) << query.output;
  EXPECT_NE(query.output.find(c.id), std::string::npos) << query.output;
  const CapturedRun check = vft({"db", "check", "--db", db_file.string()});
  EXPECT_TRUE(check.status.ok()) << check.output;
  EXPECT_NE(check.output.find("14 HDF5 pointers"), std::string::npos) << check.output;
}

}  // namespace
}  // namespace vft::campaigns
