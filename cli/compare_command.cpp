// `vft compare COUPLED_DIR --spec COUPLED.toml [-o DIR]`: a coupled run (its coupled.csv) against
// the fast simulation of the same maneuver (sweeps/coupled_compare.hpp): compare.csv with the
// differences in alpha, beta, p, q, r and nz at the coupled instants, compare.json with their
// largest and RMS values and the short period identified from each history (the same
// equation-error estimate on both: frequency and damping ratio), and compare.png
// (scripts/coupled-compare-plot, Debian's matplotlib).
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "campaigns/shell_quote.hpp"
#include "cli/commands.hpp"
#include "cli/coupled_aero_model.hpp"
#include "sweeps/coupled_compare.hpp"
#include "sweeps/coupled_run_file.hpp"
#include "trim/short_period_identification.hpp"

namespace vft::cli {
namespace {

struct CompareOptions {
  std::string coupled;  // coupled.csv, or the folder that holds it
  std::string spec;     // the coupled-run file
  std::string out_dir;  // default: next to coupled.csv
  bool no_plot = false;
  double identify_from_s = 0;    // the short-period identification's window
  double identify_to_s = 1e300;  // (default: the whole history)
};

// The short period of one history by the equation-error method (trim/short_period_
// identification.hpp), printed; a history that does not determine it (no elevator motion: a
// roll, a rudder doublet) prints why and gives nothing.
std::optional<trim::ShortPeriodIdentification> short_period_of(const flightsim::TimeHistory& h,
                                                               const char* which,
                                                               const CompareOptions& o) {
  try {
    const auto r =
        trim::identify_short_period(h.column("time_s"), h.column("alpha_rad"), h.column("q_rad_s"),
                                    h.column("elevator_rad"), o.identify_from_s, o.identify_to_s);
    std::cout << fmt::format("  {:8s} {}\n", which, r.describe());
    return r;
  } catch (const std::invalid_argument& e) {
    std::cout << fmt::format("  {:8s} not identified: {}\n", which, e.what());
    return std::nullopt;
  }
}

nlohmann::json short_period_json(const std::optional<trim::ShortPeriodIdentification>& r) {
  if (!r) return nullptr;
  return {{"natural_frequency_rad_s", r->natural_frequency_rad_s},
          {"damping_ratio", r->damping_ratio},
          {"oscillatory", r->oscillatory},
          {"z_alpha", r->z_alpha},
          {"z_q", r->z_q},
          {"z_delta", r->z_delta},
          {"m_alpha", r->m_alpha},
          {"m_q", r->m_q},
          {"m_delta", r->m_delta},
          {"alpha_relative_rms", r->alpha_relative_rms},
          {"q_relative_rms", r->q_relative_rms},
          {"samples", r->samples}};
}

void run_compare(const CompareOptions& o) {
  std::filesystem::path csv = o.coupled;
  if (std::filesystem::is_directory(csv)) csv /= "coupled.csv";
  const auto coupled = sweeps::read_history_csv(csv);
  auto spec = sweeps::read_coupled_run_file(o.spec);
  load_coupled_aero_model(spec);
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
  std::cout << "short period (equation error, alpha, q and elevator):\n";
  const auto sp_coupled = short_period_of(coupled, "coupled", o);
  const auto sp_fast = short_period_of(fast, "fast", o);
  nlohmann::json sp = {{"coupled", short_period_json(sp_coupled)},
                       {"fast", short_period_json(sp_fast)}};
  if (sp_coupled && sp_fast) {
    const double df = sp_coupled->natural_frequency_rad_s / sp_fast->natural_frequency_rad_s - 1.0;
    const double dz = sp_coupled->damping_ratio / sp_fast->damping_ratio - 1.0;
    sp["frequency_difference"] = df;
    sp["damping_ratio_difference"] = dz;
    std::cout << fmt::format(
        "  coupled against fast: frequency {:+.2f} %, damping ratio {:+.2f} %\n", 100 * df,
        100 * dz);
  }
  summary["short_period"] = sp;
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
  cmd->add_option("--identify-from-s", opt->identify_from_s,
                  "start of the short-period identification's window (default 0)");
  cmd->add_option("--identify-to-s", opt->identify_to_s,
                  "end of the short-period identification's window (default: the end)");
  cmd->callback([opt] { run_compare(*opt); });
}

}  // namespace vft::cli
