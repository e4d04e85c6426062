// Sub-commands of the `vft` executable. Each registers its options on the CLI11 app and runs
// through a callback; errors propagate as exceptions to main(), which prints one line.
#pragma once

#include <CLI/CLI.hpp>

namespace vft::cli {

// Thrown by a command that has already told the user what happened (or whose rank is not the one
// that reports): main() exits with `status` and prints nothing more.
struct CommandExit {
  int status = 1;
};

void register_aircraft_commands(CLI::App& app);
void register_sim_command(CLI::App& app);
void register_trim_command(CLI::App& app);
void register_linearize_command(CLI::App& app);
void register_solve_command(CLI::App& app);      // cli/solve_command.cpp
void register_mesh_command(CLI::App& app);       // cli/mesh_command.cpp
void register_db_commands(CLI::App& app);        // cli/db_command.cpp
void register_campaign_commands(CLI::App& app);  // cli/campaign_command.cpp

void register_surrogate_commands(CLI::App& app);  // cli/surrogate_command.cpp
void register_screen_command(CLI::App& app);      // cli/screen_command.cpp
void register_compare_command(CLI::App& app);     // cli/compare_command.cpp
void register_report_command(CLI::App& app);      // cli/report_command.cpp

}  // namespace vft::cli
