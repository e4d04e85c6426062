// examples/campaigns/slurm_dynamic.toml run for real through the local SLURM (scripts/
// slurm-local; `make test` starts it), at a coarse setting: the example as written asks for medium
// meshes, 4 ranks a case and 27 cases of minutes to hours each. In a scratch copy of examples/,
// the file is cut (each cut below is checked to apply, so that a change of the example shows here)
// to the coarse meshes of its two configurations (made once per build tree,
// tests/support/fighter_mesh_cache.hpp), one Mach number, mean alpha and frequency, 2 cycles of
// 8 steps of 3 inner iterations, a 0.5 s slice of the pull-up at 0.1 s steps, 2 coupled steps
// and 30 iterations of each steady start, on 2 ranks. Every sweep kind still runs: pitch for both
// configurations (the ferry one on its own mesh), yaw, the replay and the coupled run. The array
// and its dependent ingest job run, every case ends done, and the database holds each kind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "campaigns/campaign_status.hpp"
#include "campaigns/work_dir.hpp"
#include "cli_campaign_support.hpp"
#include "slurm_test_support.hpp"
#include "tests/support/fighter_mesh_cache.hpp"
#include "tests/support/run_command.hpp"

namespace vft::campaigns {
namespace {

using namespace testing;
namespace fs = std::filesystem;

std::string slurm_example_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Replaces the one occurrence of `from` (a failure when it is not there exactly once).
void cut(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "the example no longer has: " << from;
  ASSERT_EQ(text.find(from, at + 1), std::string::npos) << "more than once: " << from;
  text.replace(at, from.size(), to);
}

TEST(SlurmExamples, DynamicCampaignRunsEveryKindThroughTheArray) {
  if (!slurm_running()) GTEST_SKIP() << slurm_skip_reason();
  ScratchDir dir("dynamic");
  const fs::path root = dir.path();
  fs::copy(source_dir() / "examples", root / "examples", fs::copy_options::recursive);
  fs::create_directory_symlink(source_dir() / "data", root / "data");

  for (const auto& [stem, args] : std::vector<std::pair<std::string, std::string>>{
           {"fighter_clean_coarse", "--config clean"},
           {"fighter_ferry_htail-2_coarse", "--config ferry --deflection htail=-2"}}) {
    const auto made = vft::testing::run_command(
        "cd '" + root.string() + "' && " +
        vft::testing::fighter_mesh_command(VFT_EXECUTABLE, VFT_SOURCE_DIR, VFT_BINARY_DIR, stem,
                                           args, "demo-output/fighter/" + stem + ".su2") +
        " 2>&1");
    ASSERT_EQ(made.exit_code, 0) << made.output;
  }

  const fs::path file = root / "examples/campaigns/slurm_dynamic.toml";
  std::string text = slurm_example_text(file);
  cut(text, "level = \"medium\"", "level = \"coarse\"");
  cut(text, "fighter_clean_medium.su2", "fighter_clean_coarse.su2");
  cut(text, "fighter_ferry_htail-2_medium.su2", "fighter_ferry_htail-2_coarse.su2");
  cut(text, "mach = [0.6, 0.9]", "mach = 0.6");
  cut(text, "mean_alpha_deg = { start = 0.0, stop = 10.0, count = 3 }", "mean_alpha_deg = 5.0");
  cut(text, "reduced_frequency = [0.05, 0.1]\ncycles = 3\nsteps_per_cycle = 64",
      "reduced_frequency = 0.1\ncycles = 2\nsteps_per_cycle = 8\nmax_inner_iterations = 3");
  cut(text, "reduced_frequency = 0.1\n\n",
      "reduced_frequency = 0.1\ncycles = 2\nsteps_per_cycle = 8\nmax_inner_iterations = 3\n\n");
  cut(text, "time_history = \"maneuvers/pullup.csv\"",
      "time_history = \"maneuvers/pullup.csv\"\ntime_step_s = 0.1\nmax_inner_iterations = 3");
  cut(text, "duration_s = 2.0", "duration_s = 0.02");
  cut(text, "max_iterations = 300", "max_iterations = 30");
  cut(text, "ranks_per_case = 4\ntime_limit_min = 240", "ranks_per_case = 2\ntime_limit_min = 15");
  // Every unsteady sweep holds its steps' limiter after 10 inner iterations; here after 2 of the
  // 3, so that the held, Newton-Krylov part of each step runs through the array too.
  const std::string hold = "inner_freeze_limiter_after = 10";
  std::size_t holds = 0;
  for (auto at = text.find(hold); at != std::string::npos; at = text.find(hold, at + 1)) {
    text.replace(at, hold.size(), "inner_freeze_limiter_after = 2");
    ++holds;
  }
  EXPECT_EQ(holds, 4u) << "the example's unsteady sweeps no longer all hold the limiter";
  std::ofstream(file) << text;
  // The pull-up's first 0.5 s (its first two rows after the header).
  const fs::path history = root / "examples/campaigns/maneuvers/pullup.csv";
  std::istringstream lines(slurm_example_text(history));
  std::string line, head;
  for (int i = 0; i < 3 && std::getline(lines, line); ++i) head += line + "\n";
  std::ofstream(history) << head;

  const Loaded l = load(file);
  ASSERT_EQ(l.plan.cases.size(), 5u);  // pitch x 2 configurations, yaw, replay, coupled

  const CapturedRun submitted = vft({"campaign", "submit", file.string()});
  ASSERT_TRUE(submitted.status.ok()) << submitted.output;
  EXPECT_NE(submitted.output.find("--array=0-4%8"), std::string::npos) << submitted.output;
  const auto ids = job_ids(submitted.output);
  ASSERT_EQ(ids.size(), 2u) << submitted.output;
  // About 2 minutes on 2 free cores; the limit leaves room for a loaded CI machine.
  ASSERT_TRUE(wait_for_job(ids[1], std::chrono::seconds(1200))) << "ingest job still queued";

  const WorkDir work(l.spec.work_dir);
  const CampaignStatus status = campaign_status(work, l.plan);
  for (std::size_t i = 0; i < l.plan.cases.size(); ++i) {
    const Case& c = l.plan.cases[i];
    EXPECT_EQ(status.cases[i].state, CaseState::done)
        << sweep_kind_name(c.kind) << " " << c.configuration << ": "
        << case_state_name(status.cases[i].state) << " " << status.cases[i].detail << "\n"
        << slurm_example_text(work.case_dir(c.id) / "solve.log");
  }
  const CapturedRun shown = vft({"campaign", "status", file.string()});
  EXPECT_NE(shown.output.find("5 case(s): 5 done"), std::string::npos) << shown.output;

  // The ingest job filled the database: every kind, the ferry configuration's pitch case too.
  const fs::path db = root / "build/campaigns/dynamic.db";
  for (const auto& [kind, rows] :
       std::vector<std::pair<std::string, std::string>>{{"forced_oscillation", "(3 rows)"},
                                                        {"prescribed_maneuver", "(1 rows)"},
                                                        {"coupled", "(1 rows)"}}) {
    const CapturedRun q = vft({"db", "query", "--db", db.string(), "--kind", kind});
    ASSERT_TRUE(q.status.ok()) << q.output;
    EXPECT_NE(q.output.find(rows), std::string::npos) << kind << "\n" << q.output;
  }
  const CapturedRun ferry = vft({"db", "query", "--db", db.string(), "--configuration",
                                 "ferry, htail -2", "--kind", "forced_oscillation"});
  EXPECT_NE(ferry.output.find("{\"htail\":-2.0}"), std::string::npos) << ferry.output;
}

}  // namespace
}  // namespace vft::campaigns
