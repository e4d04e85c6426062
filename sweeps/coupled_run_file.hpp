#pragma once
// The coupled-run file (TOML; docs/coupled.md "The coupled-run file"): which flight, maneuver,
// FLCS and models, and how the coupling runs. `vft solve CASE.toml --coupled FILE` reads it;
// `vft campaign run-task` writes one per coupled case. Unknown keys are errors naming file and
// line.
#include <filesystem>

#include "sweeps/coupled_run.hpp"

namespace vft::sweeps {

CoupledRunSpec read_coupled_run_file(const std::filesystem::path& path);

}  // namespace vft::sweeps
