#include "flightsim/screening/report_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "core/units.hpp"
#include "core/version.hpp"
#include "flightsim/screening/json_text.hpp"

namespace vft::flightsim::screening {

namespace fs = std::filesystem;

namespace {

std::string report_csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string report_num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

const std::string& report_loadout_of(const ScreeningSpec& spec, const ConditionResult& r) {
  return spec.loadouts.at(r.loadout).loadout.name;
}

const LoadoutSummary& report_summary_of(const ScreeningResults& res, const ConditionResult& r) {
  return res.loadouts.at(r.loadout);
}

std::string report_json_criterion(const CriterionResult& c) {
  return fmt::format(
      "{{\"name\": {}, \"maneuver\": {}, \"value\": {}, \"limit\": {}, \"margin\": {}, "
      "\"scale\": {}, \"risk\": {}, \"unit\": {}, \"note\": {}}}",
      json_string(c.name), json_string(c.maneuver), json_number(c.value), json_number(c.limit),
      json_number(c.margin), json_number(c.scale), json_number(c.risk), json_string(c.unit),
      json_string(c.note));
}

template <class T, class F>
std::string report_json_array(const std::vector<T>& v, F&& item, const char* sep = ", ") {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += sep;
    out += item(v[i]);
  }
  return out + "]";
}

}  // namespace

void write_text_file(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

std::vector<WorstManeuver> worst_maneuvers(const ScreeningResults& results, std::size_t n) {
  std::vector<WorstManeuver> all;
  for (std::size_t t = 0; t < results.conditions.size(); ++t) {
    const auto& c = results.conditions[t];
    for (std::size_t m = 0; m < c.maneuvers.size(); ++m)
      all.push_back({t, m, c.maneuvers[m].risk, {}});
  }
  // Equal risks (the many at 2): the more severe maneuver first (criterion.hpp).
  const auto severity = [&](const WorstManeuver& w) {
    return results.conditions[w.task].maneuvers[w.maneuver].severity;
  };
  std::stable_sort(all.begin(), all.end(), [&](const WorstManeuver& a, const WorstManeuver& b) {
    return ranks_above(a.risk, severity(a), b.risk, severity(b));
  });
  if (all.size() > n) all.resize(n);
  return all;
}

void write_summary_csv(const fs::path& path, const ScreeningSpec& spec,
                       const ScreeningResults& res) {
  std::string s =
      "loadout,increment,mach,altitude_m,airspeed_m_s,trimmed,trim_alpha_deg,risk,"
      "worst_criterion,worst_maneuver,worst_margin,worst_unit,flagged,flag_reason,mass_kg,"
      "cg_shift_x_m,cg_y_m,dIxx_kg_m2,dIzz_kg_m2\n";
  for (const auto& r : res.conditions) {
    const LoadoutSummary& l = report_summary_of(res, r);
    const CriterionResult* w = r.criteria.empty() ? nullptr : &r.criteria[r.worst];
    s += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
        report_csv_field(report_loadout_of(spec, r)), l.increment_basis, report_num(r.mach),
        report_num(r.altitude_m), report_num(r.airspeed_m_s), r.trimmed ? "yes" : "no",
        r.trimmed ? report_num(r.trim_alpha_rad / units::deg) : "", report_num(r.risk),
        w ? w->name : "", w ? report_csv_field(w->maneuver) : "", w ? report_num(w->margin) : "",
        w ? w->unit : "", r.flagged ? "yes" : "no", r.flag_reason, report_num(l.mass.mass_kg),
        report_num(l.cg_shift_m.x()), report_num(l.lateral_cg_m), report_num(l.inertia_change.xx),
        report_num(l.inertia_change.zz));
  }
  write_text_file(path, s);
}

void write_criteria_csv(const fs::path& path, const ScreeningSpec& spec,
                        const ScreeningResults& res) {
  std::string s =
      "loadout,increment,mach,altitude_m,maneuver,criterion,value,limit,margin,unit,risk,note\n";
  for (const auto& r : res.conditions) {
    for (const auto& c : r.criteria) {
      s += fmt::format(
          "{},{},{},{},{},{},{},{},{},{},{},{}\n", report_csv_field(report_loadout_of(spec, r)),
          report_summary_of(res, r).increment_basis, report_num(r.mach), report_num(r.altitude_m),
          report_csv_field(c.maneuver), c.name, report_num(c.value), report_num(c.limit),
          std::isinf(c.margin) ? std::string("-inf") : report_num(c.margin), c.unit,
          report_num(c.risk), report_csv_field(c.note));
    }
  }
  write_text_file(path, s);
}

