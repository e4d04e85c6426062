// Departure parameters of the Stevens & Lewis F-16 tables against
// ../shared/validation/f16/stevens_lewis/derived_departure_parameters.csv.
// The CSV's definitions (from its values): beta derivatives as the 0 to 5 deg secant of the
// CN and CL tables (e.g. alpha 0: CN(0, 5 deg) / 5 = 0.018 / 5 = 0.0036 /deg), aileron
// derivatives DNDA / 20 and DLDA / 20 at beta = 0 (the model is linear in aileron), Izz/Ixx =
// 63100 / 9496 = 6.645 with Ixz neglected, moments about xcg = 0.35 (the tables' reference).
// The same definition is used here: a 5-deg secant in beta, the book mass properties.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "flightsim/criteria/departure.hpp"
#include "flightsim/f16_models.hpp"
#include "tests/support/tolerance.hpp"

#ifndef VFT_SHARED_DIR
#define VFT_SHARED_DIR "/work/shared"
#endif

namespace vft::flightsim {
namespace {

std::vector<std::vector<double>> read_departure_csv(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  std::getline(f, line);  // header
  while (std::getline(f, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

TEST(DepartureF16, ReproducesTheDerivedCsv) {
  const std::string path = std::string(VFT_SHARED_DIR) +
                           "/validation/f16/stevens_lewis/derived_departure_parameters.csv";
  const auto rows = read_departure_csv(path);
  ASSERT_EQ(rows.size(), 12u) << path;
  const StevensLewisAero aero;
  const MassProperties mass = f16_mass_properties(0.35);
  DepartureOptions opt;
  opt.beta_secant_rad = 5 * std::numbers::pi / 180;
  // The CSV prints 6 decimals (half a unit: 5e-7 /deg); its input derivatives are exact table
  // values / 5 or / 20 and its composites were computed from them, so 1e-6 /deg covers the
  // printing and the inertia ratio's rounding (6.645 vs 6.6449: 1e-5 relative of a term below
  // 0.012 /deg, 1.2e-7).
  const vft::testing::Tolerance tol{0, 1e-6};
  for (const auto& r : rows) {
    const double alpha = r[0] * std::numbers::pi / 180;
    const DepartureParameters p = departure_parameters(aero, mass, alpha, opt).per_deg();
    SCOPED_TRACE("alpha " + std::to_string(r[0]) + " deg");
    EXPECT_CLOSE(p.Cn_beta, r[1], tol);
    EXPECT_CLOSE(p.Cl_beta, r[2], tol);
    EXPECT_CLOSE(p.Cn_da, r[3], tol);
    EXPECT_CLOSE(p.Cl_da, r[4], tol);
    EXPECT_CLOSE(p.Cn_beta_dyn, r[5], tol);
    EXPECT_CLOSE(p.LCDP, r[6], tol);
    EXPECT_NEAR(p.inertia_ratio, 6.645, 1e-3);
  }
  // The book F-16's known trait: LCDP turns negative (aileron roll reversal) between 30 and
  // 35 deg alpha while Cn_beta_dyn stays positive.
  EXPECT_GT(departure_parameters(aero, mass, 30 * std::numbers::pi / 180, opt).LCDP, 0);
  EXPECT_LT(departure_parameters(aero, mass, 35 * std::numbers::pi / 180, opt).LCDP, 0);
}

}  // namespace
}  // namespace vft::flightsim
