#include "flightsim/screening/rerun_campaign.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "core/units.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/screening/json_text.hpp"

namespace vft::flightsim::screening {

namespace {

// A TOML float (always with a decimal point or exponent).
std::string rerun_toml_number(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos &&
      s.find("nan") == std::string::npos) {
    s += ".0";
  }
  return s;
}

// TOML basic strings take the same escapes as JSON for what we write.
std::string rerun_toml_string(const std::string& s) { return json_string(s); }

bool rerun_is_departure(const std::string& name) { return name == "cn_beta_dyn" || name == "lcdp"; }

// When the maneuver's inputs begin (its start_s, given or the built-in's default); 0 for a
// maneuver without a start time.
double maneuver_start_s(const ManeuverSpec& ms) {
  if (const auto it = ms.params.find("start_s"); it != ms.params.end()) return it->second;
  for (const auto& info : builtin_maneuvers()) {
    if (info.name != ms.name) continue;
    const auto p = info.parameters.find("start_s");
    return p == info.parameters.end() ? 0.0 : p->second.default_value;
  }
  return 0.0;
}

}  // namespace

std::vector<RerunCase> rerun_cases(const ScreeningSpec& spec, const ScreeningResults& results) {
  std::vector<RerunCase> out;
  const double threshold = spec.flags.risk_threshold;
  for (std::size_t t = 0; t < results.conditions.size(); ++t) {
    const ConditionResult& r = results.conditions[t];
    if (!r.flagged || !r.trimmed) continue;
    std::set<std::size_t> chosen;
    for (std::size_t m = 0; m < r.maneuvers.size(); ++m) {
      if (r.maneuvers[m].risk >= threshold) chosen.insert(m);
    }
    for (const auto& c : r.criteria) {
      if (!rerun_is_departure(c.name) || c.risk < threshold) continue;
      for (std::size_t m = 0; m < r.maneuvers.size(); ++m) {
        const ManeuverSummary& s = r.maneuvers[m].summary;
        if (s.alpha_min_rad <= c.at_alpha_rad + 1e-9 && c.at_alpha_rad <= s.alpha_max_rad + 1e-9) {
          chosen.insert(m);
        }
      }
    }
    if (chosen.empty() && !r.maneuvers.empty()) {
      std::size_t worst = 0;
      for (std::size_t m = 1; m < r.maneuvers.size(); ++m) {
        if (r.maneuvers[m].risk > r.maneuvers[worst].risk) worst = m;
      }
      chosen.insert(worst);
    }
    out.push_back({t, {chosen.begin(), chosen.end()}});
  }
  return out;
}

std::vector<RerunSweep> rerun_sweeps(const ScreeningSpec& spec, const ScreeningResults& results) {
  std::vector<RerunSweep> out;
  // Two maneuvers of the screening that differ only in label would be the same coupled case
  // (the campaign refuses duplicates): each is written once.
  std::set<std::tuple<std::size_t, std::string, std::map<std::string, double>, double>> written;
  for (const auto& c : rerun_cases(spec, results)) {
    for (const std::size_t m : c.maneuvers) {
      const ManeuverSpec& ms = spec.maneuvers[m];
      if (written.insert({c.task, ms.name, ms.params, ms.duration_s}).second) {
        out.push_back({c.task, m});
      }
    }
  }
  if (spec.rerun.max_cases > 0 && out.size() > static_cast<std::size_t>(spec.rerun.max_cases)) {
    // The highest risks first: the condition's, then the maneuver's; equal risks (the many at
    // 2) by severity, how far beyond the limit (criterion.hpp); exact ties keep the screening's
    // order, so the choice is deterministic.
    std::stable_sort(out.begin(), out.end(), [&](const RerunSweep& a, const RerunSweep& b) {
      const ConditionResult& ra = results.conditions[a.task];
      const ConditionResult& rb = results.conditions[b.task];
      if (ra.risk != rb.risk || ra.severity != rb.severity) {
        return ranks_above(ra.risk, ra.severity, rb.risk, rb.severity);
      }
      const ManeuverOutcome& ma = ra.maneuvers[a.maneuver];
      const ManeuverOutcome& mb = rb.maneuvers[b.maneuver];
      return ranks_above(ma.risk, ma.severity, mb.risk, mb.severity);
    });
    out.resize(static_cast<std::size_t>(spec.rerun.max_cases));
  }
  return out;
}

