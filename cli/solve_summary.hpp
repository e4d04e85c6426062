// The machine-readable outcome of `vft solve`: a JSON summary, and the database result shard.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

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

// How an unsteady run (forced oscillation, maneuver replay, coupled run) differs from the static
// case of its file: its kind, its motion and, where it starts elsewhere than the file's flow,
// the condition it starts at (the replay's first sample, the coupled run's trim).
struct UnsteadyCase {
  db::CaseKind kind = db::CaseKind::forced_oscillation;
  nlohmann::json motion;
  std::optional<double> mach;
  std::optional<double> alpha_deg;
  std::optional<double> beta_deg;
};
// The shard every unsteady run fills in: the case of c's file changed as `u` says, keyed; the run
// ok from started_at to now, with its wall time, ranks and provenance; results with c's reference
// geometry, the moment reference in body axes as every result states it. The coefficients, the
// convergence, derivatives and HDF5 pointers are the caller's.
db::ResultShard unsteady_shard(const solver::SolverCase& c, const UnsteadyCase& u,
                               const std::string& started_at, double wall_s, int ranks);
// `file` relative to the folder of the shard at `shard`, as a shard's HDF5 pointers are written.
std::filesystem::path relative_to_shard(const std::filesystem::path& file,
                                        const std::filesystem::path& shard);
void write_solve_shard(const std::filesystem::path& path, const solver::SolverCase& c,
                       const solver::CaseRunResult& r);

}  // namespace vft::cli
