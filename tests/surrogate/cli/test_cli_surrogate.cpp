// `vft surrogate fit | eval | report | export` end to end through the vft executable.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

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

// The Gaussian-process family through the CLI, the JSBSim export, and `vft surrogate suggest`
// writing campaigns that `vft campaign plan` accepts.
TEST(SurrogateCli, GaussianProcessJsbsimExportAndSuggest) {
  db::test::ScratchFolder dir("surrogate-cli-gp");
  const std::string db = (dir / "aero.db").string();
  testing::write_test_database(db);
  const std::string gp = (dir / "gp.json").string(), bs = (dir / "bs.json").string();
  auto r = db::test::run_vft({"surrogate", "fit", "--db", db, "--configuration", "clean", "-o", gp,
                              "--family", "gaussian_process", "--folds", "2"});
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = read_json(gp);
  EXPECT_EQ(j["family"], "gaussian_process");
  EXPECT_EQ(j["version"], 2);
  EXPECT_TRUE(j["fit"]["cross_validation"]["errors"].contains("Cm"));

  r = db::test::run_vft({"surrogate", "eval", gp, "--alpha-deg", "6", "--beta-deg", "-2", "--mach",
                         "0.7", "--json", "--jacobian"});
  ASSERT_EQ(r.status, 0) << r.output;
  const auto e = nlohmann::json::parse(r.output);
  const auto t = testing::truth(0.7, 6, -2);
  EXPECT_NEAR(e["Cm"].get<double>(), t[4], 2e-3);  // between the data (alpha step 4, beta 4)
  EXPECT_GT(e["std_dev"]["Cm"].get<double>(), 0.0);
  EXPECT_TRUE(e["jacobian"]["Cm"].contains("q_hat"));
  const std::string report = (dir / "report.json").string();
  r = db::test::run_vft({"surrogate", "report", gp, "--db", db, "-o", report, "--folds", "2"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_LT(read_json(report)["errors_on_selection"]["CZ"]["rms_percent_of_range"].get<double>(),
            0.01);

  // JSBSim export of a B-spline model; a GP model has no tables to export.
  r = db::test::run_vft({"surrogate", "fit", "--db", db, "--configuration", "clean", "-o", bs});
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string xml = (dir / "aero.xml").string();
  r = db::test::run_vft({"surrogate", "export", bs, "--format", "jsbsim", "-o", xml});
  ASSERT_EQ(r.status, 0) << r.output;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(xml.c_str()));
  int axes = 0;
  for (const auto& a : doc.child("aerodynamics").children("axis")) {
    ++axes;
    EXPECT_TRUE(a.child("function").child("product").child("table")) << a.attribute("name").value();
  }
  EXPECT_EQ(axes, 6);
  r = db::test::run_vft({"surrogate", "export", gp, "--format", "jsbsim", "-o", xml});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("key 'family'"), std::string::npos) << r.output;

  // Suggestions by GP variance (the GP model) and by cross-validation error (the B-spline
  // model), each a campaign that plans.
  const std::string source = VFT_SOURCE_DIR;
  for (const auto& [model, method] : {std::pair{gp, "auto"}, std::pair{bs, "cv"}}) {
    const std::string campaign = (dir / (std::string(method) + "-next.toml")).string();
    r = db::test::run_vft({"surrogate",
                           "suggest",
                           model,
                           "--db",
                           db,
                           "--configuration",
                           "clean",
                           "--alpha-deg",
                           "-4:16",
                           "--beta-deg",
                           "0:8",
                           "--mach",
                           "0.4:0.8",
                           "-n",
                           "5",
                           "--grid",
                           "5",
                           "--method",
                           method,
                           "--aircraft-file",
                           source + "/examples/aircraft/generic_fighter.toml",
                           "--mesh-file",
                           source + "/data/meshes/naca0012/mesh_NACA0012_inv.su2",
                           "--mesh-axes",
                           "x_aft_y_up",
                           "--extrude-2d-thickness",
                           "0.1",
                           "--marker",
                           "airfoil=slip_wall",
                           "--marker",
                           "farfield=farfield",
                           "-o",
                           campaign});
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("suggested 5 cases"), std::string::npos) << r.output;
    r = db::test::run_vft({"campaign", "plan", campaign});
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("5 case(s)"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace vft::surrogate
