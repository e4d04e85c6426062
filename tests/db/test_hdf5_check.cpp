// HDF5 files with units attributes, written atomically; `check` finds what is broken.
#include <gtest/gtest.h>

#include "db/check.hpp"
#include "db/database.hpp"
#include "db/hdf5_store.hpp"
#include "db/ingest.hpp"
#include "db_test_support.hpp"

namespace vft::db {
namespace {

using test::make_shard;
using test::ScratchFolder;
using test::ShardSpec;

std::vector<Hdf5Group> histories() {
  return {{"/residual_history", {{"iteration", "1", {1, 2, 3}}, {"density", "1", {1, 0.1, 0.01}}}},
          {"/coefficient_history", {{"CL", "1", {0.1, 0.2, 0.25}}}},
          {"/surface_field/wing", {{"cp", "1", {-1.2, 0.3}}, {"x", "m", {0.0, 1.0}}}}};
}

TEST(Hdf5Store, WritesDatasetsWithUnitsAndReadsThemBack) {
  ScratchFolder dir("h5");
  const auto file = dir / "case.h5";
  write_hdf5_file(file, histories());
  const Hdf5Column x = read_hdf5_column(file, "/surface_field/wing/x");
  EXPECT_EQ(x.units, "m");
  EXPECT_EQ(x.values, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(read_hdf5_column(file, "/residual_history/density").values[2], 0.01);
  EXPECT_TRUE(hdf5_dataset_exists(file, "/coefficient_history/CL"));
  EXPECT_FALSE(hdf5_dataset_exists(file, "/coefficient_history/CD"));
  EXPECT_FALSE(hdf5_dataset_exists(file, "/nope/CL"));
  EXPECT_FALSE(hdf5_dataset_exists(file, "/coefficient_history"));  // a group, not a dataset
  EXPECT_FALSE(hdf5_dataset_exists(dir / "missing.h5", "/a"));
  // Only the final name is left behind.
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) n += e.is_regular_file();
  EXPECT_EQ(n, 1u);
  EXPECT_THROW(read_hdf5_column(file, "/coefficient_history/CD"), std::runtime_error);
}

TEST(Check, ASoundDatabasePassesAndEachDefectIsReported) {
  ScratchFolder dir("check");
  write_hdf5_file(dir / "a.h5", histories());
  write_hdf5_file(dir / "orphan.h5", histories());
  Database db(dir / "aero.db");
  std::vector<LoadedShard> shards;
  for (int i = 0; i < 3; ++i) {
    ShardSpec s;
    s.alpha_deg = i;
    ResultShard r = make_shard(s);
    r.hdf5 = {{"coefficient_history", "a.h5", "/coefficient_history/CL"}};
    shards.push_back({dir / "s.shard.json", r});
  }
  ingest_batch(db, shards);
  CheckReport r = check_database(db, std::nullopt);
  EXPECT_TRUE(r.ok()) << r.problems.front();
  EXPECT_EQ(r.cases, 3u);
  EXPECT_EQ(r.results, 15u);
  EXPECT_EQ(r.hdf5_pointers, 3u);

  // A solver checkpoint beside the data is restart state, not an orphan.
  std::filesystem::create_directories(dir / "case" / "output");
  write_hdf5_file(dir / "case" / "output" / "checkpoint.h5", histories());
  r = check_database(db, dir.path());
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_NE(r.problems[0].find("orphan HDF5 file"), std::string::npos);
  EXPECT_NE(r.problems[0].find("orphan.h5"), std::string::npos);
  std::filesystem::remove(dir / "orphan.h5");
  EXPECT_TRUE(check_database(db, dir.path()).ok());

  // A pointer to a dataset that is not there, and to a file that is not there.
  db.connection().exec(
      "UPDATE hdf5_datasets SET dataset = '/coefficient_history/CD' WHERE run_id = 1");
  db.connection().exec("UPDATE hdf5_datasets SET file = 'gone.h5' WHERE run_id = 2");
  r = check_database(db, std::nullopt);
  ASSERT_EQ(r.problems.size(), 2u);
  EXPECT_NE(r.problems[0].find("has no dataset /coefficient_history/CD"), std::string::npos);
  EXPECT_NE(r.problems[1].find("gone.h5 is missing"), std::string::npos);
  db.connection().exec("DELETE FROM hdf5_datasets");

  // Defects that the schema itself cannot rule out once foreign keys are off.
  db.connection().exec("PRAGMA foreign_keys = OFF");
  db.connection().exec("UPDATE runs SET case_id = 999 WHERE id = 3");
  db.connection().exec("UPDATE runs SET is_current = 0 WHERE id = 2");
  db.connection().exec("DELETE FROM results WHERE run_id = 1 AND component = 'total'");
  r = check_database(db, std::nullopt);
  std::string all;
  for (const auto& p : r.problems) all += p + "\n";
  EXPECT_NE(all.find("foreign key: table runs row 3"), std::string::npos) << all;
  EXPECT_NE(all.find("0 current runs"), std::string::npos) << all;
  EXPECT_NE(all.find("no run"), std::string::npos) << all;
  EXPECT_NE(all.find("run 1: status ok but no total result"), std::string::npos) << all;
}

}  // namespace
}  // namespace vft::db
