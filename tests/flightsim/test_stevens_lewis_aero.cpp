// StevensLewisAero: interpolation at and between the book's breakpoints, the book's linear
// extrapolation, sideslip symmetry, the build-up terms, the analytic Jacobian, reference
// geometry and the load errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/units.hpp"
#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "flightsim/data_paths.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim {
namespace {

using T = StevensLewisAeroTables;
using units::to_rad;

// Inputs in the book's units (deg), rates non-dimensional.
AeroInput sl_aero_input(double alpha_deg, double beta_deg = 0, double el_deg = 0,
                        double ail_deg = 0, double rdr_deg = 0) {
  AeroInput in;
  in.alpha_rad = to_rad(alpha_deg);
  in.beta_rad = to_rad(beta_deg);
  in.controls.elevator_rad = to_rad(el_deg);
  in.controls.aileron_rad = to_rad(ail_deg);
  in.controls.rudder_rad = to_rad(rdr_deg);
  return in;
}

// deg -> rad -> deg is not exact to the last bit (15 deg may come back as 15.000000000000002),
// which moves a breakpoint lookup by a few 1e-16 of a cell: values O(0.1..1) change by < 1e-15.
constexpr testing::Tolerance kRadianRoundTrip{0, 1e-15};

class StevensLewisAeroTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = new StevensLewisAero(); }
  static void TearDownTestSuite() {
    delete model_;
    model_ = nullptr;
  }
  static const StevensLewisAero& model() { return *model_; }
  static const T& tables() { return model_->tables(); }
  static double cell(const std::array<double, T::kAlpha * T::kElevator>& t, int a, int e) {
    return t[a * T::kElevator + e];
  }

 private:
  static inline StevensLewisAero* model_ = nullptr;
};

