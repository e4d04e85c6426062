#include "flightsim/screening/loadout_matrix_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "core/aircraft_file.hpp"
#include "core/toml_reader.hpp"
#include "core/units.hpp"
#include "flightsim/f16_models.hpp"
#include "flightsim/flcs/flight_control_system.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/screening/json_text.hpp"
#include "flightsim/screening/loadout_enumeration.hpp"

namespace vft::flightsim::screening {

namespace fs = std::filesystem;

namespace {

fs::path lm_resolve(const fs::path& base, const std::string& p) {
  const fs::path path(p);
  return fs::absolute(path.is_absolute() ? path : base / path).lexically_normal();
}

fs::path lm_existing_file(const TomlTable& t, std::string_view key, const fs::path& base,
                          const char* what) {
  const std::string p = t.string(key);
  if (p.empty()) throw t.error(key, fmt::format("expected the path of the {}", what));
  fs::path path = lm_resolve(base, p);
  if (!fs::is_regular_file(path)) {
    throw t.error(key, fmt::format("{} not found: {}", what, path.string()));
  }
  return path;
}

Loadout lm_read_store_list(const TomlTable& t, std::string_view key,
                           const AircraftDefinition& aircraft) {
  Loadout l;
  for (const auto& text : t.string_array(key)) {
    try {
      l.stores.push_back(parse_store_load(text));
    } catch (const std::invalid_argument& e) {
      throw t.error(key, e.what());
    }
  }
  try {
    check_loadout(aircraft, l);
  } catch (const std::invalid_argument& e) {
    throw t.error(key, e.what());
  }
  return l;
}

std::vector<double> lm_increasing(const TomlTable& t, std::string_view key, const NumberBounds& b) {
  std::vector<double> v = t.number_array(key, 0, b);
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] > v[i - 1])) throw t.error(key, "expected strictly increasing values");
  }
  return v;
}

void lm_read_loadouts(const TomlTable& root, ScreeningSpec& spec) {
  const TomlTable t = root.table("loadouts");
  const bool has_list = t.contains("list");
  const bool has_stations = t.contains("stations");
  if (has_list == has_stations) {
    throw t.error("expected exactly one of 'stations' (enumerate) and 'list' (explicit loadouts)");
  }
  std::set<std::string> names;
  auto add = [&](Loadout l, const TomlTable& where, std::string_view key) {
    if (l.name.empty()) l.name = loadout_name(l);
    if (!names.insert(l.name).second) {
      throw where.error(key, fmt::format("loadout \"{}\" listed twice", l.name));
    }
    spec.loadouts.push_back({std::move(l)});
  };
  if (has_list) {
    const auto entries = t.table_array("list");
    if (entries.empty()) throw t.error("list", "expected at least one loadout");
    for (const auto& e : entries) {
      Loadout l = lm_read_store_list(e, "stores", spec.aircraft);
      l.name = e.string_or("name", "");
      add(std::move(l), e, e.contains("name") ? "name" : "stores");
    }
    return;
  }
  EnumerationOptions opt;
  const TomlTable st = t.table("stations");
  for (const auto& station : st.keys()) {
    opt.stations[station] = st.string_array(station);
  }
  if (opt.stations.empty()) throw t.error("stations", "expected at least one station");
  opt.symmetric_only = t.boolean_or("symmetric_only", false);
  opt.fuel_fraction = t.number_or("fuel_fraction", 1.0, NumberBounds::closed(0, 1));
  opt.max_loadouts =
      static_cast<std::size_t>(t.integer_or("max_loadouts", 10000, NumberBounds::closed(1, 1e6)));
  std::vector<Loadout> all;
  try {
    all = enumerate_loadouts(spec.aircraft, opt);
  } catch (const std::invalid_argument& e) {
    throw t.error("stations", e.what());
  }
  for (auto& l : all) add(std::move(l), t, "stations");
}

void lm_read_conditions(const TomlTable& root, ScreeningSpec& spec) {
  const TomlTable t = root.table("conditions");
  const auto mach = t.number_array("mach", 0, {0.0, 2.5, true, false});
  const auto alt = t.number_array("altitude_m", 0, NumberBounds::closed(-5000, 20000));
  for (double h : alt) {
    for (double m : mach) spec.conditions.push_back({m, h});
  }
}