void write_departure_csv(const fs::path& path, const ScreeningSpec& spec,
                         const ScreeningResults& res) {
  std::string s =
      "loadout,increment,mach,altitude_m,alpha_deg,Cn_beta_per_deg,Cl_beta_per_deg,"
      "Cn_da_per_deg,Cl_da_per_deg,Cn_beta_dyn_per_deg,LCDP_per_deg\n";
  for (const auto& r : res.conditions) {
    for (const auto& p0 : r.departure) {
      const DepartureParameters p = p0.per_deg();
      s += fmt::format(
          "{},{},{},{},{},{},{},{},{},{},{}\n", report_csv_field(report_loadout_of(spec, r)),
          report_summary_of(res, r).increment_basis, report_num(r.mach), report_num(r.altitude_m),
          report_num(p.alpha_rad / units::deg), report_num(p.Cn_beta), report_num(p.Cl_beta),
          report_num(p.Cn_da), report_num(p.Cl_da), report_num(p.Cn_beta_dyn), report_num(p.LCDP));
    }
  }
  write_text_file(path, s);
}

void write_json(const fs::path& path, const ScreeningSpec& spec, const ScreeningResults& res,
                const std::vector<WorstManeuver>& worst) {
  std::string s = "{\n";
  s += fmt::format("  \"format\": \"vft-screening-report\",\n  \"version\": 1,\n");
  s += fmt::format("  \"vft_version\": {},\n", json_string(std::string(version())));
  s += fmt::format("  \"name\": {},\n  \"source\": {},\n  \"aircraft\": {},\n",
                   json_string(spec.name), json_string(spec.source.string()),
                   json_string(spec.aircraft.name));
  s += fmt::format(
      "  \"aero\": {},\n",
      json_string(spec.surrogate_file ? spec.surrogate_file->string() : spec.aero_model));
  s += fmt::format("  \"flags\": {{\"risk_threshold\": {}, \"top_n\": {}}},\n",
                   json_number(spec.flags.risk_threshold), spec.flags.top_n);
  s += "  \"maneuvers\": " +
       report_json_array(
           spec.maneuvers,
           [](const ManeuverSpec& m) {
             std::string p = "{";
             bool first = true;
             for (const auto& [k, v] : m.params) {
               p += fmt::format("{}{}: {}", first ? "" : ", ", json_string(k), json_number(v));
               first = false;
             }
             return fmt::format(
                 "{{\"label\": {}, \"name\": {}, \"duration_s\": {}, \"parameters\": {}}}}}",
                 json_string(m.label), json_string(m.name), json_number(m.duration_s), p);
           }) +
       ",\n";
  s +=
      "  \"loadouts\": " +
      report_json_array(
          res.loadouts,
          [](const LoadoutSummary& l) {
            const InertiaComponents j = l.mass.components();
            return fmt::format(
                "{{\"name\": {}, \"stores\": {}, \"increment\": {}, \"estimated\": {}, "
                "\"increment_missing\": {}, \"mass_kg\": {}, \"cg_m\": [{}, {}, {}], "
                "\"cg_shift_m\": [{}, {}, {}], \"inertia_kg_m2\": {{\"xx\": {}, \"yy\": {}, "
                "\"zz\": {}, \"xy\": {}, \"xz\": {}, \"yz\": {}}}, \"inertia_change_kg_m2\": "
                "{{\"xx\": {}, \"yy\": {}, \"zz\": {}, \"xz\": {}}}, \"lateral_cg_m\": {}}}",
                json_string(l.loadout.name), json_string(canonical_loadout_key(l.loadout)),
                json_string(l.increment_basis), l.increment_basis == "estimated" ? "true" : "false",
                report_json_array(l.increment_missing,
                                  [](const std::string& m) { return json_string(m); }),
                json_number(l.mass.mass_kg), json_number(l.mass.cg_m.x()),
                json_number(l.mass.cg_m.y()), json_number(l.mass.cg_m.z()),
                json_number(l.cg_shift_m.x()), json_number(l.cg_shift_m.y()),
                json_number(l.cg_shift_m.z()), json_number(j.xx), json_number(j.yy),
                json_number(j.zz), json_number(j.xy), json_number(j.xz), json_number(j.yz),
                json_number(l.inertia_change.xx), json_number(l.inertia_change.yy),
                json_number(l.inertia_change.zz), json_number(l.inertia_change.xz),
                json_number(l.lateral_cg_m));
          },
          ",\n    ") +
      ",\n";
  s += "  \"results\": " +
       report_json_array(
           res.conditions,
           [&](const ConditionResult& r) {
             const std::string modes = report_json_array(r.modes, [](const trim::Mode& m) {
               return fmt::format(
                   "{{\"kind\": {}, \"real\": {}, \"imag\": {}, \"frequency_rad_s\": {}, "
                   "\"damping\": {}, \"stable\": {}}}",
                   json_string(trim::to_string(m.kind)), json_number(m.eigenvalue.real()),
                   json_number(m.eigenvalue.imag()), json_number(m.natural_frequency_rad_s),
                   json_number(m.damping_ratio), m.stable ? "true" : "false");
             });
             const std::string fq =
                 report_json_array(r.flying_qualities.criteria, [](const trim::CriterionResult& c) {
                   return fmt::format(
                       "{{\"name\": {}, \"value\": {}, \"level\": {}, \"margin_to_level1\": {}, "
                       "\"note\": {}}}",
                       json_string(c.name), json_number(c.value), c.level,
                       json_number(c.margin_to_level1), json_string(c.note));
                 });
             const std::string man = report_json_array(r.maneuvers, [](const ManeuverOutcome& m) {
               const ManeuverSummary& u = m.summary;
               return fmt::format(
                   "{{\"label\": {}, \"risk\": {}, \"alpha_max_deg\": {}, \"beta_max_deg\": {}, "
                   "\"p_max_deg_s\": {}, \"r_max_deg_s\": {}, \"nz_min_g\": {}, \"nz_max_g\": "
                   "{}, \"airspeed_min_m_s\": {}, \"finite\": {}}}",
                   json_string(m.label), json_number(m.risk),
                   json_number(u.alpha_max_rad / units::deg),
                   json_number(u.beta_max_abs_rad / units::deg),
                   json_number(u.p_max_abs_rad_s / units::deg),
                   json_number(u.r_max_abs_rad_s / units::deg), json_number(u.nz_min_g),
                   json_number(u.nz_max_g), json_number(u.airspeed_min_m_s),
                   u.finite ? "true" : "false");
             });
             return fmt::format(
                 "{{\"loadout\": {}, \"increment\": {}, \"mach\": {}, \"altitude_m\": {}, "
                 "\"airspeed_m_s\": {}, \"trimmed\": {}, \"trim_message\": {}, "
                 "\"trim\": {{\"alpha_deg\": {}, \"elevator_deg\": {}, \"aileron_deg\": {}, "
                 "\"rudder_deg\": {}, \"throttle\": {}}}, \"risk\": {}, \"flagged\": {}, "
                 "\"flag_reason\": {}, \"worst\": {}, \"maneuver_alpha_range_deg\": [{}, {}], "
                 "\"criteria\": {}, \"maneuvers\": {}, \"modes\": {}, \"flying_qualities\": {}}}",
                 json_string(report_loadout_of(spec, r)),
                 json_string(res.loadouts.at(r.loadout).increment_basis), json_number(r.mach),
                 json_number(r.altitude_m), json_number(r.airspeed_m_s),
                 r.trimmed ? "true" : "false", json_string(r.trim_message),
                 json_number(r.trim_alpha_rad / units::deg),
                 json_number(r.trim_elevator_rad / units::deg),
                 json_number(r.trim_aileron_rad / units::deg),
                 json_number(r.trim_rudder_rad / units::deg), json_number(r.trim_throttle),
                 json_number(r.risk), r.flagged ? "true" : "false", json_string(r.flag_reason),
                 r.criteria.empty() ? std::string("null")
                                    : report_json_criterion(r.criteria[r.worst]),
                 json_number(r.maneuver_alpha_min_rad / units::deg),
                 json_number(r.maneuver_alpha_max_rad / units::deg),
                 report_json_array(r.criteria, report_json_criterion), man, modes, fq);
           },
           ",\n    ") +
       ",\n";
  s += "  \"worst_maneuvers\": " +
       report_json_array(
           worst,
           [&](const WorstManeuver& w) {
             const ConditionResult& r = res.conditions.at(w.task);
             return fmt::format(
                 "{{\"loadout\": {}, \"mach\": {}, \"altitude_m\": {}, \"maneuver\": {}, "
                 "\"risk\": {}, \"history\": {}}}",
                 json_string(report_loadout_of(spec, r)), json_number(r.mach),
                 json_number(r.altitude_m), json_string(spec.maneuvers.at(w.maneuver).label),
                 json_number(w.risk), json_string(w.history_file));
           }) +
       "\n}\n";
  write_text_file(path, s);
}

}  // namespace vft::flightsim::screening
