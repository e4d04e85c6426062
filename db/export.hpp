// Gridded export of stored results: the chosen grid (Mach x alpha x beta) is filled from the
// stored points of one configuration, to CSV or to a DAVE-ML (AIAA S-119) file with one
// griddedTable per coefficient and checkData staticShots taken from stored points.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "db/query.hpp"

namespace vft::db {

struct ExportGrid {
  std::vector<double> mach;       // ascending
  std::vector<double> alpha_deg;  // ascending
  std::vector<double> beta_deg;   // ascending
};

// "0.8", "0.6,0.8,0.9" or "start:step:stop" (stop included when on the step); `what` names the
// option in errors (std::invalid_argument).
// Text for an XML attribute or element: & < > " escaped.
std::string xml_escape(const std::string& s);

std::vector<double> parse_grid_axis(const std::string& text, const std::string& what);

struct GriddedData {
  ExportGrid grid;
  std::vector<std::string> coefficients;
  // values[k][(i_mach * n_beta + i_beta) * n_alpha + i_alpha] for coefficient k: the last axis
  // (alpha) changes fastest, as in a DAVE-ML dataTable whose breakpoints are mach, beta, alpha.
  std::vector<std::vector<double>> values;
  std::string description;  // what was selected, for the file headers
};

// Every grid node must have exactly one stored current ok run of the selected configuration
// (within 1e-6 in Mach and degrees): the export never invents values. Throws vft::InputError
// (file = the database, key = the grid axis) naming the first node without a stored point, or
// naming the configurations when the filter selects more than one.
GriddedData gridded_data(Database& db, const QueryFilter& selection, const ExportGrid& grid,
                         const std::vector<std::string>& coefficients);

void write_gridded_csv(const std::filesystem::path& path, const GriddedData& d);

// Axes with a single breakpoint are left out of the tables (their value is fixed by the grid and
// stated in the description). `check_points` staticShots are taken from grid nodes spread over
// the table (all of them when fewer), each output with tolerance `check_tolerance`.
void write_gridded_daveml(const std::filesystem::path& path, const GriddedData& d,
                          std::size_t check_points = 20, double check_tolerance = 1e-9);

}  // namespace vft::db
