// The result shard: round trip, case-key identity, and one clear error per kind of bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "db/result_shard.hpp"
#include "db_test_support.hpp"

namespace vft::db {
namespace {

using test::make_shard;
using test::ScratchFolder;
using test::ShardSpec;

void expect_same(const ResultShard& a, const ResultShard& b) {
  // The JSON form covers every field; doubles are printed round-trip exactly by nlohmann.
  EXPECT_EQ(to_json(a).dump(), to_json(b).dump());
  EXPECT_EQ(run_key(a), run_key(b));
}

// Case and run keys are the database's identity of a result: a stored key that changed with a
// code change would make the next ingest of the same shard a new run. These are the keys of
// vft 0.1.0 (computed by the shard code of 2026-12-13); any change to how a shard is turned into
// JSON must keep them, or come with a schema migration.
TEST(ResultShard, KeysAreStableAcrossCodeVersions) {
  ShardSpec plain;
  const ResultShard s = make_shard(plain);
  EXPECT_EQ(case_key(s.case_info),
            "3c19e06303102241397780de4b0af6920c092446f004a4d86a978e49c17c063e");
  EXPECT_EQ(run_key(s), "4d9db5b723f9484cfd35189b4b75a99244e798a8c22684ded6ed7981d14abc93");

  ShardSpec moving;
  moving.kind = CaseKind::forced_oscillation;
  moving.configuration = "tanks";
  ResultShard m = make_shard(moving);
  m.derivatives.push_back({"Cm_q_plus_Cm_alphadot", -4.25, 0.1, 1.0});
  m.derivatives.push_back({"Cm_alpha", -0.5, std::nullopt, std::nullopt});
  m.hdf5.push_back({"time_history", "run.h5", "/history/Cm"});
  EXPECT_EQ(case_key(m.case_info),
            "859dd65dd2bfa40b5d9af6cb5329cc80e3344eb3876659b16f56f6568a532331");
  EXPECT_EQ(run_key(m), "b34965832ad15c465c0365a016da6158ee702379298a6d70e74cf7ddbbd7b192");
}

TEST(ResultShard, WritesAndReadsBackEveryField) {
  ScratchFolder dir("shard");
  ShardSpec spec;
  spec.configuration = "tanks";
  spec.kind = CaseKind::forced_oscillation;
  ResultShard s = make_shard(spec);
  s.derivatives = {{"Cm_alpha", -0.61, 0.1, 1.0}, {"Cm_q+Cm_alphadot", -5.2, 0.1, std::nullopt}};
  s.hdf5 = {{"time_history", "histories/case.h5", "/time_history/Cm"}};
  const auto path = dir / "a.shard.json";
  write_result_shard(path, s);
  const ResultShard back = read_result_shard(path);
  expect_same(s, back);
  EXPECT_EQ(back.case_info.configuration.stores.size(), 2u);
  EXPECT_EQ(back.derivatives[1].name, "Cm_q+Cm_alphadot");
  EXPECT_FALSE(back.derivatives[1].amplitude_deg.has_value());
  // Written atomically: only the final name is left.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1u);
}

TEST(ResultShard, WindAxesFollowCoreAxesConventions) {
  // At alpha = beta = 0, CL = -CZ and CD = -CX exactly; at alpha = 90 deg, CL = CX.
  AeroCoefficients b;
  b.CX = -0.03;
  b.CY = 0.01;
  b.CZ = -0.5;
  const Coefficients zero = with_wind_axes(b, 0, 0);
  EXPECT_DOUBLE_EQ(zero.CL, 0.5);
  EXPECT_DOUBLE_EQ(zero.CD, 0.03);
  EXPECT_DOUBLE_EQ(zero.CY_wind, 0.01);
  const Coefficients ninety = with_wind_axes(b, 90, 0);
  // cos(90 deg) is 6e-17 in floating point: products with O(1) coefficients err by ~1e-16.
  EXPECT_NEAR(ninety.CL, b.CX, 1e-15);
  EXPECT_NEAR(ninety.CD, -b.CZ, 1e-15);
}

TEST(ResultShard, CaseKeyCoversWhatDeterminesTheResultAndNothingElse) {
  const ResultShard base = make_shard(ShardSpec{});
  EXPECT_EQ(base.case_info.key.size(), 64u);
  // The key is the SHA-256 of the canonical case JSON: the same case always gives the same key.
  const std::string expected = case_key(base.case_info);
  EXPECT_EQ(case_key(make_shard(ShardSpec{}).case_info), expected);

  // The run (when, where, how long) and the results are not part of the case.
  ShardSpec other_run;
  other_run.finished_at = "2026-12-02T10:00:00Z";
  other_run.host = "node777";
  EXPECT_EQ(make_shard(other_run).case_info.key, expected);
  EXPECT_NE(run_key(make_shard(other_run)), run_key(base));

  // Each determining input changes the key.
  std::vector<ShardCase> changed(7, base.case_info);
  changed[0].condition.mach = 0.61;
  changed[1].condition.alpha_deg += 1e-9;
  changed[2].condition.beta_deg = 2;
  changed[3].configuration.deflections_deg["elevator"] = -5;
  changed[4].mesh.hash = "sha256:other-mesh";
  changed[5].solver_options["cfl_max"] = 20.0;
  changed[6].code_version = "0.2.0";
  for (const auto& c : changed) EXPECT_NE(case_key(c), expected);
}

class BadShard : public ::testing::Test {
 protected:
  // Writes the shard's JSON after `edit` and expects one InputError naming the file and `key`.
  void expect_error(const std::function<void(nlohmann::json&)>& edit, const std::string& key,
                    const std::string& words) {
    nlohmann::json j = to_json(make_shard(ShardSpec{}));
    edit(j);
    const auto path = dir_ / "bad.shard.json";
    std::ofstream(path) << j.dump(1);
    try {
      read_result_shard(path);
      ADD_FAILURE() << "no error for key " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path.string());
      EXPECT_EQ(e.where().key, key) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  }
  ScratchFolder dir_{"badshard"};
};

TEST_F(BadShard, NamesTheKeyOfEachProblem) {
  expect_error([](auto& j) { j["case"]["condition"].erase("mach"); }, "case.condition.mach",
               "missing");
  expect_error([](auto& j) { j["case"]["condition"]["mach"] = "fast"; }, "case.condition.mach",
               "expected a number");
  expect_error([](auto& j) { j["case"]["condition"]["mach"] = -1.0; }, "case.condition.mach",
               "expected > 0");
  expect_error([](auto& j) { j["case"]["kind"] = "steady"; }, "case.kind", "forced_oscillation");
  expect_error([](auto& j) { j["run"]["status"] = "done"; }, "run.status", "ok or failed");
  expect_error([](auto& j) { j["run"]["colour"] = "red"; }, "run.colour", "unknown key");
  expect_error([](auto& j) { j["run"]["finished_at"] = "yesterday"; }, "run.finished_at",
               "UTC time");
  expect_error([](auto& j) { j.erase("results"); }, "results", "status ok");
  expect_error([](auto& j) { j["results"]["total"].erase("Cm"); }, "results.total.Cm", "missing");
  expect_error([](auto& j) { j["version"] = 7; }, "version", "version 1");
  expect_error([](auto& j) { j["format"] = "other"; }, "format", "vft-result-shard");
  expect_error(
      [](auto& j) {
        j["hdf5"] = {{{"role", "x"}, {"file", "a.h5"}, {"dataset", "/a"}}};
      },
      "hdf5[0].role", "time_history");
  // A case edited after its key was computed.
  expect_error([](auto& j) { j["case"]["condition"]["alpha_deg"] = 5.0; }, "case.key",
               "does not match");
  expect_error(
      [](auto& j) {
        j["case"]["kind"] = "forced_oscillation";
        j["case"]["key"] = "x";
      },
      "case.motion", "states its motion");
}

TEST(ResultShard, JsonSyntaxErrorsGiveLineAndColumn) {
  ScratchFolder dir("syntax");
  const auto path = dir / "broken.shard.json";
  std::ofstream(path) << "{\n  \"format\": \"vft-result-shard\",\n  \"version\": 1,,\n}";
  try {
    read_result_shard(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);  // the second comma after "version": 1
    EXPECT_TRUE(e.where().column.has_value());
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
}

TEST(ResultShard, WriterRefusesAStaleKey) {
  ScratchFolder dir("stale");
  ResultShard s = make_shard(ShardSpec{});
  s.case_info.condition.mach = 0.9;
  EXPECT_THROW(write_result_shard(dir / "s.shard.json", s), std::invalid_argument);
}

}  // namespace
}  // namespace vft::db
