#pragma once
// A coupled run against the fast simulation of the same maneuver (`vft compare`): the fast
// simulator (flightsim, the coupled run's own fast model, FLCS, trim and maneuver) flies the
// coupled run's spec, and the two histories are compared at the coupled run's instants (the
// fast one interpolated linearly) in alpha, beta, the body rates and the load factor.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "flightsim/simulation/time_history.hpp"
#include "sweeps/coupled_run.hpp"

namespace vft::sweeps {

struct CompareStatistic {
  double max_abs = 0;  // largest |coupled - fast|
  double rms = 0;
};

struct CoupledComparison {
  std::vector<std::string> quantities;  // alpha_rad, beta_rad, p_rad_s, q_rad_s, r_rad_s, nz_g
  std::vector<double> time_s;
  // quantity -> values at time_s
  std::map<std::string, std::vector<double>> coupled, fast;
  std::map<std::string, CompareStatistic> statistics;  // of coupled - fast
};

// Reads a CSV time history with a header line (coupled.csv, or `vft sim`'s output): InputError
// naming the file and line for a malformed one.
flightsim::TimeHistory read_history_csv(const std::filesystem::path& path);

// The fast simulation of the coupled run's spec (trimmed at its Mach and altitude, its maneuver
// for its duration).
flightsim::TimeHistory fast_simulation(const CoupledRunSpec& spec);

// InputError when `coupled` lacks a compared column.
CoupledComparison compare_histories(const flightsim::TimeHistory& coupled,
                                    const flightsim::TimeHistory& fast);

// compare.csv: time_s, then per quantity its coupled, fast and difference columns.
void write_comparison_csv(const CoupledComparison& c, const std::filesystem::path& path);

}  // namespace vft::sweeps
