// The acceptance tests with real processes: concurrent ingest from 8 `vft db ingest` processes,
// SIGKILL of an ingest at random moments, and the CLI's query/check/export round trip.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <random>
#include <thread>

#include "db/database.hpp"
#include "db/hdf5_store.hpp"
#include "tests/db/db_test_support.hpp"

namespace vft::db {
namespace {

using test::make_shard;
using test::run_vft;
using test::ScratchFolder;
using test::ShardSpec;
using test::spawn_vft;
using test::wait_for;

std::int64_t count(const std::filesystem::path& db, const std::string& sql) {
  Connection c(db, Connection::Mode::read_only);
  auto s = c.prepare(sql);
  s.step();
  return s.column_int(0);
}

ShardSpec spec_for(int i) {
  ShardSpec s;
  s.mach = 0.3 + 0.05 * (i / 400);
  s.alpha_deg = -10 + 0.25 * (i % 80);
  s.beta_deg = (i / 80) % 5;
  return s;
}

TEST(DbProcesses, EightConcurrentIngestsLoseAndDuplicateNothing) {
  // 6,000 distinct cases; process p ingests cases [750 p, 750 p + 1000) mod 6000, so each shares
  // 250 shard files with its neighbour and every case is offered by one or two processes.
  ScratchFolder dir("concurrent");
  constexpr int kCases = 6000, kProcesses = 8, kPerProcess = 1000;
  std::filesystem::create_directories(dir / "all");
  for (int i = 0; i < kCases; ++i) {
    write_result_shard(dir / fmt::format("all/c{:05}.shard.json", i), make_shard(spec_for(i)));
  }
  for (int p = 0; p < kProcesses; ++p) {
    const auto folder = dir / fmt::format("p{}", p);
    std::filesystem::create_directories(folder);
    for (int k = 0; k < kPerProcess; ++k) {
      const int i = (750 * p + k) % kCases;
      std::filesystem::create_hard_link(dir / fmt::format("all/c{:05}.shard.json", i),
                                        folder / fmt::format("c{:05}.shard.json", i));
    }
  }
  const auto db = dir / "aero.db";
  std::vector<pid_t> pids;
  // Small batches make the processes interleave their transactions many times.
  for (int p = 0; p < kProcesses; ++p) {
    pids.push_back(spawn_vft({"db", "ingest", "--db", db.string(), "--batch-size", "50",
                              (dir / fmt::format("p{}", p)).string()},
                             dir / fmt::format("p{}.log", p)));
  }
  for (int p = 0; p < kProcesses; ++p) {
    const int status = wait_for(pids[static_cast<std::size_t>(p)]);
    const std::string log = test::read_text(dir / fmt::format("p{}.log", p));
    EXPECT_EQ(status, 0) << log;
    EXPECT_EQ(log.find("locked"), std::string::npos) << log;
    EXPECT_NE(log.find("ingested 1000 shards"), std::string::npos) << log;
  }
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM cases"), kCases);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM runs"), kCases);
  EXPECT_EQ(count(db, "SELECT COUNT(DISTINCT run_key) FROM runs"), kCases);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM runs WHERE is_current = 1"), kCases);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM results"), 5 * kCases);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM aircraft"), 1);
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM configurations"), 1);
  const auto check = run_vft({"db", "check", "--db", db.string()});
  EXPECT_EQ(check.status, 0) << check.output;
}

