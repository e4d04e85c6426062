// Pilot models: built-in maneuvers' stick histories and parameter checking, CSV time histories.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "flightsim/pilot/pilot_model.hpp"

namespace vft::flightsim {
namespace {

PilotView at(double t) {
  PilotView v;
  v.time_s = t;
  return v;
}

TEST(Maneuvers, PitchDoubletShape) {
  const PilotInputs trim{0.05, 0, 0, 0.4};
  auto m =
      make_maneuver("pitch_doublet", {{"amplitude", 0.2}, {"start_s", 1}, {"pulse_s", 0.5}}, trim);
  EXPECT_DOUBLE_EQ(m->command(at(0.5)).stick_pitch, 0.05);
  EXPECT_DOUBLE_EQ(m->command(at(1.2)).stick_pitch, 0.25);
  EXPECT_DOUBLE_EQ(m->command(at(1.7)).stick_pitch, -0.15);
  EXPECT_DOUBLE_EQ(m->command(at(2.1)).stick_pitch, 0.05);
  EXPECT_DOUBLE_EQ(m->command(at(1.2)).throttle, 0.4);  // throttle held at trim
  EXPECT_DOUBLE_EQ(m->duration_s(), 2.0);
}

TEST(Maneuvers, FullRollReleasesTheStickAfterTheTurn) {
  auto m = make_maneuver("roll_360", {{"lead_deg", 0}}, {});
  PilotView v = at(1.5);
  EXPECT_DOUBLE_EQ(m->command(v).stick_roll, 1.0);
  v.roll_angle_turned_rad = 6.3;  // past 2 pi
  v.time_s = 4.0;
  EXPECT_DOUBLE_EQ(m->command(v).stick_roll, 0.0);
  v.roll_angle_turned_rad = 0.0;  // stays released
  EXPECT_DOUBLE_EQ(m->command(v).stick_roll, 0.0);
}

TEST(Maneuvers, EveryBuiltinBuildsWithDefaults) {
  for (const auto& info : builtin_maneuvers()) {
    auto m = make_maneuver(info.name, {}, {});
    EXPECT_EQ(m->name(), info.name);
    EXPECT_GT(m->duration_s(), 0.0) << info.name;
    const PilotInputs u = m->command(at(2.0));
    EXPECT_LE(std::fabs(u.stick_pitch), 1.0);
    EXPECT_LE(std::fabs(u.stick_roll), 1.0);
  }
}

TEST(Maneuvers, BadNamesAndParametersAreClearErrors) {
  try {
    make_maneuver("barrel_roll", {}, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown maneuver 'barrel_roll' (expected one of: "
                                         "pitch_doublet"),
              std::string::npos)
        << e.what();
  }
  try {
    make_maneuver("loaded_roll", {{"load_factor_g", 12}}, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'load_factor_g' = 12 is out of range (expected -3 .. 9"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(make_maneuver("pitch_doublet", {{"amplitud", 0.1}}, {}), std::invalid_argument);
}

class CsvPilot : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("vft_pilot_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv");
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

TEST_F(CsvPilot, InterpolatesAndHoldsTrimForMissingColumns) {
  const auto p = write("time_s,stick_pitch\n0,0\n1,0.5\n3,0.5\n");
  auto m = load_time_history_pilot(p, {0, 0, 0, 0.7});
  EXPECT_DOUBLE_EQ(m->command(at(0.5)).stick_pitch, 0.25);
  EXPECT_DOUBLE_EQ(m->command(at(10)).stick_pitch, 0.5);
  EXPECT_DOUBLE_EQ(m->command(at(0.5)).throttle, 0.7);
  EXPECT_DOUBLE_EQ(m->duration_s(), 3.0);
}

std::string pilot_error_of(const std::filesystem::path& p) {
  try {
    load_time_history_pilot(p, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST_F(CsvPilot, MalformedFilesNameLineAndColumn) {
  auto p = write("time_s,stick_pitch\n0,0\n1,abc\n");
  EXPECT_EQ(pilot_error_of(p), p.string() + ":3: key 'stick_pitch': 'abc' is not a number");
  p = write("time_s,stick_pich\n0,0\n");
  EXPECT_NE(pilot_error_of(p).find(":1: key 'stick_pich': unknown column"), std::string::npos);
  p = write("time_s,pedal\n0,0\n0,0.1\n");
  EXPECT_NE(pilot_error_of(p).find(":3: key 'time_s': time 0 does not increase"),
            std::string::npos);
  p = write("time_s,pedal\n0,1.5\n");
  EXPECT_NE(pilot_error_of(p).find(":2: key 'pedal': 1.5 is out of range"), std::string::npos);
  p = write("time_s,pedal\n0\n");
  EXPECT_NE(pilot_error_of(p).find(":2: expected 2 values, got 1"), std::string::npos);
}

}  // namespace
}  // namespace vft::flightsim