std::vector<RerunMesh> rerun_meshes(const ScreeningSpec& spec, const ScreeningResults& results,
                                    const std::filesystem::path& work_dir) {
  std::vector<RerunMesh> out;
  if (spec.rerun.mesh_level.empty()) return out;
  // One configuration per loadout of the kept sweeps, in loadout order.
  std::set<std::size_t> loadouts;
  for (const auto& c : rerun_sweeps(spec, results))
    loadouts.insert(results.conditions[c.task].loadout);
  std::set<std::string> used;
  for (const std::size_t l : loadouts) {
    const Loadout& lo = spec.loadouts[l].loadout;
    RerunMesh m;
    m.configuration = lo.name;
    for (const auto& st : lo.stores) {
      m.stores.push_back(fmt::format("{}={}@{}", st.station, st.store, st.fuel_fraction));
    }
    // A file name from the loadout's name: letters, digits, '.', '-' kept, the rest '_'; a
    // number appended where two names would give the same file.
    std::string stem;
    for (const char ch : lo.name) {
      stem += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-') ? ch : '_';
    }
    std::string unique = stem;
    for (int k = 2; !used.insert(unique).second; ++k) unique = fmt::format("{}_{}", stem, k);
    m.file = work_dir.parent_path() / "rerun_meshes" /
             fmt::format("{}_{}.su2", unique, spec.rerun.mesh_level);
    out.push_back(std::move(m));
  }
  return out;
}

