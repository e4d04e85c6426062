// Store increments: a combination given in the file is used as given; others are the sum of the
// single-store increments (superposition) and marked estimated; the incremented model adds them.
#include <gtest/gtest.h>

#include <cmath>

#include "flightsim/f16_models.hpp"
#include "flightsim/screening/loadout_enumeration.hpp"
#include "flightsim/screening/store_increments.hpp"
#include "screening_test_support.hpp"

namespace vft::flightsim::screening {
namespace {

ScreeningSpec example() {
  return read_loadout_matrix_file(testing::source_dir() / "examples/screening/f16_stores.toml");
}

Loadout loadout_of(const std::vector<std::string>& stores) {
  Loadout l;
  for (const auto& s : stores) {
    const auto eq = s.find('=');
    l.stores.push_back({s.substr(0, eq), s.substr(eq + 1), 1.0});
  }
  return l;
}

TEST(StoreIncrements, BasisOfEachKindOfLoadout) {
  const ScreeningSpec s = example();
  EXPECT_EQ(loadout_increment(s.increments, Loadout{}).basis, "clean");
  EXPECT_EQ(loadout_increment(s.increments, loadout_of({"5=tank_300gal"})).basis, "given");
  const auto pair = loadout_increment(s.increments, loadout_of({"6=tank_370gal", "4=tank_370gal"}));
  EXPECT_EQ(pair.basis, "given");  // the file has the pair measured together
  ASSERT_EQ(pair.parts.size(), 1u);
  EXPECT_EQ(pair.parts[0]->stores.size(), 2u);
  const auto ferry = loadout_increment(
      s.increments, loadout_of({"4=tank_370gal", "5=tank_300gal", "6=tank_370gal"}));
  EXPECT_EQ(ferry.basis, "estimated");
  EXPECT_TRUE(ferry.estimated());
  EXPECT_EQ(ferry.parts.size(), 3u);
  EXPECT_TRUE(ferry.missing.empty());
}

TEST(StoreIncrements, SuperpositionIsTheSumOfTheSingleStoreTables) {
  const ScreeningSpec s = example();
  const auto est =
      loadout_increment(s.increments, loadout_of({"1=aim9", "5=tank_300gal", "9=aim9"}));
  ASSERT_EQ(est.basis, "estimated");
  const double a = 15 * std::acos(-1.0) / 180;  // between table points 10 and 20 deg
  // Linear interpolation at 15 deg: centre tank dCX -0.00375, each AIM-9 -0.0005.
  EXPECT_NEAR(est.at(a).dCX, -0.00375 - 2 * 0.0005, 1e-15);
  EXPECT_NEAR(est.at(a).dCn_beta, -0.0005 * 180 / std::acos(-1.0), 1e-12);
}

TEST(StoreIncrements, MissingDataIsNamed) {
  std::vector<StoreIncrement> none;
  const auto inc = loadout_increment(none, loadout_of({"5=tank_300gal"}));
  EXPECT_EQ(inc.basis, "none");
  ASSERT_EQ(inc.missing.size(), 1u);
  EXPECT_EQ(inc.missing[0], "5=tank_300gal");
}

TEST(StoreIncrements, IncrementedAeroAddsToTheCleanModel) {
  const ScreeningSpec s = example();
  const auto clean = make_f16_aero("stevens_lewis");
  const IncrementedAero model(clean,
                              loadout_increment(s.increments, loadout_of({"4=tank_370gal"})));
  AeroInput in;
  in.alpha_rad = 10 * std::acos(-1.0) / 180;  // a table point: the values are exact
  in.beta_rad = 0.05;
  in.mach = 0.5;
  const AeroCoefficients c0 = clean->evaluate(in), c = model.evaluate(in);
  const double per_deg = 180 / std::acos(-1.0);
  EXPECT_NEAR(c.CX - c0.CX, -0.0045, 1e-12);
  EXPECT_NEAR(c.Cl - c0.Cl, 0.0005 - 0.0001 * per_deg * 0.05, 1e-12);
  EXPECT_NEAR(c.Cn - c0.Cn, 0.0003 - 0.0002 * per_deg * 0.05, 1e-12);
  EXPECT_NEAR(c.Cm, c0.Cm, 1e-15);  // no dCm for this store
  // Beta column of the Jacobian carries the derivative increments.
  const AeroJacobian j0 = clean->jacobian(in), j = model.jacobian(in);
  EXPECT_NEAR(j(5, 1) - j0(5, 1), -0.0002 * per_deg, 1e-12);
}

TEST(LoadoutEnumeration, SymmetricOnlyKeepsMirroredPairs) {
  const ScreeningSpec s = example();
  EnumerationOptions o;
  o.stations = {{"4", {}}, {"5", {}}, {"6", {}}};
  EXPECT_EQ(enumerate_loadouts(s.aircraft, o).size(), 8u);  // 2^3
  o.symmetric_only = true;
  const auto sym = enumerate_loadouts(s.aircraft, o);
  ASSERT_EQ(sym.size(), 4u);  // clean, 5, 4+6, 4+5+6
  EXPECT_EQ(sym[0].name, "clean");
  // In order of store count: clean, the centreline alone, the wing pair, all three.
  for (std::size_t i = 0; i < sym.size(); ++i) EXPECT_EQ(sym[i].stores.size(), i);
  EXPECT_EQ(sym[1].stores[0].station, "5");
  EXPECT_EQ(mirror_station(s.aircraft, *s.aircraft.find_station("4"))->name, "6");
  EXPECT_EQ(mirror_station(s.aircraft, *s.aircraft.find_station("5"))->name, "5");
}

}  // namespace
}  // namespace vft::flightsim::screening
