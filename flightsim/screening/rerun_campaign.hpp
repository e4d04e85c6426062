// The rerun campaign: a campaign file (campaigns/, docs/campaigns.md) with one `coupled` sweep
// per flagged loadout, condition and maneuver that flagged it, started from the screening's trim
// (alpha, throttle) at that Mach number and altitude. A flag raised by a departure criterion
// reruns the maneuvers whose alpha range reached the alpha of the lowest value; a flag with no
// maneuver of its own above the threshold (top-N) reruns the condition's worst maneuver.
// Conditions without a trim cannot be rerun and are listed in the file's comments.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "flightsim/screening/screening_result.hpp"
#include "flightsim/screening/screening_spec.hpp"

namespace vft::flightsim::screening {

struct RerunCase {
  std::size_t task = 0;
  std::vector<std::size_t> maneuvers;  // indices into the spec's maneuvers
};

std::vector<RerunCase> rerun_cases(const ScreeningSpec& spec, const ScreeningResults& results);

// The coupled sweeps the campaign gets: one per flagged condition and maneuver (the same maneuver
// twice under two labels once), the `[rerun] max_cases` highest risks only when that is set.
struct RerunSweep {
  std::size_t task = 0;      // index into results.conditions
  std::size_t maneuver = 0;  // index into the spec's maneuvers
};
std::vector<RerunSweep> rerun_sweeps(const ScreeningSpec& spec, const ScreeningResults& results);

// With `[rerun] mesh_level`: the mesh each configuration of the campaign flies on, to be made by
// `vft mesh AIRCRAFT --stores ... --level L -o file` (a .su2 beside the .msh it writes), in the
// folder rerun_meshes/ beside `work_dir`. Empty without mesh_level.
struct RerunMesh {
  std::string configuration;        // the loadout's name
  std::vector<std::string> stores;  // STATION=STORE@FUEL, empty for the clean aircraft
  std::filesystem::path file;       // the .su2 the campaign names
};
std::vector<RerunMesh> rerun_meshes(const ScreeningSpec& spec, const ScreeningResults& results,
                                    const std::filesystem::path& work_dir);

// The campaign file's text; `work_dir` is where the campaign keeps its run state. Requires
// spec.rerun.mesh_file or mesh_level (std::invalid_argument otherwise).
std::string rerun_campaign_text(const ScreeningSpec& spec, const ScreeningResults& results,
                                const std::filesystem::path& work_dir);

}  // namespace vft::flightsim::screening
