// The screening's departure parameters for the clean example fighter on the Stevens & Lewis
// tables against data/aircraft/f16/stevens_lewis/derived_departure_parameters.csv (a copy of
// ../shared/validation/f16/stevens_lewis/): the values at every reference alpha, and the
// high-alpha LCDP trend (falling from its peak near alpha 10 deg, through zero between 30 and 35
// deg, to -0.0091 per degree at 45 deg: aileron roll reversal) with Cn_beta_dyn positive
// throughout. The screening computes them for the loadout's mass build-up (the example's
// clean mass and inertia are the book F-16's in SI) at the condition's trim elevator, through
// the store-increment wrapper (no stores: the clean tables).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "flightsim/screening/screening_runner.hpp"
#include "tests/flightsim/screening/screening_test_support.hpp"

namespace vft::flightsim::screening {
namespace {

std::vector<std::vector<double>> read_csv(const std::filesystem::path& path) {
  std::ifstream f(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

TEST(ScreeningDepartureF16, ReproducesTheHighAlphaLcdpTrend) {
  const auto ref = read_csv(testing::source_dir() /
                            "data/aircraft/f16/stevens_lewis/derived_departure_parameters.csv");
  ASSERT_EQ(ref.size(), 12u);
  // The departure sweep of the reference: -10 to 45 deg in 5-deg steps, 5-deg beta secant.
  // (matrix_text's [departure] table has the 5-deg step; these keys are appended to it.)
  const std::string text =
      testing::matrix_text("list = [ { stores = [] } ]\n",
                           "alpha_min_deg = -10.0\nalpha_max_deg = 45.0\nbeta_secant_deg = 5.0\n");
  // Only the departure table is needed: one short maneuver keeps the run small.
  ScreeningSpec spec = testing::parse(text);
  spec.maneuvers.resize(1);
  const ScreeningResults r = run_screening(spec, table_models(spec));
  ASSERT_EQ(r.conditions.size(), 1u);
  const auto& dep = r.conditions[0].departure;
  ASSERT_EQ(dep.size(), ref.size());
  // The example's inertia is the book's converted to SI and rounded to 0.1 kg m^2 (Izz/Ixx
  // 6.6449 vs the CSV's 6.645, 1.5e-5 relative) and its mass 9295 kg (the moment reference is the
  // cg, so the mass does not enter); the elevator is the trim's (the lateral tables of the model
  // do not depend on it). The CSV prints 6 decimals: 1e-6 /deg covers printing and the ratio's
  // rounding (1.5e-5 of a term below 0.012 /deg: 2e-7), as in the flightsim validation test.
  constexpr double kTol = 1e-6;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const DepartureParameters p = dep[i].per_deg();
    SCOPED_TRACE("alpha " + std::to_string(ref[i][0]) + " deg");
    EXPECT_NEAR(p.alpha_rad * 180 / std::acos(-1.0), ref[i][0], 1e-9);
    EXPECT_NEAR(p.Cn_beta_dyn, ref[i][5], kTol);
    EXPECT_NEAR(p.LCDP, ref[i][6], kTol);
  }
  // The trend itself, from the computed values: LCDP peaks at or below 15 deg, falls at every
  // step from 15 to 45 deg, changes sign between 30 and 35 deg and ends below -0.009 /deg.
  const auto lcdp = [&](std::size_t i) { return dep[i].per_deg().LCDP; };
  std::size_t peak = 0;
  for (std::size_t i = 1; i < dep.size(); ++i)
    if (lcdp(i) > lcdp(peak)) peak = i;
  EXPECT_LE(ref[peak][0], 15.0);
  for (std::size_t i = 5; i + 1 < dep.size(); ++i) {  // from 15 deg on
    EXPECT_LT(lcdp(i + 1), lcdp(i)) << "at " << ref[i][0] << " deg";
  }
  EXPECT_GT(lcdp(8), 0);  // 30 deg
  EXPECT_LT(lcdp(9), 0);  // 35 deg: roll reversal
  EXPECT_LT(lcdp(11), -0.009);
  for (const auto& p : dep) EXPECT_GT(p.Cn_beta_dyn, 0);
}

}  // namespace
}  // namespace vft::flightsim::screening
