// The loadout matrix file (TOML, docs/screening.md): which loadouts of which aircraft to screen,
// at which flight conditions, with which maneuvers, aerodynamics, store increments, limits,
// flags and rerun-campaign settings. Every bad input is one vft::InputError naming file, line
// and key and what was expected; unknown keys are errors.
#pragma once

#include <filesystem>
#include <string_view>

#include "flightsim/screening/screening_spec.hpp"

namespace vft::flightsim::screening {

ScreeningSpec read_loadout_matrix_file(const std::filesystem::path& path);
// The same from text; relative paths resolve against `base_dir`.
ScreeningSpec read_loadout_matrix(std::string_view text, const std::string& source_name,
                                  const std::filesystem::path& base_dir);

}  // namespace vft::flightsim::screening
