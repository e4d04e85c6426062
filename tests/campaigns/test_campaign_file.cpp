// The campaign reader: the examples read, and each kind of bad input is one InputError that names
// the file, the line and the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "campaign_test_support.hpp"
#include "campaigns/campaign_file.hpp"
#include "campaigns/case_expansion.hpp"
#include "core/error.hpp"

namespace vft::campaigns {
namespace {

using testing::campaign_text;
using testing::kOneStaticSweep;
using testing::ScratchDir;

CampaignSpec read_in(const ScratchDir& dir, const std::string& text) {
  dir.write("mesh.su2", testing::kTestMesh);
  return read_campaign_file(dir.write("c.toml", text));
}

// Runs `text` and returns the error; fails the test when it reads.
InputError read_error(const ScratchDir& dir, const std::string& text) {
  try {
    read_in(dir, text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return InputError({}, "none");
}

TEST(CampaignFile, ExamplesReadWithTheirDocumentedShape) {
  const auto examples = testing::example_campaigns();
  const CampaignSpec s = read_campaign_file(examples / "static_sweep.toml");
  EXPECT_EQ(s.name, "generic_fighter_static");
  ASSERT_EQ(s.configurations.size(), 2u);
  EXPECT_EQ(s.configurations[1].loadout.stores.size(), 2u);  // two_tanks: stations 4 and 6
  ASSERT_EQ(s.sweeps.size(), 1u);
  EXPECT_EQ(s.sweeps[0].alpha_deg, (std::vector<double>{-4, -2, 0, 2, 4, 6, 8}));
  EXPECT_EQ(s.sweeps[0].mach, (std::vector<double>{0.6, 0.8}));
  EXPECT_EQ(s.resources.local_jobs, 2);

  const CampaignSpec d = read_campaign_file(examples / "slurm_dynamic.toml");
  EXPECT_EQ(d.resources.executor, ExecutorKind::slurm);
  EXPECT_EQ(d.resources.array_throttle, 8);
  ASSERT_EQ(d.sweeps.size(), 4u);
  EXPECT_EQ(d.sweeps[0].alpha_deg, (std::vector<double>{0, 5, 10}));  // count = 3 over 0..10
  EXPECT_EQ(d.configurations[1].deflections_deg.at("htail"), -2.0);
  ASSERT_TRUE(d.configurations[1].mesh_file.has_value());  // its own shape, its own mesh
  EXPECT_EQ(d.configurations[1].mesh_file->filename(), "fighter_ferry_htail-2_medium.su2");

  const CampaignSpec m = read_campaign_file(examples / "demo_small.toml");
  // Three static alpha points and one forced pitch oscillation.
  const CampaignPlan plan = expand_campaign(m);
  ASSERT_EQ(plan.cases.size(), 4u);
  EXPECT_EQ(std::count_if(plan.cases.begin(), plan.cases.end(),
                          [](const Case& c) { return c.kind == SweepKind::forced_oscillation; }),
            1);
}

TEST(CampaignFile, UnknownKeyNamesFileLineAndKey) {
  ScratchDir dir("unknown");
  const std::string text = campaign_text(std::string(kOneStaticSweep) + "alpha_dg = 3\n");
  const auto e = read_error(dir, text);
  EXPECT_EQ(e.where().key, "sweeps[0].alpha_dg");
  // The typo is the last line of the text.
  const int last_line = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  EXPECT_EQ(e.where().line, last_line);
  EXPECT_NE(std::string(e.what()).find("c.toml:" + std::to_string(last_line) + ":"),
            std::string::npos)
      << e.what();
  EXPECT_NE(e.problem().find("unknown key"), std::string::npos);
}

TEST(CampaignFile, KeyOfAnotherSweepKindIsUnknown) {
  ScratchDir dir("kind");
  const auto e = read_error(dir, campaign_text(std::string(kOneStaticSweep) + "cycles = 3\n"));
  EXPECT_EQ(e.where().key, "sweeps[0].cycles");
}

TEST(CampaignFile, BadValuesNameTheirKeyAndLine) {
  ScratchDir dir("values");
  struct Bad {
    std::string replace, with, key;
  };
  const std::vector<Bad> bad{
      {"mach = [0.6, 0.8]", "mach = [0.6, -0.8]", "sweeps[0].mach"},
      {"mach = [0.6, 0.8]", "mach = \"fast\"", "sweeps[0].mach"},
      {"mach = [0.6, 0.8]", "mach = [0.6, 0.6]", "sweeps[0].mach"},
      {"step = 2.0", "step = 0.0", "sweeps[0].alpha_deg.step"},
      {"step = 2.0", "step = 1e-9", "sweeps[0].alpha_deg.step"},
      {"stop = 8.0", "stop = -8.0", "sweeps[0].alpha_deg.stop"},
      {"kind = \"static\"", "kind = \"steady\"", "sweeps[0].kind"},
      {"name = \"clean\"", "name = \"clean\"\nloadout = \"three_tanks\"",
       "configurations[0].loadout"},
      {"name = \"clean\"", "name = \"clean\"\nstores = [\"4=aim9\"]", "configurations[0].stores"},
      {"name = \"clean\"", "name = \"\"", "configurations[0].name"},
  };
  for (const auto& b : bad) {
    std::string text = campaign_text(kOneStaticSweep);
    text.replace(text.find(b.replace), b.replace.size(), b.with);
    const auto e = read_error(dir, text);
    EXPECT_EQ(e.where().key, b.key) << b.with << ": " << e.what();
    EXPECT_TRUE(e.where().line.has_value()) << b.with << ": " << e.what();
    EXPECT_EQ(e.where().file, (dir.path() / "c.toml").string());
  }
}

TEST(CampaignFile, SolverConvergenceKeysAreCheckedAtTheirKey) {
  ScratchDir dir("solver-keys");
  const std::string base = campaign_text(kOneStaticSweep) + "\n[solver]\n";
  const auto spec =
      read_in(dir, base + "freeze_limiter_after = 60\nlinear_operator = \"newton_krylov\"\n");
  EXPECT_EQ(spec.solver.freeze_limiter_after, 60);
  EXPECT_EQ(spec.solver.linear_operator, "newton_krylov");
  const auto fast = read_in(dir, base +
                                     "cfl_ramp_factor = 1.2\njacobian_update_every = 3\n"
                                     "preconditioner_precision = \"single\"\n"
                                     "first_order_iterations = 10\nvenkatakrishnan_k = 3.0\n");
  EXPECT_EQ(fast.solver.cfl_ramp_factor, 1.2);
  EXPECT_EQ(fast.solver.jacobian_update_every, 3);
  EXPECT_EQ(fast.solver.preconditioner_precision, "single");
  EXPECT_EQ(fast.solver.first_order_iterations, 10);
  EXPECT_EQ(fast.solver.venkatakrishnan_k, 3.0);
  for (const auto& [line, key] : std::vector<std::pair<std::string, std::string>>{
           {"linear_operator = \"gmres\"", "solver.linear_operator"},
           {"freeze_limiter_after = -2", "solver.freeze_limiter_after"},
           {"cfl_ramp_factor = 2.5", "solver.cfl_ramp_factor"},
           {"jacobian_update_every = 0", "solver.jacobian_update_every"},
           {"preconditioner_precision = \"half\"", "solver.preconditioner_precision"},
           {"first_order_iterations = -1", "solver.first_order_iterations"},
           {"venkatakrishnan_k = 0", "solver.venkatakrishnan_k"}}) {
    const auto e = read_error(dir, base + line + "\n");
    EXPECT_EQ(e.where().key, key) << line << ": " << e.what();
    EXPECT_TRUE(e.where().line.has_value()) << line << ": " << e.what();
  }
}

TEST(CampaignFile, MissingFilesAreErrorsAtTheirKey) {
  ScratchDir dir("files");
  std::string text = campaign_text(kOneStaticSweep);
  text.replace(text.find("mesh.su2"), 8, "no_such_mesh.su2");
  EXPECT_EQ(read_error(dir, text).where().key, "mesh.file");
  text = campaign_text(kOneStaticSweep);
  text.replace(text.find(testing::example_aircraft().string()),
               testing::example_aircraft().string().size(), "nowhere.toml");
  EXPECT_EQ(read_error(dir, text).where().key, "campaign.aircraft");
}

TEST(CampaignFile, SlurmNamesMustNeedNoQuoting) {
  ScratchDir dir("slurm");
  const auto e = read_error(
      dir, campaign_text(std::string(kOneStaticSweep) + "\n[resources]\npartition = \"a b\"\n"));
  EXPECT_EQ(e.where().key, "resources.partition");
}

TEST(CampaignFile, ConfigurationNamesMayHoldAnyCharacter) {
  ScratchDir dir("names");
  std::string text = campaign_text(kOneStaticSweep);
  text.replace(text.find("\"clean\""), 7, R"("it's \"$(rm -rf ~)\"; `x` \n\t&|<>")");
  const CampaignSpec s = read_in(dir, text);
  EXPECT_EQ(s.configurations[0].name, "it's \"$(rm -rf ~)\"; `x` \n\t&|<>");
}

TEST(CampaignFile, DuplicateConfigurationIsAnError) {
  ScratchDir dir("dup");
  const auto e = read_error(dir, campaign_text(std::string(kOneStaticSweep) +
                                               "\n[[configurations]]\nname = \"clean\"\n"));
  EXPECT_EQ(e.where().key, "configurations[1].name");
}

TEST(CampaignFile, ShapesThatDifferNeedMeshesOfTheirOwn) {
  // Two wing tanks, or a stabilator setting, on the clean aircraft's mesh would be filed as a
  // loadout's (or a deflection's) flow that is the clean one: an increment of exactly zero.
  ScratchDir dir("shapes");
  const std::string tanks = "\n[[configurations]]\nname = \"tanks\"\nloadout = \"two_tanks\"\n";
  auto e = read_error(dir, campaign_text(std::string(kOneStaticSweep) + tanks));
  EXPECT_EQ(e.where().key, "configurations[1].name");
  EXPECT_NE(e.problem().find("\"tanks\" (4=tank_370gal, 6=tank_370gal) and configuration "
                             "\"clean\" (clean) differ in shape"),
            std::string::npos)
      << e.problem();
  EXPECT_NE(e.problem().find("mesh.su2: expected a 'mesh_file'"), std::string::npos) << e.problem();

  const std::string htail =
      "\n[[configurations]]\nname = \"htail\"\ndeflections_deg = { htail = -2.0 }\n"
      "mesh_file = \"mesh.su2\"\n";
  e = read_error(dir, campaign_text(std::string(kOneStaticSweep) + htail));
  EXPECT_EQ(e.where().key, "configurations[1].mesh_file");
  EXPECT_NE(e.problem().find("(htail -2 deg)"), std::string::npos) << e.problem();

  // Each its own mesh: read. The same stores with other fuel (mass, not shape) may share one.
  dir.write("tanks.su2", testing::kTestMesh);
  const CampaignSpec own = read_in(
      dir, campaign_text(std::string(kOneStaticSweep) + tanks + "mesh_file = \"tanks.su2\"\n"));
  EXPECT_EQ(own.configurations.size(), 2u);
  const std::string half_fuel =
      "\n[[configurations]]\nname = \"tanks, half fuel\"\nstores = [\"4=tank_370gal@0.5\", "
      "\"6=tank_370gal@0.5\"]\nmesh_file = \"tanks.su2\"\n";
  const CampaignSpec fuel = read_in(dir, campaign_text(std::string(kOneStaticSweep) + tanks +
                                                       "mesh_file = \"tanks.su2\"\n" + half_fuel));
  EXPECT_EQ(fuel.configurations.size(), 3u);
}

}  // namespace
}  // namespace vft::campaigns
