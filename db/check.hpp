// `vft db check`: the integrity of a database and of the HDF5 files it points to.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"

namespace vft::db {

struct CheckReport {
  std::vector<std::string> problems;  // each a one-line description; empty: the database is sound
  std::size_t cases = 0, runs = 0, results = 0, hdf5_pointers = 0, hdf5_files_scanned = 0;
  bool ok() const { return problems.empty(); }
};

// Checks: SQLite's integrity_check and foreign_key_check; exactly one current run per case that
// has runs and none for a case without; an ok run has a "total" result, a failed run has none;
// every HDF5 pointer names an existing dataset; and, when `data_folder` is given, every *.h5 file
// under it is pointed to by some run (else it is an orphan); solver checkpoints (checkpoint.h5,
// restart state, not data) are not searched.
CheckReport check_database(Database& db, const std::optional<std::filesystem::path>& data_folder);

}  // namespace vft::db
