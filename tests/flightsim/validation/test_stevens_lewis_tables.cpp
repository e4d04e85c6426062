// The Stevens-Lewis F-16 aero model and engine against the book's listings (Aircraft Control
// and Simulation, 3rd ed., App. A.7-A.8, as transcribed in ../shared/validation/f16/
// stevens_lewis/): spot values typed in here from those tables, independently of the data/
// copies the models read; and the DAVE-ML / AeroBenchVV listings differ from the book's exactly
// in the cells table_variants.csv lists, by exactly the listed values.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <span>
#include <string>
#include <tuple>

#include "core/units.hpp"
#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "flightsim/aero/table_variants.hpp"
#include "flightsim/data_paths.hpp"
#include "flightsim/propulsion/stevens_lewis_engine.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim {
namespace {

using T = StevensLewisAeroTables;

AeroInput sl_input(double alpha_deg, double beta_deg = 0, double el_deg = 0, double ail_deg = 0,
                   double rdr_deg = 0) {
  AeroInput in;
  in.alpha_rad = units::to_rad(alpha_deg);
  in.beta_rad = units::to_rad(beta_deg);
  in.controls.elevator_rad = units::to_rad(el_deg);
  in.controls.aileron_rad = units::to_rad(ail_deg);
  in.controls.rudder_rad = units::to_rad(rdr_deg);
  return in;
}

// The book's values are 3-4 significant digits; the model returns them through a rad <-> deg
// round trip, which is exact to ~1e-16 of a cell.
constexpr testing::Tolerance kBook{0, 1e-14};

TEST(StevensLewisBookTables, AeroSpotValuesAreTheBooks) {
  const StevensLewisAero m;
  // CX(alpha, el) corners and an interior cell.
  EXPECT_CLOSE(m.evaluate(sl_input(-10, 0, -24)).CX, -0.099, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(45, 0, 24)).CX, 0.040, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(20, 0, 0)).CX, 0.128, kBook);
  // CM about 0.35 cbar.
  EXPECT_CLOSE(m.evaluate(sl_input(0, 0, 0)).Cm, -0.009, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(45, 0, -24)).Cm, 0.192, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(30, 0, 12)).Cm, -0.087, kBook);
  // CZ = CZ0 at beta = el = 0.
  EXPECT_CLOSE(m.evaluate(sl_input(-10)).CZ, 0.770, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(20)).CZ, -1.366, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(45)).CZ, -2.229, kBook);
  // CL, CN (odd in beta); CL at alpha 20 has the 3rd edition's values.
  EXPECT_CLOSE(m.evaluate(sl_input(20, 30)).Cl, -0.074, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(15, -5)).Cl, 0.019, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(-10, 30)).Cl, 0.009, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(45, 15)).Cn, -0.073, kBook);
  EXPECT_CLOSE(m.evaluate(sl_input(0, -30)).Cn, -0.106, kBook);
  // Control increments at unit deflections (ail 20 deg, rdr 30 deg).
  const auto dCl = [&](AeroInput with, AeroInput without) {
    return m.evaluate(with).Cl - m.evaluate(without).Cl;
  };
  const auto dCn = [&](AeroInput with, AeroInput without) {
    return m.evaluate(with).Cn - m.evaluate(without).Cn;
  };
  EXPECT_CLOSE(dCl(sl_input(20, 30, 0, 20), sl_input(20, 30)), -0.003, kBook);         // DLDA
  EXPECT_CLOSE(dCl(sl_input(30, -10, 0, 0, 30), sl_input(30, -10)), -0.002, kBook);    // DLDR
  EXPECT_CLOSE(dCn(sl_input(35, -20, 0, 20), sl_input(35, -20)), 0.015, kBook);        // DNDA
  EXPECT_CLOSE(dCn(sl_input(-10, -30, 0, 0, 30), sl_input(-10, -30)), -0.018, kBook);  // DNDR
  // Damping at unit non-dimensional rate.
  AeroInput in = sl_input(45);
  in.p_hat = 1;
  EXPECT_CLOSE(m.evaluate(in).CY, -2.27, kBook);  // CYp(45), as printed
  in = sl_input(-5);
  in.q_hat = 1;
  EXPECT_CLOSE(m.evaluate(in).Cm - m.evaluate(sl_input(-5)).Cm, -0.540, kBook);  // Cmq(-5)
  in = sl_input(35);
  in.r_hat = 1;
  EXPECT_CLOSE(m.evaluate(in).Cl, 0.100, kBook);  // Clr(35)
}

