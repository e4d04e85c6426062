// Validation of the NASA TP-1538 high-fidelity F-16 model against public reference values:
// (1) an independent public transcription of the same tables, which fixes the storage order
//     (alpha fastest, then beta, then dh) and the LEF algebra; (2) the Stevens & Lewis
//     low-fidelity tables, derived from the same wind-tunnel tests, at low alpha with the
//     leading-edge flap on its schedule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "flightsim/aero/hifi_tp1538_aero.hpp"
#include "flightsim/data_paths.hpp"
#include "tests/flightsim/test_hifi_support.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim {
namespace {

namespace fs = std::filesystem;

// The reference values are the tables' printed digits, reproduced up to round-off.
constexpr testing::Tolerance kHifiValidationRoundOff{1e-12, 1e-13};

const HifiTp1538Aero& model() {
  static const HifiTp1538Aero m;
  return m;
}

AeroInput input(double alpha_deg, double beta_deg, double dh_deg, double lef_deg) {
  AeroInput in;
  in.alpha_rad = units::to_rad(alpha_deg);
  in.beta_rad = units::to_rad(beta_deg);
  in.controls.elevator_rad = units::to_rad(dh_deg);
  in.controls.leading_edge_flap_rad = units::to_rad(lef_deg);
  return in;
}

double brett(const char* file, std::size_t alpha_index) {
  return hifi_test::read_all(hifi_test::shipped_dir() / file)[alpha_index];
}

// Reference: github johnviljoen/Nguyen_F_16_6DoF_model, commit c15465302758, files
// raw_data/csv_processed/hifi_C/Cm_dh_neg10.csv, hifi_C/Cn_dh_pos25.csv and
// hifi_C_lef/Cz_lef.csv: the TP-1538 tables re-laid out by MATLAB as one row per alpha
// breakpoint and one column per beta breakpoint, one file per dh. Values copied as printed.
struct Spot {
  double alpha, beta, value;
  std::size_t alpha_index;  // into ALPHA1, for the delta_Cm correction
};

TEST(HifiTp1538Validation, PitchingMomentMatchesThePublicTranscriptionAtDhMinus10) {
  // Cm = Cm(a,b,dh) eta(dh) + delta_Cm(a) with the flap down; eta(-10) = 1.
  const Spot spots[] = {{-20, -30, 0.1469, 0},
                        {0, 0, 0.043, 4},
                        {50, -30, -0.0111, 14},
                        {90, 30, -0.6038, 19},
                        {15, -6, 0.067, 7}};
  for (const auto& s : spots) {
    EXPECT_CLOSE(model().evaluate(input(s.alpha, s.beta, -10, 25)).Cm,
                 s.value + brett("CM9999_ALPHA1_brett.dat", s.alpha_index), kHifiValidationRoundOff)
        << s.alpha << " " << s.beta;
  }
}

TEST(HifiTp1538Validation, YawingMomentMatchesThePublicTranscriptionAtDhPlus25) {
  // delta_Cn_beta is zero at these alphas (non-zero only at 25 and 30 deg, and beta = 0 there).
  const Spot spots[] = {{60, -30, -0.046, 16},
                        {90, 30, -0.0101, 19},
                        {30, 0, 0.0006, 10},
                        {0, 30, 0.093, 4},
                        {-20, -30, -0.0479, 0}};
  for (const auto& s : spots) {
    EXPECT_CLOSE(model().evaluate(input(s.alpha, s.beta, 25, 25)).Cn, s.value,
                 kHifiValidationRoundOff)
        << s.alpha << " " << s.beta;
  }
}

TEST(HifiTp1538Validation, FlapRetractedNormalForceMatchesThePublicLefTranscription) {
  // dlef = 0, dh = 0: CZ is the Cz_lef table itself.
  const Spot spots[] = {
      {15, -6, -1.1144, 7}, {45, 30, -1.76, 13}, {-20, -30, 1.183, 0}, {0, 0, -0.1, 4}};
  for (const auto& s : spots) {
    EXPECT_CLOSE(model().evaluate(input(s.alpha, s.beta, 0, 0)).CZ, s.value,
                 kHifiValidationRoundOff)
        << s.alpha << " " << s.beta;
  }
}

// --- Cross-model check against Stevens & Lewis -------------------------------------------

// A CSV of numbers with one header line, as in shared/validation/f16/stevens_lewis.
std::vector<std::vector<double>> read_hifi_csv(const fs::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << "cannot open " << file;
  std::vector<std::vector<double>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

// The project's copy of shared/validation/f16/stevens_lewis (tests never reach outside the tree).
fs::path stevens_lewis_dir() { return vft::flightsim::f16_data_dir() / "stevens_lewis"; }

// The leading-edge-flap schedule of TP-1538 as used with these tables (R. S. Russell's trim
// routine and its ports): dlef = 1.38 alpha - 9.05 qbar/ps + 1.45 deg, limited to 0..25 deg;
// static, as in a trim (the flap's lag has settled).
double scheduled_lef_deg(double alpha_deg, double qbar_over_ps) {
  return std::clamp(1.38 * alpha_deg - 9.05 * qbar_over_ps + 1.45, 0.0, 25.0);
}

struct MaxError {
  double cx = 0, cz = 0, cm = 0;
};

// Stevens & Lewis, App. A: CX(alpha, el), CM(alpha, el) about 0.35 cbar (the TP-1538 reference
// too), CZ = CZ0(alpha) (1 - (beta/57.3)^2) - 0.19 el/25; no beta term in CX, CM.
MaxError compare_with_stevens_lewis(double beta_deg, double qbar_over_ps, testing::Tolerance cx_tol,
                                    testing::Tolerance cm_tol, testing::Tolerance cz_tol) {
  const auto cx = read_hifi_csv(stevens_lewis_dir() / "aero_CX_alpha_el.csv");
  const auto cm = read_hifi_csv(stevens_lewis_dir() / "aero_CM_alpha_el.csv");
  const auto cz0 = read_hifi_csv(stevens_lewis_dir() / "aero_CZ0_alpha.csv");
  EXPECT_EQ(cx.size(), 12u);
  EXPECT_EQ(cm.size(), cx.size());
  EXPECT_EQ(cz0.size(), cx.size());
  const double elevators[] = {-24, -12, 0, 12, 24};  // the CSV columns
  MaxError worst;
  for (std::size_t r = 0; r < cx.size() && r < cm.size() && r < cz0.size(); ++r) {
    const double alpha = cx[r][0];
    if (alpha < 0 || alpha > 15) continue;
    const double lef = scheduled_lef_deg(alpha, qbar_over_ps);
    for (std::size_t e = 0; e < 5; ++e) {
      const double el = elevators[e];
      const auto c = model().evaluate(input(alpha, beta_deg, el, lef));
      const double cz_sl = cz0[r][1] * (1 - std::pow(beta_deg / 57.3, 2)) - 0.19 * el / 25;
      EXPECT_CLOSE(c.CX, cx[r][e + 1], cx_tol) << "CX alpha " << alpha << " el " << el;
      EXPECT_CLOSE(c.Cm, cm[r][e + 1], cm_tol) << "Cm alpha " << alpha << " el " << el;
      EXPECT_CLOSE(c.CZ, cz_sl, cz_tol) << "CZ alpha " << alpha << " el " << el;
      worst.cx = std::max(worst.cx, std::fabs(c.CX - cx[r][e + 1]));
      worst.cm = std::max(worst.cm, std::fabs(c.Cm - cm[r][e + 1]));
      worst.cz = std::max(worst.cz, std::fabs(c.CZ - cz_sl));
    }
  }
  return worst;
}

// The textbook's reference condition, 502 ft/s at sea level (Stevens & Lewis Table 3.6-3):
// Mach 0.45, qbar/ps = (gamma/2) M^2.
double reference_qbar_over_ps() {
  const double a0 = std::sqrt(constants::gamma_air * constants::R_air * 288.15);
  const double mach = 502 * units::ft / a0;
  return constants::gamma_air / 2 * mach * mach;
}

// Tolerances. CX and Cm at beta = 0: 0.0025, from (a) the Stevens & Lewis values being printed
// to 3 decimals (+-0.0005), (b) their elevator columns (+-12, +-24 deg) falling between the
// TP-1538 ones (+-10, +-25 deg), where the tables' elevator effect is not linear, and (c) the
// schedule's Mach: between Mach 0.2 and 0.6 it moves the flap by 2 deg and CX, Cm at 15 deg by
// up to 0.004. Measured: 0.0013 in CX, 0.0015 in Cm. CZ: 8 % of CZ with a 0.05 floor, because
// Stevens & Lewis replace the tables' elevator effect (-0.0056 .. -0.0102 per deg over
// alpha 0..15) by one constant, -0.19/25 = -0.0076 per deg (up to 0.05 at 12..24 deg), and
// their CZ0(15 deg) = -1.053 lies 6 % above the tables' -1.116. Measured: 0.064.
constexpr testing::Tolerance kCxCm{0, 0.0025};
constexpr testing::Tolerance kCz{0.08, 0.05};
// At beta = +-2 deg CX and Cm also carry the tables' own sideslip dependence, absent from
// Stevens & Lewis: up to 0.006 in CX and 0.0096 in Cm (alpha 15, el 24). Measured, then 0.012.
constexpr testing::Tolerance kCxCmSideslip{0, 0.012};

TEST(HifiTp1538Validation, AgreesWithStevensLewisAtLowAlphaWithTheFlapScheduled) {
  ASSERT_TRUE(fs::exists(stevens_lewis_dir())) << stevens_lewis_dir();
  const double qp = reference_qbar_over_ps();
  EXPECT_NEAR(qp, 0.1415, 5e-4);
  const auto level = compare_with_stevens_lewis(0, qp, kCxCm, kCxCm, kCz);
  std::cout << "[ hifi vs S&L, beta 0 ] max |dCX| " << level.cx << ", |dCm| " << level.cm
            << ", |dCZ| " << level.cz << "\n";
  for (double beta : {-2.0, 2.0}) {
    const auto slip = compare_with_stevens_lewis(beta, qp, kCxCmSideslip, kCxCmSideslip, kCz);
    std::cout << "[ hifi vs S&L, beta " << beta << " ] max |dCX| " << slip.cx << ", |dCm| "
              << slip.cm << ", |dCZ| " << slip.cz << "\n";
  }
}

// The comparison needs the flap on its schedule: held retracted, CX at alpha 15 deg is off by
// 0.07 (the flap-down basic tables are what Stevens & Lewis tabulate at high alpha).
TEST(HifiTp1538Validation, WithoutTheFlapScheduleStevensLewisIsNotMatched) {
  const auto cx = read_hifi_csv(stevens_lewis_dir() / "aero_CX_alpha_el.csv");
  ASSERT_GE(cx.size(), 6u);
  ASSERT_EQ(cx[5][0], 15.0);
  const double retracted = model().evaluate(input(15, 0, 0, 0)).CX;
  EXPECT_GT(std::fabs(retracted - cx[5][3]), 10 * kCxCm.abs_floor);
}

}  // namespace
}  // namespace vft::flightsim
