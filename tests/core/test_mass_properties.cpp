// Mass-property build-up: the parallel-axis theorem against hand-computed cases, the sign
// convention of the products of inertia, and the store loadout build-up of an aircraft.
#include <gtest/gtest.h>

#include "core/aircraft.hpp"
#include "core/mass_properties.hpp"
#include "tests/support/tolerance.hpp"

namespace vft {
namespace {

// All cases are sums of a few exact products: only round-off separates the results.
constexpr testing::Tolerance kMassRoundOff{1e-12, 1e-9};

MassProperties point_mass(double m, const Eigen::Vector3d& at) {
  MassProperties p;
  p.mass_kg = m;
  p.cg_m = at;
  return p;
}

TEST(MassProperties, TensorAndComponentsRoundTrip) {
  const InertiaComponents c{10, 20, 25, 1.5, -2.0, 0.5};
  MassProperties m;
  m.inertia_kg_m2 = MassProperties::tensor(c);
  const auto back = m.components();
  EXPECT_DOUBLE_EQ(back.xx, 10);
  EXPECT_DOUBLE_EQ(back.xy, 1.5);
  EXPECT_DOUBLE_EQ(back.xz, -2.0);
  EXPECT_DOUBLE_EQ(back.yz, 0.5);
  // The tensor holds the negated products (h = J omega).
  EXPECT_DOUBLE_EQ(m.inertia_kg_m2(0, 2), 2.0);
}

TEST(MassProperties, TwoPointMassesByHand) {
  // 2 kg at x = +1 and 2 kg at x = -1: cg at 0; Iyy = Izz = 2*1 + 2*1 = 4; Ixx = 0.
  const auto total = combine({point_mass(2, {1, 0, 0}), point_mass(2, {-1, 0, 0})});
  EXPECT_DOUBLE_EQ(total.mass_kg, 4);
  EXPECT_TRUE(total.cg_m.isZero());
  const auto c = total.components();
  EXPECT_CLOSE(c.xx, 0.0, kMassRoundOff);
  EXPECT_CLOSE(c.yy, 4.0, kMassRoundOff);
  EXPECT_CLOSE(c.zz, 4.0, kMassRoundOff);
}

TEST(MassProperties, ProductOfInertiaSignFromOffsetMasses) {
  // 1 kg at (1, 0, 1) and 1 kg at (-1, 0, -1): cg at 0, Ixz = sum x z m = 2 (positive), Iyy = 4,
  // Ixx = sum (y^2 + z^2) m = 2, Izz = 2.
  const auto total = combine({point_mass(1, {1, 0, 1}), point_mass(1, {-1, 0, -1})});
  const auto c = total.components();
  EXPECT_CLOSE(c.xz, 2.0, kMassRoundOff);
  EXPECT_CLOSE(c.yy, 4.0, kMassRoundOff);
  EXPECT_CLOSE(c.xx, 2.0, kMassRoundOff);
  EXPECT_CLOSE(c.zz, 2.0, kMassRoundOff);
  EXPECT_CLOSE(c.xy, 0.0, kMassRoundOff);
}

TEST(MassProperties, ParallelAxisAddsMd2) {
  // Body of 100 kg with Iyy = 50 about its cg at (3, 0, 0): about the origin Iyy = 50 + 100*9.
  MassProperties body;
  body.mass_kg = 100;
  body.cg_m = {3, 0, 0};
  body.inertia_kg_m2 = MassProperties::tensor({40, 50, 60, 0, 0, 0});
  const Eigen::Matrix3d j = inertia_about_point(body, Eigen::Vector3d::Zero());
  EXPECT_CLOSE(j(0, 0), 40.0, kMassRoundOff);
  EXPECT_CLOSE(j(1, 1), 950.0, kMassRoundOff);
  EXPECT_CLOSE(j(2, 2), 960.0, kMassRoundOff);
}

TEST(MassProperties, CombinationIsOrderIndependentAndAssociative) {
  MassProperties a = point_mass(5, {1, 2, 3});
  a.inertia_kg_m2 = MassProperties::tensor({1, 2, 2.5, 0.1, 0.2, 0.3});
  const MassProperties b = point_mass(7, {-2, 0.5, 1});
  const MassProperties c = point_mass(3, {0, -1, -4});
  const auto abc = combine({a, b, c});
  const auto cab = combine({c, combine({a, b})});
  EXPECT_CLOSE(abc.mass_kg, cab.mass_kg, kMassRoundOff);
  for (int i = 0; i < 3; ++i) EXPECT_CLOSE(abc.cg_m(i), cab.cg_m(i), kMassRoundOff);
  for (int i = 0; i < 9; ++i) {
    EXPECT_CLOSE(abc.inertia_kg_m2(i), cab.inertia_kg_m2(i), kMassRoundOff);
  }
}

TEST(MassProperties, SolidCylinderFormulas) {
  // m = 12, L = 2, d = 1 (r = 0.5): Ixx = m r^2 / 2 = 1.5; Iyy = m (3 r^2 + L^2) / 12 = 4.75.
  const auto cyl = solid_cylinder_x(12, 2, 1, {0, 0, 0});
  EXPECT_CLOSE(cyl.inertia_kg_m2(0, 0), 1.5, kMassRoundOff);
  EXPECT_CLOSE(cyl.inertia_kg_m2(1, 1), 4.75, kMassRoundOff);
  EXPECT_CLOSE(cyl.inertia_kg_m2(2, 2), 4.75, kMassRoundOff);
}

AircraftDefinition test_aircraft() {
  AircraftDefinition ac;
  ac.name = "test";
  ac.basic.mass_kg = 1000;
  ac.basic.inertia_kg_m2 = MassProperties::tensor({1000, 3000, 3500, 0, 100, 0});
  StoreType tank;
  tank.name = "tank";
  tank.kind = "fuel_tank";
  tank.empty_mass_kg = 10;
  tank.fuel_capacity_kg = 90;
  tank.length_m = 2;
  tank.diameter_m = 0.5;
  ac.store_library["tank"] = tank;
  StoreType ghost = tank;
  ghost.name = "ghost";
  ghost.kind = "other";
  ghost.empty_mass_kg = 0;
  ghost.fuel_capacity_kg = 0;
  ac.store_library["ghost"] = ghost;
  ac.stations.push_back({"L", {0, -2, 0.5}, 0.0, {}});
  ac.stations.push_back({"R", {0, 2, 0.5}, 0.0, {}});
  ac.stations.push_back({"C", {1, 0, 1}, 20.0, {"tank"}});
  return ac;
}

TEST(Loadout, ZeroMassStoreChangesNothing) {
  const auto ac = test_aircraft();
  const auto clean = loadout_mass_properties(ac, Loadout{});
  const auto ghost = loadout_mass_properties(ac, Loadout{"g", {{"L", "ghost", 1.0}}});
  EXPECT_EQ(ghost.mass_kg, clean.mass_kg);
  EXPECT_EQ(ghost.cg_m, clean.cg_m);
  EXPECT_EQ(ghost.inertia_kg_m2, clean.inertia_kg_m2);
}

TEST(Loadout, SymmetricTanksByHand) {
  // Two 100-kg tanks at y = +-2, z = 0.5 on a 1000-kg aircraft with cg at 0:
  // mass 1200; cg z = 2*100*0.5/1200 = 1/12; lateral symmetry keeps Ixy = Iyz = 0.
  const auto ac = test_aircraft();
  const auto m = loadout_mass_properties(ac, Loadout{"two", {{"L", "tank", 1}, {"R", "tank", 1}}});
  EXPECT_DOUBLE_EQ(m.mass_kg, 1200);
  EXPECT_CLOSE(m.cg_m.z(), 1.0 / 12.0, kMassRoundOff);
  EXPECT_CLOSE(m.cg_m.y(), 0.0, kMassRoundOff);
  const auto c = m.components();
  EXPECT_CLOSE(c.xy, 0.0, kMassRoundOff);
  EXPECT_CLOSE(c.yz, 0.0, kMassRoundOff);
  // Ixx by hand: basic 1000 + basic offset 1000*(1/12)^2 + per tank: own Ixx (100 * 0.0625 / 2 =
  // 3.125) + 100 * (2^2 + (0.5 - 1/12)^2).
  const double dz = 0.5 - 1.0 / 12.0;
  const double ixx = 1000 + 1000 * (1.0 / 144.0) + 2 * (3.125 + 100 * (4 + dz * dz));
  EXPECT_CLOSE(c.xx, ixx, kMassRoundOff);
}

TEST(Loadout, AsymmetricTankShiftsCgAndCreatesProducts) {
  const auto ac = test_aircraft();
  const auto m = loadout_mass_properties(ac, Loadout{"one", {{"R", "tank", 0.5}}});
  // 55 kg (10 empty + 45 fuel) at y = 2: cg y = 110 / 1055.
  EXPECT_DOUBLE_EQ(m.mass_kg, 1055);
  EXPECT_CLOSE(m.cg_m.y(), 110.0 / 1055.0, kMassRoundOff);
  // Iyz = sum y z m about the cg: store at (y, z) = (2, 0.5) vs cg (110/1055, 27.5/1055).
  const double ycg = 110.0 / 1055.0, zcg = 27.5 / 1055.0;
  const double iyz = 55 * (2 - ycg) * (0.5 - zcg) + 1000 * (0 - ycg) * (0 - zcg);
  EXPECT_CLOSE(m.components().yz, iyz, kMassRoundOff);
}

TEST(Loadout, PylonMassCountsOnlyWithAStore) {
  const auto ac = test_aircraft();
  const auto m = loadout_mass_properties(ac, Loadout{"c", {{"C", "tank", 0.0}}});
  EXPECT_DOUBLE_EQ(m.mass_kg, 1000 + 20 + 10);
}

TEST(Loadout, InvalidLoadoutsAreRejectedByName) {
  const auto ac = test_aircraft();
  EXPECT_THROW(loadout_mass_properties(ac, Loadout{"x", {{"Z", "tank", 1}}}),
               std::invalid_argument);
  EXPECT_THROW(loadout_mass_properties(ac, Loadout{"x", {{"L", "nope", 1}}}),
               std::invalid_argument);
  EXPECT_THROW(loadout_mass_properties(ac, Loadout{"x", {{"C", "ghost", 1}}}),
               std::invalid_argument);  // not allowed on C
  EXPECT_THROW(loadout_mass_properties(ac, Loadout{"x", {{"L", "tank", 1}, {"L", "tank", 1}}}),
               std::invalid_argument);
  EXPECT_THROW(loadout_mass_properties(ac, Loadout{"x", {{"L", "tank", 1.5}}}),
               std::invalid_argument);
}

TEST(Loadout, CanonicalKeyIgnoresOrder) {
  const Loadout a{"a", {{"L", "tank", 1}, {"R", "tank", 0.5}}};
  const Loadout b{"b", {{"R", "tank", 0.5}, {"L", "tank", 1}}};
  EXPECT_EQ(canonical_loadout_key(a), canonical_loadout_key(b));
  EXPECT_EQ(canonical_loadout_key(a), "L=tank@1,R=tank@0.5");
}

}  // namespace
}  // namespace vft