TEST_F(StevensLewisAeroTest, ReferenceGeometryIsTheBooksInSi) {
  const ReferenceGeometry r = model().reference();
  EXPECT_DOUBLE_EQ(r.area_m2, 300.0 * 0.3048 * 0.3048);
  EXPECT_DOUBLE_EQ(r.span_m, 30.0 * 0.3048);
  EXPECT_DOUBLE_EQ(r.chord_m, 11.32 * 0.3048);
  EXPECT_EQ(r.moment_reference_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(model().evaluate(sl_aero_input(5)).reference.area_m2, r.area_m2);
}

TEST_F(StevensLewisAeroTest, BreakpointsReproduceTheTableCells) {
  for (int a = 0; a < T::kAlpha; ++a) {
    for (int e = 0; e < T::kElevator; ++e) {
      const double alpha = T::alpha_deg.breakpoint(a), el = T::elevator_deg.breakpoint(e);
      const AeroCoefficients c = model().evaluate(sl_aero_input(alpha, 0, el));
      EXPECT_CLOSE(c.CX, cell(tables().CX, a, e), kRadianRoundTrip) << alpha << ", " << el;
      EXPECT_CLOSE(c.Cm, cell(tables().CM, a, e), kRadianRoundTrip) << alpha << ", " << el;
      EXPECT_CLOSE(c.CZ, tables().CZ0[a] - 0.19 * el / 25.0, kRadianRoundTrip);
    }
    for (int b = 0; b < T::kAbsBeta; ++b) {
      const double alpha = T::alpha_deg.breakpoint(a), beta = T::abs_beta_deg.breakpoint(b);
      const double cl = tables().CL[a * T::kAbsBeta + b], cn = tables().CN[a * T::kAbsBeta + b];
      EXPECT_CLOSE(model().evaluate(sl_aero_input(alpha, beta)).Cl, cl, kRadianRoundTrip);
      EXPECT_CLOSE(model().evaluate(sl_aero_input(alpha, -beta)).Cl, -cl, kRadianRoundTrip);
      EXPECT_CLOSE(model().evaluate(sl_aero_input(alpha, beta)).Cn, cn, kRadianRoundTrip);
    }
    for (int b = 0; b < T::kBeta; ++b) {
      // Aileron 20 deg and rudder 30 deg are the book's unit deflections: the increments
      // DLDA ... DNDR appear as they are in the table.
      const double alpha = T::alpha_deg.breakpoint(a), beta = T::beta_deg.breakpoint(b);
      const AeroCoefficients base = model().evaluate(sl_aero_input(alpha, beta));
      const AeroCoefficients ail = model().evaluate(sl_aero_input(alpha, beta, 0, 20));
      const AeroCoefficients rdr = model().evaluate(sl_aero_input(alpha, beta, 0, 0, 30));
      const int i = a * T::kBeta + b;
      EXPECT_CLOSE(ail.Cl - base.Cl, tables().DLDA[i], kRadianRoundTrip) << alpha << ", " << beta;
      EXPECT_CLOSE(ail.Cn - base.Cn, tables().DNDA[i], kRadianRoundTrip) << alpha << ", " << beta;
      EXPECT_CLOSE(rdr.Cl - base.Cl, tables().DLDR[i], kRadianRoundTrip) << alpha << ", " << beta;
      EXPECT_CLOSE(rdr.Cn - base.Cn, tables().DNDR[i], kRadianRoundTrip) << alpha << ", " << beta;
    }
  }
}

TEST_F(StevensLewisAeroTest, MidpointsAreAveragesOfTheNeighbouringCells) {
  for (int a = 0; a + 1 < T::kAlpha; ++a) {
    for (int e = 0; e + 1 < T::kElevator; ++e) {
      const double alpha = T::alpha_deg.breakpoint(a) + 2.5;
      const double el = T::elevator_deg.breakpoint(e) + 6.0;
      const double centre = 0.25 * (cell(tables().CX, a, e) + cell(tables().CX, a + 1, e) +
                                    cell(tables().CX, a, e + 1) + cell(tables().CX, a + 1, e + 1));
      EXPECT_CLOSE(model().evaluate(sl_aero_input(alpha, 0, el)).CX, centre, kRadianRoundTrip);
      const double edge = 0.5 * (cell(tables().CM, a, e) + cell(tables().CM, a + 1, e));
      EXPECT_CLOSE(model().evaluate(sl_aero_input(alpha, 0, T::elevator_deg.breakpoint(e))).Cm,
                   edge, kRadianRoundTrip);
    }
    // Damping, through q_hat = 1: CXq at the midpoint.
    AeroInput in = sl_aero_input(T::alpha_deg.breakpoint(a) + 2.5);
    const double without_rate = model().evaluate(in).CX;
    in.q_hat = 1;
    const double cxq = 0.5 * (tables().damping[a * T::kDamping + T::CXq] +
                              tables().damping[(a + 1) * T::kDamping + T::CXq]);
    EXPECT_CLOSE(model().evaluate(in).CX - without_rate, cxq, kRadianRoundTrip);
  }
}

TEST_F(StevensLewisAeroTest, ExtrapolatesLinearlyWithTheEndIntervalsAsTheBook) {
  // alpha 50 = 45 + 5: A(9) + (A(9) - A(8)); alpha -15: A(-2) + (A(-2) - A(-1)); el 36 and -36.
  const int last = T::kAlpha - 1;
  const int el0 = 2;  // el = 0 column
  EXPECT_CLOSE(model().evaluate(sl_aero_input(50)).CX,
               2 * cell(tables().CX, last, el0) - cell(tables().CX, last - 1, el0),
               kRadianRoundTrip);
  EXPECT_CLOSE(model().evaluate(sl_aero_input(-15)).Cm,
               2 * cell(tables().CM, 0, el0) - cell(tables().CM, 1, el0), kRadianRoundTrip);
  EXPECT_CLOSE(model().evaluate(sl_aero_input(0, 0, 36)).Cm,
               2 * cell(tables().CM, 2, 4) - cell(tables().CM, 2, 3), kRadianRoundTrip);
  EXPECT_CLOSE(model().evaluate(sl_aero_input(0, 0, -36)).CX,
               2 * cell(tables().CX, 2, 0) - cell(tables().CX, 2, 1), kRadianRoundTrip);
  // |beta| = 35: CL(alpha, 30) + (CL(30) - CL(25)), odd in beta.
  const int a10 = 4;
  const double cl = 2 * tables().CL[a10 * T::kAbsBeta + 6] - tables().CL[a10 * T::kAbsBeta + 5];
  EXPECT_CLOSE(model().evaluate(sl_aero_input(10, 35)).Cl, cl, kRadianRoundTrip);
  EXPECT_CLOSE(model().evaluate(sl_aero_input(10, -35)).Cl, -cl, kRadianRoundTrip);
  // CZ0 at alpha 55: two cells beyond the end.
  EXPECT_CLOSE(model().evaluate(sl_aero_input(55)).CZ,
               3 * tables().CZ0[last] - 2 * tables().CZ0[last - 1], kRadianRoundTrip);
}

TEST_F(StevensLewisAeroTest, LateralCoefficientsAreOddAndLongitudinalEvenInBeta) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> alpha(-12, 48), beta(0, 33), el(-25, 25);
  for (int i = 0; i < 200; ++i) {
    AeroInput plus = sl_aero_input(alpha(rng), beta(rng), el(rng));
    plus.q_hat = 0.01;
    AeroInput minus = plus;
    minus.beta_rad = -plus.beta_rad;
    const AeroCoefficients p = model().evaluate(plus), m = model().evaluate(minus);
    EXPECT_EQ(p.CY, -m.CY);
    EXPECT_EQ(p.Cl, -m.Cl);
    EXPECT_EQ(p.Cn, -m.Cn);
    EXPECT_EQ(p.CX, m.CX);
    EXPECT_EQ(p.CZ, m.CZ);
    EXPECT_EQ(p.Cm, m.Cm);
  }
}

