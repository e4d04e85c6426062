// Unit tests of the first-harmonic fit, the derivative extraction and the [unsteady]/[motion]
// case-file keys.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "solver/case/case_file.hpp"
#include "sweeps/forced_oscillation.hpp"
#include "sweeps/fourier.hpp"

namespace vft::sweeps {
namespace {

TEST(FirstHarmonic, RecoversMeanInPhaseAndOutOfPhaseParts) {
  // A harmonic plus a second harmonic (which the first-harmonic fit must ignore on whole cycles).
  std::vector<double> values, phases;
  const int n = 25;
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * std::numbers::pi * (k + 1) / n + 7.0;  // one cycle, any start
    phases.push_back(phi);
    values.push_back(0.3 + 1.7 * std::sin(phi) - 0.4 * std::cos(phi) + 0.2 * std::sin(2 * phi));
  }
  const auto fit = fit_first_harmonic(values, phases);
  // Exact for whole cycles of evenly spaced samples: round-off only.
  EXPECT_NEAR(fit.mean, 0.3, 1e-13);
  EXPECT_NEAR(fit.in_phase, 1.7, 1e-13);
  EXPECT_NEAR(fit.out_of_phase, -0.4, 1e-13);
}

TEST(FirstHarmonic, RejectsTooFewOrDegenerateSamples) {
  const std::vector<double> two{1.0, 2.0};
  EXPECT_THROW((void)fit_first_harmonic(two, two), std::invalid_argument);
  const std::vector<double> values{1.0, 2.0, 3.0}, same{0.5, 0.5, 0.5};
  EXPECT_THROW((void)fit_first_harmonic(values, same), std::invalid_argument);
}

TEST(DynamicDerivatives, PitchDividesByAmplitudeAndReducedRate) {
  std::map<std::string, HarmonicFit> h;
  h["CL"] = {0.0, 0.06, 0.012};
  h["Cm"] = {0.0, -0.01, -0.004};
  const auto d = dynamic_derivatives("pitch", h, 0.01, 0.2);
  EXPECT_DOUBLE_EQ(d.at("CL_alpha"), 6.0);
  EXPECT_DOUBLE_EQ(d.at("Cm_alpha"), -1.0);
  EXPECT_DOUBLE_EQ(d.at("CL_q+CL_alphadot"), 6.0);
  EXPECT_DOUBLE_EQ(d.at("Cm_q+Cm_alphadot"), -2.0);
  h["Cl"] = {0.0, 0.001, -0.002};
  h["Cn"] = {0.0, 0.003, 0.004};
  const auto roll = dynamic_derivatives("roll", h, 0.01, 0.2);
  EXPECT_DOUBLE_EQ(roll.at("Cl_p+Cl_betadot*sin(alpha)"), -1.0);
  const auto yaw = dynamic_derivatives("yaw", h, 0.01, 0.2);
  EXPECT_DOUBLE_EQ(yaw.at("Cn_r-Cn_betadot*cos(alpha)"), 2.0);
  EXPECT_DOUBLE_EQ(yaw.at("-Cn_beta*cos(alpha)"), 0.3);
}

std::filesystem::path write(const std::string& name, const std::string& extra) {
  const auto dir = std::filesystem::path(VFT_BINARY_DIR) / "test-output" / "motion-keys";
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".toml");
  std::ofstream(path) << "[mesh]\nfile = \"m.su2\"\n[flow]\nmach = 0.5\n[boundaries]\nwall = "
                         "\"slip_wall\"\n"
                      << extra;
  return path;
}

TEST(MotionKeys, ReadsMotionAndImpliesUnsteady) {
  const auto c = solver::read_case_file(
      write("ok",
            "[motion]\nkind = \"roll\"\namplitude_deg = 2.0\nomega_rad_s = 50.0\n"
            "pivot_m = [1.0, 0.0, 0.5]\n"));
  ASSERT_TRUE(c.motion && c.unsteady);
  EXPECT_EQ(c.motion->kind, "roll");
  EXPECT_DOUBLE_EQ(*c.motion->omega_rad_s, 50.0);
  EXPECT_DOUBLE_EQ((*c.motion->pivot_m)[2], 0.5);
  EXPECT_EQ(c.unsteady->time_scheme, "bdf2");
  EXPECT_EQ(c.motion->periodic_measure, "loops");         // the default
  EXPECT_EQ(c.unsteady->inner_freeze_limiter_after, -1);  // recomputed throughout
  EXPECT_FALSE(solver::read_case_file(write("steady", "")).unsteady.has_value());
  const auto held = solver::read_case_file(
      write("held",
            "[unsteady]\ninner_freeze_limiter_after = 8\n[motion]\nreduced_frequency = 0.1\n"
            "periodic_measure = \"harmonics\"\n"));
  EXPECT_EQ(held.unsteady->inner_freeze_limiter_after, 8);
  EXPECT_EQ(held.motion->periodic_measure, "harmonics");
}

TEST(MotionKeys, BadInputNamesTheKey) {
  const auto message = [](const std::filesystem::path& p) {
    try {
      (void)solver::read_case_file(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(write("both", "[motion]\nreduced_frequency = 0.1\nomega_rad_s = 5.0\n"))
                .find("exactly one of reduced_frequency and omega_rad_s"),
            std::string::npos);
  EXPECT_NE(message(write("unknown", "[motion]\nreduced_frequency = 0.1\nfrequency = 3\n"))
                .find("frequency"),
            std::string::npos);
  EXPECT_NE(
      message(write("kind", "[motion]\nkind = \"plunge\"\nreduced_frequency = 0.1\n")).find("kind"),
      std::string::npos);
  EXPECT_NE(message(write("nostep", "[unsteady]\nsteps = 10\n")).find("time_step_s"),
            std::string::npos);
  const std::string measure = message(
      write("measure", "[motion]\nreduced_frequency = 0.1\nperiodic_measure = \"phase\"\n"));
  EXPECT_NE(measure.find("periodic_measure"), std::string::npos) << measure;
  EXPECT_NE(measure.find("harmonics"), std::string::npos) << measure;  // what is expected
  EXPECT_NE(message(write("freeze",
                          "[unsteady]\ninner_freeze_limiter_after = -2\n"
                          "[motion]\nreduced_frequency = 0.1\n"))
                .find("inner_freeze_limiter_after"),
            std::string::npos);
}

}  // namespace
}  // namespace vft::sweeps
