#include "db/query.hpp"

#include <fmt/format.h>

#include <charconv>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace vft::db {

namespace {

double parse_number(const std::string& s, const std::string& what) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) {
    throw std::invalid_argument(fmt::format("{}: expected a number, got \"{}\"", what, s));
  }
  return v;
}

}  // namespace

Range parse_range(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) return Range::exactly(parse_number(text, what));
  const Range r{parse_number(text.substr(0, colon), what),
                parse_number(text.substr(colon + 1), what)};
  if (r.max < r.min) {
    throw std::invalid_argument(fmt::format("{}: empty interval \"{}\" (min > max)", what, text));
  }
  return r;
}

const std::vector<std::string>& coefficient_names() {
  static const std::vector<std::string> names = {"CX", "CY", "CZ", "Cl",     "Cm",
                                                 "Cn", "CL", "CD", "CY_wind"};
  return names;
}

double coefficient(const Coefficients& c, const std::string& name) {
  if (name == "CX") return c.CX;
  if (name == "CY") return c.CY;
  if (name == "CZ") return c.CZ;
  if (name == "Cl") return c.Cl;
  if (name == "Cm") return c.Cm;
  if (name == "Cn") return c.Cn;
  if (name == "CL") return c.CL;
  if (name == "CD") return c.CD;
  if (name == "CY_wind") return c.CY_wind;
  throw std::invalid_argument(fmt::format(
      "unknown coefficient \"{}\" (expected one of CX CY CZ Cl Cm Cn CL CD CY_wind)", name));
}

std::vector<ResultRow> query_results(Database& db, const QueryFilter& f) {
  // The SQL text depends only on which filters are present; every value is a bound parameter.
  std::string sql =
      "SELECT c.case_key, a.name, cf.name, cf.loadout, cf.deflections_json, c.kind, c.mach, "
      "c.alpha_deg, c.beta_deg, r.id, r.is_current, r.status, r.failure_reason, "
      "res.CX, res.CY, res.CZ, res.Cl_roll, res.Cm, res.Cn, res.CL, res.CD, res.CY_wind, "
      "res.ref_area_m2, res.ref_span_m, res.ref_chord_m, res.mrp_x_m, res.mrp_y_m, res.mrp_z_m "
      "FROM configurations cf "
      "JOIN aircraft a ON a.id = cf.aircraft_id "
      "JOIN cases c ON c.configuration_id = cf.id "
      "JOIN runs r ON r.case_id = c.id ";
  sql += f.all_runs ? "" : "AND r.is_current = 1 ";
  sql += "LEFT JOIN results res ON res.run_id = r.id AND res.component = ? WHERE 1 ";
  if (f.aircraft) sql += "AND a.name = ? ";
  if (f.configuration) sql += "AND cf.name = ? ";
  if (f.loadout) sql += "AND cf.loadout = ? ";
  if (f.kind) sql += "AND c.kind = ? ";
  if (f.mach) sql += "AND c.mach BETWEEN ? AND ? ";
  if (f.alpha_deg) sql += "AND c.alpha_deg BETWEEN ? AND ? ";
  if (f.beta_deg) sql += "AND c.beta_deg BETWEEN ? AND ? ";
  for (std::size_t i = 0; i < f.deflections_deg.size(); ++i) {
    sql +=
        "AND EXISTS (SELECT 1 FROM configuration_deflections d WHERE d.configuration_id = cf.id "
        "AND d.surface = ? AND d.deflection_deg BETWEEN ? AND ?) ";
  }
  if (f.status) sql += "AND r.status = ? ";
  sql += "ORDER BY a.name, cf.name, cf.loadout, c.mach, c.beta_deg, c.alpha_deg, r.id";

  Statement s = db.connection().prepare(sql);
  int p = 1;
  s.bind(p++, f.component);
  if (f.aircraft) s.bind(p++, *f.aircraft);
  if (f.configuration) s.bind(p++, *f.configuration);
  if (f.loadout) s.bind(p++, *f.loadout);
  if (f.kind) s.bind(p++, to_string(*f.kind));
  for (const auto* r : {&f.mach, &f.alpha_deg, &f.beta_deg}) {
    if (*r) {
      s.bind(p++, (*r)->min);
      s.bind(p++, (*r)->max);
    }
  }
  for (const auto& [surface, r] : f.deflections_deg) {
    s.bind(p++, surface);
    s.bind(p++, r.min);
    s.bind(p++, r.max);
  }
  if (f.status) s.bind(p++, to_string(*f.status));

  std::vector<ResultRow> rows;
  while (s.step()) {
    ResultRow r;
    r.case_key = s.column_text(0);
    r.aircraft = s.column_text(1);
    r.configuration = s.column_text(2);
    r.loadout = s.column_text(3);
    const nlohmann::json deflections = nlohmann::json::parse(s.column_text(4));
    for (auto it = deflections.begin(); it != deflections.end(); ++it) {
      r.deflections_deg[it.key()] = it.value().get<double>();
    }
    r.kind = case_kind_from_string(s.column_text(5)).value_or(CaseKind::static_case);
    r.mach = s.column_double(6);
    r.alpha_deg = s.column_double(7);
    r.beta_deg = s.column_double(8);
    r.run_id = s.column_int(9);
    r.is_current = s.column_int(10) == 1;
    r.status = run_status_from_string(s.column_text(11)).value_or(RunStatus::failed);
    r.failure_reason = s.column_text(12);
    if (!s.is_null(13)) {
      r.coefficients = Coefficients{s.column_double(13), s.column_double(14), s.column_double(15),
                                    s.column_double(16), s.column_double(17), s.column_double(18),
                                    s.column_double(19), s.column_double(20), s.column_double(21)};
      ReferenceGeometry g;
      g.area_m2 = s.column_double(22);
      g.span_m = s.column_double(23);
      g.chord_m = s.column_double(24);
      g.moment_reference_m = {s.column_double(25), s.column_double(26), s.column_double(27)};
      r.reference = g;
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<DerivativeRow> query_derivatives(Database& db, const QueryFilter& filter) {
  Statement s = db.connection().prepare(
      "SELECT name, value, reduced_frequency, amplitude_deg FROM dynamic_derivatives "
      "WHERE run_id = ? ORDER BY name");
  std::vector<DerivativeRow> rows;
  for (const ResultRow& r : query_results(db, filter)) {
    s.bind(1, r.run_id);
    while (s.step()) {
      rows.push_back({r,
                      {s.column_text(0), s.column_double(1), s.column_optional_double(2),
                       s.column_optional_double(3)}});
    }
    s.reset();
  }
  return rows;
}

}  // namespace vft::db
