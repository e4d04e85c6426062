// Store increments from a surrogate model file (issue 11 Deliver 1: "store increments from the
// database or surrogate"): a small synthetic database holds the clean aircraft and the centreline
// tank computed with the laterally unstable increment of the file-based test
// (screening_test_support.hpp), `vft surrogate fit --store-increments` fits it, and `vft screen`
// with `[aero] increments = <model>` flags the tank and not the clean aircraft, as
// ScreeningFlags.LaterallyUnstableCentrelineStoreIsFlaggedCleanIsNot does with the file's table;
// a loadout never computed as a whole is marked estimated.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "campaigns/subprocess.hpp"
#include "db/ingest.hpp"
#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "screening_test_support.hpp"
#include "tests/db/db_test_support.hpp"

namespace vft::flightsim::screening {
namespace {

namespace fs = std::filesystem;

campaigns::CapturedRun vft_increments(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1", VFT_EXECUTABLE};
  argv.insert(argv.end(), args.begin(), args.end());
  return campaigns::run_capturing(argv);
}

// kUnstableIncrement's dCn_beta (per degree) against alpha: 0 up to 8 deg, -0.012 from 10 to 30
// deg, 0 from 32 deg, linear between.
double unstable_dcn_beta_per_deg(double alpha_deg) {
  const double x[] = {0.0, 8.0, 10.0, 30.0, 32.0};
  const double y[] = {0.0, 0.0, -0.012, -0.012, 0.0};
  if (alpha_deg <= x[0]) return y[0];
  for (int i = 0; i < 4; ++i) {
    if (alpha_deg <= x[i + 1]) {
      return y[i] + (y[i + 1] - y[i]) * (alpha_deg - x[i]) / (x[i + 1] - x[i]);
    }
  }
  return y[4];
}

// Clean: smooth made-up coefficients (the screening flies the Stevens-Lewis tables as its clean
// model: only the difference of the two configurations matters). The tank: clean plus the
// unstable increment. Mach 0.5, alpha -6..46 deg every 2 deg (the data alphas include the
// increment's kinks), beta 0, 4, 8 deg; the Stevens-Lewis reference geometry, so that the
// increments add to the tables' coefficients.
void write_unstable_store_database(const fs::path& file) {
  db::Database database(file);
  std::vector<db::LoadedShard> batch;
  for (const bool tank : {false, true}) {
    for (double a = -6; a <= 46; a += 2) {
      for (double b : {0.0, 4.0, 8.0}) {
        db::test::ShardSpec spec;
        spec.aircraft = "generic fighter";
        spec.configuration = tank ? "centre tank" : "clean";
        spec.mach = 0.5;
        spec.alpha_deg = a;
        spec.beta_deg = b;
        spec.components = 0;
        db::ResultShard s = db::test::make_shard(spec);
        s.case_info.configuration.loadout = tank ? "centre tank" : "";
        s.case_info.configuration.stores.clear();
        if (tank) s.case_info.configuration.stores = {{"5", "tank_300gal", 1.0}};
        s.case_info.key = db::case_key(s.case_info);
        AeroCoefficients body;
        body.CX = -0.02 + 0.0004 * a;
        body.CY = -0.015 * b;
        body.CZ = -0.08 * a;
        body.Cl = -0.002 * b;
        body.Cm = 0.01 - 0.012 * a;
        body.Cn = 0.003 * b + (tank ? unstable_dcn_beta_per_deg(a) * b : 0.0);
        body.reference = stevens_lewis_f16_reference();
        s.results->reference = body.reference;
        s.results->total = db::with_wind_axes(body, a, b);
        batch.push_back({file.parent_path() / "x.shard.json", s});
      }
    }
  }
  db::ingest_batch(database, batch);
}

TEST(ScreeningSurrogateIncrements, UnstableStoreFromTheSurrogateIsFlaggedCleanIsNot) {
  const fs::path dir = fs::path(VFT_BINARY_DIR) / "test-scratch" / "screening" /
                       ("increments." + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_unstable_store_database(dir / "aero.db");
  const fs::path model = dir / "increments.json";
  auto run =
      vft_increments({"surrogate", "fit", "--db", (dir / "aero.db").string(), "--configuration",
                      "clean", "--store-increments", "-o", model.string()});
  ASSERT_TRUE(run.status.ok()) << run.output;
  ASSERT_NE(run.output.find("increment centre tank (5=tank_300gal)"), std::string::npos)
      << run.output;

  // The file-based test's loadouts and condition, the increments from the model file; and the
  // three tanks, never computed together: superposition (the wing tanks have no data: missing).
  std::ofstream(dir / "loadouts.toml") << testing::matrix_text(
      "list = [ { name = \"clean\", stores = [] }, { name = \"centre pod\", stores = "
      "[\"5=tank_300gal\"] }, { name = \"three tanks\", stores = [\"4=tank_370gal\", "
      "\"5=tank_300gal\", \"6=tank_370gal\"] } ]\n",
      "\n[aero]\nincrements = \"" + model.string() + "\"\n");
  run = vft_increments({"screen", (dir / "loadouts.toml").string(), "-o", (dir / "out").string(),
                        "-j", "2", "--no-html", "--strip-charts", "0"});
  ASSERT_TRUE(run.status.ok()) << run.output;
  EXPECT_NE(run.output.find("store increments " + model.string()), std::string::npos) << run.output;

  std::ifstream in(dir / "out" / "screening.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["results"].size(), 3u);
  const auto result = [&](const std::string& name) -> const nlohmann::json& {
    for (const auto& r : j["results"]) {
      if (r["loadout"] == name) return r;
    }
    throw std::runtime_error("no result for " + name);
  };
  const auto criterion = [](const nlohmann::json& r, const std::string& name) {
    for (const auto& c : r["criteria"]) {
      if (c["name"] == name) return c;
    }
    throw std::runtime_error("no criterion " + name);
  };
  const auto& clean = result("clean");
  EXPECT_TRUE(clean["trimmed"].get<bool>());
  EXPECT_FALSE(clean["flagged"].get<bool>()) << clean["worst"].dump();
  EXPECT_GT(criterion(clean, "cn_beta_dyn")["margin"].get<double>(), 0);

  const auto& pod = result("centre pod");
  EXPECT_EQ(pod["increment"], "measured");
  ASSERT_TRUE(pod["trimmed"].get<bool>());
  EXPECT_TRUE(pod["flagged"].get<bool>());
  const auto cn = criterion(pod, "cn_beta_dyn");
  // As the file-based test: the margin is negative by at least 1e-3 /deg (it is about -0.004
  // there; the cubic increment through the table's kinks differs from the linear table by a few
  // 1e-4 /deg near them).
  EXPECT_LT(cn["margin"].get<double>(), -1e-3) << cn.dump();
  EXPECT_EQ(cn["unit"], "1/deg");
  EXPECT_GE(pod["risk"].get<double>(), 1.0);

  // Three tanks: estimated (the centre tank's own increment, the wing tanks' missing), marked.
  bool marked = false;
  for (const auto& l : j["loadouts"]) {
    if (l["name"] != "three tanks") continue;
    EXPECT_EQ(l["increment"], "estimated");
    EXPECT_TRUE(l["estimated"].get<bool>());
    EXPECT_EQ(l["increment_missing"].size(), 2u);
    marked = true;
  }
  EXPECT_TRUE(marked);
  EXPECT_TRUE(result("three tanks")["flagged"].get<bool>());
  std::cout << "surrogate increments: pod Cn_beta_dyn margin " << cn["margin"] << " " << cn["unit"]
            << ", clean risk " << clean["risk"] << "\n";
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace vft::flightsim::screening
