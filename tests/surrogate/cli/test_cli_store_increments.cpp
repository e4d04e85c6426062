// Store increments and the report's plots through the vft executable: `vft surrogate fit
// --store-increments`, `vft surrogate eval --store` (measured vs estimated, marked in the text and
// the JSON), `vft surrogate report` with its PNG plots (data vs model, residuals).
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "tests/surrogate/store_increment_db.hpp"

namespace vft::surrogate {
namespace {

nlohmann::json read_increment_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The eight-byte PNG signature, and more than a few kilobytes: six panels with points and axes
// (an empty 13x8-inch figure at 90 dpi compresses to about 20 kB; a failed plot writes nothing).
void expect_png(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  ASSERT_TRUE(in) << p;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GE(bytes.size(), 8u) << p;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
  EXPECT_GT(bytes.size(), 10'000u) << p;
}

TEST(SurrogateIncrementsCli, FitEvalAndReportWithPlots) {
  db::test::ScratchFolder dir("surrogate-increments-cli");
  const std::string db = (dir / "aero.db").string();
  testing::write_store_database(db, {{"clean", {}, {}},
                                     {"pod", {{"5", "pod", 1.0}}, testing::pod_increment},
                                     {"tank", {{"4", "tank", 1.0}}, testing::tanks_increment}});
  const std::string model = (dir / "model.json").string();
  auto r = db::test::run_vft({"surrogate", "fit", "--db", db, "--configuration", "clean", "-o",
                              model, "--store-increments"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("increment pod (5=pod): 54 static points"), std::string::npos)
      << r.output;
  const auto j = read_increment_json(model);
  EXPECT_EQ(j["version"], 3);
  EXPECT_EQ(j["store_increments"].size(), 2u);

  // Measured: the pod alone was computed.
  r = db::test::run_vft({"surrogate", "eval", model, "--alpha-deg", "6", "--mach", "0.6", "--store",
                         "5=pod", "--json"});
  ASSERT_EQ(r.status, 0) << r.output;
  auto e = nlohmann::json::parse(r.output);
  EXPECT_EQ(e["increment"]["basis"], "measured");
  EXPECT_FALSE(e["increment"]["estimated"].get<bool>());
  const auto clean = testing::truth(0.6, 6, 0);
  const auto pod = testing::pod_increment(0.6, 6, 0);
  // Inside the spline space (store_increment_db.hpp): 2e-4 as StoreIncrements.* justifies.
  EXPECT_NEAR(e["CZ"].get<double>(), clean[2] + pod[2], 2e-4);
  // Estimated: pod and tank together were never computed; the text output says so.
  r = db::test::run_vft({"surrogate", "eval", model, "--alpha-deg", "6", "--mach", "0.6", "--store",
                         "5=pod,4=tank@0.5"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("estimated: 4=tank (tank) + 5=pod (pod)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[ESTIMATED: superposition"), std::string::npos) << r.output;
  r = db::test::run_vft({"surrogate", "eval", model, "--alpha-deg", "6", "--mach", "0.6", "--store",
                         "5=pod", "--store", "4=tank", "--json"});
  ASSERT_EQ(r.status, 0) << r.output;
  e = nlohmann::json::parse(r.output);
  EXPECT_TRUE(e["increment"]["estimated"].get<bool>());
  EXPECT_EQ(e["increment"]["basis"], "estimated");

  // The report: JSON with the increments' errors and the two PNG plots beside it.
  const std::string report = (dir / "report.json").string();
  r = db::test::run_vft({"surrogate", "report", model, "--db", db, "--configuration", "clean", "-o",
                         report, "--folds", "0"});
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rep = read_increment_json(report);
  ASSERT_EQ(rep["store_increments"].size(), 2u);
  EXPECT_EQ(rep["store_increments"][0]["basis"], "measured");
  EXPECT_LT(rep["store_increments"][0]["errors_on_configuration"]["CZ"]["rms_percent_of_range"]
                .get<double>(),
            0.1);
  ASSERT_TRUE(rep.contains("plots")) << rep.dump(1);
  ASSERT_TRUE(rep["plots"].contains("data_vs_model")) << rep["plots"].dump();
  EXPECT_EQ(rep["plots"]["data_vs_model"], "report_data_vs_model.png");
  EXPECT_EQ(rep["plots"]["residuals"], "report_residuals.png");
  expect_png(dir / rep["plots"]["data_vs_model"].get<std::string>());
  expect_png(dir / rep["plots"]["residuals"].get<std::string>());
  // The points behind them: the clean selection's 54 and each configuration's 54, one a line.
  std::ifstream csv(dir / rep["plots"]["points_csv"].get<std::string>());
  const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 3 * 54);
}

}  // namespace
}  // namespace vft::surrogate
