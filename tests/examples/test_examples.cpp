// Every example file under examples/ is run by the test suite at a coarse setting: the files no
// other test runs are run here through the command a user would type, one table row each, in a
// scratch copy of examples/ (data/ linked beside it, so the examples' relative paths, which
// write into ../../demo-output, land in the scratch folder and never in the source tree). A row
// passes when the commands exit 0, their outputs exist and are not trivially small, and the
// expected text is printed. A last test checks that every file under examples/ is either in the
// table or named with the test that runs it, so a new example without a test fails here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "tests/support/fighter_mesh_cache.hpp"
#include "tests/support/run_command.hpp"

namespace vft::examples_testing {
namespace {

namespace fs = std::filesystem;

struct ExampleOutput {
  std::string path;  // relative to the scratch root
  std::uintmax_t min_bytes;
};

struct ExampleRow {
  std::string name;                   // test name
  std::vector<std::string> examples;  // files under examples/ this row runs
  // Shell commands run in the scratch root; {vft}, where it stands, is the executable.
  std::vector<std::string> commands;
  std::vector<ExampleOutput> outputs;
  std::string expect_text;  // printed by the commands (empty: not checked)
};

// The example fighter's coarse mesh `stem` (made once per build tree by `vft mesh ARGS`), linked
// as demo-output/fighter/<stem>.su2 where the examples look for it.
std::string fighter_mesh(const std::string& stem, const std::string& args) {
  return testing::fighter_mesh_command(VFT_EXECUTABLE, VFT_SOURCE_DIR, VFT_BINARY_DIR, stem, args,
                                       "demo-output/fighter/" + stem + ".su2");
}

const std::vector<ExampleRow>& example_rows() {
  static const std::vector<ExampleRow> rows = {
      {"DbImportReferenceWindTunnel",
       {"db/reference_wind_tunnel.csv", "db/README.md"},
       // The commands of examples/db/README.md.
       {"{vft} db import --db wt.db --source demo-wt --kind wind_tunnel --citation 'layout "
        "example' --configuration clean examples/db/reference_wind_tunnel.csv",
        "{vft} db query --db wt.db --reference --configuration clean --format csv"},
       {{"wt.db", 4096}},
       "demo-wt"},
      {"ScreenLoadoutMatrixCoarse",
       {"screening/f16_loadout_matrix.toml"},
       // Coarse: the first 3 of its 64 loadouts, one strip chart; then its rerun campaign planned
       // on header stand-ins of the meshes rerun_meshes.sh would make (a fighter mesh is half a
       // minute; make demo's stage 9 makes it and runs the case).
       {"{vft} screen examples/screening/f16_loadout_matrix.toml -o screen-matrix -j 2 "
        "--max-loadouts 3 --strip-charts 1",
        "for f in $(grep -o \"'[^']*[.]su2'\" screen-matrix/rerun_meshes.sh | tr -d \"'\"); do "
        "mkdir -p \"$(dirname \"$f\")\" && printf 'NDIME= 3\\nNPOIN= 23503\\n' > \"$f\"; done",
        "{vft} campaign plan screen-matrix/rerun_campaign.toml"},
       {{"screen-matrix/summary.csv", 200},
        {"screen-matrix/screening.json", 1000},
        {"screen-matrix/rerun_meshes.sh", 200}},
       "1 case(s) in 1 task(s)"},
      {"CampaignStaticSweepRunsCoarse",
       {"campaigns/static_sweep.toml"},
       // On the coarse meshes its header says to make (clean and two tanks, from the shared
       // cache): planned as written (2 configurations x 2 Mach x 7 alpha: 28 cases), then run cut
       // to alpha -4, 2, 8 deg and 10 iterations a point (12 cases, warm-started chains,
       // ingested): the file's 300 iterations a point are minutes of CFD.
       {fighter_mesh("fighter_clean_coarse", "--config clean"),
        fighter_mesh("fighter_two_tanks_coarse", "--config two_tanks"),
        "{vft} campaign plan examples/campaigns/static_sweep.toml | grep '28 case(s)'",
        "sed -i 's/step = 2.0 }/step = 6.0 }/; s/^max_iterations = 300$/max_iterations = 10/' "
        "examples/campaigns/static_sweep.toml",
        "{vft} campaign run examples/campaigns/static_sweep.toml -j 2",
        "{vft} db query --db build/campaigns/static_sweep.db"},
       {{"build/campaigns/static_sweep.db", 16384}},
       "(12 rows)"},
      {"CampaignSlurmDynamicSubmitsDryRun",
       {"campaigns/slurm_dynamic.toml", "campaigns/maneuvers/pullup.csv"},
       // As written, on header stand-ins of its two medium meshes (planning reads a mesh's node
       // count only): the sbatch scripts printed, nothing submitted. The SLURM suite runs it for
       // real at a coarse setting (tests/campaigns/test_slurm_examples.cpp).
       {"mkdir -p demo-output/fighter && for c in clean ferry_htail-2; do printf 'NDIME= 3\\n"
        "NPOIN= 158057\\n' > demo-output/fighter/fighter_${c}_medium.su2; done",
        "{vft} campaign plan examples/campaigns/slurm_dynamic.toml | grep '27 case(s)'",
        "{vft} campaign submit examples/campaigns/slurm_dynamic.toml --dry-run"},
       {},
       "#SBATCH"},
      {"SolveFighterCoarseFewIterations",
       {"solver/fighter_coarse_m06.toml", "coupled/pitch_doublet.toml",
        "coupled/pitch_doublet_trimmed.toml", "campaigns/demo_fighter.toml"},
       // The mesh its header says to make first (coarse, clean; from the shared cache, as the
       // header's `vft mesh` command makes it), then 3 solver iterations: the
       // case reads, every marker has its boundary, the coefficients come out (convergence is
       // the fighter verification suite's business). Then the coupled pitch doublet on that
       // mesh, cut to 2 steps of 3 inner iterations (its 3 s are minutes of CFD), and vft
       // compare of it against the fast simulation: the whole coupled path, 6 s.
       {fighter_mesh("fighter_clean_coarse", "--config clean"),
        "{vft} solve examples/solver/fighter_coarse_m06.toml --max-iterations 3",
        "sed -i 's/^duration_s = 3.0/duration_s = 0.02/; s/^max_inner_iterations = 30/"
        "max_inner_iterations = 3/' examples/coupled/pitch_doublet.toml",
        "{vft} solve examples/solver/fighter_coarse_m06.toml --coupled "
        "examples/coupled/pitch_doublet.toml --max-iterations 3 --quiet",
        "{vft} compare demo-output/fighter/solve_coarse_m06 --spec "
        "examples/coupled/pitch_doublet.toml",
        // The trimmed doublet (transpiring surfaces, trim in CFD, held limiter) cut alike: 2 trim
        // solutions of 3 iterations, 2 steps of 3 inner iterations; the trim and the flight report.
        "sed -i 's/^duration_s = 3.0/duration_s = 0.02/; s/^max_iterations = 6/max_iterations = "
        "2/; "
        "s/^max_inner_iterations = 30/max_inner_iterations = 3/' "
        "examples/coupled/pitch_doublet_trimmed.toml",
        "{vft} solve examples/solver/fighter_coarse_m06.toml --coupled "
        "examples/coupled/pitch_doublet_trimmed.toml --max-iterations 3 > trimmed.log && grep "
        "-c '^CFD trim: alpha' trimmed.log && grep '^coupled run: 2 steps' trimmed.log",
        // Then make demo's fighter campaign on that mesh at a coarse setting: the clean
        // configuration only (the loadouts' meshes are a minute more), 3 iterations a static
        // point, its forced oscillation left out (16 steps of 30 inner iterations on the fighter;
        // CampaignDemoSmallRuns runs that kind through a campaign): 5 cases on 2 ranks, ingested.
        "perl -0pi -e 's/\\[\\[configurations\\]\\]\\nname = \"(two_tanks|ferry)\"\\n[^\\[]*//g; "
        "s/\\[\\[sweeps\\]\\]\\nkind = \"forced_oscillation\"\\n[^\\[]*//; "
        "s/^max_iterations = 200$/max_iterations = 3/m' examples/campaigns/demo_fighter.toml",
        "{vft} campaign run examples/campaigns/demo_fighter.toml -j 1",
        "{vft} db query --db demo-output/fighter_campaign.db"},
       {{"demo-output/fighter/fighter_clean_coarse.su2", 100000},
        {"demo-output/fighter/solve_coarse_m06/result.json", 200},
        {"demo-output/fighter/solve_coarse_m06/coupled.h5", 4096},
        {"demo-output/fighter/solve_coarse_m06/compare.csv", 200},
        {"demo-output/fighter_campaign.db", 16384}},
       "(5 rows)"},
      {"CoupledHoldControllerLibraryFlies",
       {"coupled/hold_controller.c"},
       // Built as its header says, named by a coupled-run file ([controller] library, relative
       // to the file), and flown for 2 steps on the NACA 0012 case through the C ABI.
       {"cc -shared -fPIC -I'" VFT_SOURCE_DIR "' examples/coupled/hold_controller.c -o "
        "libhold_controller.so",
        "printf '[controller]\\nlibrary = \"libhold_controller.so\"\\n[coupling]\\n"
        "duration_s = 0.02\\ntime_step_s = 0.01\\nmax_inner_iterations = 5\\n' > hold.toml",
        "{vft} solve examples/solver/naca0012_m080.toml --coupled hold.toml --max-iterations 20 "
        "--quiet"},
       {{"demo-output/naca0012_m080/coupled.h5", 4096}},
       "coupled run: 2 steps"},
      {"CoupledCampaignRunsTwoSteps",
       {"coupled/campaign_naca_doublet.toml"},
       // Run through the campaign (run-task, `vft solve --coupled`, ingest) cut to 2 coupled steps
       // after a 40-iteration steady start: its full 10 steps are 73 s of CFD on a loaded core.
       {"sed -i 's/^duration_s = 0.1$/duration_s = 0.02/; s/^max_iterations = 300$/"
        "max_iterations = 40/' examples/coupled/campaign_naca_doublet.toml",
        "{vft} campaign run examples/coupled/campaign_naca_doublet.toml -j 1",
        "{vft} db query --db demo-output/coupled_demo.db --kind coupled"},
       {{"demo-output/coupled_demo.db", 16384}},
       "coupled"},
      {"ManeuverReplayPitchTwoSteps",
       {"sweeps/pitch_replay.toml", "sweeps/pitch_replay.csv"},
       // The harmonic pitch history replayed on the NACA 0012 M 0.8 case, cut to 2 steps of 3
       // inner iterations after a 20-iteration start: the file reads, the mesh moves, the
       // histories are written (tests/sweeps/verification checks the replay's accuracy).
       {"sed -i 's/^end_time_s = .*/end_time_s = 0.0049/; s/^max_inner_iterations = 30/"
        "max_inner_iterations = 3/' examples/sweeps/pitch_replay.toml",
        "{vft} solve examples/solver/naca0012_m080.toml --maneuver "
        "examples/sweeps/pitch_replay.toml --max-iterations 20 --quiet"},
       {{"demo-output/naca0012_m080/maneuver.h5", 4096},
        {"demo-output/naca0012_m080/maneuver.csv", 200}},
       "maneuver replay: 2 steps"},
      {"CampaignDemoFighterPlans",
       {"campaigns/demo_fighter.toml"},
       // Planned, not run: its 16 fighter cases are minutes of CFD each on 2 cores (make demo's
       // stage 6 runs them on the meshes of stage 5). Planning reads only a mesh's node count,
       // so the three meshes are header stand-ins here (the coarse clean mesh's NPOIN).
       {"mkdir -p demo-output/fighter && for c in clean two_tanks ferry; do printf 'NDIME= 3\\n"
        "NPOIN= 23503\\n' > demo-output/fighter/fighter_${c}_coarse.su2; done",
        "{vft} campaign plan examples/campaigns/demo_fighter.toml"},
       {},
       "16 case(s)"},
      {"CampaignDemoSmallRuns",
       {"campaigns/demo_small.toml"},
       // What make demo runs: 3 static points and one 2-cycle oscillation of 8 steps.
       {"{vft} campaign run examples/campaigns/demo_small.toml -j 2",
        "{vft} db query --db demo-output/campaign_demo.db --kind forced_oscillation "
        "--derivatives"},
       {{"demo-output/campaign_demo.db", 16384}},
       "Cm_q+Cm_alphadot"},
  };
  return rows;
}

// Files run by other suites (the test that runs each, for the reader).
const std::vector<std::pair<std::string, std::string>>& covered_elsewhere() {
  static const std::vector<std::pair<std::string, std::string>> files = {
      {"aircraft/generic_fighter.toml", "tests/cli/test_cli_aircraft.cpp, tests/core"},
      {"screening/f16_stores.toml", "tests/flightsim/screening/test_screen_cli.cpp"},
      {"solver/naca0012_m080.toml", "tests/solver/validation/test_naca0012_transonic.cpp"},
      {"solver/naca0012_pitching_m020.toml", "tests/sweeps/validation/test_pitching_naca0012.cpp"},
      {"solver/naca0012_pitching_mesh.py", "tests/sweeps/mpi/test_forced_oscillation_ranks.cpp"},
      {"solver/onera_m6.toml", "tests/solver/validation/test_onera_m6.cpp (coarse mesh)"},
      {"sweeps/naca64a010_pitching.toml",
       "tests/sweeps/validation/test_pitching_naca64a010.cpp (coarse setting)"},
  };
  return files;
}

// Files no test runs yet, with why: listed, so that the gap is visible here and in the test's
// output, instead of hidden (issue 12's coupled examples arrived without a test of their own).
const std::vector<std::pair<std::string, std::string>>& not_yet_run() {
  static const std::vector<std::pair<std::string, std::string>> files = {
      {"campaigns/fighter_consistency.toml",
       "issue 12's consistency loop: two more meshes and 9 min of CFD on 2 cores; "
       "scripts/consistency-loop runs it, docs/validation.md has the run"},
      {"coupled/consistency_doublet.toml",
       "the consistency loop's coupled doublet on the surrogate of that campaign's database: "
       "9.5 min of CFD; scripts/consistency-loop runs it (its keys: CoupledControls.*, "
       "tests/sweeps)"}};
  return files;
}

class ExampleRun : public ::testing::TestWithParam<ExampleRow> {};

TEST_P(ExampleRun, ExitsZeroWithItsOutputs) {
  const ExampleRow& row = GetParam();
  const fs::path root = fs::path(VFT_BINARY_DIR) / "test-scratch" / "examples" /
                        (row.name + "." + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  fs::copy(fs::path(VFT_SOURCE_DIR) / "examples", root / "examples", fs::copy_options::recursive);
  fs::create_directory_symlink(fs::path(VFT_SOURCE_DIR) / "data", root / "data");
  std::string printed;
  for (std::string cmd : row.commands) {
    if (const auto at = cmd.find("{vft}"); at != std::string::npos) {
      cmd.replace(at, 5, std::string("'") + VFT_EXECUTABLE + "'");
    }
    const auto r = testing::run_command("cd '" + root.string() + "' && " + cmd + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.output;
    printed += r.output;
  }
  for (const auto& out : row.outputs) {
    const fs::path p = root / out.path;
    ASSERT_TRUE(fs::exists(p)) << out.path;
    EXPECT_GE(fs::file_size(p), out.min_bytes) << out.path;
  }
  if (!row.expect_text.empty()) {
    EXPECT_NE(printed.find(row.expect_text), std::string::npos) << printed;
  }
  std::error_code ec;
  fs::remove_all(root, ec);
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleRun, ::testing::ValuesIn(example_rows()),
                         [](const ::testing::TestParamInfo<ExampleRow>& row_info) {
                           return row_info.param.name;
                         });

TEST(ExampleInventory, EveryExampleFileIsRunByATest) {
  std::set<std::string> known;
  for (const auto& row : example_rows()) known.insert(row.examples.begin(), row.examples.end());
  for (const auto& [file, test] : covered_elsewhere()) known.insert(file);
  for (const auto& [file, why] : not_yet_run()) {
    known.insert(file);
    std::cout << "not run by a test yet: examples/" << file << " (" << why << ")\n";
  }
  const fs::path examples = fs::path(VFT_SOURCE_DIR) / "examples";
  std::vector<std::string> missing;
  for (const auto& e : fs::recursive_directory_iterator(examples)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), examples).generic_string();
    if (!known.contains(rel)) missing.push_back(rel);
  }
  std::string list;
  for (const auto& m : missing) list += "\n  examples/" + m;
  EXPECT_TRUE(missing.empty())
      << "example files no test runs (add a row to tests/examples/test_examples.cpp):" << list;
}

}  // namespace
}  // namespace vft::examples_testing
