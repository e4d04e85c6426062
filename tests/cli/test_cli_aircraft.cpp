// The vft executable as a user meets it: `vft aircraft show` on the example and on bad files.
// Bad input must give exactly one line naming file, line and key, and a non-zero exit.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_test_support.hpp"

namespace {

using vft::testing::run_vft;

int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

const std::string kExample =
    std::string(VFT_SOURCE_DIR) + "/examples/aircraft/generic_fighter.toml";

class BadAircraftFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("vft_cli_bad_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".toml");
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

const char* kMinimal = R"([aircraft]
name = "t"
[reference]
area_m2 = 1.0
span_m = 1.0
chord_m = 1.0
[mass]
mass_kg = 100.0
inertia_kg_m2 = { xx = 1.0, yy = 1.0, zz = 1.0 }
)";

TEST(CliAircraftShow, ExampleShowsMassPropertiesAndStations) {
  const auto r = run_vft("aircraft show " + kExample);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("9295.0 kg"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("store stations (9)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("S = 27.870 m^2"), std::string::npos) << r.output;
}

TEST(CliAircraftShow, LoadoutAddsTheStoreMasses) {
  const auto r = run_vft("aircraft show --json --loadout two_tanks " + kExample);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 9295 + 2 x (110 pylon + 165 tank + 1126 fuel) = 12097 kg.
  EXPECT_NE(r.output.find("\"mass_kg\": 12097.0"), std::string::npos) << r.output;
}

TEST(CliAircraftShow, VersionAndHelp) {
  const auto v = run_vft("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.output.rfind("vft 0.", 0), 0u) << v.output;
  const auto h = run_vft("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.output.find("aircraft"), std::string::npos);
}

TEST_F(BadAircraftFile, UnknownKeyNamesFileLineAndKey) {
  const auto p = write(std::string(kMinimal) + "wingspan_m = 3.0\n");
  const auto r = run_vft("aircraft show " + p.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find(p.string() + ":10:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'mass.wingspan_m': unknown key"), std::string::npos) << r.output;
}

TEST_F(BadAircraftFile, WrongTypeNamesFileLineAndKey) {
  std::string text = kMinimal;
  text.replace(text.find("span_m = 1.0"), 12, "span_m = \"wide\"");
  const auto p = write(text);
  const auto r = run_vft("aircraft show " + p.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find(p.string() + ":5:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'reference.span_m': expected a number > 0, got a string"),
            std::string::npos)
      << r.output;
}

TEST_F(BadAircraftFile, NegativeMassNamesFileLineAndKey) {
  std::string text = kMinimal;
  text.replace(text.find("mass_kg = 100.0"), 15, "mass_kg = -5.0");
  const auto p = write(text);
  const auto r = run_vft("aircraft show " + p.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find(p.string() + ":8:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'mass.mass_kg': expected a number > 0, got -5"), std::string::npos)
      << r.output;
}

TEST_F(BadAircraftFile, MissingFileIsOneLine) {
  const auto r = run_vft("aircraft show /nonexistent/dir/plane.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/dir/plane.toml: file not found"), std::string::npos)
      << r.output;
}

TEST_F(BadAircraftFile, UnknownStoreInLoadoutIsOneLine) {
  const auto r = run_vft("aircraft show --store 4=tank_999gal " + kExample);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("tank_999gal"), std::string::npos) << r.output;
}

}  // namespace
