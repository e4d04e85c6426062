// `vft surrogate fit --store-increments` on a database whose forced oscillations are at one
// condition per configuration (as the demo's fighter campaign has): the rate terms are constants
// (the summary says so), the increment is fitted instead of refused, and `vft surrogate eval`
// of a loadout gives the configuration's measured derivative.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/surrogate/store_increment_db.hpp"

namespace vft::surrogate {
namespace {

// One forced pitch oscillation of `configuration` at alpha 2 deg, M 0.6.
void add_one_oscillation(const std::filesystem::path& file, const std::string& configuration,
                         const std::vector<db::StoreLoad>& stores, double cm_q) {
  db::Database database(file);
  db::test::ShardSpec spec;
  spec.kind = db::CaseKind::forced_oscillation;
  spec.configuration = configuration;
  spec.mach = 0.6;
  spec.alpha_deg = 2.0;
  spec.components = 0;
  db::ResultShard s = db::test::make_shard(spec);
  s.case_info.configuration.loadout = stores.empty() ? "" : configuration;
  s.case_info.configuration.stores = stores;
  s.case_info.key = db::case_key(s.case_info);
  s.derivatives = {{"Cm_q+Cm_alphadot", cm_q, 0.1, 1.0}};
  const std::vector<db::LoadedShard> batch = {{file.parent_path() / "fo.shard.json", s}};
  db::ingest_batch(database, batch);
}

TEST(SurrogateOneAlphaCli, RateTermsAreConstantsAndTheIncrementIsFitted) {
  db::test::ScratchFolder dir("surrogate-one-alpha-cli");
  const std::filesystem::path db = dir / "aero.db";
  const std::vector<db::StoreLoad> tank = {{"4", "tank", 1.0}};
  testing::write_store_database(db, {{"clean", {}, {}}, {"tank", tank, testing::tanks_increment}});
  add_one_oscillation(db, "clean", {}, -16.376);
  add_one_oscillation(db, "tank", tank, -17.017);
  const std::string model = (dir / "model.json").string();
  auto r = db::test::run_vft({"surrogate", "fit", "--db", db.string(), "--configuration", "clean",
                              "--store-increments", "-o", model});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("1 parameters  RMS 0 (single value -16.376, RMS 0 % of |value|); "
                          "constant over alpha and Mach: measured at alpha 2 deg, M 0.6 only"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("increment tank (4=tank)"), std::string::npos) << r.output;

  // The loadout's pitch damping at the measured alpha and elsewhere: the configuration's value
  // (clean constant + increment constant; 1e-9: two one-row linear fits, exact to round-off).
  for (const char* alpha : {"2", "9"}) {
    r = db::test::run_vft({"surrogate", "eval", model, "--alpha-deg", alpha, "--mach", "0.6",
                           "--store", "4=tank", "--jacobian", "--json"});
    ASSERT_EQ(r.status, 0) << r.output;
    const auto e = nlohmann::json::parse(r.output);
    EXPECT_EQ(e["increment"]["basis"], "measured");
    EXPECT_NEAR(e["jacobian"]["Cm"]["q_hat"].get<double>(), -17.017, 1e-9) << r.output;
  }
  r = db::test::run_vft(
      {"surrogate", "eval", model, "--alpha-deg", "9", "--mach", "0.6", "--jacobian", "--json"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NEAR(nlohmann::json::parse(r.output)["jacobian"]["Cm"]["q_hat"].get<double>(), -16.376,
              1e-9);
}

}  // namespace
}  // namespace vft::surrogate
