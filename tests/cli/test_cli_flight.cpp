// `vft trim`, `vft linearize` and `vft sim` as a user runs them: results on success, one clear
// line and a non-zero exit on failure or bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_test_support.hpp"

namespace {

using vft::testing::run_vft;

std::filesystem::path temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() /
           ("vft_cli_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::create_directories(p);
  return p;
}

TEST(CliTrim, StevensLewisLevelTrimPrintsTheTable) {
  // 502 ft/s at sea level with the book's air data, as the book's Table 3.6-3.
  const auto r = run_vft("trim --airspeed-m-s 153.0096 --altitude-m 0 --atmosphere stevens_lewis");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("trimmed wings-level flight"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("active constraints: none"), std::string::npos) << r.output;
}

TEST(CliTrim, ImpossibleTrimIsOneErrorLineAndExit2) {
  const auto r = run_vft("trim --airspeed-m-s 30", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("vft: error: no trim exists for wings-level flight at V = 30.0 m/s"),
            std::string::npos)
      << r.output;
}

TEST(CliTrim, JsonOutput) {
  const auto r = run_vft("trim --target coordinated_turn --load-factor 3 --mach 0.6 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"success\": true"), std::string::npos);
  EXPECT_NE(r.output.find("\"target\": \"coordinated_turn\""), std::string::npos);
}

TEST(CliLinearize, PrintsModesFlyingQualitiesAndDepartureParameters) {
  const auto r = run_vft("linearize --airspeed-m-s 153 --altitude-m 0 --xcg 0.3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* s : {"short period:", "Dutch roll:", "roll subsidence:", "spiral:",
                        "short_period_damping", "Cn_beta_dyn"}) {
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  }
}

TEST(CliSim, FliesAManeuverAndWritesHistoriesAndAStripChart) {
  const auto dir = temp_dir("sim");
  const auto r = run_vft("sim --maneuver pitch_doublet --duration-s 3 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "history.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "history.h5"));
  EXPECT_TRUE(std::filesystem::exists(dir / "strip_chart.png"));
  EXPECT_GT(std::filesystem::file_size(dir / "strip_chart.png"), 10000u);
  std::ifstream csv(dir / "history.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time_s,north_m,east_m,altitude_m,airspeed_m_s", 0), 0u) << header;
  std::filesystem::remove_all(dir);
}

TEST(CliSim, UnknownManeuverAndBadParameterAreOneLine) {
  auto r = run_vft("sim --maneuver barrel_roll --no-plot", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("unknown maneuver 'barrel_roll'"), std::string::npos) << r.output;
  r = run_vft("sim --maneuver loaded_roll --param load_factor_g=15 --no-plot", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("'load_factor_g' = 15 is out of range"), std::string::npos) << r.output;
}

TEST(CliSim, MalformedPilotCsvIsOneLineWithFileAndLine) {
  const auto dir = temp_dir("csv");
  const auto csv = dir / "pilot.csv";
  std::ofstream(csv) << "time_s,stick_pitch\n0,0\n1,x\n";
  const auto r = run_vft(
      "sim --pilot-csv " + csv.string() + " --no-plot --out " + (dir / "out").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(csv.string() + ":3: key 'stick_pitch': 'x' is not a number"),
            std::string::npos)
      << r.output;
  std::filesystem::remove_all(dir);
}

TEST(CliSim, FliesTheNasaDavemlAeroModel) {
  // The DAVE-ML file (data/aircraft/f16/daveml/F16_aero.dml) as the aero model of a run; its
  // reader's error messages are tested in tests/flightsim/test_daveml_errors.cpp.
  const auto r = run_vft(
      "sim --aero daveml --maneuver pitch_doublet --duration-s 1 --no-plot "
      "--out " +
      temp_dir("dml").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("aero daveml"), std::string::npos) << r.output;
}

}  // namespace