TEST(DbProcesses, SigkillAtRandomMomentsNeverBreaksTheDatabase) {
  ScratchFolder dir("kill");
  constexpr int kCases = 1500;
  std::filesystem::create_directories(dir / "shards");
  write_hdf5_file(dir / "shards/histories.h5",
                  {{"/coefficient_history", {{"CL", "1", {0.1, 0.2}}, {"Cm", "1", {0.0, 0.01}}}}});
  for (int i = 0; i < kCases; ++i) {
    ResultShard s = make_shard(spec_for(i));
    s.hdf5 = {{"coefficient_history", "histories.h5", "/coefficient_history/CL"}};
    write_result_shard(dir / fmt::format("shards/c{:05}.shard.json", i), s);
  }
  // How long an uninterrupted ingest takes sets the window the kills fall in.
  const auto reference_db = dir / "reference.db";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_vft({"db", "ingest", "--db", reference_db.string(), "--batch-size", "100",
                     (dir / "shards").string()})
                .status,
            0);
  const auto full =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<long> when(0, full.count());
  int killed_midway = 0;
  // 20 trials, and more (up to 60) until 5 of them have hit a running ingest: the kill times are
  // drawn over one measured ingest, and a loaded machine can stretch or shrink the next ones
  // (one CI-like run saw 3 of 20 land midway: the test then failed with every check passing).
  int trial = 0;
  for (; trial < 60 && (trial < 20 || killed_midway < 5); ++trial) {
    const auto db = dir / fmt::format("t{}.db", trial);
    const pid_t pid = spawn_vft(
        {"db", "ingest", "--db", db.string(), "--batch-size", "100", (dir / "shards").string()},
        dir / "kill.log");
    std::this_thread::sleep_for(std::chrono::microseconds(when(rng)));
    ::kill(pid, SIGKILL);
    const int status = wait_for(pid);
    if (!std::filesystem::exists(db)) continue;  // killed before it created the file
    if (status == -SIGKILL) ++killed_midway;
    const auto check = run_vft({"db", "check", "--db", db.string(), "--no-orphans"});
    EXPECT_EQ(check.status, 0) << "trial " << trial << ": " << check.output;
    const std::int64_t partial = count(db, "SELECT COUNT(*) FROM runs");
    EXPECT_EQ(partial % 100, 0) << "a batch is all or nothing";
    const auto rerun = run_vft({"db", "ingest", "--db", db.string(), (dir / "shards").string()});
    ASSERT_EQ(rerun.status, 0) << rerun.output;
    EXPECT_EQ(count(db, "SELECT COUNT(*) FROM runs"), kCases) << "trial " << trial;
    EXPECT_EQ(count(db, "SELECT COUNT(*) FROM results"), 5 * kCases) << "trial " << trial;
    EXPECT_EQ(count(db, "SELECT COUNT(*) FROM hdf5_datasets"), kCases);
    EXPECT_EQ(run_vft({"db", "check", "--db", db.string(), "--no-orphans"}).status, 0);
  }
  // The kill times are random over the ingest's expected duration, which varies with the load
  // of the machine: require 5 trials to have hit a running ingest (seen: 9 to 15 of the first
  // 20, and once 3), so the test cannot pass by killing only finished processes.
  EXPECT_GE(killed_midway, 5) << "kills should land while the ingest runs (" << trial << " trials)";
}

TEST(DbProcesses, CliQueriesExportsAndReportsErrors) {
  ScratchFolder dir("cli");
  for (int a = 0; a <= 8; a += 2) {
    ShardSpec s;
    s.alpha_deg = a;
    s.configuration = "x'; DROP TABLE runs; --";
    write_result_shard(dir / fmt::format("c{}.shard.json", a), make_shard(s));
  }
  const auto db = (dir / "aero.db").string();
  auto r = run_vft({"db", "ingest", "--db", db, dir.path().string()});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("5 new runs (25 results)"), std::string::npos) << r.output;
  r = run_vft({"db", "ingest", "--db", db, dir.path().string()});
  EXPECT_NE(r.output.find("0 new runs (0 results), 5 already present"), std::string::npos);

  r = run_vft({"db", "query", "--db", db, "--configuration", "x'; DROP TABLE runs; --", "--alpha",
               "2:6", "--format", "csv"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 4) << r.output;  // header + 3
  EXPECT_NE(r.output.find("case_key,aircraft,configuration"), std::string::npos);
  r = run_vft({"db", "query", "--db", db, "--alpha", "4", "--format", "json"});
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["alpha_deg"], 4.0);
  EXPECT_EQ(j[0]["Cm"], with_wind_axes(test::manufactured_body(0.6, 4, 0), 4, 0).Cm);
  r = run_vft({"db", "query", "--db", db});
  EXPECT_NE(r.output.find("(5 rows)"), std::string::npos) << r.output;

  r = run_vft({"db", "export", "--db", db, "--format", "daveml", "-o", (dir / "t.dml").string(),
               "--grid-mach", "0.6", "--grid-alpha", "0:2:8", "--grid-beta", "0"});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "t.dml"));
  r = run_vft({"db", "export", "--db", db, "--format", "csv", "-o", (dir / "t.csv").string(),
               "--grid-mach", "0.6", "--grid-alpha", "0:1:8", "--grid-beta", "0"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("vft: error: "), std::string::npos);
  EXPECT_NE(r.output.find("alpha 1 deg"), std::string::npos) << r.output;

  r = run_vft({"db", "check", "--db", db});
  EXPECT_EQ(r.status, 0) << r.output;
  {
    Connection c(db, Connection::Mode::read_write);
    c.exec("PRAGMA foreign_keys = OFF");
    c.exec("DELETE FROM cases WHERE id = 1");
  }
  r = run_vft({"db", "check", "--db", db});
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.output.find("problem: foreign key"), std::string::npos) << r.output;

  r = run_vft({"db", "query", "--db", (dir / "none.db").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no such database"), std::string::npos) << r.output;
  std::ofstream(dir / "broken.shard.json") << "{";
  r = run_vft({"db", "ingest", "--db", db, (dir / "broken.shard.json").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("broken.shard.json:1:"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vft::db
