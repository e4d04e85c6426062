// `vft screen LOADOUTS.toml -o DIR`: desktop screening of store loadouts (docs/screening.md).
// Every loadout at every flight condition on all cores, flags by risk threshold or top-N, the
// report (CSV, JSON, HTML with plots from scripts/screening-report) and the rerun campaign of
// coupled CFD cases for what was flagged.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "campaigns/campaign_file.hpp"
#include "campaigns/shell_quote.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "flightsim/f16_models.hpp"
#include "flightsim/screening/loadout_matrix_file.hpp"
#include "flightsim/screening/report_files.hpp"
#include "flightsim/screening/rerun_campaign.hpp"
#include "flightsim/screening/screening_runner.hpp"
#include "surrogate/model_file.hpp"
#include "surrogate/store_increments.hpp"

namespace vft::cli {

namespace {

namespace fs = std::filesystem;
namespace scr = flightsim::screening;

// Whether the rerun campaign of a `[rerun] mesh_file` reads as a campaign (its mesh exists, so it
// can be read here); if not, *note says why. Per-loadout meshes are checked by `vft campaign
// plan` once rerun_meshes.sh has made them.
bool rerun_campaign_reads(const std::string& text, const fs::path& out, std::string* note) {
  try {
    (void)vft::campaigns::read_campaign_string(text, "rerun_campaign.toml", out);
    return true;
  } catch (const InputError& e) {
    *note = std::string("no rerun campaign: ") + e.what();
    return false;
  }
}

struct ScreenOptions {
  std::string file;
  std::string out = "screening-output";
  unsigned jobs = 0;
  std::size_t strip_charts = 4;
  std::size_t max_loadouts = 0;  // 0: all
  bool no_html = false;
};

// Store increments from a surrogate model file's store increments (`vft surrogate fit
// --store-increments`): the exact configuration when it was fitted ("measured"), else the sum of
// the single-store increments ("estimated"). Built here because flightsim never reads surrogate
// files; handed in through flightsim's StoreIncrementSource.
class SurrogateIncrementSource final : public scr::StoreIncrementSource {
 public:
  SurrogateIncrementSource(std::shared_ptr<const surrogate::SurrogateAeroModel> model,
                           std::string file)
      : model_(std::move(model)), file_(std::move(file)) {}
  std::string description() const override { return file_; }
  scr::SourcedIncrement loadout_increment(const Loadout& loadout) const override {
    std::vector<std::string> keys;
    for (const StoreLoad& s : loadout.stores)
      keys.push_back(surrogate::store_key(s.station, s.store));
    auto inc = std::make_shared<const surrogate::LoadoutIncrementModel>(model_, keys);
    scr::SourcedIncrement out;
    out.basis = std::string(surrogate::to_string(inc->selection().basis));
    out.missing = inc->selection().missing;
    out.description = "surrogate " + inc->describe();
    if (!inc->selection().parts.empty()) out.increment = inc;
    return out;
  }

