// `vft report` end to end through the executable: a small database (static sweeps in alpha and
// beta, forced-oscillation derivatives, one oscillation with its HDF5 time history), a surrogate
// fitted from it by `vft surrogate fit`, a coarse `vft screen` of the example loadouts, then the
// report opened in headless Chromium: every image must decode and every table have rows. The
// screenshot stays in the build tree (test-output/report/index.png). The check is shown to fail
// on a broken image and on an empty table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "db/hdf5_store.hpp"
#include "db/ingest.hpp"
#include "tests/report/chromium_check.hpp"
#include "tests/surrogate/surrogate_db.hpp"

namespace vft::report_testing {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// One forced pitch oscillation with a time history as sweeps/forced_oscillation.cpp writes it
// (/history/time, angle in rad, the coefficients), ingested with its HDF5 pointer.
void add_oscillation_with_history(const fs::path& db_file) {
  const fs::path folder = db_file.parent_path();
  std::vector<db::Hdf5Column> cols = {{"time", "s", {}}, {"angle", "rad", {}}};
  for (const char* c : {"CL", "CD", "Cm", "Cl", "Cn"}) cols.push_back({c, "1", {}});
  for (int k = 0; k <= 32; ++k) {
    const double ph = 2 * M_PI * k / 16.0;  // two cycles of 16 steps
    cols[0].values.push_back(0.01 * k);
    cols[1].values.push_back(std::sin(ph) * M_PI / 180);
    cols[2].values.push_back(0.4 + 0.05 * std::sin(ph) + 0.01 * std::cos(ph));
    cols[3].values.push_back(0.02);
    cols[4].values.push_back(-0.02 * std::sin(ph) - 0.005 * std::cos(ph));
    cols[5].values.push_back(0.0);
    cols[6].values.push_back(0.0);
  }
  db::write_hdf5_file(folder / "osc_history.h5", {{"/history", cols}});
  db::test::ShardSpec spec;
  spec.kind = db::CaseKind::forced_oscillation;
  spec.alpha_deg = 6;  // beside the -4..16 deg oscillations of the test database: its own case
  spec.mach = 0.5;
  spec.components = 0;
  db::ResultShard s = db::test::make_shard(spec);
  s.derivatives = {{"Cm_q+Cm_alphadot", -5.6, 0.1, 1.0}};
  s.hdf5 = {{"time_history", "osc_history.h5", "/history/CL"},
            {"time_history", "osc_history.h5", "/history/Cm"}};
  db::Database database(db_file);
  std::vector<db::LoadedShard> batch{{folder / "osc.shard.json", s}};
  db::ingest_batch(database, batch);
}

class ReportHtml : public ::testing::Test {
 protected:
  // The inputs and the report are made once per test program (about 8 s: the fit and the
  // screen). CTest runs each test in its own process, perhaps two at once: each process works in
  // its own folder; the screenshots go to test-output/report/ (shots_).
  static void SetUpTestSuite() {
    shots_ = fs::path(VFT_BINARY_DIR) / "test-output" / "report";
    root_ = shots_ / ("run." + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    db_ = root_ / "aero.db";
    surrogate::testing::write_test_database(db_);
    add_oscillation_with_history(db_);
    model_ = root_ / "model.json";
    fit_ = db::test::run_vft({"surrogate", "fit", "--db", db_.string(), "--configuration", "clean",
                              "-o", model_.string()});
    screening_ = root_ / "screening";
    // Coarse: the first 4 loadouts of the example, two strip charts, two threads.
    screen_ = db::test::run_vft(
        {"screen", (fs::path(VFT_SOURCE_DIR) / "examples/screening/f16_stores.toml").string(), "-o",
         screening_.string(), "-j", "2", "--strip-charts", "2", "--max-loadouts", "4"});
    report_ = root_ / "report";
    report_run_ = db::test::run_vft({"report", "--db", db_.string(), "--surrogate", model_.string(),
                                     "--screening", screening_.string(), "-o", report_.string()});
  }
  // The screenshots stay; the inputs and reports of this process go.
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  static fs::path shots_, root_, db_, model_, screening_, report_;
  static db::test::ProcessResult fit_, screen_, report_run_;
};
fs::path ReportHtml::shots_, ReportHtml::root_, ReportHtml::db_, ReportHtml::model_,
    ReportHtml::screening_, ReportHtml::report_;
db::test::ProcessResult ReportHtml::fit_, ReportHtml::screen_, ReportHtml::report_run_;

TEST_F(ReportHtml, EveryImageLoadsAndEveryTableHasRows) {
  ASSERT_EQ(fit_.status, 0) << fit_.output;
  ASSERT_EQ(screen_.status, 0) << screen_.output;
  ASSERT_EQ(report_run_.status, 0) << report_run_.output;
  const fs::path index = report_ / "index.html";
  ASSERT_TRUE(fs::exists(index));
  const std::string html = read_text(index);
  // Every section of the pipeline is there; the coupled one says it is not run yet.
  for (const char* id : {"sweeps", "lateral", "derivatives", "loops", "surrogate", "screening",
                         "strip-charts", "coupled"}) {
    EXPECT_NE(html.find(std::string("id='") + id + "'"), std::string::npos) << id;
  }
  EXPECT_NE(html.find("Not run yet"), std::string::npos);
  EXPECT_NE(html.find("href='#strip-1'"), std::string::npos) << "risk table links a strip chart";
  for (const char* png :
       {"sweep_clean.png", "lateral_clean.png", "derivatives_vs_alpha.png", "loop_1.png",
        "surrogate_errors.png", "risk_ranking.png", "strip_1.png"}) {
    EXPECT_TRUE(fs::exists(report_ / png)) << png;
  }

  const PageCheck c = check_page_in_chromium(index, shots_ / "index.png");
  ASSERT_TRUE(c.ran) << "Chromium did not run the page check:\n" << c.output;
  EXPECT_GE(c.images, 7);
  EXPECT_EQ(c.broken_images, 0) << c.problems;
  EXPECT_GE(c.tables, 5);
  EXPECT_EQ(c.empty_tables, 0) << c.problems;
  EXPECT_GT(fs::file_size(shots_ / "index.png"), 10'000u) << "the screenshot is kept";
}

// The check itself can fail: a copy of the report with one image overwritten by bytes that are
// no PNG, and one table emptied of its rows.
TEST_F(ReportHtml, CheckFailsOnABrokenImageAndAnEmptyTable) {
  ASSERT_EQ(report_run_.status, 0) << report_run_.output;
  const fs::path broken = root_ / "report-broken";
  fs::remove_all(broken);
  fs::copy(report_, broken, fs::copy_options::recursive);
  std::ofstream(broken / "loop_1.png", std::ios::trunc) << "not a PNG";
  std::string html = read_text(broken / "index.html");
  const auto body = html.find("<tbody>");
  ASSERT_NE(body, std::string::npos);
  html.erase(body + 7, html.find("</tbody>", body) - (body + 7));
  std::ofstream(broken / "index.html", std::ios::trunc) << html;

  const PageCheck c = check_page_in_chromium(broken / "index.html", shots_ / "broken.png");
  ASSERT_TRUE(c.ran) << c.output;
  EXPECT_EQ(c.broken_images, 1) << c.problems;
  EXPECT_NE(c.problems.find("loop_1.png"), std::string::npos) << c.problems;
  EXPECT_EQ(c.empty_tables, 1) << c.problems;
}

// A partial pipeline: only the screening given; the other sections say what is missing. An input
// that is given but absent is one error naming it.
TEST_F(ReportHtml, MissingInputsAreNamed) {
  ASSERT_EQ(screen_.status, 0) << screen_.output;
  const fs::path partial = root_ / "report-partial";
  auto r =
      db::test::run_vft({"report", "--screening", screening_.string(), "-o", partial.string()});
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string html = read_text(partial / "index.html");
  EXPECT_NE(html.find("No database given"), std::string::npos);
  EXPECT_NE(html.find("No surrogate given"), std::string::npos);

  r = db::test::run_vft(
      {"report", "--db", (root_ / "no-such.db").string(), "-o", (root_ / "x").string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no-such.db"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--db"), std::string::npos) << r.output;

  r = db::test::run_vft({"report", "--screening", root_.string(), "-o", (root_ / "x").string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("screening.json"), std::string::npos) << r.output;

  r = db::test::run_vft({"report", "-o", (root_ / "x").string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("at least one of"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vft::report_testing
