// The outcome of `vft solve` on a case with a [motion] (a forced oscillation run by sweeps/):
// a JSON summary and the database result shard, with its dynamic derivatives.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/case/case_file.hpp"
#include "sweeps/forced_oscillation.hpp"

namespace vft::cli {

nlohmann::json oscillation_summary_json(const solver::SolverCase& c,
                                        const sweeps::ForcedOscillationResult& r);

// Status ok with the cycle-mean coefficients of the last cycle as the results, the derivatives
// at the motion's reduced frequency and amplitude, and pointers into oscillation.h5;
// convergence.converged says whether the loops became periodic within max_cycles.
void write_oscillation_shard(const std::filesystem::path& path, const solver::SolverCase& c,
                             const sweeps::ForcedOscillationResult& r,
                             const std::string& started_at);

}  // namespace vft::cli
