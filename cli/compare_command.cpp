// `vft compare COUPLED_DIR --spec COUPLED.toml [-o DIR]`: a coupled run (its coupled.csv) against
// the fast simulation of the same maneuver (sweeps/coupled_compare.hpp): compare.csv with the
// differences in alpha, beta, p, q, r and nz at the coupled instants, compare.json with their
// largest and RMS values, and compare.png (scripts/coupled-compare-plot, Debian's matplotlib).
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "campaigns/shell_quote.hpp"
#include "cli/commands.hpp"
#include "sweeps/coupled_compare.hpp"
#include "sweeps/coupled_run_file.hpp"

namespace vft::cli {
namespace {

struct CompareOptions {
  std::string coupled;  // coupled.csv, or the folder that holds it
  std::string spec;     // the coupled-run file
  std::string out_dir;  // default: next to coupled.csv
  bool no_plot = false;
};

void run_compare(const CompareOptions& o) {
  std::filesystem::path csv = o.coupled;
  if (std::filesystem::is_directory(csv)) csv /= "coupled.csv";
  const auto coupled = sweeps::read_history_csv(csv);
  const auto spec = sweeps::read_coupled_run_file(o.spec);
  const auto fast = sweeps::fast_simulation(spec);
  const auto c = sweeps::compare_histories(coupled, fast);
  const std::filesystem::path dir =
      o.out_dir.empty() ? csv.parent_path() : std::filesystem::path(o.out_dir);
  std::filesystem::create_directories(dir);
  sweeps::write_comparison_csv(c, dir / "compare.csv");
  nlohmann::json summary = nlohmann::json::object();
  std::cout << fmt::format("coupled {} vs fast simulation of {} ({} instants):\n", csv.string(),
                           spec.maneuver, c.time_s.size());
  for (const auto& q : c.quantities) {
    const auto& s = c.statistics.at(q);
    summary[q] = {{"max_abs_difference", s.max_abs}, {"rms_difference", s.rms}};
    std::cout << fmt::format("  {:10s} max |difference| {:.4g}  RMS {:.4g}\n", q, s.max_abs, s.rms);
  }
  {
    std::ofstream out(dir / "compare.json");
    out << summary.dump(2) << '\n';
  }
  std::cout << "differences: " << (dir / "compare.csv").string() << '\n';
  if (o.no_plot) return;
  const auto script = std::filesystem::path(VFT_SOURCE_DIR) / "scripts" / "coupled-compare-plot";
  const std::string command =
      fmt::format("/usr/bin/python3 {} {} {}", campaigns::shell_quote(script.string()),
                  campaigns::shell_quote((dir / "compare.csv").string()),
                  campaigns::shell_quote((dir / "compare.png").string()));
  // The command runs on this thread only (no other thread reads the environment meanwhile).
  if (std::system(command.c_str()) != 0) {  // NOLINT(concurrency-mt-unsafe)
    throw std::runtime_error(
        "the plot failed (scripts/coupled-compare-plot needs /usr/bin/python3 with Debian's "
        "python3-matplotlib; --no-plot skips it)");
  }
  std::cout << "plot: " << (dir / "compare.png").string() << '\n';
}

}  // namespace

void register_compare_command(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Overlay a coupled run and the fast simulation of the same maneuver");
  cmd->add_option("coupled", opt->coupled, "coupled.csv of a coupled run, or its folder")
      ->required();
  cmd->add_option("--spec", opt->spec, "the run's coupled-run file (docs/coupled.md)")->required();
  cmd->add_option("-o,--out", opt->out_dir, "output folder (default: the coupled run's)");
  cmd->add_flag("--no-plot", opt->no_plot, "write the CSV and JSON only");
  cmd->callback([opt] { run_compare(*opt); });
}

}  // namespace vft::cli