TEST(StevensLewisBookTables, ThrustSpotValuesAreTheBooks) {
  const StevensLewisEngine e;
  constexpr testing::Tolerance kLbf{1e-13, 1e-9};
  EXPECT_CLOSE(e.thrust_lbf(0, 0.0, 0), 1060.0, kLbf);
  EXPECT_CLOSE(e.thrust_lbf(0, 0.6, 10000), -710.0, kLbf);  // the book's, not AeroBenchVV's
  EXPECT_CLOSE(e.thrust_lbf(50, 0.4, 20000), 6610.0, kLbf);
  EXPECT_CLOSE(e.thrust_lbf(50, 1.0, 50000), 2310.0, kLbf);
  EXPECT_CLOSE(e.thrust_lbf(100, 0.8, 0), 26070.0, kLbf);
  EXPECT_CLOSE(e.thrust_lbf(100, 1.0, 0), 28886.0, kLbf);
  EXPECT_CLOSE(e.thrust_N(100, 0.0, 0), 20000.0 * units::lbf, kLbf);
}

// (table, alpha or Mach row index, column index) of every cell that differs between two
// listings, and the new value.
using CellKey = std::tuple<std::string, int, int>;

void collect(std::map<CellKey, double>& out, const std::string& name, std::span<const double> a,
             std::span<const double> b, int columns) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i])
      out[{name, static_cast<int>(i) / columns, static_cast<int>(i) % columns}] = b[i];
  }
}

int row_of(double x, const BookAxis& axis) {
  for (int i = 0; i < axis.size(); ++i) {
    if (std::fabs(axis.breakpoint(i) - x) < 1e-9) return i;
  }
  return -1;
}

int column_of(const TableVariantCell& c) {
  if (c.column_variable == "none") return 0;
  if (c.column_variable == "coefficient") {
    for (int i = 0; i < T::kDamping; ++i) {
      if (T::damping_names[i] == c.column_value) return i;
    }
    return -1;
  }
  const double x = std::stod(c.column_value);
  if (c.column_variable == "absbeta_deg") return row_of(x, T::abs_beta_deg);
  if (c.column_variable == "beta_deg") return row_of(x, T::beta_deg);
  if (c.column_variable == "el_deg") return row_of(x, T::elevator_deg);
  if (c.column_variable == "alt_ft") return row_of(x, StevensLewisEngine::altitude_ft_axis);
  return -1;
}

// The cells table_variants.csv says differ between the book and `listing`, with their values.
std::map<CellKey, double> listed_differences(TableListing listing, const std::string& prefix) {
  std::map<CellKey, double> out;
  for (const TableVariantCell& c :
       read_table_variants(f16_data_dir() / "stevens_lewis" / "table_variants.csv")) {
    if (c.table.rfind(prefix, 0) != 0) continue;
    if (c.value(listing) == c.value(TableListing::book_3rd_edition)) continue;
    const BookAxis& rows = prefix == "aero_" ? T::alpha_deg : StevensLewisEngine::mach_axis;
    out[{c.table, row_of(c.row_value, rows), column_of(c)}] = c.value(listing);
  }
  return out;
}