void lm_read_maneuvers(const TomlTable& root, ScreeningSpec& spec) {
  const auto tables = root.table_array("maneuvers");
  if (tables.empty())
    throw root.error("maneuvers", "missing required [[maneuvers]] (at least one)");
  std::vector<std::string> known;
  for (const auto& m : builtin_maneuvers()) known.push_back(m.name);
  std::set<std::string> seen;
  for (const auto& t : tables) {
    ManeuverSpec m;
    m.name = t.choice("name", known);
    const std::string label = t.string_or("label", m.name);
    if (!seen.insert(label).second) {
      throw t.error(
          t.contains("label") ? "label" : "name",
          fmt::format("maneuver \"{}\" listed twice (give each a distinct 'label')", label));
    }
    if (auto p = t.optional_table("parameters")) {
      for (const auto& k : p->keys()) m.params[k] = p->number(k);
    }
    double own = 0;
    try {
      own = make_maneuver(m.name, m.params, PilotInputs{})->duration_s();
    } catch (const std::invalid_argument& e) {
      throw t.error("parameters", e.what());
    }
    // Default: the maneuver's own duration (for the rolls, the longest the stick is held) and
    // 3 s more, so that the yaw-divergence check sees the aircraft after the inputs.
    m.duration_s = t.number_or("duration_s", own + 3.0, {0.0, 600.0, true, false});
    m.label = label;
    spec.maneuvers.push_back(std::move(m));
  }
}

void lm_read_aero(const TomlTable& root, ScreeningSpec& spec, const fs::path& base) {
  auto t = root.optional_table("aero");
  if (!t) return;
  if (t->contains("model") && t->contains("surrogate")) {
    throw t->error("surrogate", "expected either 'model' or 'surrogate', not both");
  }
  if (t->contains("surrogate")) {
    spec.surrogate_file = lm_existing_file(*t, "surrogate", base, "surrogate model file");
    spec.aero_model = "surrogate";
  } else {
    spec.aero_model = t->choice_or("model", f16_aero_model_names(), spec.aero_model);
  }
  if (t->contains("increments")) {
    spec.increments_file =
        lm_existing_file(*t, "increments", base, "surrogate model file with store increments");
  }
  spec.engine = t->choice_or("engine", f16_engine_names(), spec.engine);
  spec.flcs = t->choice_or("flcs", {"f16", "lqr"}, spec.flcs);
}

void lm_read_increments(const TomlTable& root, ScreeningSpec& spec) {
  std::set<std::string> seen;
  for (const auto& t : root.table_array("increments")) {
    if (spec.increments_file) {
      throw t.error("stores",
                    "[aero] increments already names the source of the store increments (a "
                    "surrogate model file); give either it or [[increments]] tables");
    }
    StoreIncrement inc;
    const Loadout l = lm_read_store_list(t, "stores", spec.aircraft);
    if (l.stores.empty()) throw t.error("stores", "expected at least one STATION=STORE");
    inc.stores = l.stores;
    if (!seen.insert(canonical_loadout_key(l)).second) {
      throw t.error("stores", "an increment for these stores is given twice");
    }
    inc.source = t.string_or("source", "loadout matrix file");
    const auto alpha = lm_increasing(t, "alpha_deg", NumberBounds::closed(-90, 90));
    for (double a : alpha) inc.alpha_rad.push_back(a * units::deg);
    const std::size_t n = alpha.size();
    auto column = [&](const char* key, double scale) {
      std::vector<double> v;
      if (t.contains(key)) {
        v = t.number_array(key, n);
        for (double& x : v) x *= scale;
      }
      return v;
    };
    const double per_deg = 1.0 / units::deg;  // file per degree -> code per radian
    inc.dCX = column("dCX", 1);
    inc.dCZ = column("dCZ", 1);
    inc.dCm = column("dCm", 1);
    inc.dCY0 = column("dCY", 1);
    inc.dCl0 = column("dCl", 1);
    inc.dCn0 = column("dCn", 1);
    inc.dCY_beta = column("dCY_beta_per_deg", per_deg);
    inc.dCl_beta = column("dCl_beta_per_deg", per_deg);
    inc.dCn_beta = column("dCn_beta_per_deg", per_deg);
    spec.increments.push_back(std::move(inc));
  }
}

