// The outcome of `vft solve CASE.toml --coupled FILE` (a coupled run of sweeps/): the database
// result shard, kind coupled, with pointers to the full time histories in coupled.h5.
#pragma once

#include <filesystem>
#include <string>

#include "solver/case/case_file.hpp"
#include "sweeps/coupled_run.hpp"

namespace vft::cli {

// Status ok; results: the CFD coefficients at the trimmed start (t = 0, about the cg, body and
// wind axes); convergence: steps, inner iterations, steady start; hdf5: every column of
// /time_history in coupled.h5 (role time_history).
void write_coupled_shard(const std::filesystem::path& path, const solver::SolverCase& c,
                         const sweeps::CoupledRunSpec& spec, const sweeps::CoupledRunResult& r,
                         const std::string& started_at);

}  // namespace vft::cli
