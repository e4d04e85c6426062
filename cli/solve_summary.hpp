// The machine-readable outcome of `vft solve`: a JSON summary, and the database result shard.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "db/result_shard.hpp"
#include "solver/case/case_file.hpp"
#include "solver/steady/run_case.hpp"

namespace vft::cli {

nlohmann::json solve_summary_json(const solver::SolverCase& c, const solver::CaseRunResult& r);
// The case part of the shard (and its key) for a case file; also used for failed runs.
db::ShardCase solve_shard_case(const solver::SolverCase& c, std::int64_t node_count);
// A shard of status failed (the run diverged): the case, the run and the reason, no results.
void write_failed_solve_shard(const std::filesystem::path& path,
                              const std::filesystem::path& case_file, const std::string& reason);
// Where and by what the run was made: host name, vft version, git sha.
void fill_run_provenance(db::ShardRun& run);
void write_solve_shard(const std::filesystem::path& path, const solver::SolverCase& c,
                       const solver::CaseRunResult& r);

}  // namespace vft::cli
