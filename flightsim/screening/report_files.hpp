// The screening report's machine-readable files (docs/screening.md "Output"):
//   summary.csv     one row per loadout and condition: risk, worst criterion and margin, flag
//   criteria.csv    one row per criterion evaluated (loadout, condition, maneuver, margin, risk)
//   departure.csv   Cn_beta_dyn and LCDP against alpha per loadout and condition
//   screening.json  all of it, with mass properties, trims, modes, flying qualities, flags
// Increments obtained by superposition are marked "estimated" in every file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "flightsim/screening/screening_result.hpp"
#include "flightsim/screening/screening_spec.hpp"

namespace vft::flightsim::screening {

// A maneuver of a task, for strip charts.
struct WorstManeuver {
  std::size_t task = 0;      // index into ScreeningResults::conditions
  std::size_t maneuver = 0;  // index into the spec's maneuvers
  double risk = 0;
  std::string history_file;  // relative to the output folder, once written
};

// The n maneuvers of highest risk over all tasks (ties: by task, then maneuver order).
std::vector<WorstManeuver> worst_maneuvers(const ScreeningResults& results, std::size_t n);

void write_summary_csv(const std::filesystem::path& path, const ScreeningSpec& spec,
                       const ScreeningResults& results);
void write_criteria_csv(const std::filesystem::path& path, const ScreeningSpec& spec,
                        const ScreeningResults& results);
void write_departure_csv(const std::filesystem::path& path, const ScreeningSpec& spec,
                         const ScreeningResults& results);
void write_json(const std::filesystem::path& path, const ScreeningSpec& spec,
                const ScreeningResults& results, const std::vector<WorstManeuver>& worst);

// Writes `text` to `path` under a temporary name and renames it (std::runtime_error on failure).
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace vft::flightsim::screening