void lm_read_criteria(const TomlTable& root, ScreeningSpec& spec) {
  CriteriaLimits& c = spec.limits;
  const auto deg = [](double v) { return v * units::deg; };
  auto t = root.optional_table("criteria");
  auto num = [&](const char* key, double fallback, const NumberBounds& b) {
    return t ? t->number_or(key, fallback, b) : fallback;
  };
  const auto pos = NumberBounds::positive();
  c.alpha_max_rad = deg(num("alpha_max_deg", 30.0, NumberBounds::closed(1, 90)));
  c.beta_max_rad = deg(num("beta_max_deg", 10.0, NumberBounds::closed(0.1, 90)));
  c.nz_max_g = num("nz_max_g", 9.5, pos);
  c.nz_min_g = num("nz_min_g", -3.5, {std::nullopt, 1.0, false, true});
  c.uncommanded_rate_rad_s = deg(num("uncommanded_rate_deg_s", 20.0, pos));
  c.yaw_divergence_rate_rad_s = deg(num("yaw_divergence_rate_deg_s", 15.0, pos));
  c.tail_s = num("tail_s", 2.0, pos);
  c.departure_alpha_rad = deg(num("departure_alpha_deg", 45.0, NumberBounds::closed(1, 90)));
  c.min_airspeed_m_s = num("min_airspeed_m_s", 50.0, pos);
  c.spin_yaw_rate_rad_s = deg(num("spin_yaw_rate_deg_s", 30.0, pos));
  c.spin_alpha_rad = deg(num("spin_alpha_deg", 25.0, NumberBounds::closed(0, 90)));
  c.cn_beta_dyn_min_per_rad = num("cn_beta_dyn_min_per_deg", 0.0, {}) / units::deg;
  c.lcdp_min_per_rad = num("lcdp_min_per_deg", 0.0, {}) / units::deg;
  if (t && c.alpha_max_rad >= c.departure_alpha_rad) {  // the defaults are consistent
    throw t->error("departure_alpha_deg", "expected departure_alpha_deg > alpha_max_deg");
  }
}

void lm_read_departure(const TomlTable& root, ScreeningSpec& spec) {
  auto t = root.optional_table("departure");
  auto num = [&](const char* key, double fallback, const NumberBounds& b) {
    return (t ? t->number_or(key, fallback, b) : fallback) * units::deg;
  };
  DepartureSweep& d = spec.departure;
  d.alpha_min_rad = num("alpha_min_deg", -5.0, NumberBounds::closed(-20, 90));
  d.alpha_max_rad = num("alpha_max_deg", 45.0, NumberBounds::closed(-20, 90));
  d.alpha_step_rad = num("alpha_step_deg", 1.0, {0.0, 45.0, true, false});
  d.beta_secant_rad = num("beta_secant_deg", 5.0, NumberBounds::closed(0, 20));
  if (t && d.alpha_max_rad <= d.alpha_min_rad) {  // the defaults are consistent
    throw t->error("alpha_max_deg", "expected alpha_max_deg > alpha_min_deg");
  }
}

void lm_read_flags(const TomlTable& root, ScreeningSpec& spec) {
  auto t = root.optional_table("flags");
  if (!t) return;
  spec.flags.risk_threshold = t->number_or("risk_threshold", 1.0, NumberBounds::closed(0, 2));
  spec.flags.top_n = static_cast<int>(t->integer_or("top_n", 0, NumberBounds::closed(0, 1e6)));
}

