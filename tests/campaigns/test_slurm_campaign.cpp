// A campaign of 8 cases through a real single-node SLURM (scripts/slurm-local; `make test` starts
// it): `vft campaign submit` queues the job array and the dependent ingest job; every case ends
// with a shard; the broken configuration's tasks fail, show as failed in `vft campaign status`,
// and `vft campaign resubmit --failed` submits exactly those tasks again.
#include <gtest/gtest.h>

#include <chrono>

#include "campaigns/slurm_script.hpp"
#include "campaigns/work_dir.hpp"
#include "cli_campaign_support.hpp"
#include "db/result_shard.hpp"
#include "slurm_test_support.hpp"

namespace vft::campaigns {
namespace {

using namespace testing;
namespace fs = std::filesystem;

TEST(SlurmCampaign, ArrayRunsEveryTaskFailedOnesAreResubmitted) {
  if (!slurm_running()) GTEST_SKIP() << slurm_skip_reason();
  ScratchDir dir("slurm");
  const auto file = write_eight_case_campaign(
      dir, "executor = \"slurm\"\ntime_limit_min = 5\narray_throttle = 2\n");
  const Loaded l = load(file);
  const WorkDir work(l.spec.work_dir);

  const CapturedRun submitted = vft({"campaign", "submit", file.string()});
  ASSERT_TRUE(submitted.status.ok()) << submitted.output;
  EXPECT_NE(submitted.output.find("--array=0-3%2"), std::string::npos) << submitted.output;
  const auto ids = job_ids(submitted.output);
  ASSERT_EQ(ids.size(), 2u) << submitted.output;
  ASSERT_TRUE(wait_for_job(ids[1], std::chrono::seconds(240))) << "ingest job still queued";

  // Per-task logs, one per array task.
  std::size_t logs = 0;
  for (const auto& e : fs::directory_iterator(work.slurm_dir())) {
    logs += e.path().filename().string().rfind("task-" + ids[0] + "_", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(logs, 4u);

  const CampaignStatus status = campaign_status(work, l.plan);
  std::vector<std::size_t> failed_tasks;
  for (const auto& task : l.plan.tasks) {
    bool failed = false;
    for (std::size_t i : task.cases) {
      const Case& c = l.plan.cases[i];
      ASSERT_TRUE(fs::exists(work.shard(c.id))) << "case " << i << " has no shard";
      const CaseState s = status.cases[i].state;
      EXPECT_TRUE(s == CaseState::done || s == CaseState::failed) << case_state_name(s);
      if (c.configuration != "good") {
        EXPECT_EQ(s, CaseState::failed);
      }
      if (solver_available() && c.configuration == "good") {
        EXPECT_EQ(s, CaseState::done);
      }
      failed = failed || s == CaseState::failed;
    }
    if (failed) failed_tasks.push_back(task.index);
  }
  ASSERT_FALSE(failed_tasks.empty());

  const CapturedRun shown = vft({"campaign", "status", file.string()});
  EXPECT_NE(shown.output.find("failed"), std::string::npos) << shown.output;

  const CapturedRun again = vft({"campaign", "resubmit", file.string(), "--failed"});
  ASSERT_TRUE(again.status.ok()) << again.output;
  // Only the failed tasks (as a list, or a range when they are consecutive).
  const std::string listed = again.output.substr(again.output.find("--array=") + 8);
  const std::string spec = listed.substr(0, listed.find_first_of(")"));
  EXPECT_EQ(spec, array_spec(failed_tasks, 2)) << again.output;
  const auto ids2 = job_ids(again.output);
  ASSERT_EQ(ids2.size(), 2u);
  ASSERT_TRUE(wait_for_job(ids2[1], std::chrono::seconds(240)));
}

}  // namespace
}  // namespace vft::campaigns
