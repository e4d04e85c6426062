#include "campaigns/campaign_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "core/aircraft_file.hpp"
#include "core/toml_reader.hpp"

namespace vft::campaigns {

const char* sweep_kind_name(SweepKind kind) {
  switch (kind) {
    case SweepKind::static_sweep:
      return "static";
    case SweepKind::forced_oscillation:
      return "forced_oscillation";
    case SweepKind::prescribed_maneuver:
      return "prescribed_maneuver";
    case SweepKind::coupled:
      return "coupled";
  }
  return "?";
}

const char* oscillation_axis_name(OscillationAxis axis) {
  switch (axis) {
    case OscillationAxis::pitch:
      return "pitch";
    case OscillationAxis::roll:
      return "roll";
    case OscillationAxis::yaw:
      return "yaw";
  }
  return "?";
}

const char* mesh_level_name(MeshLevel level) {
  switch (level) {
    case MeshLevel::coarse:
      return "coarse";
    case MeshLevel::medium:
      return "medium";
    case MeshLevel::fine:
      return "fine";
  }
  return "?";
}

namespace {

namespace fs = std::filesystem;

// A path from the file, made absolute against the campaign file's folder.
fs::path resolve_path(const fs::path& base_dir, const std::string& text) {
  fs::path p(text);
  if (p.is_relative()) p = base_dir / p;
  return p.lexically_normal();
}

fs::path existing_file(const TomlTable& t, std::string_view key, const fs::path& base_dir,
                       const char* what) {
  const std::string text = t.string(key);
  if (text.empty()) throw t.error(key, fmt::format("expected the path of {}, got \"\"", what));
  fs::path p = resolve_path(base_dir, text);
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    throw t.error(key, fmt::format("{} not found: {}", what, p.string()));
  }
  return p;
}

// A name SLURM accepts as partition or account and that needs no quoting anywhere.
bool is_plain_token(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

bool is_identifier(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// A problem of the form "expected X, got <a type>" means the value has another TOML type.
bool is_type_mismatch(const InputError& e) {
  const std::string& p = e.problem();
  return p.find(", got a") != std::string::npos || p.find(", got an") != std::string::npos ||
         p.find(", got nothing") != std::string::npos;
}

std::vector<double> read_range(const TomlTable& range, const NumberBounds& bounds) {
  const double start = range.number("start", bounds);
  const double stop = range.number("stop", bounds);
  if (stop < start) {
    throw range.error("stop", fmt::format("expected stop >= start ({:g}), got {:g}", start, stop));
  }
  const bool has_step = range.contains("step");
  const bool has_count = range.contains("count");
  if (has_step == has_count) {
    throw range.error("expected exactly one of 'step' or 'count' next to start and stop");
  }
  std::vector<double> out;
  if (has_step) {
    const double step = range.number("step", NumberBounds::positive());
    // The small allowance keeps the stop value when (stop - start) / step is an integer up to
    // rounding (e.g. -4 to 8 by 0.1).
    const double intervals = std::floor((stop - start) / step + 1e-9);
    if (!(intervals < static_cast<double>(kMaxGridPoints))) {
      throw range.error("step", fmt::format("expands to more than {} points", kMaxGridPoints));
    }
    const auto n = static_cast<std::size_t>(intervals) + 1;
    for (std::size_t i = 0; i < n; ++i) out.push_back(start + static_cast<double>(i) * step);
  } else {
    const std::int64_t count =
        range.integer("count", NumberBounds::closed(1, static_cast<double>(kMaxGridPoints)));
    if (count == 1 && stop != start) {
      throw range.error("count", "expected count >= 2 when stop differs from start");
    }
    for (std::int64_t i = 0; i < count; ++i) {
      const double f = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
      out.push_back(start + f * (stop - start));
    }
  }
  return out;
}

// A grid: one number, an array of numbers, or a range table { start, stop, step | count }.
std::vector<double> read_grid(const TomlTable& t, std::string_view key, const NumberBounds& bounds,
                              std::optional<std::vector<double>> fallback = std::nullopt) {
  if (!t.contains(key)) {
    if (fallback) return *fallback;
    throw t.error(key,
                  "missing required key (expected a number, an array of numbers or a range "
                  "{ start, stop, step })");
  }
  std::optional<TomlTable> range;
  try {
    range = t.optional_table(key);
  } catch (const InputError&) {
    // not a table: a number or an array
  }
  std::vector<double> values;
  if (range) {
    values = read_range(*range, bounds);
  } else {
    try {
      values = t.number_array(key, 0, bounds);
    } catch (const InputError& as_array) {
      if (!is_type_mismatch(as_array)) throw;
      try {
        values = {t.number(key, bounds)};
      } catch (const InputError& as_number) {
        if (!is_type_mismatch(as_number)) throw;
        throw t.error(key, fmt::format("expected {} (one value, an array or a range {{ start, "
                                       "stop, step }}), got another type",
                                       bounds.describe()));
      }
    }
  }
  if (values.size() > kMaxGridPoints) {
    throw t.error(key,
                  fmt::format("expected at most {} values, got {}", kMaxGridPoints, values.size()));
  }
  // Duplicates would be two cases with one id.
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    throw t.error(key, "expected distinct values, got a value twice");
  }
  return values;
}

const NumberBounds kMachBounds{0.0, 10.0, true, false};
const NumberBounds kAlphaBounds = NumberBounds::closed(-90.0, 90.0);
const NumberBounds kBetaBounds = NumberBounds::closed(-90.0, 90.0);
const NumberBounds kDeflectionBounds = NumberBounds::closed(-60.0, 60.0);
// The US Standard Atmosphere 1976 range core implements.
const NumberBounds kAltitudeBounds = NumberBounds::closed(-5000.0, 86000.0);

std::map<std::string, double> read_deflections(const TomlTable& t) {
  std::map<std::string, double> out;
  auto table = t.optional_table("deflections_deg");
  if (!table) return out;
  for (const auto& surface : table->keys()) {
    if (!is_identifier(surface)) {
      throw table->error(surface, "expected a surface name of letters, digits and '_'");
    }
    out[surface] = table->number(surface, kDeflectionBounds);
  }
  return out;
}

Configuration read_configuration(const TomlTable& t, const AircraftDefinition& aircraft,
                                 const fs::path& base_dir) {
  Configuration c;
  c.name = t.string("name");
  if (c.name.empty()) throw t.error("name", "expected a non-empty configuration name");
  const bool has_loadout = t.contains("loadout");
  const bool has_stores = t.contains("stores");
  if (has_loadout && has_stores) {
    throw t.error("stores", "expected either 'loadout' (a named loadout) or 'stores', not both");
  }
  if (has_stores) {
    c.loadout.name = c.name;
    for (const auto& text : t.string_array("stores")) {
      try {
        c.loadout.stores.push_back(parse_store_load(text));
      } catch (const std::invalid_argument& e) {
        throw t.error("stores", e.what());
      }
    }
  } else {
    const std::string name = t.string_or("loadout", "clean");
    auto it = aircraft.loadouts.find(name);
    if (it == aircraft.loadouts.end()) {
      if (name != "clean") {
        std::vector<std::string> known;
        for (const auto& [k, v] : aircraft.loadouts) known.push_back(k);
        throw t.error("loadout",
                      fmt::format("no loadout \"{}\" in {} (it has: {})", name,
                                  aircraft.source_file.string(), fmt::join(known, ", ")));
      }
      c.loadout = Loadout{};
    } else {
      c.loadout = it->second;
    }
  }
  try {
    check_loadout(aircraft, c.loadout);
  } catch (const std::invalid_argument& e) {
    throw t.error(has_stores ? "stores" : "loadout", e.what());
  }
  c.deflections_deg = read_deflections(t);
  if (t.contains("mesh_file")) c.mesh_file = existing_file(t, "mesh_file", base_dir, "mesh file");
  return c;
}

// What a configuration's mesh must show: its stores by station (a tank's fuel is mass, not shape)
// and its deflections, as one text for messages and comparison ("clean" when none).
std::string geometry_text(const Configuration& c) {
  std::vector<std::string> parts;
  for (const auto& s : c.loadout.stores) parts.push_back(s.station + "=" + s.store);
  std::sort(parts.begin(), parts.end());
  for (const auto& [surface, deg] : c.deflections_deg) {
    parts.push_back(fmt::format("{} {:g} deg", surface, deg));
  }
  return parts.empty() ? "clean" : fmt::format("{}", fmt::join(parts, ", "));
}

// Two configurations of different shape on one mesh would file the same flow under two names (a
// loadout's or a deflection's increment of exactly zero in the database): each shape needs a mesh
// of its own, made by `vft mesh --config/--stores/--deflection`. The later configuration's table
// is named; configurations that differ only in fuel or name may share.
void check_one_shape_per_mesh(const std::vector<Configuration>& configs,
                              const std::vector<TomlTable>& tables, const MeshOptions& mesh) {
  for (std::size_t j = 1; j < configs.size(); ++j) {
    const fs::path mesh_j = configs[j].mesh_file ? *configs[j].mesh_file : *mesh.file;
    for (std::size_t i = 0; i < j; ++i) {
      const fs::path mesh_i = configs[i].mesh_file ? *configs[i].mesh_file : *mesh.file;
      if (mesh_i.lexically_normal() != mesh_j.lexically_normal()) continue;
      const std::string a = geometry_text(configs[i]);
      const std::string b = geometry_text(configs[j]);
      if (a == b) continue;
      const std::string where = configs[j].mesh_file ? "mesh_file" : "name";
      throw tables[j].error(
          where,
          fmt::format("configuration \"{}\" ({}) and configuration \"{}\" ({}) differ in "
                      "shape but both are meshed by {}: expected a 'mesh_file' of this "
                      "configuration's own geometry (vft mesh --config/--stores/--deflection)",
                      configs[j].name, b, configs[i].name, a, mesh_j.string()));
    }
  }
}

std::vector<std::string> read_sweep_configurations(const TomlTable& t,
                                                   const std::vector<Configuration>& all) {
  std::vector<std::string> names;
  if (!t.contains("configurations")) {
    for (const auto& c : all) names.push_back(c.name);
    return names;
  }
  names = t.string_array("configurations");
  if (names.empty()) throw t.error("configurations", "expected at least one configuration");
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (std::none_of(all.begin(), all.end(), [&](const auto& c) { return c.name == n; })) {
      throw t.error("configurations", fmt::format("no configuration named \"{}\"", n));
    }
    if (!seen.insert(n).second) {
      throw t.error("configurations", fmt::format("configuration \"{}\" listed twice", n));
    }
  }
  return names;
}

// An unsteady sweep's inner_freeze_limiter_after: -1 (never held) or an inner iteration count.
int read_limiter_hold(const TomlTable& t) {
  return static_cast<int>(
      t.integer_or("inner_freeze_limiter_after", -1, NumberBounds::closed(-1, 500)));
}

Sweep read_sweep(const TomlTable& t, std::size_t index, const std::vector<Configuration>& configs,
                 const fs::path& base_dir) {
  Sweep s;
  s.index = index;
  const std::string kind =
      t.choice("kind", {"static", "forced_oscillation", "prescribed_maneuver", "coupled"});
  s.configurations = read_sweep_configurations(t, configs);
  s.mach = read_grid(t, "mach", kMachBounds);
  s.altitude_m = read_grid(t, "altitude_m", kAltitudeBounds, std::vector<double>{0.0});
  if (kind == "static") {
    s.kind = SweepKind::static_sweep;
    s.alpha_deg = read_grid(t, "alpha_deg", kAlphaBounds);
    s.beta_deg = read_grid(t, "beta_deg", kBetaBounds, std::vector<double>{0.0});
    if (auto grid = t.optional_table("deflections_deg")) {
      for (const auto& surface : grid->keys()) {
        if (!is_identifier(surface)) {
          throw grid->error(surface, "expected a surface name of letters, digits and '_'");
        }
        s.deflection_grid_deg[surface] = read_grid(*grid, surface, kDeflectionBounds);
      }
    }
  } else if (kind == "forced_oscillation") {
    s.kind = SweepKind::forced_oscillation;
    const std::string axis = t.choice("axis", {"pitch", "roll", "yaw"});
    s.axis = axis == "pitch"  ? OscillationAxis::pitch
             : axis == "roll" ? OscillationAxis::roll
                              : OscillationAxis::yaw;
    s.alpha_deg = read_grid(t, "mean_alpha_deg", kAlphaBounds, std::vector<double>{0.0});
    s.beta_deg = read_grid(t, "mean_beta_deg", kBetaBounds, std::vector<double>{0.0});
    s.amplitude_deg = t.number("amplitude_deg", {0.0, 20.0, true, false});
    s.reduced_frequency = read_grid(t, "reduced_frequency", {0.0, 2.0, true, false});
    s.cycles = static_cast<int>(t.integer_or("cycles", 3, NumberBounds::closed(2, 100)));
    s.steps_per_cycle =
        static_cast<int>(t.integer_or("steps_per_cycle", 64, NumberBounds::closed(8, 4096)));
    s.max_inner_iterations = static_cast<int>(t.integer_or(
        "max_inner_iterations", kDefaultInnerIterations, NumberBounds::closed(1, 500)));
    s.inner_freeze_limiter_after = read_limiter_hold(t);
  } else if (kind == "prescribed_maneuver") {
    s.kind = SweepKind::prescribed_maneuver;
    s.time_history = existing_file(t, "time_history", base_dir, "time-history file");
    s.time_step_s = t.number_or("time_step_s", 0.005, NumberBounds::closed(1e-5, 0.1));
    s.max_inner_iterations = static_cast<int>(t.integer_or(
        "max_inner_iterations", kDefaultInnerIterations, NumberBounds::closed(1, 500)));
    s.inner_freeze_limiter_after = read_limiter_hold(t);
    // The attitude comes from the time history: one case per configuration, Mach and altitude.
    s.alpha_deg = {0.0};
    s.beta_deg = {0.0};
  } else {
    s.kind = SweepKind::coupled;
    s.maneuver = t.string("maneuver");
    if (s.maneuver.empty()) throw t.error("maneuver", "expected a maneuver name or file");
    if (auto params = t.optional_table("maneuver_parameters")) {
      for (const auto& name : params->keys()) {
        if (!is_identifier(name)) {
          throw params->error(name, "expected a parameter name of letters, digits and '_'");
        }
        s.maneuver_parameters[name] = params->number(name);
      }
    }
    s.flcs = t.choice_or("flcs", {"none", "f16", "lqr"}, "f16");
    s.throttle = t.number_or("throttle", 0.5, NumberBounds::closed(0.0, 1.0));
    s.duration_s = t.number("duration_s", {0.0, 600.0, true, false});
    s.inner_freeze_limiter_after = read_limiter_hold(t);
    // A count, not a switch: each CFD solution of the trim is a steady run, what the plan costs.
    s.cfd_trim_max_iterations =
        static_cast<int>(t.integer_or("cfd_trim_max_iterations", 0, NumberBounds::closed(0, 50)));
    s.alpha_deg = read_grid(t, "alpha_deg", kAlphaBounds, std::vector<double>{0.0});
    s.beta_deg = {0.0};
  }
  return s;
}

MeshOptions read_mesh(const TomlTable& root, const fs::path& base_dir) {
  MeshOptions m;
  auto t = root.optional_table("mesh");
  if (!t) return m;
  const std::string level = t->choice_or("level", {"coarse", "medium", "fine"}, "coarse");
  m.level = level == "coarse"   ? MeshLevel::coarse
            : level == "medium" ? MeshLevel::medium
                                : MeshLevel::fine;
  if (t->contains("file")) m.file = existing_file(*t, "file", base_dir, "mesh file");
  m.axes = t->choice_or("axes", {"body", "x_aft_z_up", "x_aft_y_up"}, "x_aft_z_up");
  m.scale = t->number_or("scale", 1.0, NumberBounds::positive());
  m.extrude_2d_thickness = t->optional_number("extrude_2d_thickness", NumberBounds::positive());
  if (auto markers = t->optional_table("markers")) {
    for (const auto& marker : markers->keys()) {
      m.markers[marker] =
          markers->choice(marker, {"slip_wall", "symmetry", "farfield", "subsonic_inflow",
                                   "subsonic_outflow", "supersonic_inflow", "supersonic_outflow"});
    }
  }
  return m;
}

SolverOptions read_solver(const TomlTable& root) {
  SolverOptions o;
  auto t = root.optional_table("solver");
  if (!t) return o;
  o.flux = t->choice_or("flux", {"roe", "hllc"}, o.flux);
  o.order = static_cast<int>(t->integer_or("order", o.order, NumberBounds::closed(1, 2)));
  o.limiter = t->choice_or("limiter", {"venkatakrishnan", "none"}, o.limiter);
  o.cfl_start = t->number_or("cfl_start", o.cfl_start, NumberBounds::positive());
  o.cfl_max = t->number_or("cfl_max", o.cfl_max, NumberBounds::positive());
  if (o.cfl_max < o.cfl_start) {
    throw t->error("cfl_max", fmt::format("expected cfl_max >= cfl_start ({:g})", o.cfl_start));
  }
  o.max_iterations = static_cast<int>(
      t->integer_or("max_iterations", o.max_iterations, NumberBounds::closed(1, 1e7)));
  o.residual_drop_orders =
      t->number_or("residual_drop_orders", o.residual_drop_orders, {0.0, 16.0, true, false});
  o.warm_start = t->boolean_or("warm_start", o.warm_start);
  o.freeze_limiter_after = static_cast<int>(
      t->integer_or("freeze_limiter_after", o.freeze_limiter_after, NumberBounds::closed(-1, 1e7)));
  o.linear_operator =
      t->choice_or("linear_operator", {"first_order", "newton_krylov"}, o.linear_operator);
  // Bounds as the solver's case file checks them (solver/case/case_file.cpp).
  o.venkatakrishnan_k =
      t->number_or("venkatakrishnan_k", o.venkatakrishnan_k, NumberBounds::positive());
  o.cfl_ramp_factor =
      t->number_or("cfl_ramp_factor", o.cfl_ramp_factor, NumberBounds::closed(1, 2));
  o.first_order_iterations = static_cast<int>(t->integer_or(
      "first_order_iterations", o.first_order_iterations, NumberBounds::closed(0, 1e9)));
  o.jacobian_update_every = static_cast<int>(t->integer_or(
      "jacobian_update_every", o.jacobian_update_every, NumberBounds::closed(1, 1000)));
  o.preconditioner_precision =
      t->choice_or("preconditioner_precision", {"double", "single"}, o.preconditioner_precision);
  return o;
}

Resources read_resources(const TomlTable& root) {
  Resources r;
  auto t = root.optional_table("resources");
  if (!t) return r;
  r.executor = t->choice_or("executor", {"local", "slurm"}, "local") == "local"
                   ? ExecutorKind::local
                   : ExecutorKind::slurm;
  r.ranks_per_case =
      static_cast<int>(t->integer_or("ranks_per_case", 1, NumberBounds::closed(1, 100000)));
  r.time_limit_min =
      static_cast<int>(t->integer_or("time_limit_min", 60, NumberBounds::closed(1, 525600)));
  for (const char* key : {"partition", "account"}) {
    std::string v = t->string_or(key, "");
    if (t->contains(key) && !is_plain_token(v)) {
      throw t->error(key, "expected a SLURM name of letters, digits, '_', '-' and '.'");
    }
    (std::string_view(key) == "partition" ? r.partition : r.account) = v;
  }
  r.array_throttle =
      static_cast<int>(t->integer_or("array_throttle", 0, NumberBounds::closed(0, 100000)));
  r.max_cases_per_task =
      static_cast<int>(t->integer_or("max_cases_per_task", 4, NumberBounds::closed(1, 10000)));
  r.local_jobs = static_cast<int>(t->integer_or("local_jobs", 1, NumberBounds::closed(1, 1024)));
  return r;
}

CampaignSpec read_document(const TomlDocument& doc, const fs::path& source,
                           const fs::path& base_dir) {
  const TomlTable root = doc.root();
  CampaignSpec spec;
  spec.source = source;
  const TomlTable campaign = root.table("campaign");
  spec.name = campaign.string("name");
  if (spec.name.empty()) throw campaign.error("name", "expected a non-empty campaign name");
  spec.aircraft_file = existing_file(campaign, "aircraft", base_dir, "aircraft file");
  spec.aircraft = read_aircraft_file(spec.aircraft_file);
  spec.database = resolve_path(base_dir, campaign.string("database"));
  if (campaign.string("database").empty()) {
    throw campaign.error("database", "expected the path of the database file");
  }
  const std::string stem = source.stem().string().empty() ? "campaign" : source.stem().string();
  spec.work_dir = resolve_path(base_dir, campaign.string_or("work_dir", stem + ".campaign"));

  spec.mesh = read_mesh(root, base_dir);

  const auto config_tables = root.table_array("configurations");
  if (config_tables.empty()) {
    throw root.error("configurations", "missing required [[configurations]] (at least one)");
  }
  std::set<std::string> names;
  for (const auto& t : config_tables) {
    spec.configurations.push_back(read_configuration(t, spec.aircraft, base_dir));
    if (!names.insert(spec.configurations.back().name).second) {
      throw t.error("name", fmt::format("configuration \"{}\" defined twice",
                                        spec.configurations.back().name));
    }
    if (!spec.configurations.back().mesh_file && !spec.mesh.file) {
      throw t.error("expected 'mesh_file' here or 'file' in [mesh]: every case needs a mesh");
    }
  }
  check_one_shape_per_mesh(spec.configurations, config_tables, spec.mesh);

  const auto sweep_tables = root.table_array("sweeps");
  if (sweep_tables.empty())
    throw root.error("sweeps", "missing required [[sweeps]] (at least one)");
  for (std::size_t i = 0; i < sweep_tables.size(); ++i) {
    spec.sweeps.push_back(read_sweep(sweep_tables[i], i, spec.configurations, base_dir));
  }
  spec.solver = read_solver(root);
  spec.resources = read_resources(root);
  doc.reject_unknown_keys();
  return spec;
}

}  // namespace

CampaignSpec read_campaign_file(const fs::path& path) {
  const TomlDocument doc = TomlDocument::parse_file(path);
  const fs::path absolute = fs::absolute(path).lexically_normal();
  return read_document(doc, absolute, absolute.parent_path());
}

CampaignSpec read_campaign_string(std::string_view text, const std::string& source_name,
                                  const fs::path& base_dir) {
  const TomlDocument doc = TomlDocument::parse_string(text, source_name);
  return read_document(doc, fs::absolute(base_dir / source_name).lexically_normal(),
                       fs::absolute(base_dir));
}

}  // namespace vft::campaigns
