// The NASA TP-1538 F-16 model against its own tables: nodes, midpoints, the leading-edge-flap
// (LEF) algebra, control and rate terms, symmetry in beta, clamping, sign conventions and the
// errors of a broken table set. Expected values come from an independent read of the files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/units.hpp"
#include "flightsim/aero/hifi_tp1538_aero.hpp"
#include "tests/flightsim/test_hifi_support.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim {
namespace {

namespace fs = std::filesystem;
using hifi_test::ScratchDir;

// Angles make a deg -> rad -> deg round trip (an ulp or two) and the build-up adds a few O(1)
// terms: round-off only.
constexpr testing::Tolerance kHifiAeroRoundOff{1e-12, 1e-13};

const HifiTp1538Aero& model() {
  static const HifiTp1538Aero m;
  return m;
}

// The shipped file, read by the test's own parser.
const std::vector<double>& raw(const std::string& file) {
  static std::map<std::string, std::vector<double>> cache;
  auto it = cache.find(file);
  if (it == cache.end())
    it = cache.emplace(file, hifi_test::read_all(hifi_test::shipped_dir() / file)).first;
  return it->second;
}

AeroInput input(double alpha_deg, double beta_deg, double dh_deg = 0, double lef_deg = 25,
                double da_deg = 0, double dr_deg = 0) {
  AeroInput in;
  in.alpha_rad = units::to_rad(alpha_deg);
  in.beta_rad = units::to_rad(beta_deg);
  in.controls.elevator_rad = units::to_rad(dh_deg);
  in.controls.leading_edge_flap_rad = units::to_rad(lef_deg);
  in.controls.aileron_rad = units::to_rad(da_deg);
  in.controls.rudder_rad = units::to_rad(dr_deg);
  return in;
}

void expect_close(const AeroCoefficients& a, const AeroCoefficients& b) {
  EXPECT_CLOSE(a.CX, b.CX, kHifiAeroRoundOff);
  EXPECT_CLOSE(a.CY, b.CY, kHifiAeroRoundOff);
  EXPECT_CLOSE(a.CZ, b.CZ, kHifiAeroRoundOff);
  EXPECT_CLOSE(a.Cl, b.Cl, kHifiAeroRoundOff);
  EXPECT_CLOSE(a.Cm, b.Cm, kHifiAeroRoundOff);
  EXPECT_CLOSE(a.Cn, b.Cn, kHifiAeroRoundOff);
}

std::size_t at3(std::size_t i, std::size_t j, std::size_t k) { return i + 20 * (j + 19 * k); }

TEST(HifiTp1538Aero, ReferenceGeometryIsTheF16sInSi) {
  const auto ref = model().reference();
  EXPECT_CLOSE(ref.area_m2, 300 * 0.3048 * 0.3048, kHifiAeroRoundOff);
  EXPECT_CLOSE(ref.span_m, 9.144, kHifiAeroRoundOff);
  EXPECT_CLOSE(ref.chord_m, 11.32 * 0.3048, kHifiAeroRoundOff);
  EXPECT_EQ(ref.moment_reference_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(model().evaluate(input(5, 0)).reference.chord_m, ref.chord_m);
}

// With the flap fully down (dlef = 25) the LEF terms vanish and the basic tables are the model:
// CX, CZ, CY as tabulated, Cm = Cm eta(dh) + dCm, Cn and Cl plus dC_beta beta.
TEST(HifiTp1538Aero, BasicTablesAtTheirNodesWithTheFlapDown) {
  const auto &A = raw("ALPHA1.dat"), &B = raw("BETA1.dat"), &H1 = raw("DH1.dat");
  const auto &H2 = raw("DH2.dat"), &eta = raw("ETA_DH1_brett.dat"),
             &dcm = raw("CM9999_ALPHA1_brett.dat");
  const auto &cx = raw("CX0120_ALPHA1_BETA1_DH1_201.dat"),
             &cz = raw("CZ0120_ALPHA1_BETA1_DH1_301.dat");
  const auto &cm = raw("CM0120_ALPHA1_BETA1_DH1_101.dat"), &cy = raw("CY0320_ALPHA1_BETA1_401.dat");
  const auto &cn = raw("CN0120_ALPHA1_BETA1_DH2_501.dat"),
             &cl = raw("CL0120_ALPHA1_BETA1_DH2_601.dat");
  const auto &dcnb = raw("CN9999_ALPHA1_brett.dat"), &dclb = raw("CL9999_ALPHA1_brett.dat");
  for (std::size_t i = 0; i < 20; ++i) {
    for (std::size_t j = 0; j < 19; ++j) {
      for (std::size_t k = 0; k < 5; ++k) {
        const auto c = model().evaluate(input(A[i], B[j], H1[k], 25));
        EXPECT_CLOSE(c.CX, cx[at3(i, j, k)], kHifiAeroRoundOff);
        EXPECT_CLOSE(c.CZ, cz[at3(i, j, k)], kHifiAeroRoundOff);
        EXPECT_CLOSE(c.Cm, cm[at3(i, j, k)] * eta[k] + dcm[i], kHifiAeroRoundOff);
        EXPECT_CLOSE(c.CY, cy[at3(i, j, 0)], kHifiAeroRoundOff);
      }
      for (std::size_t k = 0; k < 3; ++k) {
        const auto c = model().evaluate(input(A[i], B[j], H2[k], 25));
        EXPECT_CLOSE(c.Cn, cn[at3(i, j, k)] + dcnb[i] * B[j], kHifiAeroRoundOff);
        EXPECT_CLOSE(c.Cl, cl[at3(i, j, k)] + dclb[i] * B[j], kHifiAeroRoundOff);
      }
    }
  }
}

TEST(HifiTp1538Aero, CellCentresAreTheMeansOfTheCorners) {
  // alpha 12.5 (10..15), beta -1 (-2..0), dh 5 (0..10; eta = 1 at both ends): cell (6, 8, 2).
  const auto& cx = raw("CX0120_ALPHA1_BETA1_DH1_201.dat");
  const auto& cm = raw("CM0120_ALPHA1_BETA1_DH1_101.dat");
  const auto& cy = raw("CY0320_ALPHA1_BETA1_401.dat");
  const auto& dcm = raw("CM9999_ALPHA1_brett.dat");
  double cx_mean = 0, cm_mean = 0, cy_mean = 0;
  for (std::size_t di = 0; di < 2; ++di)
    for (std::size_t dj = 0; dj < 2; ++dj) {
      cy_mean += cy[at3(6 + di, 8 + dj, 0)] / 4;
      for (std::size_t dk = 0; dk < 2; ++dk) {
        cx_mean += cx[at3(6 + di, 8 + dj, 2 + dk)] / 8;
        cm_mean += cm[at3(6 + di, 8 + dj, 2 + dk)] / 8;
      }
    }
  const auto c = model().evaluate(input(12.5, -1, 5, 25));
  EXPECT_CLOSE(c.CX, cx_mean, kHifiAeroRoundOff);
  EXPECT_CLOSE(c.Cm, cm_mean + (dcm[6] + dcm[7]) / 2, kHifiAeroRoundOff);
  EXPECT_CLOSE(c.CY, cy_mean, kHifiAeroRoundOff);
}

// The algebra of C + (C_lef - C(dh=0)) (1 - dlef/25): at dlef = 25 the increment vanishes (the
// basic tables, measured with the flap down); at dlef = 0 it replaces C(dh=0) by C_lef, so the
// "_lef" tables, measured with the flap retracted, take over; in between the two are blended.
TEST(HifiTp1538Aero, WithTheFlapRetractedTheLefTablesTakeOver) {
  const auto &A = raw("ALPHA2.dat"), &B = raw("BETA1.dat"), &dcm = raw("CM9999_ALPHA1_brett.dat");
  const auto &dcnb = raw("CN9999_ALPHA1_brett.dat"), &dclb = raw("CL9999_ALPHA1_brett.dat");
  const auto &cx = raw("CX0820_ALPHA2_BETA1_202.dat"), &cz = raw("CZ0820_ALPHA2_BETA1_302.dat");
  const auto &cm = raw("CM0820_ALPHA2_BETA1_102.dat"), &cy = raw("CY0820_ALPHA2_BETA1_402.dat");
  const auto &cn = raw("CN0820_ALPHA2_BETA1_502.dat"), &cl = raw("CL0820_ALPHA2_BETA1_602.dat");
  const auto& cx_down = raw("CX0120_ALPHA1_BETA1_DH1_201.dat");
  for (std::size_t i = 0; i < 14; ++i) {
    for (std::size_t j = 0; j < 19; ++j) {
      const std::size_t n = i + 14 * j;
      const auto c = model().evaluate(input(A[i], B[j], 0, 0));
      EXPECT_CLOSE(c.CX, cx[n], kHifiAeroRoundOff);
      EXPECT_CLOSE(c.CZ, cz[n], kHifiAeroRoundOff);
      EXPECT_CLOSE(c.Cm, cm[n] + dcm[i], kHifiAeroRoundOff);
      EXPECT_CLOSE(c.CY, cy[n], kHifiAeroRoundOff);
      EXPECT_CLOSE(c.Cn, cn[n] + dcnb[i] * B[j], kHifiAeroRoundOff);
      EXPECT_CLOSE(c.Cl, cl[n] + dclb[i] * B[j], kHifiAeroRoundOff);
      const auto half = model().evaluate(input(A[i], B[j], 0, 12.5));
      EXPECT_CLOSE(half.CX, (cx[n] + cx_down[at3(i, j, 2)]) / 2, kHifiAeroRoundOff);
    }
  }
}

TEST(HifiTp1538Aero, AileronAndRudderIncrementsReproduceTheirTables) {
  const auto &A = raw("ALPHA2.dat"), &B = raw("BETA1.dat"), &dcnb = raw("CN9999_ALPHA1_brett.dat");
  const auto &cy = raw("CY0320_ALPHA1_BETA1_401.dat"), &cy_a20 = raw("CY0620_ALPHA1_BETA1_403.dat");
  const auto& cy_a20_lef = raw("CY0920_ALPHA2_BETA1_404.dat");
  const auto& cn_a20_lef = raw("CN0920_ALPHA2_BETA1_505.dat");
  const auto& cl_a20 = raw("CL0620_ALPHA1_BETA1_604.dat");
  const auto& cn_r30 = raw("CN0720_ALPHA1_BETA1_503.dat");
  const auto& cy_r30 = raw("CY0720_ALPHA1_BETA1_405.dat");
  const auto& dclb = raw("CL9999_ALPHA1_brett.dat");
  for (std::size_t i = 0; i < 14; ++i) {
    for (std::size_t j = 0; j < 19; ++j) {
      const std::size_t n = at3(i, j, 0);
      const auto down = model().evaluate(input(A[i], B[j], 0, 25, 20));
      EXPECT_CLOSE(down.CY, cy_a20[n], kHifiAeroRoundOff);
      EXPECT_CLOSE(down.Cl, cl_a20[n] + dclb[i] * B[j], kHifiAeroRoundOff);
      const auto up = model().evaluate(input(A[i], B[j], 0, 0, 20));  // flap retracted
      EXPECT_CLOSE(up.CY, cy_a20_lef[i + 14 * j], kHifiAeroRoundOff);
      EXPECT_CLOSE(up.Cn, cn_a20_lef[i + 14 * j] + dcnb[i] * B[j], kHifiAeroRoundOff);
      // Linear in the deflection: -20 deg gives the increment with the other sign.
      const auto left = model().evaluate(input(A[i], B[j], 0, 25, -20));
      EXPECT_CLOSE(left.CY, 2 * cy[n] - cy_a20[n], kHifiAeroRoundOff);
      const auto rudder = model().evaluate(input(A[i], B[j], 0, 25, 0, 30));
      EXPECT_CLOSE(rudder.CY, cy_r30[n], kHifiAeroRoundOff);
      EXPECT_CLOSE(rudder.Cn, cn_r30[n] + dcnb[i] * B[j], kHifiAeroRoundOff);
    }
  }
}

// The damping terms are (C_q + dC_q_lef (1 - dlef/25)) times the non-dimensional rate; the Z
// term uses delta_CZq_lef (not the static delta_Cz_lef of the public nlplant.c).
TEST(HifiTp1538Aero, RateTermsAreTheDampingTablesTimesTheRates) {
  const auto& A = raw("ALPHA2.dat");
  const auto rate = [](const char* basic, const char* lef, std::size_t i) {
    return raw(basic)[i] + 0.6 * raw(lef)[i];  // dlef = 10 deg: f = 0.6
  };
  for (std::size_t i = 0; i < 14; ++i) {
    const auto still = model().evaluate(input(A[i], 3, 4, 10, 5, -7));
    auto in = input(A[i], 3, 4, 10, 5, -7);
    in.q_hat = 0.01;
    const auto pitching = model().evaluate(in);
    EXPECT_CLOSE(pitching.CX - still.CX,
                 0.01 * rate("CX1120_ALPHA1_204.dat", "CX1420_ALPHA2_205.dat", i),
                 kHifiAeroRoundOff);
    EXPECT_CLOSE(pitching.CZ - still.CZ,
                 0.01 * rate("CZ1120_ALPHA1_304.dat", "CZ1420_ALPHA2_305.dat", i),
                 kHifiAeroRoundOff);
    EXPECT_CLOSE(pitching.Cm - still.Cm,
                 0.01 * rate("CM1120_ALPHA1_104.dat", "CM1420_ALPHA2_105.dat", i),
                 kHifiAeroRoundOff);
    EXPECT_EQ(pitching.CY, still.CY);
    in = input(A[i], 3, 4, 10, 5, -7);
    in.p_hat = 0.02;
    in.r_hat = -0.03;
    const auto rolling = model().evaluate(in);
    EXPECT_CLOSE(rolling.CY - still.CY,
                 0.02 * rate("CY1220_ALPHA1_408.dat", "CY1520_ALPHA2_409.dat", i) -
                     0.03 * rate("CY1320_ALPHA1_406.dat", "CY1620_ALPHA2_407.dat", i),
                 kHifiAeroRoundOff);
    EXPECT_CLOSE(rolling.Cn - still.Cn,
                 0.02 * rate("CN1220_ALPHA1_508.dat", "CN1520_ALPHA2_509.dat", i) -
                     0.03 * rate("CN1320_ALPHA1_506.dat", "CN1620_ALPHA2_507.dat", i),
                 kHifiAeroRoundOff);
    EXPECT_CLOSE(rolling.Cl - still.Cl,
                 0.02 * rate("CL1220_ALPHA1_608.dat", "CL1520_ALPHA2_609.dat", i) -
                     0.03 * rate("CL1320_ALPHA1_606.dat", "CL1620_ALPHA2_607.dat", i),
                 kHifiAeroRoundOff);
    EXPECT_EQ(rolling.CZ, still.CZ);
  }
}

// Fed tables made exactly odd (lateral) or even (longitudinal) in beta, the build-up must give
// exactly odd CY, Cl, Cn and even CX, CZ, Cm with zero lateral controls and rates: it adds no
// asymmetry of its own, at any alpha, dh or flap setting.
TEST(HifiTp1538Aero, AntisymmetricTablesGiveOddLateralCoefficients) {
  const ScratchDir dir;
  dir.copy_shipped_tables();
  struct Spec {
    const char* file;
    std::size_t n_alpha, n_dh;
    bool odd;
  };
  const Spec specs[] = {{"CX0120_ALPHA1_BETA1_DH1_201.dat", 20, 5, false},
                        {"CZ0120_ALPHA1_BETA1_DH1_301.dat", 20, 5, false},
                        {"CM0120_ALPHA1_BETA1_DH1_101.dat", 20, 5, false},
                        {"CX0820_ALPHA2_BETA1_202.dat", 14, 1, false},
                        {"CZ0820_ALPHA2_BETA1_302.dat", 14, 1, false},
                        {"CM0820_ALPHA2_BETA1_102.dat", 14, 1, false},
                        {"CN0120_ALPHA1_BETA1_DH2_501.dat", 20, 3, true},
                        {"CL0120_ALPHA1_BETA1_DH2_601.dat", 20, 3, true},
                        {"CY0320_ALPHA1_BETA1_401.dat", 20, 1, true},
                        {"CY0820_ALPHA2_BETA1_402.dat", 14, 1, true},
                        {"CN0820_ALPHA2_BETA1_502.dat", 14, 1, true},
                        {"CL0820_ALPHA2_BETA1_602.dat", 14, 1, true}};
  for (const auto& s : specs) {
    const auto& v = raw(s.file);
    std::vector<double> w(v.size());
    for (std::size_t k = 0; k < s.n_dh; ++k)
      for (std::size_t j = 0; j < 19; ++j)
        for (std::size_t i = 0; i < s.n_alpha; ++i) {
          const double here = v[i + s.n_alpha * (j + 19 * k)];
          const double mirror = v[i + s.n_alpha * ((18 - j) + 19 * k)];
          w[i + s.n_alpha * (j + 19 * k)] = s.odd ? (here - mirror) / 2 : (here + mirror) / 2;
        }
    hifi_test::write_numbers(dir.path() / s.file, w);
  }
  const HifiTp1538Aero symmetric(dir.path());
  for (double alpha : {-17.0, 0.0, 12.3, 33.0, 47.0, 61.0, 85.0})
    for (double beta : {0.0, 1.0, 3.3, 9.0, 17.0, 29.0})
      for (double lef : {0.0, 10.0, 25.0})
        for (double dh : {-7.0, 13.0}) {
          const auto right = symmetric.evaluate(input(alpha, beta, dh, lef));
          auto mirrored = symmetric.evaluate(input(alpha, -beta, dh, lef));
          mirrored.CY = -mirrored.CY;
          mirrored.Cl = -mirrored.Cl;
          mirrored.Cn = -mirrored.Cn;
          expect_close(mirrored, right);
        }
}

// The shipped wind-tunnel tables are not exactly odd in beta (at alpha > 20 deg the asymmetry
// is physical: CY(b) + CY(-b) reaches 0.21 at alpha 40). At alpha -10..15, dh = 0 the largest
// |C(b) + C(-b)| of the tables themselves is CY 0.029 (basic) / 0.025 (flap up), Cn 0.0036 /
// 0.0072, Cl 0.0018 / 0.0037: the bounds below, rounded up. The derivative signs are physical.
TEST(HifiTp1538Aero, ShippedTablesAreNearlyOddInBetaAtLowAlpha) {
  for (double alpha = -10; alpha <= 15; alpha += 2.5)
    for (double beta : {2.0, 5.0, 10.0, 20.0, 30.0})
      for (double lef : {0.0, 25.0}) {
        const auto right = model().evaluate(input(alpha, beta, 0, lef));
        const auto left = model().evaluate(input(alpha, -beta, 0, lef));
        EXPECT_LE(std::fabs(right.CY + left.CY), 0.03) << alpha << " " << beta << " " << lef;
        EXPECT_LE(std::fabs(right.Cn + left.Cn), 0.008) << alpha << " " << beta << " " << lef;
        EXPECT_LE(std::fabs(right.Cl + left.Cl), 0.004) << alpha << " " << beta << " " << lef;
        EXPECT_LT(right.CY, 0) << "side force opposes sideslip";
        EXPECT_GT(right.Cn, 0) << "weathercock stability at " << alpha << " " << beta;
        // The swept wing's dihedral effect follows its lift: it reverses at negative alpha.
        if (alpha >= 0) {
          EXPECT_LT(right.Cl, 0) << "dihedral effect at " << alpha << " " << beta;
        }
      }
}

TEST(HifiTp1538Aero, ClampsOutsideTheTables) {
  expect_close(model().evaluate(input(95, 3, 4, 10)), model().evaluate(input(90, 3, 4, 10)));
  expect_close(model().evaluate(input(-35, 3, 4, 10)), model().evaluate(input(-20, 3, 4, 10)));
  expect_close(model().evaluate(input(20, 40, 4, 10)), model().evaluate(input(20, 30, 4, 10)));
  expect_close(model().evaluate(input(20, -33, 4, 10)), model().evaluate(input(20, -30, 4, 10)));
  expect_close(model().evaluate(input(20, 3, 31, 10)), model().evaluate(input(20, 3, 25, 10)));
  expect_close(model().evaluate(input(20, 3, -28, 10)), model().evaluate(input(20, 3, -25, 10)));
  expect_close(model().evaluate(input(20, 3, 4, 40)), model().evaluate(input(20, 3, 4, 25)));
  expect_close(model().evaluate(input(20, 3, 4, -5)), model().evaluate(input(20, 3, 4, 0)));
}

// Beyond alpha 45 (end of the LEF tables) the whole LEF increment, static, aileron and rate
// parts, is the one at 45 deg; with the flap down it has no weight and the basic tables rule.
TEST(HifiTp1538Aero, LefIncrementIsHeldAtItsFortyFiveDegreeValue) {
  const auto increment = [](double alpha) {
    auto in = input(alpha, 6, 5, 0, 12, -9);
    in.p_hat = 0.01;
    in.q_hat = 0.02;
    in.r_hat = -0.01;
    const auto up = model().evaluate(in);
    in.controls.leading_edge_flap_rad = units::to_rad(25);
    auto down = model().evaluate(in);
    down.CX = up.CX - down.CX;
    down.CY = up.CY - down.CY;
    down.CZ = up.CZ - down.CZ;
    down.Cl = up.Cl - down.Cl;
    down.Cm = up.Cm - down.Cm;
    down.Cn = up.Cn - down.Cn;
    return down;
  };
  expect_close(increment(60), increment(45));
  expect_close(increment(90), increment(45));
  EXPECT_GT(std::fabs(increment(45).CZ - increment(40).CZ), 1e-3);  // the test has teeth
}

// vft signs (core/aero_model.hpp): elevator + trailing edge down gives nose down; aileron +
// gives left wing down; rudder + (trailing edge left) gives nose left and side force right.
TEST(HifiTp1538Aero, ControlSignsAreThoseOfTheAeroModelInterface) {
  for (double alpha : {0.0, 5.0, 10.0}) {
    const double lef = alpha < 10 ? 0 : 25;
    const auto neutral = model().evaluate(input(alpha, 0, 0, lef));
    EXPECT_LT(model().evaluate(input(alpha, 0, 10, lef)).Cm, neutral.Cm);
    EXPECT_GT(model().evaluate(input(alpha, 0, -10, lef)).Cm, neutral.Cm);
    EXPECT_LT(model().evaluate(input(alpha, 0, 0, lef, 10)).Cl, neutral.Cl);
    const auto rudder = model().evaluate(input(alpha, 0, 0, lef, 0, 10));
    EXPECT_LT(rudder.Cn, neutral.Cn);
    EXPECT_GT(rudder.CY, neutral.CY);
  }
}

InputError load_error(const fs::path& dir) {
  try {
    const HifiTp1538Aero broken(dir);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << dir;
  return InputError({}, "none");
}

TEST(HifiTp1538Aero, MissingTableIsAnInputErrorNamingTheFile) {
  const ScratchDir dir;
  dir.copy_shipped_tables();
  fs::remove(dir.path() / "CY0320_ALPHA1_BETA1_401.dat");
  const auto e = load_error(dir.path());
  EXPECT_NE(e.where().file.find("CY0320_ALPHA1_BETA1_401.dat"), std::string::npos);
  EXPECT_NE(e.problem().find("380 numbers (Cy on ALPHA1 x BETA1 = 20 x 19)"), std::string::npos)
      << e.what();
}

TEST(HifiTp1538Aero, ShortTableNamesFileLineAndCounts) {
  const ScratchDir dir;
  dir.copy_shipped_tables();
  auto values = raw("CZ0120_ALPHA1_BETA1_DH1_301.dat");
  values.pop_back();
  hifi_test::write_numbers(dir.path() / "CZ0120_ALPHA1_BETA1_DH1_301.dat", values);
  const auto e = load_error(dir.path());
  EXPECT_NE(e.where().file.find("CZ0120_ALPHA1_BETA1_DH1_301.dat"), std::string::npos);
  EXPECT_EQ(e.where().line, 1899);  // one number per line: the last one
  EXPECT_NE(e.problem().find(
                "expected 1900 numbers (Cz on ALPHA1 x BETA1 x DH1 = 20 x 19 x 5), found 1899"),
            std::string::npos)
      << e.what();
}

TEST(HifiTp1538Aero, GarbageInABreakpointFileGivesLineAndColumn) {
  const ScratchDir dir;
  dir.copy_shipped_tables();
  dir.write("DH2.dat", "-25.0\n 0.0 +25.O\n");
  const auto e = load_error(dir.path());
  EXPECT_NE(e.where().file.find("DH2.dat"), std::string::npos);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 6);
  EXPECT_NE(e.problem().find("value 3 of 3, DH2 breakpoints), got '+25.O'"), std::string::npos)
      << e.what();
}

}  // namespace
}  // namespace vft::flightsim
