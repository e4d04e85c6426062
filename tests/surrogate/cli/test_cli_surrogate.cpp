// `vft surrogate fit | eval | report | export` end to end through the vft executable.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "flightsim/daveml/check_case.hpp"
#include "flightsim/daveml/daveml_model.hpp"
#include "tests/surrogate/surrogate_db.hpp"

namespace vft::surrogate {
namespace {

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(SurrogateCli, FitEvalReportExport) {
  db::test::ScratchFolder dir("surrogate-cli");
  const std::string db = (dir / "aero.db").string();
  testing::write_test_database(db);
  const std::string model = (dir / "model.json").string();
  auto r = db::test::run_vft(
      {"surrogate", "fit", "--db", db, "--configuration", "clean", "-o", model, "--folds", "3"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("fitted    90 static points (54 stored), 12 derivatives"),
            std::string::npos)
      << r.output;
  const auto j = read_json(model);
  EXPECT_EQ(j["format"], "vft-surrogate-model");
  EXPECT_EQ(j["source"]["kind"], "database");
  EXPECT_EQ(j["source"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_TRUE(j["fit"]["cross_validation"]["errors"].contains("Cm"));

  r = db::test::run_vft({"surrogate", "eval", model, "--alpha-deg", "6", "--beta-deg", "-2",
                         "--mach", "0.7", "--json", "--jacobian"});
  ASSERT_EQ(r.status, 0) << r.output;
  const auto e = nlohmann::json::parse(r.output);
  const auto t = testing::truth(0.7, 6, -2);
  EXPECT_NEAR(e["Cm"].get<double>(), t[4], 1e-4);  // as DatabaseSource: inside the spline space
  EXPECT_NEAR(e["Cl"].get<double>(), t[3], 1e-4);
  EXPECT_TRUE(e["jacobian"]["Cm"].contains("q_hat"));

  const std::string report = (dir / "report.json").string();
  r = db::test::run_vft({"surrogate", "report", model, "--db", db, "-o", report, "--folds", "3"});
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rep = read_json(report);
  EXPECT_LT(rep["errors_on_selection"]["CZ"]["rms_percent_of_range"].get<double>(), 0.01);
  EXPECT_EQ(rep["cross_validation"]["folds"], 3);

  const std::string dml = (dir / "model.dml").string();
  r = db::test::run_vft({"surrogate", "export", model, "--format", "daveml", "-o", dml});
  ASSERT_EQ(r.status, 0) << r.output;
  const auto m = flightsim::daveml::DavemlModel::load(dml);
  ASSERT_EQ(m.check_cases().size(), 20u);
  for (const auto& c : m.check_cases()) {
    for (const auto& cmp : flightsim::daveml::compare_outputs(m, c)) EXPECT_TRUE(cmp.passed());
  }

  // Bad input: one line naming the file and key, exit status 2.
  std::ofstream(dir / "bad.json") << "{\"format\": \"vft-surrogate-model\", \"version\": 7}";
  r = db::test::run_vft({"surrogate", "eval", (dir / "bad.json").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("bad.json: key 'version'"), std::string::npos) << r.output;
  r = db::test::run_vft({"surrogate", "fit", "--db", db, "--configuration", "nope", "-o", model});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no current ok static results"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vft::surrogate