TEST(StevensLewisTableListings, DavemlAeroTablesDifferExactlyWhereTheVariantFileSays) {
  const T book = T::load(f16_data_dir() / "stevens_lewis", StevensLewisTables::book_3rd_edition);
  const T dml = T::load(f16_data_dir() / "stevens_lewis", StevensLewisTables::daveml_morelli);
  std::map<CellKey, double> found;
  collect(found, "aero_CX", book.CX, dml.CX, T::kElevator);
  collect(found, "aero_CM", book.CM, dml.CM, T::kElevator);
  collect(found, "aero_CZ", book.CZ0, dml.CZ0, 1);
  collect(found, "aero_CL", book.CL, dml.CL, T::kAbsBeta);
  collect(found, "aero_CN", book.CN, dml.CN, T::kAbsBeta);
  collect(found, "aero_DLDA", book.DLDA, dml.DLDA, T::kBeta);
  collect(found, "aero_DLDR", book.DLDR, dml.DLDR, T::kBeta);
  collect(found, "aero_DNDA", book.DNDA, dml.DNDA, T::kBeta);
  collect(found, "aero_DNDR", book.DNDR, dml.DNDR, T::kBeta);
  collect(found, "aero_damping", book.damping, dml.damping, T::kDamping);
  const std::map<CellKey, double> listed = listed_differences(TableListing::nasa_daveml, "aero_");
  EXPECT_EQ(listed.size(), 22u);  // 18 Cl, DLDR, DNDA, CYp, Cmq
  EXPECT_EQ(found, listed);
}

TEST(StevensLewisTableListings, DavemlModelDiffersByTheListedCellsAtThoseNodes) {
  const StevensLewisAero book, dml(StevensLewisTables::daveml_morelli);
  // CL at alpha 20, |beta| 10: -0.040 (3rd ed.) vs -0.045 (DAVE-ML); odd in beta for both.
  EXPECT_CLOSE(book.evaluate(sl_input(20, 10)).Cl, -0.040, kBook);
  EXPECT_CLOSE(dml.evaluate(sl_input(20, -10)).Cl, 0.045, kBook);
  // CYp(45): -2.27 printed, -0.227 corrected; Cmq(-5): -0.540 printed, -5.40 corrected.
  AeroInput in = sl_input(45);
  in.p_hat = 1;
  EXPECT_CLOSE(dml.evaluate(in).CY, -0.227, kBook);
  in = sl_input(-5);
  in.q_hat = 1;
  EXPECT_CLOSE(dml.evaluate(in).Cm - dml.evaluate(sl_input(-5)).Cm, -5.40, kBook);
  // DLDR(30, -10): -0.002 vs 0.
  EXPECT_CLOSE(dml.evaluate(sl_input(30, -10, 0, 0, 30)).Cl - dml.evaluate(sl_input(30, -10)).Cl,
               0.0, kBook);
  // A node listed nowhere is the same in both.
  EXPECT_EQ(book.evaluate(sl_input(10, 10, 12, 5, 5)).Cl,
            dml.evaluate(sl_input(10, 10, 12, 5, 5)).Cl);
}

TEST(StevensLewisTableListings, ThrustListingsDifferExactlyWhereTheVariantFileSays) {
  const StevensLewisEngine book;
  for (const auto& [listing, source] :
       {std::pair{StevensLewisThrustTables::aerobenchvv, TableListing::aerobenchvv},
        std::pair{StevensLewisThrustTables::daveml_nasa, TableListing::nasa_daveml}}) {
    const StevensLewisEngine other(listing);
    std::map<CellKey, double> found;
    collect(found, "engine_thrust_idle_lbf", book.idle_lbf(), other.idle_lbf(), 6);
    collect(found, "engine_thrust_mil_lbf", book.mil_lbf(), other.mil_lbf(), 6);
    collect(found, "engine_thrust_max_lbf", book.max_lbf(), other.max_lbf(), 6);
    EXPECT_EQ(found, listed_differences(source, "engine_")) << other.name();
  }
}

}  // namespace
}  // namespace vft::flightsim