TEST_F(StevensLewisAeroTest, BuildUpTermsAreTheBooks) {
  // CY = -0.02 beta + 0.021 ail/20 + 0.086 rdr/30 (deg) + CYr r_hat + CYp p_hat.
  AeroInput in = sl_aero_input(0, 4, 0, 10, -15);
  in.p_hat = 0.02;
  in.r_hat = -0.03;
  const int a0 = 2;  // alpha = 0 row
  const double* d = &tables().damping[a0 * T::kDamping];
  EXPECT_CLOSE(model().evaluate(in).CY,
               -0.02 * 4 + 0.021 * 0.5 + 0.086 * -0.5 + d[T::CYr] * -0.03 + d[T::CYp] * 0.02,
               kRadianRoundTrip);
  // CZ = CZ0 (1 - (beta/57.3)^2) - 0.19 el/25 + CZq q_hat: the book's 57.3, not 180/pi.
  in = sl_aero_input(0, 10, 5);
  in.q_hat = 0.01;
  EXPECT_CLOSE(
      model().evaluate(in).CZ,
      tables().CZ0[a0] * (1 - (10 / 57.3) * (10 / 57.3)) - 0.19 * 5 / 25 + d[T::CZq] * 0.01,
      kRadianRoundTrip);
  // No cg transfer: Cm does not contain CZ.
  EXPECT_CLOSE(model().evaluate(sl_aero_input(0)).Cm, cell(tables().CM, a0, 2), kRadianRoundTrip);
}

TEST_F(StevensLewisAeroTest, AnalyticJacobianMatchesCentralDifferences) {
  // Inside a cell the tables are linear in each argument and CZ is quadratic in beta, so central
  // differences are exact but for round-off: ~1e-16 * O(1) / 1e-4 = 1e-12.
  constexpr testing::Tolerance kCentral{1e-9, 1e-9};
  for (const AeroInput& base :
       {sl_aero_input(12.3, 7.1, -3.3, 4.4, -6.2), sl_aero_input(-7.2, -13.7, 17.9, -11.0, 22.0),
        sl_aero_input(41.1, 23.3, 9.7, 15.5, 3.3), sl_aero_input(52.0, -36.0, 30.0, 1.0, -2.0)}) {
    AeroInput in = base;
    in.p_hat = 0.03;
    in.q_hat = -0.02;
    in.r_hat = 0.05;
    const AeroJacobian analytic = model().jacobian(in);
    const AeroJacobian numeric = finite_difference_jacobian(model(), in);
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < kAeroVariableCount; ++c) {
        EXPECT_CLOSE(analytic(r, c), numeric(r, c), kCentral)
            << "row " << r << ", " << to_string(static_cast<AeroVariable>(c));
      }
    }
  }
}