std::string rerun_campaign_text(const ScreeningSpec& spec, const ScreeningResults& results,
                                const std::filesystem::path& work_dir) {
  const bool per_loadout = !spec.rerun.mesh_level.empty();
  if (spec.rerun.mesh_file.empty() && !per_loadout) {
    throw std::invalid_argument(
        "no [rerun] mesh_file or mesh_level: the rerun campaign needs a mesh");
  }
  const std::vector<RerunSweep> sweeps = rerun_sweeps(spec, results);
  const std::vector<RerunMesh> meshes = rerun_meshes(spec, results, work_dir);
  // Without `[rerun] database`, the campaign's database sits with its run state, in the
  // screening's output folder (work_dir's parent).
  const std::filesystem::path database = spec.rerun.database.empty()
                                             ? work_dir.parent_path() / (spec.name + ".db")
                                             : spec.rerun.database;
  std::string s = fmt::format(
      "# Rerun campaign written by `vft screen` from {}: coupled CFD runs (kind \"coupled\") of\n"
      "# the flagged loadouts, for the maneuvers that flagged them, at the conditions where they\n"
      "# flagged, started from the screening's trim (alpha, throttle). Check it with\n"
      "# `vft campaign plan`; docs/screening.md explains how the cases were chosen.\n",
      spec.source.filename().string());
  if (spec.rerun.max_cases > 0) {
    s += fmt::format("# [rerun] max_cases = {}: the {} highest-risk case(s) only.\n",
                     spec.rerun.max_cases, sweeps.size());
  }
  if (per_loadout) {
    s += fmt::format(
        "# Each configuration flies on its own {} mesh of the aircraft with its stores: make them\n"
        "# first with rerun_meshes.sh beside this file (one `vft mesh --stores` each).\n",
        spec.rerun.mesh_level);
  }
  s += "\n";
  s += fmt::format("[campaign]\nname = {}\naircraft = {}\ndatabase = {}\nwork_dir = {}\n\n",
                   rerun_toml_string(spec.name + "_rerun"),
                   rerun_toml_string(spec.aircraft_file.string()),
                   rerun_toml_string(database.string()), rerun_toml_string(work_dir.string()));
  if (per_loadout) {
    s += fmt::format("[mesh]\nlevel = {}\naxes = {}\n", rerun_toml_string(spec.rerun.mesh_level),
                     rerun_toml_string(spec.rerun.mesh_axes));
  } else {
    s += fmt::format("[mesh]\nfile = {}\naxes = {}\n",
                     rerun_toml_string(spec.rerun.mesh_file.string()),
                     rerun_toml_string(spec.rerun.mesh_axes));
  }
  if (!spec.rerun.markers.empty()) {
    std::vector<std::string> m;
    for (const auto& [k, v] : spec.rerun.markers) {
      m.push_back(fmt::format("{} = {}", rerun_toml_string(k), rerun_toml_string(v)));
    }
    s += fmt::format("markers = {{ {} }}\n", fmt::join(m, ", "));
  }
  s += "\n";
  if (spec.rerun.ranks_per_case > 0) {
    s += fmt::format("[resources]\nranks_per_case = {}\n\n", spec.rerun.ranks_per_case);
  }
  if (!spec.rerun.solver.empty()) {
    s += "[solver]\n";
    for (const auto& [k, v] : spec.rerun.solver) s += fmt::format("{} = {}\n", k, v);
    s += "\n";
  }
  // One configuration per loadout of the kept sweeps, in loadout order.
  std::set<std::size_t> loadouts;
  for (const auto& c : sweeps) loadouts.insert(results.conditions[c.task].loadout);
  std::size_t mesh_index = 0;
  for (const std::size_t l : loadouts) {
    const Loadout& lo = spec.loadouts[l].loadout;
    std::vector<std::string> stores;
    for (const auto& st : lo.stores) {
      stores.push_back(
          rerun_toml_string(fmt::format("{}={}@{}", st.station, st.store, st.fuel_fraction)));
    }
    s += fmt::format("[[configurations]]\nname = {}\nstores = [{}]\n", rerun_toml_string(lo.name),
                     fmt::join(stores, ", "));
    if (per_loadout) {
      s += fmt::format("mesh_file = {}\n", rerun_toml_string(meshes[mesh_index++].file.string()));
    }
    s += fmt::format("# store increments: {}\n\n", results.loadouts[l].increment_basis);
  }
  for (const auto& c : sweeps) {
    const ConditionResult& r = results.conditions[c.task];
    const CriterionResult& w = r.criteria[r.worst];
    const ManeuverSpec& ms = spec.maneuvers[c.maneuver];
    std::map<std::string, double> maneuver_params = ms.params;
    s += fmt::format(
        "# {} at Mach {}, {} m: risk {:.3f} ({}{}, margin {:.4g} {}); maneuver '{}' risk "
        "{:.3f}\n",
        spec.loadouts[r.loadout].loadout.name, r.mach, r.altitude_m, r.risk, w.name,
        w.maneuver.empty() ? "" : " in " + w.maneuver, w.margin, w.unit, ms.label,
        r.maneuvers[c.maneuver].risk);
    double duration = ms.duration_s;
    if (spec.rerun.max_duration_s > 0 && duration > spec.rerun.max_duration_s) {
      duration = spec.rerun.max_duration_s;
      // A cut run keeps the pilot's first inputs, not the trimmed flight before them: the
      // maneuver starts at once (start_s 0) where it has a start time.
      const double start = maneuver_start_s(ms);
      if (start > 0) maneuver_params["start_s"] = 0.0;
      s += fmt::format(
          "# the first {} s of the {} s maneuver ([rerun] max_duration_s){}\n", duration,
          ms.duration_s,
          start > 0 ? fmt::format(", its inputs from t = 0 (screened from t = {} s)", start) : "");
    }
    std::vector<std::string> params;
    for (const auto& [k, v] : maneuver_params)
      params.push_back(fmt::format("{} = {}", k, rerun_toml_number(v)));
    s += fmt::format(
        "[[sweeps]]\nkind = \"coupled\"\nconfigurations = [{}]\nmach = {}\naltitude_m = {}\n"
        "maneuver = {}\nflcs = {}\nthrottle = {}\nduration_s = {}\nalpha_deg = {}\n",
        rerun_toml_string(spec.loadouts[r.loadout].loadout.name), rerun_toml_number(r.mach),
        rerun_toml_number(r.altitude_m), rerun_toml_string(ms.name),
        rerun_toml_string(spec.rerun.flcs),
        rerun_toml_number(std::clamp(r.trim_throttle, 0.0, 1.0)), rerun_toml_number(duration),
        rerun_toml_number(r.trim_alpha_rad / units::deg));
    if (!params.empty()) {
      s += fmt::format("maneuver_parameters = {{ {} }}\n", fmt::join(params, ", "));
    }
    s += "\n";
  }
  for (const auto& r : results.conditions) {
    if (r.flagged && !r.trimmed) {
      s += fmt::format("# not rerun: {} at Mach {}, {} m has no trim ({})\n",
                       spec.loadouts[r.loadout].loadout.name, r.mach, r.altitude_m, r.trim_message);
    }
  }
  if (sweeps.empty()) s += "# no loadout was flagged: nothing to rerun\n";
  return s;
}

}  // namespace vft::flightsim::screening
