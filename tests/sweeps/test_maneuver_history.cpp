// The time-history file of a prescribed-maneuver replay (sweeps/maneuver_history.hpp) and the
// maneuver file (sweeps/maneuver_replay.hpp): what a good file gives, and one clear error naming
// the file, the column or line and what was expected for each kind of bad file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "sweeps/maneuver_history.hpp"
#include "sweeps/maneuver_replay.hpp"

namespace vft::sweeps {
namespace {

namespace fs = std::filesystem;

fs::path write_text(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(VFT_BINARY_DIR) / "test-output" / "maneuver-history";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// The InputError's full message (file, position, problem) of reading `csv`.
std::string history_error(const std::string& name, const std::string& text) {
  const fs::path p = write_text(name, text);
  try {
    (void)read_maneuver_history(p);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, p.string());
    return e.what();
  }
  ADD_FAILURE() << name << ": no error";
  return "";
}

TEST(ManeuverHistory, ReadsSimColumnsInDegreesOrRadians) {
  // The columns of the campaign example (examples/campaigns/maneuvers/pullup.csv): degrees, no
  // attitude (the rates are integrated), comment and blank lines skipped.
  const auto p = write_text("deg.csv",
                            "# a pull-up\ntime_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s,mach\n"
                            "0,2,0,0,0,0,0.5\n\n0.5,4,0,0,8,0,0.55\n1.0,8,1,0,10,0,0.6\n");
  const auto h = read_maneuver_history(p);
  ASSERT_EQ(h.time_s.size(), 3u);
  EXPECT_FALSE(h.has_attitude);
  EXPECT_NEAR(h.alpha_rad[2], 8.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(h.q_rad_s[1], 8.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(h.speed_ratio[2], 1.2, 1e-15);  // mach relative to the first row
  EXPECT_NEAR(interpolate_column(h.time_s, h.alpha_rad, 0.75), 6.0 * std::numbers::pi / 180.0,
              1e-15);
  EXPECT_EQ(interpolate_column(h.time_s, h.alpha_rad, -1.0), h.alpha_rad.front());  // held
  EXPECT_EQ(interpolate_column(h.time_s, h.alpha_rad, 9.0), h.alpha_rad.back());
}

TEST(ManeuverHistory, UnwrapsRecordedHeading) {
  // `vft sim` records psi in (-pi, pi]: a turn through 180 deg must stay continuous.
  const auto p = write_text("turn.csv",
                            "time_s,alpha_rad,beta_rad,phi_rad,theta_rad,psi_rad,p_rad_s,q_rad_s,"
                            "r_rad_s,elevator_rad\n"
                            "0,0.05,0,0.5,0.05,3.1,0,0,0.1,-0.01\n"
                            "1,0.05,0,0.5,0.05,-3.1,0,0,0.1,-0.02\n");
  const auto h = read_maneuver_history(p);
  ASSERT_TRUE(h.has_attitude);
  EXPECT_NEAR(h.psi_rad[1], 2.0 * std::numbers::pi - 3.1, 1e-12);
  EXPECT_EQ(h.columns.at("elevator_rad")[1], -0.02);  // kept for the surfaces
}

TEST(ManeuverHistory, MissingColumnsAreNamed) {
  EXPECT_NE(
      history_error("no_time.csv", "t,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s\n0,0,0,0,0,0\n")
          .find("missing column time_s"),
      std::string::npos);
  const std::string no_q = history_error(
      "no_q.csv", "time_s,alpha_deg,beta_deg,p_deg_s,r_deg_s\n0,0,0,0,0\n1,0,0,0,0\n");
  EXPECT_NE(no_q.find("missing column q_rad_s or q_deg_s"), std::string::npos) << no_q;
  const std::string partial = history_error("partial_attitude.csv",
                                            "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s,"
                                            "theta_deg\n0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n");
  EXPECT_NE(partial.find("all three of phi, theta and psi"), std::string::npos) << partial;
}

TEST(ManeuverHistory, TimeMustIncrease) {
  const std::string e =
      history_error("backwards.csv",
                    "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s\n0,0,0,0,0,0\n0.2,1,0,0,0,"
                    "0\n0.1,2,0,0,0,0\n");
  EXPECT_NE(e.find("time must increase strictly: data row 3 has t = 0.1 after t = 0.2"),
            std::string::npos)
      << e;
  const std::string repeated = history_error(
      "repeated.csv",
      "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s\n0,0,0,0,0,0\n0,1,0,0,0,0\n");
  EXPECT_NE(repeated.find("time must increase strictly"), std::string::npos) << repeated;
}

TEST(ManeuverHistory, BadRowsNameTheLineAndColumn) {
  const std::string e = history_error(
      "bad_number.csv",
      "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s\n0,0,0,0,0,0\n1,x,0,0,0,0\n");
  EXPECT_NE(e.find("expected a finite number, got 'x'"), std::string::npos) << e;
  EXPECT_NE(e.find(":3"), std::string::npos) << e;  // line 3
  EXPECT_NE(e.find("alpha_deg"), std::string::npos) << e;
  const std::string short_row = history_error(
      "short_row.csv", "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s\n0,0,0,0,0\n");
  EXPECT_NE(short_row.find("expected 6 values (one per header column), got 5"), std::string::npos)
      << short_row;
  EXPECT_NE(history_error("one_row.csv",
                          "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s\n0,0,0,0,0,0\n")
                .find("expected at least 2 rows, got 1"),
            std::string::npos);
  EXPECT_NE(history_error("empty.csv", "").find("empty file"), std::string::npos);
  EXPECT_THROW((void)read_maneuver_history(write_text("x", "").parent_path() / "absent.csv"),
               InputError);
}

TEST(ManeuverFile, ReadsTheReplayAndRejectsBadKeys) {
  write_text("pitch.csv",
             "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s\n0,0,0,0,0,0\n1,0,0,0,0,0\n");
  const auto good = write_text("good.toml", R"toml(
[maneuver]
history = "pitch.csv"
time_step_s = 0.01
max_inner_iterations = 20
inner_freeze_limiter_after = 6
[[surfaces]]
name = "flap"
markers = ["flap"]
hinge_point_m = [0.75, 0.0, 0.0]
hinge_axis = [0.0, 0.0, -1.0]
column = "elevator_deg"
)toml");
  const ManeuverSpec s = read_maneuver_file(good);
  EXPECT_EQ(s.history, good.parent_path() / "pitch.csv");  // relative to the maneuver file
  EXPECT_EQ(s.time_step_s, 0.01);
  EXPECT_EQ(s.max_inner_iterations, 20);
  EXPECT_EQ(s.inner_freeze_limiter_after, 6);
  ASSERT_EQ(s.surfaces.size(), 1u);
  EXPECT_EQ(s.surfaces[0].column, "elevator_deg");
  EXPECT_EQ(s.surfaces[0].hinge_axis[2], -1.0);
  const auto typo =
      write_text("typo.toml", "[maneuver]\nhistory = \"pitch.csv\"\ntime_step = 0.01\n");
  try {
    (void)read_maneuver_file(typo);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "maneuver.time_step_s") << e.what();  // the required key missing
  }
  const auto unknown = write_text(
      "unknown.toml", "[maneuver]\nhistory = \"pitch.csv\"\ntime_step_s = 0.01\nsteps = 3\n");
  try {
    (void)read_maneuver_file(unknown);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "maneuver.steps") << e.what();
  }
}

}  // namespace
}  // namespace vft::sweeps
