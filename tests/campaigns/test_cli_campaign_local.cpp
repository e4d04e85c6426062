// The local executor end to end: `vft campaign plan|submit --dry-run|run|status|resubmit` on the
// real executable, each task its own `vft campaign run-task` process.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <random>
#include <thread>

#include "campaigns/work_dir.hpp"
#include "cli_campaign_support.hpp"
#include "db/result_shard.hpp"

namespace vft::campaigns {
namespace {

using namespace testing;
namespace fs = std::filesystem;

TEST(CampaignCli, PlanPrintsCasesTasksAndDefaultCost) {
  ScratchDir dir("plan");
  const auto file = write_eight_case_campaign(dir, "");
  const CapturedRun run = vft({"campaign", "plan", file.string()});
  ASSERT_TRUE(run.status.ok()) << run.output;
  EXPECT_NE(run.output.find("8 case(s) in 4 task(s)"), std::string::npos) << run.output;
  // 4 chains of 2: one cold (600 core-s) and one warm (0.4 x 600) each = 0.933 core-hours.
  EXPECT_NE(run.output.find("estimated cost: 0.933 core-hours"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("cost model: default"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path() / "eight.campaign"));  // plan runs and writes nothing
}

TEST(CampaignCli, UnknownCoupledManeuverIsThePlansErrorAtTheKey) {
  // The coupled sweep's maneuver is checked against flightsim's built-ins when the campaign is
  // read, not when its case runs (slurm_dynamic.toml named "pull_up" until this check).
  ScratchDir dir("maneuver");
  const auto file = write_naca0012_campaign(dir, "bad.toml", "bad maneuver", "bad.db",
                                            "[[configurations]]\nname = \"clean\"\n\n"
                                            "[[sweeps]]\nkind = \"coupled\"\nmach = 0.5\n"
                                            "maneuver = \"pull_up\"\nduration_s = 1.0\n");
  // run_capturing reads stdout; the error goes to stderr.
  const CapturedRun run = run_capturing(
      {"bash", "-c", std::string(VFT_EXECUTABLE) + " campaign plan '" + file.string() + "' 2>&1"});
  EXPECT_EQ(run.status.code, 2) << run.output;
  EXPECT_NE(run.output.find("bad.toml"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("sweeps[0].maneuver"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("unknown maneuver 'pull_up'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("max_g_pullup"), std::string::npos) << run.output;  // the list
}

TEST(CampaignCli, DryRunPrintsTheArrayScriptAndSubmitsNothing) {
  ScratchDir dir("dry");
  const auto file = write_eight_case_campaign(dir, "executor = \"slurm\"\narray_throttle = 2\n");
  const CapturedRun run = vft({"campaign", "submit", file.string(), "--dry-run"});
  ASSERT_TRUE(run.status.ok()) << run.output;
  EXPECT_NE(run.output.find("#SBATCH --array=0-3%2\n"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(" campaign run-task "), std::string::npos);
  EXPECT_NE(run.output.find("--dependency=afterany:"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path() / "eight.campaign" / "slurm" / "tasks.sbatch"));
}

// Every case ends with a shard, done or failed; the broken configuration's cases fail; a
// resubmit reruns only what failed (the done shards stay as they were).
TEST(CampaignCli, RunRecordsEveryCaseAndResubmitRerunsOnlyFailures) {
  ScratchDir dir("run");
  const auto file = write_eight_case_campaign(dir, "");
  const Loaded l = load(file);
  const WorkDir work(l.spec.work_dir);
  const CapturedRun run = vft({"campaign", "run", file.string(), "-j", "2"});
  EXPECT_TRUE(run.status.code == 0 || run.status.code == 3) << run.output;  // 3: cases failed

  CampaignStatus status = campaign_status(work, l.plan);
  std::map<std::string, fs::file_time_type> done_times, failed_times;
  for (std::size_t i = 0; i < l.plan.cases.size(); ++i) {
    const Case& c = l.plan.cases[i];
    const CaseStatus& s = status.cases[i];
    ASSERT_TRUE(s.state == CaseState::done || s.state == CaseState::failed)
        << c.configuration << " " << case_state_name(s.state);
    ASSERT_TRUE(fs::exists(work.shard(c.id)));
    EXPECT_EQ(db::read_result_shard(work.shard(c.id)).case_info.key, c.id);
    if (c.configuration != "good") {
      EXPECT_EQ(s.state, CaseState::failed) << s.detail;
    }
    (s.state == CaseState::done ? done_times : failed_times)[c.id] =
        fs::last_write_time(work.shard(c.id));
  }
  ASSERT_FALSE(failed_times.empty());

  // Continuation (sweeps/static_sweep.hpp): each chain of the good configuration (alpha 0-1 and
  // 2-3) starts cold at its least alpha; the next point restarts from it only if it converged.
  std::map<double, nlohmann::json> good;
  for (const Case& c : l.plan.cases) {
    const db::ResultShard sh = db::read_result_shard(work.shard(c.id));
    if (c.configuration == "good" && sh.run.status == db::RunStatus::ok) {
      good[c.alpha_deg] = sh.run.convergence;
    }
  }
  if (solver_available()) {
    ASSERT_EQ(good.size(), 4u);
    for (const double first : {0.0, 2.0}) {
      EXPECT_FALSE(good[first].value("warm_started", true)) << "alpha " << first;
      EXPECT_EQ(good[first + 1].value("warm_started", false), good[first].value("converged", false))
          << "alpha " << first + 1;
    }
  }

  const CapturedRun again = vft({"campaign", "resubmit", file.string(), "--failed", "-j", "2"});
  EXPECT_NE(again.output.find(fmt::format("({} case(s) done already)", done_times.size())),
            std::string::npos)
      << again.output;
  for (const auto& [id, t] : done_times) EXPECT_EQ(fs::last_write_time(work.shard(id)), t);
  for (const auto& [id, t] : failed_times) EXPECT_NE(fs::last_write_time(work.shard(id)), t);

  const CapturedRun shown = vft({"campaign", "status", file.string()});
  ASSERT_TRUE(shown.status.ok());
  EXPECT_NE(shown.output.find(fmt::format("8 case(s): {} done, 0 running, {} failed, 0 pending",
                                          done_times.size(), failed_times.size())),
            std::string::npos)
      << shown.output;
}

// With the solver: the good configuration completes into the database and a rerun does nothing.
TEST(CampaignCli, FinishedCampaignRerunDoesNothing) {
  if (!solver_available()) {
    GTEST_SKIP() << "needs `vft solve` (the solver issue), not registered in this build yet";
  }
  ScratchDir dir("rerun");
  // Only the good configuration: the campaign can finish.
  auto file = write_eight_case_campaign(dir, "");
  std::string text;
  {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  text.replace(text.find("mesh_file = \"broken.su2\""), 24, "");
  file = dir.write("eight.toml", text);
  ASSERT_EQ(vft({"campaign", "run", file.string(), "-j", "2"}).status.code, 0);
  const CapturedRun again = vft({"campaign", "run", file.string()});
  EXPECT_TRUE(again.status.ok());
  EXPECT_NE(again.output.find("nothing to do"), std::string::npos) << again.output;
}

// SIGKILL of `vft campaign run` at random points, 10 times; after a final run the database holds
// exactly one current result per case and passes `vft db check`.
TEST(CampaignCli, SigkillAtRandomPointsThenResume) {
  if (!solver_available()) {
    GTEST_SKIP() << "needs `vft solve` (the solver issue), not registered in this build yet";
  }
  ScratchDir dir("sigkill");
  const auto file = write_eight_case_campaign(dir, "");
  const Loaded l = load(file);
  std::mt19937 rng(8);
  for (int trial = 0; trial < 10; ++trial) {
    const pid_t pid = spawn_process({VFT_EXECUTABLE, "campaign", "run", file.string(), "-j", "2"},
                                    {dir.path() / "run.log", false});
    std::this_thread::sleep_for(
        std::chrono::milliseconds(std::uniform_int_distribution<int>(50, 1500)(rng)));
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  vft({"campaign", "run", file.string(), "-j", "2"});
  const CampaignStatus status = campaign_status(WorkDir(l.spec.work_dir), l.plan);
  EXPECT_EQ(status.count(CaseState::pending) + status.count(CaseState::running), 0u);
  const CapturedRun check = vft({"db", "check", "--db", l.spec.database.string()});
  EXPECT_TRUE(check.status.ok()) << check.output;
}

// Ctrl-C: SIGINT to `vft campaign run` stops it cleanly (status 130, no case left running); a
// second run resumes.
TEST(CampaignCli, InterruptStopsCleanlyAndRunResumes) {
  if (!solver_available()) {
    GTEST_SKIP() << "needs `vft solve` (the solver issue), not registered in this build yet";
  }
  ScratchDir dir("sigint");
  const auto file = write_eight_case_campaign(dir, "");
  const Loaded l = load(file);
  const pid_t pid = spawn_process({VFT_EXECUTABLE, "campaign", "run", file.string(), "-j", "2"},
                                  {dir.path() / "run.log", false});
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ::kill(pid, SIGINT);
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  const ExitStatus exit = decode_wait_status(raw);
  EXPECT_TRUE(exit.code == 130 || exit.code == 0 || exit.code == 3) << exit.code;
  const WorkDir work(l.spec.work_dir);
  EXPECT_EQ(campaign_status(work, l.plan).count(CaseState::running), 0u);
  vft({"campaign", "run", file.string(), "-j", "2"});
  EXPECT_EQ(campaign_status(work, l.plan).count(CaseState::pending), 0u);
}

}  // namespace
}  // namespace vft::campaigns