 private:
  std::shared_ptr<const surrogate::SurrogateAeroModel> model_;
  std::string file_;
};

bool same_reference(const ReferenceGeometry& a, const ReferenceGeometry& b) {
  const auto close = [](double x, double y) {
    return std::abs(x - y) <= 1e-6 * std::max({1.0, std::abs(x), std::abs(y)});
  };
  return close(a.area_m2, b.area_m2) && close(a.span_m, b.span_m) && close(a.chord_m, b.chord_m) &&
         (a.moment_reference_m - b.moment_reference_m).norm() <= 1e-6;
}

scr::ScreeningModels load_models(const scr::ScreeningSpec& spec) {
  scr::ScreeningModels m;
  if (spec.surrogate_file) {
    // Either family of model file (B-spline or Gaussian process), as a core AeroModel.
    m.clean_aero = surrogate::read_aero_model_file(*spec.surrogate_file);
    m.engine = flightsim::make_f16_engine(spec.engine);
  } else {
    m = scr::table_models(spec);
  }
  if (spec.increments_file) {
    const std::string file = spec.increments_file->string();
    auto model = std::make_shared<const surrogate::SurrogateAeroModel>(
        surrogate::read_model_file(*spec.increments_file));
    if (model->store_increments().empty()) {
      throw InputError({file, std::nullopt, std::nullopt, "store_increments"},
                       "the model holds no store increments (fit it with `vft surrogate fit "
                       "--store-increments`)");
    }
    // The increments are coefficients about the surrogate's reference; they add to the clean
    // model's only when both use the same one.
    if (!same_reference(model->reference(), m.clean_aero->reference())) {
      throw InputError({file, std::nullopt, std::nullopt, "reference"},
                       fmt::format("the increments' reference geometry (S {:g} m2, b {:g} m, c "
                                   "{:g} m) differs from the clean model's ({})",
                                   model->reference().area_m2, model->reference().span_m,
                                   model->reference().chord_m, m.clean_aero->name()));
    }
    m.increments = std::make_shared<const SurrogateIncrementSource>(model, file);
  }
  return m;
}

// The meshes of a rerun campaign with [rerun] mesh_level: one `vft mesh --stores` line each, by
// the vft that screened, skipping a mesh already made (the mesher is deterministic: the same
// stores give the same mesh), so the script can be run again after an interruption.
void write_rerun_mesh_script(const fs::path& path, const scr::ScreeningSpec& spec,
                             const std::vector<scr::RerunMesh>& meshes) {
  using campaigns::shell_quote;
  const std::string vft = shell_quote(fs::read_symlink("/proc/self/exe").string());
  std::string s = fmt::format(
      "#!/usr/bin/env bash\n# The meshes of rerun_campaign.toml, written by `vft screen` from {}.\n"
      "set -euo pipefail\n",
      spec.source.string());
  for (const auto& m : meshes) {
    fs::path msh = m.file;
    msh.replace_extension(".msh");
    const std::string what =
        m.stores.empty() ? "--config clean"
                         : "--stores " + shell_quote(fmt::format("{}", fmt::join(m.stores, ",")));
    s += fmt::format(
        "# {}\nif [[ ! -f {} ]]; then\n  {} mesh {} {} --level {} --no-picture -o {}\nfi\n",
        m.configuration, shell_quote(m.file.string()), vft,
        shell_quote(spec.aircraft_file.string()), what, spec.rerun.mesh_level,
        shell_quote(msh.string()));
  }
  scr::write_text_file(path, s);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

void run_screen(const ScreenOptions& o) {
  scr::ScreeningSpec spec = scr::read_loadout_matrix_file(o.file);
  if (o.max_loadouts > 0 && spec.loadouts.size() > o.max_loadouts) {
    std::cout << fmt::format("screening the first {} of {} loadouts (--max-loadouts)\n",
                             o.max_loadouts, spec.loadouts.size());
    spec.loadouts.resize(o.max_loadouts);
  }
  const scr::ScreeningModels models = load_models(spec);
  const fs::path out = fs::absolute(o.out).lexically_normal();
  fs::create_directories(out / "histories");
  const auto tasks = static_cast<std::int64_t>(spec.loadouts.size() * spec.conditions.size());
  std::cout << fmt::format(
      "screening '{}': {} loadouts x {} conditions x {} maneuvers, aero {}, store increments {}\n",
      spec.name, spec.loadouts.size(), spec.conditions.size(), spec.maneuvers.size(),
      spec.surrogate_file ? spec.surrogate_file->string() : spec.aero_model,
      models.increments ? models.increments->description() : "from the loadout matrix file");

  scr::ScreeningResults results;
  {
    Progress progress("screening", tasks, std::cerr);
    std::int64_t shown = 0;
    scr::RunnerOptions ro;
    ro.threads = o.jobs;
    ro.progress = [&](std::int64_t done, std::int64_t) {
      if (done > shown) progress.advance(done - shown);
      shown = done;
    };
    results = scr::run_screening(spec, models, ro);
    progress.finish();
  }
  scr::apply_flags(spec.flags, results);

  std::vector<scr::WorstManeuver> worst = scr::worst_maneuvers(results, o.strip_charts);
  for (std::size_t k = 0; k < worst.size(); ++k) {
    const auto& r = results.conditions[worst[k].task];
    if (!r.trimmed) continue;
    const std::string name = fmt::format("histories/worst_{}.csv", k + 1);
    scr::fly_maneuver(spec, models, r.loadout, r.condition, worst[k].maneuver)
        .write_csv(out / name);
    worst[k].history_file = name;
  }
  scr::write_summary_csv(out / "summary.csv", spec, results);
  scr::write_criteria_csv(out / "criteria.csv", spec, results);
  scr::write_departure_csv(out / "departure.csv", spec, results);
  scr::write_json(out / "screening.json", spec, results, worst);

  std::size_t flagged = 0;
  for (const auto& r : results.conditions) flagged += r.flagged ? 1 : 0;
  const auto cases = scr::rerun_cases(spec, results);
  std::string campaign_note;
  std::error_code stale;  // an earlier run's campaign in this folder is not this run's
  fs::remove(out / "rerun_campaign.toml", stale);
  fs::remove(out / "rerun_meshes.sh", stale);
  if (cases.empty()) {
    campaign_note = "no rerun campaign: nothing flagged that can be rerun";
  } else if (spec.rerun.mesh_file.empty() && spec.rerun.mesh_level.empty()) {
    campaign_note = "no rerun campaign: the file has no [rerun] mesh_file or mesh_level";
  } else if (const std::string text =
                 scr::rerun_campaign_text(spec, results, out / "rerun.campaign");
             // One mesh for every configuration and flagged loadouts of different shapes: the
             // reader's error (both shapes, the mesh) is the note, and no campaign is written.
             spec.rerun.mesh_file.empty() || rerun_campaign_reads(text, out, &campaign_note)) {
    scr::write_text_file(out / "rerun_campaign.toml", text);
    campaign_note = fmt::format("rerun campaign: {} (check it with `vft campaign plan`)",
                                (out / "rerun_campaign.toml").string());
    const auto meshes = scr::rerun_meshes(spec, results, out / "rerun.campaign");
    if (!meshes.empty()) {
      write_rerun_mesh_script(out / "rerun_meshes.sh", spec, meshes);
      campaign_note += fmt::format("; its {} mesh(es) first: bash {}", meshes.size(),
                                   (out / "rerun_meshes.sh").string());
    }
  }

  std::cout << fmt::format("{} of {} loadout/condition results flagged\n", flagged, tasks);
  std::size_t shown = 0;
  for (const auto& r : results.conditions) {
    if (!r.flagged || shown >= 20) continue;
    ++shown;
    const auto& w = r.criteria[r.worst];
    std::cout << fmt::format(
        "  FLAG {} at M {:g} h {:g} m: risk {:.2f}, {}{} margin {:.4g} {}{}\n",
        spec.loadouts[r.loadout].loadout.name, r.mach, r.altitude_m, r.risk, w.name,
        w.maneuver.empty() ? "" : " (" + w.maneuver + ")", w.margin, w.unit,
        results.loadouts[r.loadout].increment_basis == "estimated" ? " [increments estimated]"
                                                                   : "");
  }
  std::cout << campaign_note << "\n";

  if (!o.no_html) {
    // Debian's python3 has python3-matplotlib (scripts/install-deps); VFT_PYTHON overrides it.
    // Single-threaded here: the screening's threads have ended.
    const char* env_python = std::getenv("VFT_PYTHON");  // NOLINT(concurrency-mt-unsafe)
    const std::string python = env_python && *env_python ? env_python : "/usr/bin/python3";
    const std::string cmd = fmt::format(
        "{} {} {} 2>&1", campaigns::shell_quote(python),
        campaigns::shell_quote(std::string(VFT_SOURCE_DIR) + "/scripts/screening-report"),
        campaigns::shell_quote(out.string()));
    if (std::system(cmd.c_str()) != 0) {  // NOLINT(concurrency-mt-unsafe)
      std::cerr << "vft screen: warning: the HTML report failed (python3 with matplotlib is "
                   "needed); the CSV and JSON files are written\n";
    } else {
      std::cout << "report: " << (out / "report.html").string() << "\n";
    }
  }
}

}  // namespace

void register_screen_command(CLI::App& app) {
  auto opt = std::make_shared<ScreenOptions>();
  CLI::App* cmd = app.add_subcommand(
      "screen", "Screen store loadouts: trims, modes, departure criteria, maneuvers, risk flags");
  cmd->add_option("file", opt->file, "Loadout matrix file (TOML, docs/screening.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out, "Output folder")->capture_default_str();
  cmd->add_option("-j,--jobs", opt->jobs, "Threads (default: all cores)");
  cmd->add_option("--strip-charts", opt->strip_charts,
                  "Worst maneuvers flown again for strip charts")
      ->capture_default_str();
  cmd->add_option("--max-loadouts", opt->max_loadouts,
                  "Screen only the first N loadouts of the matrix (a quick, coarse look)");
  cmd->add_flag("--no-html", opt->no_html, "Skip the HTML report (CSV and JSON only)");
  cmd->callback([opt] { run_screen(*opt); });
}

}  // namespace vft::cli
