// Fitting data from a real aero database (db/ ingest and query): static results and
// forced-oscillation derivatives of one configuration, mirror images, the automatic structure.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "surrogate/database_source.hpp"
#include "tests/surrogate/surrogate_db.hpp"

namespace vft::surrogate {
namespace {

using testing::truth;

class DatabaseSource : public ::testing::Test {
 protected:
  db::test::ScratchFolder dir_{"surrogate"};
  void SetUp() override { testing::write_test_database(dir_ / "aero.db"); }
};

TEST_F(DatabaseSource, FitsTheStoredResultsOfAConfiguration) {
  db::Database database(dir_ / "aero.db", false);
  db::QueryFilter f;
  f.configuration = "clean";
  DatabaseData d = dataset_from_database(database, f);
  ASSERT_EQ(d.data.points.size(), 54u);
  ASSERT_EQ(d.data.derivatives.size(), 12u);  // Cm_q and Cl_p at 6 alphas
  EXPECT_EQ(d.skipped_derivatives, 6u);       // Cn_beta_dyn is not a rate derivative
  EXPECT_DOUBLE_EQ(d.reference.span_m, 9.144);
  add_mirror_images(d.data);
  EXPECT_EQ(d.data.points.size(), 54u + 36u);
  const ModelSpec spec = automatic_spec(d.data, {}, true);
  ASSERT_EQ(spec.axes.size(), 3u);                 // alpha, beta (mirrored), Mach
  EXPECT_EQ(spec.axes[1].breakpoints.size(), 5u);  // -8 -4 0 4 8 deg
  EXPECT_EQ(spec.terms.size(), 8u);
  const SurrogateAeroModel m(fit_model(spec, d.data, FitOptions{}), d.reference, "db");
  AeroInput in;
  in.alpha_rad = 6 * units::deg;  // between stored points
  in.beta_rad = -2 * units::deg;
  in.mach = 0.7;
  in.q_hat = 0.01;
  in.p_hat = 0.02;
  const AeroCoefficients c = m.evaluate(in);
  const auto t = truth(0.7, 6, -2);
  // Inside the spline space: the light smoothing and the robust loss leave round-off-level
  // error on these smooth data; 1e-4 is 1e-4 of the ranges (CZ spans 1.7).
  EXPECT_NEAR(c.CX, t[0], 1e-4);
  EXPECT_NEAR(c.CY, t[1], 1e-4);
  EXPECT_NEAR(c.CZ, t[2], 1e-4);
  EXPECT_NEAR(c.Cl, t[3] + 0.02 * -0.3, 1e-4);
  EXPECT_NEAR(c.Cm, t[4] + 0.01 * (-5.0 - 0.6), 1e-4);
  EXPECT_NEAR(c.Cn, t[5], 1e-4);
  f.configuration = "no such configuration";
  EXPECT_THROW(dataset_from_database(database, f), InputError);
}

TEST(DatabaseSourceLiftDerivatives, LiftAndDragRateDerivativesBecomeBodyAxisOnes) {
  // A pitch oscillation's analysis gives CL_q and Cm_q (sweeps/forced_oscillation.cpp); the model
  // holds body axes. At alpha 4 deg with CL_q and CD_q both: CZ_q and CX_q; at 8 deg with CL_q
  // alone: CZ_q from it (CX_q not estimated).
  db::test::ScratchFolder dir{"surrogate-lift"};
  {
    db::Database database(dir / "aero.db");
    std::vector<db::LoadedShard> batch;
    db::test::ShardSpec st;
    st.components = 0;
    batch.push_back({dir / "s.shard.json", db::test::make_shard(st)});
    for (double a : {4.0, 8.0}) {
      db::test::ShardSpec spec;
      spec.kind = db::CaseKind::forced_oscillation;
      spec.alpha_deg = a;
      spec.components = 0;
      db::ResultShard s = db::test::make_shard(spec);
      s.derivatives = {{"CL_q+CL_alphadot", 2.0 + a, 0.1, 1.0},
                       {"Cm_q+Cm_alphadot", -6.0, 0.1, 1.0}};
      if (a == 4.0) s.derivatives.push_back({"CD_q+CD_alphadot", 0.5, 0.1, 1.0});
      batch.push_back({dir / "o.shard.json", s});
    }
    db::ingest_batch(database, batch);
  }
  db::Database database(dir / "aero.db", false);
  const DatabaseData d = dataset_from_database(database, db::QueryFilter{});
  EXPECT_EQ(d.skipped_derivatives, 0u);
  const auto value = [&](const char* coefficient, double alpha_deg) {
    for (const DerivativePoint& p : d.data.derivatives) {
      if (p.coefficient == coefficient_index(coefficient) &&
          std::abs(p.input.alpha_rad - alpha_deg * units::deg) < 1e-12) {
        return p.value;
      }
    }
    return std::nan("");
  };
  const double a4 = 4 * units::deg, a8 = 8 * units::deg;
  // The transforms are exact: only round-off separates them.
  EXPECT_NEAR(value("CZ", 4), -6.0 * std::cos(a4) - 0.5 * std::sin(a4), 1e-14);
  EXPECT_NEAR(value("CX", 4), 6.0 * std::sin(a4) - 0.5 * std::cos(a4), 1e-14);
  EXPECT_NEAR(value("CZ", 8), -10.0 * std::cos(a8), 1e-14);
  EXPECT_TRUE(std::isnan(value("CX", 8)));
  EXPECT_DOUBLE_EQ(value("Cm", 8), -6.0);
  EXPECT_EQ(d.data.derivatives.size(), 5u);  // Cm twice, CZ twice, CX once
}

}  // namespace
}  // namespace vft::surrogate
