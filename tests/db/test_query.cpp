// Query filters select exactly the rows they name; filter values are bound, never SQL.
#include <gtest/gtest.h>

#include "db/database.hpp"
#include "db/ingest.hpp"
#include "db/query.hpp"
#include "db_test_support.hpp"

namespace vft::db {
namespace {

using test::make_shard;
using test::ScratchFolder;
using test::ShardSpec;

class Query : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<LoadedShard> shards;
    // 2 configurations x 2 elevator settings x 3 Mach x 7 alpha x 2 beta = 168 cases.
    for (const char* config : {"clean", "tanks"}) {
      for (const double de : {0.0, -10.0}) {
        for (const double mach : {0.4, 0.6, 0.8}) {
          for (int a = -4; a <= 20; a += 4) {
            for (const double beta : {0.0, 5.0}) {
              ShardSpec s;
              s.configuration = config;
              s.deflections_deg = {{"elevator", de}, {"aileron", 0.0}};
              s.mach = mach;
              s.alpha_deg = a;
              s.beta_deg = beta;
              s.components = 1;
              shards.push_back({dir_ / "x.shard.json", make_shard(s)});
            }
          }
        }
      }
    }
    ShardSpec f;
    f.configuration = "clean";
    f.kind = CaseKind::forced_oscillation;
    f.status = RunStatus::failed;
    shards.push_back({dir_ / "f.shard.json", make_shard(f)});
    ingest_batch(db_, shards);
  }
  ScratchFolder dir_{"query"};
  Database db_{dir_ / "aero.db"};
};

TEST_F(Query, FiltersSelectExactlyTheNamedRows) {
  QueryFilter f;
  EXPECT_EQ(query_results(db_, f).size(), 169u);
  f.configuration = "clean";
  EXPECT_EQ(query_results(db_, f).size(), 85u);
  f.kind = CaseKind::static_case;
  EXPECT_EQ(query_results(db_, f).size(), 84u);
  f.mach = Range::exactly(0.6);
  EXPECT_EQ(query_results(db_, f).size(), 28u);
  f.beta_deg = Range::exactly(5);
  EXPECT_EQ(query_results(db_, f).size(), 14u);
  f.deflections_deg["elevator"] = Range::exactly(-10);
  const auto slice = query_results(db_, f);
  ASSERT_EQ(slice.size(), 7u);
  for (std::size_t i = 0; i < slice.size(); ++i) {
    EXPECT_EQ(slice[i].alpha_deg, -4.0 + 4.0 * static_cast<double>(i));  // ordered by alpha
    EXPECT_EQ(slice[i].deflections_deg.at("elevator"), -10.0);
    EXPECT_EQ(slice[i].mach, 0.6);
    EXPECT_EQ(slice[i].coefficients->Cm,
              with_wind_axes(test::manufactured_body(0.6, slice[i].alpha_deg, 5), 0, 0).Cm);
  }
  f.alpha_deg = parse_range("0:12", "--alpha");
  EXPECT_EQ(query_results(db_, f).size(), 4u);  // 0, 4, 8, 12
  f.component = "component_0";
  EXPECT_EQ(query_results(db_, f).size(), 4u);
  f.component = "no_such_component";
  for (const auto& r : query_results(db_, f)) EXPECT_FALSE(r.coefficients.has_value());

  QueryFilter failed;
  failed.status = RunStatus::failed;
  ASSERT_EQ(query_results(db_, failed).size(), 1u);
  EXPECT_EQ(query_results(db_, failed)[0].kind, CaseKind::forced_oscillation);
  QueryFilter by_deflection;
  by_deflection.deflections_deg["elevator"] = parse_range("-20:-5", "--deflection");
  EXPECT_EQ(query_results(db_, by_deflection).size(), 84u);
  by_deflection.deflections_deg["rudder"] = Range::exactly(0);  // no configuration has one
  EXPECT_EQ(query_results(db_, by_deflection).size(), 0u);
}

TEST_F(Query, RangesParseOrSayWhatIsWrong) {
  const Range r = parse_range("-2.5:7", "--alpha");
  EXPECT_EQ(r.min, -2.5);
  EXPECT_EQ(r.max, 7.0);
  EXPECT_TRUE(Range::exactly(0.8).contains(0.8));
  EXPECT_THROW(parse_range("abc", "--mach"), std::invalid_argument);
  EXPECT_THROW(parse_range("5:1", "--mach"), std::invalid_argument);
}

TEST_F(Query, SqlInjectionLookingValuesAreJustData) {
  const std::string evil = "x'; DROP TABLE runs; --";
  ShardSpec s;
  s.configuration = evil;
  s.aircraft = "F-16\"; DELETE FROM results; --";
  s.deflections_deg = {{"elevator'; DROP TABLE cases; --", 1.0}};
  std::vector<LoadedShard> one = {{dir_ / "evil.shard.json", make_shard(s)}};
  ingest_batch(db_, one);
  QueryFilter f;
  f.configuration = evil;
  const auto rows = query_results(db_, f);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].configuration, evil);
  f.aircraft = "' OR '1'='1";
  EXPECT_EQ(query_results(db_, f).size(), 0u);
  QueryFilter g;
  g.deflections_deg["elevator'; DROP TABLE cases; --"] = Range::exactly(1.0);
  EXPECT_EQ(query_results(db_, g).size(), 1u);
  // Every table is still there with every row.
  EXPECT_EQ(query_results(db_, QueryFilter{}).size(), 170u);
}

// Dynamic derivatives come back per run, by name, with the frequency and amplitude they were
// measured at; the same filters select them (here: kind and Mach).
TEST(QueryDerivatives, ReturnsEachRunsDerivativesUnderTheFilters) {
  ScratchFolder dir("query-derivatives");
  Database db(dir.path() / "aero.db");
  std::vector<LoadedShard> shards;
  for (const double mach : {0.4, 0.6}) {
    ShardSpec spec;
    spec.kind = CaseKind::forced_oscillation;
    spec.mach = mach;
    ResultShard s = make_shard(spec);
    s.derivatives = {{"Cm_q+Cm_alphadot", -4.0 - mach, 0.1, 1.0},
                     {"Cm_alpha", -0.5 - mach, 0.1, 1.0}};
    shards.push_back({dir.path() / "f.shard.json", s});
  }
  ShardSpec plain;  // a static case: results, no derivatives
  shards.push_back({dir.path() / "s.shard.json", make_shard(plain)});
  ingest_batch(db, shards);

  QueryFilter f;
  f.kind = CaseKind::forced_oscillation;
  f.mach = Range::exactly(0.6);
  const auto rows = query_derivatives(db, f);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].derivative.name, "Cm_alpha");  // by name within the run
  EXPECT_DOUBLE_EQ(rows[0].derivative.value, -1.1);
  EXPECT_EQ(rows[1].derivative.name, "Cm_q+Cm_alphadot");
  EXPECT_DOUBLE_EQ(rows[1].derivative.value, -4.6);
  EXPECT_DOUBLE_EQ(rows[1].derivative.reduced_frequency.value_or(0), 0.1);
  EXPECT_DOUBLE_EQ(rows[1].derivative.amplitude_deg.value_or(0), 1.0);
  EXPECT_DOUBLE_EQ(rows[1].result.mach, 0.6);
  EXPECT_EQ(query_derivatives(db, QueryFilter{}).size(), 4u);  // the static case has none
}

}  // namespace
}  // namespace vft::db