TEST_F(StevensLewisAeroTest, JacobianAtABreakpointIsTheSlopeAbove) {
  // alpha = el = beta = 0 are exact in radians: the slopes of the intervals above them.
  const AeroInput in = sl_aero_input(0, 0, 0);
  const AeroJacobian j = model().jacobian(in);
  const double per_rad = 1.0 / units::deg;
  EXPECT_DOUBLE_EQ(j(0, static_cast<int>(AeroVariable::alpha)),
                   per_rad * (cell(tables().CX, 3, 2) - cell(tables().CX, 2, 2)) / 5.0);
  EXPECT_DOUBLE_EQ(j(4, static_cast<int>(AeroVariable::elevator)),
                   per_rad * (cell(tables().CM, 2, 3) - cell(tables().CM, 2, 2)) / 12.0);
  // Cl_beta at beta = 0: CL's first |beta| interval (the same from both sides, CL being odd).
  EXPECT_DOUBLE_EQ(
      j(3, static_cast<int>(AeroVariable::beta)),
      per_rad * (tables().CL[2 * T::kAbsBeta + 1] - tables().CL[2 * T::kAbsBeta]) / 5.0);
  for (AeroVariable v :
       {AeroVariable::mach, AeroVariable::alpha_dot_hat, AeroVariable::leading_edge_flap,
        AeroVariable::trailing_edge_flap, AeroVariable::speedbrake}) {
    EXPECT_TRUE(j.col(static_cast<int>(v)).isZero()) << to_string(v);
  }
}

// A copy of the shipped tables in a scratch folder, to be damaged by a test.
class DamagedTables : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vft_sl_tables_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::copy(f16_data_dir() / "stevens_lewis", dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void replace(const std::string& file, const std::string& from, const std::string& to) {
    std::ifstream in(dir_ / file);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::filesystem::permissions(dir_ / file, std::filesystem::perms::owner_write,
                                 std::filesystem::perm_options::add);
    std::ofstream(dir_ / file) << text;
  }
  InputError load_error() {
    try {
      StevensLewisAero model(StevensLewisTables::book_3rd_edition, dir_);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "expected an InputError";
    return InputError({}, "none");
  }
  std::filesystem::path dir_;
};

TEST_F(DamagedTables, WrongBreakpointIsReportedWithFileAndLine) {
  replace("aero_CM_alpha_el.csv", "\n15,", "\n16,");
  const InputError e = load_error();
  EXPECT_NE(e.where().file.find("aero_CM_alpha_el.csv"), std::string::npos);
  EXPECT_EQ(e.where().line, 7);
  EXPECT_NE(e.problem().find("expected the breakpoint alpha_deg 15"), std::string::npos)
      << e.what();
}

TEST_F(DamagedTables, MalformedCellIsReported) {
  replace("aero_damping_alpha.csv", "-0.267", "-0.2.67");
  const InputError e = load_error();
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().key, "CXq");
}

TEST_F(DamagedTables, VariantFileThatDisagreesWithTheTablesIsReported) {
  replace("aero_DNDA_alpha_beta.csv", "35,0.017,0.015", "35,0.017,0.016");
  const InputError e = load_error();
  EXPECT_NE(e.where().file.find("table_variants.csv"), std::string::npos);
  EXPECT_NE(e.problem().find("aero_DNDA"), std::string::npos) << e.what();
}

TEST_F(DamagedTables, MissingFileIsReported) {
  std::filesystem::remove(dir_ / "aero_CN_alpha_absbeta.csv");
  const InputError e = load_error();
  EXPECT_NE(e.where().file.find("aero_CN_alpha_absbeta.csv"), std::string::npos);
}

}  // namespace
}  // namespace vft::flightsim
