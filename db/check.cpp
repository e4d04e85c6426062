#include "db/check.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

#include "db/hdf5_store.hpp"

namespace vft::db {

namespace fs = std::filesystem;

namespace {

std::size_t count(Connection& c, const char* sql) {
  auto s = c.prepare(sql);
  s.step();
  return static_cast<std::size_t>(s.column_int(0));
}

// Each row of `sql` is a problem; `describe` turns the current row into its line.
template <class Describe>
void collect(Connection& c, const char* sql, std::vector<std::string>& out, Describe describe) {
  auto s = c.prepare(sql);
  while (s.step()) out.push_back(describe(s));
}

}  // namespace

CheckReport check_database(Database& db, const std::optional<fs::path>& data_folder) {
  CheckReport rep;
  Connection& c = db.connection();
  collect(c, "PRAGMA integrity_check", rep.problems,
          [](Statement& s) { return "integrity: " + s.column_text(0); });
  if (rep.problems.size() == 1 && rep.problems[0] == "integrity: ok") rep.problems.clear();
  collect(c, "PRAGMA foreign_key_check", rep.problems, [](Statement& s) {
    return fmt::format("foreign key: table {} row {} refers to a missing row of {}",
                       s.column_text(0), s.column_int(1), s.column_text(2));
  });
  collect(c,
          "SELECT c.case_key, COUNT(r.id), SUM(r.is_current) FROM cases c "
          "LEFT JOIN runs r ON r.case_id = c.id GROUP BY c.id "
          "HAVING COUNT(r.id) = 0 OR SUM(r.is_current) <> 1",
          rep.problems, [](Statement& s) {
            return s.column_int(1) == 0
                       ? fmt::format("case {}: no run", s.column_text(0))
                       : fmt::format("case {}: {} current runs (expected exactly one)",
                                     s.column_text(0), s.column_int(2));
          });
  collect(c,
          "SELECT r.id, r.status FROM runs r WHERE (r.status = 'ok') <> EXISTS "
          "(SELECT 1 FROM results x WHERE x.run_id = r.id AND x.component = 'total')",
          rep.problems, [](Statement& s) {
            return s.column_text(1) == "ok"
                       ? fmt::format("run {}: status ok but no total result", s.column_int(0))
                       : fmt::format("run {}: status failed but has results", s.column_int(0));
          });

  // HDF5 pointers, each file opened once per dataset check.
  std::set<fs::path> referenced;
  {
    auto s = c.prepare("SELECT run_id, file, dataset FROM hdf5_datasets ORDER BY file");
    while (s.step()) {
      ++rep.hdf5_pointers;
      const fs::path file = (db.folder() / s.column_text(1)).lexically_normal();
      referenced.insert(file);
      if (!fs::exists(file)) {
        rep.problems.push_back(
            fmt::format("run {}: HDF5 file {} is missing", s.column_int(0), file.string()));
      } else if (!hdf5_dataset_exists(file, s.column_text(2))) {
        rep.problems.push_back(fmt::format("run {}: HDF5 file {} has no dataset {}",
                                           s.column_int(0), file.string(), s.column_text(2)));
      }
    }
  }
  if (data_folder) {
    if (!fs::is_directory(*data_folder)) {
      rep.problems.push_back(fmt::format("data folder {} does not exist", data_folder->string()));
    } else {
      for (const auto& e : fs::recursive_directory_iterator(*data_folder)) {
        if (!e.is_regular_file() || e.path().extension() != ".h5") continue;
        // The solver's restart state (solver/output/checkpoint.hpp) is not database data: a
        // campaign keeps one per case in its work directory to warm-start neighbours.
        if (e.path().filename() == "checkpoint.h5") continue;
        ++rep.hdf5_files_scanned;
        const fs::path p = fs::absolute(e.path()).lexically_normal();
        if (referenced.count(p) == 0) {
          rep.problems.push_back(
              fmt::format("orphan HDF5 file {}: no run points to it", p.string()));
        }
      }
    }
  }
  rep.cases = count(c, "SELECT COUNT(*) FROM cases");
  rep.runs = count(c, "SELECT COUNT(*) FROM runs");
  rep.results = count(c, "SELECT COUNT(*) FROM results");
  return rep;
}

}  // namespace vft::db
