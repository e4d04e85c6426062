// Small loadout matrix files for the screening tests: the example fighter's aircraft file, the
// Stevens & Lewis tables, one condition and short maneuvers, so that a screening takes well
// under a second.
#pragma once

#include <filesystem>
#include <string>

#include "flightsim/screening/loadout_matrix_file.hpp"

namespace vft::flightsim::screening::testing {

inline std::filesystem::path source_dir() { return VFT_SOURCE_DIR; }

inline std::string aircraft_path() {
  return (source_dir() / "examples/aircraft/generic_fighter.toml").string();
}

// The centreline tank made laterally unstable: its increment takes 0.012 per degree off Cn_beta
// between alpha 10 and 30 deg, more than the clean F-16's Cn_beta_dyn there (0.0074 to 0.0125 per
// degree, derived_departure_parameters.csv), so Cn_beta_dyn turns negative inside the alpha
// range that the wind-up turn sweeps (trim alpha to the FLCS limiter, about 28 deg).
inline const char* kUnstableIncrement = R"toml(
[[increments]]
stores = ["5=tank_300gal"]
source = "test: built to be laterally unstable"
alpha_deg = [0.0, 8.0, 10.0, 30.0, 32.0]
dCn_beta_per_deg = [0.0, 0.0, -0.012, -0.012, 0.0]
)toml";

// `loadouts` is the [loadouts] table's body; `extra` is appended (increments, flags ...).
inline std::string matrix_text(
    const std::string& loadouts, const std::string& extra = "",
    const std::string& conditions = "mach = [0.5]\naltitude_m = [3000.0]\n") {
  return "[screening]\nname = \"test\"\naircraft = \"" + aircraft_path() + "\"\n\n[loadouts]\n" +
         loadouts + "\n[conditions]\n" + conditions + R"toml(
[[maneuvers]]
name = "pitch_doublet"
parameters = { pulse_s = 0.5 }
duration_s = 3.0

[[maneuvers]]
name = "roll_360"
duration_s = 5.0

[[maneuvers]]
name = "wind_up_turn"
parameters = { ramp_s = 3.0 }
duration_s = 6.0

[departure]
alpha_step_deg = 5.0
)toml" + extra;
}

inline ScreeningSpec parse(const std::string& text) {
  return read_loadout_matrix(text, "test.toml", std::filesystem::temp_directory_path());
}

}  // namespace vft::flightsim::screening::testing
