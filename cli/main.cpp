// vft: the command-line entry point. Errors the user can fix are printed as one line
// ("vft: error: FILE:LINE:COL: key 'K': what was expected") with exit status 2; internal errors
// exit with 1.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "vft - virtual flight test: CFD aero database, surrogate models and 6-DoF screening of "
      "aircraft/store configurations"};
  app.name("vft");
  app.require_subcommand(1);
  app.set_version_flag("--version",
                       fmt::format("vft {} ({})", vft::version(), vft::git_describe()));
  vft::cli::register_aircraft_commands(app);
  vft::cli::register_sim_command(app);
  vft::cli::register_trim_command(app);
  vft::cli::register_linearize_command(app);
  vft::cli::register_solve_command(app);
  vft::cli::register_mesh_command(app);
  vft::cli::register_db_commands(app);
  vft::cli::register_campaign_commands(app);
  vft::cli::register_surrogate_commands(app);
  vft::cli::register_screen_command(app);
  vft::cli::register_compare_command(app);
  vft::cli::register_report_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const vft::cli::CommandExit& e) {
    return e.status;
  } catch (const vft::InputError& e) {
    std::cerr << "vft: error: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "vft: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vft: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
