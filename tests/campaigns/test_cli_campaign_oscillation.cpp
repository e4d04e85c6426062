// A forced-oscillation sweep through the whole path: campaign -> run-task -> `vft solve` with a
// [motion] (sweeps/forced_oscillation.hpp) -> result shard with dynamic derivatives -> database.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "campaigns/work_dir.hpp"
#include "cli_campaign_support.hpp"
#include "db/result_shard.hpp"

namespace vft::campaigns {
namespace {

using namespace testing;
namespace fs = std::filesystem;

TEST(CampaignCli, ForcedOscillationCaseLandsInTheDatabaseWithItsDerivatives) {
  ScratchDir dir("oscillation");
  fs::copy_file(source_dir() / "data/meshes/naca0012/mesh_NACA0012_inv.su2",
                dir.path() / "naca0012.su2");
  // The cheapest oscillation the campaign allows (2 cycles of 8 steps): this checks the path
  // and the records, not the derivatives' accuracy (tests/sweeps/validation does that).
  const auto file = dir.write("pitch.toml", "[campaign]\nname = \"pitch\"\naircraft = \"" +
                                                example_aircraft().string() + R"toml("
database = "out/pitch.db"

[mesh]
file = "naca0012.su2"
axes = "x_aft_y_up"
extrude_2d_thickness = 0.1
markers = { airfoil = "slip_wall", farfield = "farfield" }

[[configurations]]
name = "clean"

[[sweeps]]
kind = "forced_oscillation"
mach = 0.5
axis = "pitch"
mean_alpha_deg = 2.0
amplitude_deg = 1.0
reduced_frequency = 0.1
cycles = 2
steps_per_cycle = 8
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
  EXPECT_EQ(shard.case_info.kind, db::CaseKind::forced_oscillation);
  EXPECT_EQ(shard.case_info.key, c.id);  // the campaign's identity, not the solver's
  // The sweep's inner-iteration limit: in the identity (not the default 30) and in the case file
  // the solver ran.
  EXPECT_EQ(c.shard_case.motion.at("max_inner_iterations"), 5);
  std::ifstream case_file(WorkDir(l.spec.work_dir).case_dir(c.id) / "case.toml");
  const std::string case_text((std::istreambuf_iterator<char>(case_file)),
                              std::istreambuf_iterator<char>());
  EXPECT_NE(case_text.find("max_inner_iterations = 5"), std::string::npos) << case_text;
  std::map<std::string, db::DynamicDerivative> by_name;
  for (const auto& d : shard.derivatives) by_name[d.name] = d;
  for (const char* name : {"CL_alpha", "Cm_alpha", "CL_q+CL_alphadot", "Cm_q+Cm_alphadot"}) {
    ASSERT_TRUE(by_name.count(name)) << name;
    EXPECT_TRUE(std::isfinite(by_name[name].value)) << name;
    EXPECT_DOUBLE_EQ(by_name[name].reduced_frequency.value_or(-1), 0.1);
    EXPECT_NEAR(by_name[name].amplitude_deg.value_or(-1), 1.0, 1e-12);
  }
  // Lift rises with alpha even on two coarse cycles (an in-phase part of the right sign).
  EXPECT_GT(by_name["CL_alpha"].value, 0.0);
  ASSERT_EQ(shard.hdf5.size(), 2u);
  EXPECT_EQ(shard.hdf5[0].role, "time_history");

  // In the database: the derivatives and the pointers, and the integrity check passes.
  const fs::path db_file = dir.path() / "out" / "pitch.db";
  const CapturedRun query = vft({"db", "query", "--db", db_file.string(), "--kind",
                                 "forced_oscillation", "--derivatives", "--format", "csv"});
  ASSERT_TRUE(query.status.ok()) << query.output;
  for (const char* name : {"CL_alpha", "Cm_alpha", "CL_q+CL_alphadot", "Cm_q+Cm_alphadot"}) {
    EXPECT_NE(query.output.find(c.id + ",clean,forced_oscillation,0.5,2,0,1," + name + ","),
              std::string::npos)
        << name << "\n"
        << query.output;
  }
  const CapturedRun check = vft({"db", "check", "--db", db_file.string()});
  EXPECT_TRUE(check.status.ok()) << check.output;
  EXPECT_NE(check.output.find("2 HDF5 pointers"), std::string::npos) << check.output;
}

}  // namespace
}  // namespace vft::campaigns
