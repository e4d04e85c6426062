// `vft screen` through the real executable on the example loadout file, and its rerun campaign
// through `vft campaign plan` (as tests/campaigns/test_cli_campaign_local.cpp runs campaigns).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "campaigns/subprocess.hpp"

namespace vft::flightsim::screening {
namespace {

namespace fs = std::filesystem;

// stdout and stderr together (run_capturing reads stdout; errors go to stderr).
campaigns::CapturedRun vft(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1", VFT_EXECUTABLE};
  argv.insert(argv.end(), args.begin(), args.end());
  return campaigns::run_capturing(argv);
}

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

class ScreenCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(VFT_BINARY_DIR) / "test-scratch" / "screening" /
           ("cli." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(ScreenCli, ExampleScreensAndItsRerunCampaignPlans) {
  const fs::path example = fs::path(VFT_SOURCE_DIR) / "examples/screening/f16_stores.toml";
  const fs::path out = dir_ / "out";
  // Coarse: the first 4 of the 8 loadouts (clean, centreline tank, tips, wing tanks), two strip
  // charts instead of four, two threads (the CI machine's cores).
  const auto run = vft({"screen", example.string(), "-o", out.string(), "-j", "2", "--strip-charts",
                        "2", "--max-loadouts", "4"});
  ASSERT_TRUE(run.status.ok()) << run.output;
  EXPECT_NE(run.output.find("4 loadouts x 3 conditions x 6 maneuvers"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("FLAG"), std::string::npos) << run.output;  // top_n = 3 at least

  // 4 loadouts x 3 conditions, one header line.
  EXPECT_EQ(lines(read(out / "summary.csv")), 13u);
  const std::string json = read(out / "screening.json");
  EXPECT_NE(json.find("\"format\": \"vft-screening-report\""), std::string::npos);
  // The two AIM-9s have no increment of their own as a pair: superposition, marked.
  EXPECT_NE(json.find("\"increment\": \"estimated\""), std::string::npos);
  EXPECT_NE(read(out / "criteria.csv").find(",estimated,"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "histories/worst_1.csv"));
  EXPECT_TRUE(fs::exists(out / "departure.csv"));
  if (run.output.find("report: ") != std::string::npos) {
    EXPECT_TRUE(fs::exists(out / "report.html"));
    EXPECT_TRUE(fs::exists(out / "criteria_vs_alpha.png"));
  } else {
    std::cout << "no HTML report (python3 with matplotlib missing?):\n" << run.output;
  }

  const fs::path campaign = out / "rerun_campaign.toml";
  ASSERT_TRUE(fs::exists(campaign)) << run.output;
  const std::string text = read(campaign);
  EXPECT_NE(text.find("kind = \"coupled\""), std::string::npos);
  // No [rerun] database in the example: the campaign's database goes with the outputs.
  EXPECT_NE(text.find("database = \"" + (out / "f16_stores.db").string() + "\""), std::string::npos)
      << text;
  // Planned on header stand-ins of the meshes rerun_meshes.sh would make (half a minute each:
  // make demo's stage 9 makes one and runs its case); planning reads a mesh's node count only.
  const std::string script = read(out / "rerun_meshes.sh");
  const std::regex su2("'([^']*[.]su2)'");
  int stand_ins = 0;
  for (std::sregex_iterator m(script.begin(), script.end(), su2), end; m != end; ++m) {
    const fs::path mesh = (*m)[1].str();
    fs::create_directories(mesh.parent_path());
    std::ofstream(mesh) << "NDIME= 3\nNPOIN= 23503\n";
    ++stand_ins;
  }
  EXPECT_GE(stand_ins, 1) << script;
  const auto plan = vft({"campaign", "plan", campaign.string()});
  ASSERT_TRUE(plan.status.ok()) << plan.output << "\n--- campaign ---\n" << text;
  EXPECT_NE(plan.output.find("coupled"), std::string::npos) << plan.output;
}

TEST_F(ScreenCli, OneRerunMeshForLoadoutsOfDifferentShapesIsNoCampaign) {
  // `[rerun] mesh_file`: one mesh for every configuration. The flagged loadouts differ in
  // stores, so a campaign of them on it would file one flow under several shapes: no campaign,
  // the reason printed, no rerun_campaign.toml (not even an earlier run's) left in the folder.
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(out / "rerun_campaign.toml") << "# an earlier run's\n";
  std::string text = read(fs::path(VFT_SOURCE_DIR) / "examples/screening/f16_stores.toml");
  const auto at = text.find("mesh_level = \"coarse\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("mesh_level = \"coarse\"").size(),
               "mesh_file = \"" + std::string(VFT_SOURCE_DIR) +
                   "/data/meshes/naca0012/mesh_NACA0012_inv.su2\"");
  const std::string aircraft = "aircraft = \"../aircraft/generic_fighter.toml\"";
  const auto a = text.find(aircraft);
  ASSERT_NE(a, std::string::npos);
  text.replace(
      a, aircraft.size(),
      "aircraft = \"" + std::string(VFT_SOURCE_DIR) + "/examples/aircraft/generic_fighter.toml\"");
  const fs::path copy = dir_ / "one_mesh.toml";
  std::ofstream(copy) << text;
  const auto run = vft({"screen", copy.string(), "-o", out.string(), "-j", "2", "--strip-charts",
                        "0", "--max-loadouts", "4", "--no-html"});
  ASSERT_TRUE(run.status.ok()) << run.output;
  EXPECT_NE(run.output.find("no rerun campaign: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("differ in shape but both are meshed by"), std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out / "rerun_campaign.toml"));
}

TEST_F(ScreenCli, BadFileIsOneLineNamingFileLineAndKey) {
  const fs::path bad = dir_ / "bad.toml";
  std::ofstream(bad) << "[screening]\nname = \"x\"\naircraft = \"" << VFT_SOURCE_DIR
                     << "/examples/aircraft/generic_fighter.toml\"\n[loadouts]\nlist = [ { stores "
                        "= [\"5=aim9\"] } ]\n";
  const auto run = vft({"screen", bad.string(), "-o", (dir_ / "o").string()});
  EXPECT_EQ(run.status.code, 2) << run.output;
  EXPECT_NE(run.output.find("bad.toml:5:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("loadouts.list[0].stores"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace vft::flightsim::screening