void lm_read_rerun(const TomlTable& root, ScreeningSpec& spec, const fs::path& base) {
  auto t = root.optional_table("rerun");
  // No default here: the rerun database belongs with the screening's outputs (`vft screen -o
  // DIR` puts it in DIR), not beside the loadout matrix file, which may sit in a read-only
  // examples folder. A given `database` is relative to the file, like every path in it.
  spec.rerun.database.clear();
  if (!t) return;
  if (t->contains("database")) spec.rerun.database = lm_resolve(base, t->string("database"));
  if (t->contains("mesh_file") && t->contains("mesh_level")) {
    throw t->error("mesh_level",
                   "expected either 'mesh_file' (one mesh for every configuration) or "
                   "'mesh_level' (each configuration meshed with its own stores), not both");
  }
  if (t->contains("mesh_file")) {
    spec.rerun.mesh_file = lm_existing_file(*t, "mesh_file", base, "mesh file");
  }
  if (t->contains("mesh_level")) {
    spec.rerun.mesh_level = t->choice("mesh_level", {"coarse", "medium", "fine"});
  }
  spec.rerun.max_cases =
      static_cast<int>(t->integer_or("max_cases", 0, NumberBounds::closed(0, 1e6)));
  spec.rerun.max_duration_s = t->number_or("max_duration_s", 0.0, NumberBounds::closed(0, 3600));
  spec.rerun.ranks_per_case =
      static_cast<int>(t->integer_or("ranks_per_case", 0, NumberBounds::closed(0, 100000)));
  spec.rerun.mesh_axes =
      t->choice_or("mesh_axes", {"body", "x_aft_z_up", "x_aft_y_up"}, spec.rerun.mesh_axes);
  if (auto m = t->optional_table("markers")) {
    for (const auto& k : m->keys()) {
      spec.rerun.markers[k] =
          m->choice(k, {"slip_wall", "symmetry", "farfield", "subsonic_inflow", "subsonic_outflow",
                        "supersonic_inflow", "supersonic_outflow"});
    }
  }
  spec.rerun.flcs = t->choice_or("flcs", {"f16", "lqr", "none"}, spec.flcs);
  if (auto sv = t->optional_table("solver")) {
    // Typed here so a wrong one is this file's error; the campaign checks the values again.
    for (const auto& k : sv->keys()) {
      std::string v;
      if (k == "limiter" || k == "linear_operator" || k == "flux") {
        v = json_string(sv->string(k));
      } else if (k == "freeze_limiter_after" || k == "max_iterations" || k == "order") {
        v = std::to_string(sv->integer(k));
      } else if (k == "cfl_start" || k == "cfl_max" || k == "residual_drop_orders") {
        v = fmt::format("{:.17g}", sv->number(k, NumberBounds::positive()));
        if (v.find_first_of(".e") == std::string::npos) v += ".0";
      } else if (k == "warm_start") {
        v = sv->boolean(k) ? "true" : "false";
      } else {
        throw sv->error(k,
                        "expected a campaign [solver] key: flux, order, limiter, "
                        "freeze_limiter_after, linear_operator, cfl_start, cfl_max, "
                        "max_iterations, residual_drop_orders or warm_start");
      }
      spec.rerun.solver.emplace_back(k, v);
    }
  }
}

void lm_read_simulation(const TomlTable& root, ScreeningSpec& spec) {
  auto t = root.optional_table("simulation");
  if (!t) return;
  spec.step_s = t->number_or("step_s", spec.step_s, {0.0, 0.05, true, false});
  spec.record_every = static_cast<int>(
      t->integer_or("record_every", spec.record_every, NumberBounds::closed(1, 100)));
}

ScreeningSpec lm_read_document(const TomlDocument& doc, const fs::path& source,
                               const fs::path& base) {
  const TomlTable root = doc.root();
  ScreeningSpec spec;
  spec.source = source;
  const TomlTable s = root.table("screening");
  spec.name = s.string("name");
  if (spec.name.empty()) throw s.error("name", "expected a non-empty name");
  spec.aircraft_file = lm_existing_file(s, "aircraft", base, "aircraft file");
  spec.aircraft = read_aircraft_file(spec.aircraft_file);
  lm_read_aero(root, spec, base);
  lm_read_loadouts(root, spec);
  lm_read_conditions(root, spec);
  lm_read_maneuvers(root, spec);
  lm_read_increments(root, spec);
  lm_read_criteria(root, spec);
  lm_read_departure(root, spec);
  lm_read_flags(root, spec);
  lm_read_rerun(root, spec, base);
  lm_read_simulation(root, spec);
  doc.reject_unknown_keys();
  return spec;
}

}  // namespace

ScreeningSpec read_loadout_matrix_file(const fs::path& path) {
  const TomlDocument doc = TomlDocument::parse_file(path);
  const fs::path abs = fs::absolute(path).lexically_normal();
  return lm_read_document(doc, abs, abs.parent_path());
}

ScreeningSpec read_loadout_matrix(std::string_view text, const std::string& source_name,
                                  const fs::path& base_dir) {
  const TomlDocument doc = TomlDocument::parse_string(text, source_name);
  return lm_read_document(doc, fs::absolute(base_dir) / source_name, fs::absolute(base_dir));
}

}  // namespace vft::flightsim::screening
