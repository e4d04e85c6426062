#include "surrogate/database_source.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "core/error.hpp"
#include "core/units.hpp"
#include "surrogate/store_increments.hpp"

namespace vft::surrogate {

namespace {

AeroVariable surface_variable(const std::string& surface, const std::string& file) {
  for (AeroVariable v : {AeroVariable::elevator, AeroVariable::aileron, AeroVariable::rudder,
                         AeroVariable::leading_edge_flap, AeroVariable::trailing_edge_flap,
                         AeroVariable::speedbrake}) {
    if (vft::to_string(v) == surface) return v;
  }
  throw InputError({file, std::nullopt, std::nullopt, "deflections_deg." + surface},
                   "unknown control surface (expected elevator, aileron, rudder, "
                   "leading_edge_flap, trailing_edge_flap or speedbrake)");
}

AeroInput input_of(const db::ResultRow& r, const std::string& file) {
  AeroInput in;
  in.alpha_rad = r.alpha_deg * units::deg;
  in.beta_rad = r.beta_deg * units::deg;
  in.mach = r.mach;
  for (const auto& [surface, value] : r.deflections_deg) {
    set(in, surface_variable(surface, file), value * units::deg);
  }
  return in;
}

}  // namespace

DatabaseData dataset_from_database(db::Database& database, db::QueryFilter filter) {
  const std::string file = database.file().string();
  DatabaseData out;
  filter.status = db::RunStatus::ok;
  filter.all_runs = false;
  db::QueryFilter statics = filter;
  statics.kind = db::CaseKind::static_case;
  bool have_reference = false;
  for (const db::ResultRow& r : db::query_results(database, statics)) {
    if (!r.coefficients) continue;
    StaticPoint p;
    p.input = input_of(r, file);
    const db::Coefficients& c = *r.coefficients;
    p.value = {c.CX, c.CY, c.CZ, c.Cl, c.Cm, c.Cn};
    out.data.points.push_back(p);
    if (!have_reference && r.reference) {
      out.reference = *r.reference;
      have_reference = true;
    }
  }
  db::QueryFilter dynamics = filter;
  dynamics.kind = db::CaseKind::forced_oscillation;
  auto stmt = database.connection().prepare(
      "SELECT name, value FROM dynamic_derivatives WHERE run_id = ?1 ORDER BY name");
  for (const db::ResultRow& r : db::query_results(database, dynamics)) {
    stmt.reset();
    stmt.bind(1, r.run_id);
    // Wind-axis lift and drag derivatives of the run by rate (a pitch oscillation gives CL_q),
    // turned into the body axes the model holds below.
    std::map<AeroVariable, std::pair<std::optional<double>, std::optional<double>>> lift_drag;
    while (stmt.step()) {
      const std::string name = stmt.column_text(0);
      const std::string head = name.substr(0, name.find('+'));
      const auto us = head.find('_');
      const std::string coefficient = us == std::string::npos ? "" : head.substr(0, us);
      const int c = coefficient_index(coefficient);
      const std::string rate = us == std::string::npos ? "" : head.substr(us + 1);
      AeroVariable v = AeroVariable::q_hat;
      if (rate == "p" || rate == "p_hat") {
        v = AeroVariable::p_hat;
      } else if (rate == "r" || rate == "r_hat") {
        v = AeroVariable::r_hat;
      } else if (rate != "q" && rate != "q_hat") {
        ++out.skipped_derivatives;
        continue;
      }
      if (coefficient == "CL") {
        lift_drag[v].first = stmt.column_double(1);
        continue;
      }
      if (coefficient == "CD") {
        lift_drag[v].second = stmt.column_double(1);
        continue;
      }
      if (c < 0) {
        ++out.skipped_derivatives;
        continue;
      }
      DerivativePoint d;
      d.input = input_of(r, file);
      d.coefficient = c;
      d.rate = v;
      d.value = stmt.column_double(1);
      out.data.derivatives.push_back(d);
    }
    // The body axes at the run's mean alpha (beta 0 in a pitch oscillation): CZ = -CL cos(alpha)
    // - CD sin(alpha), CX = CL sin(alpha) - CD cos(alpha). Without a drag derivative (the
    // oscillation's analysis gives lift and pitching moment) CZ takes CL's part alone, the drag
    // derivative's share being sin(alpha) times a derivative that is itself small; CX, which is
    // mostly drag, is not estimated.
    for (const auto& [v, ld] : lift_drag) {
      if (!ld.first) {
        ++out.skipped_derivatives;
        continue;
      }
      const double a = r.alpha_deg * units::deg;
      DerivativePoint d;
      d.input = input_of(r, file);
      d.rate = v;
      d.coefficient = coefficient_index("CZ");
      d.value = -*ld.first * std::cos(a) - ld.second.value_or(0.0) * std::sin(a);
      out.data.derivatives.push_back(d);
      if (ld.second) {
        d.coefficient = coefficient_index("CX");
        d.value = *ld.first * std::sin(a) - *ld.second * std::cos(a);
        out.data.derivatives.push_back(d);
      }
    }
  }
  if (out.data.points.empty()) {
    throw InputError({file, std::nullopt, std::nullopt, ""},
                     "the selection holds no current ok static results to fit");
  }
  out.description = fmt::format("aircraft {}, configuration {}, loadout {}, component {}",
                                filter.aircraft.value_or("*"), filter.configuration.value_or("*"),
                                filter.loadout.value_or("*"), filter.component);
  return out;
}

std::vector<StoreConfiguration> store_configurations(db::Database& database,
                                                     const std::optional<std::string>& aircraft) {
  const std::string file = database.file().string();
  // One row per (configuration row, store); configurations of the same name differ in their
  // deflections, and must agree on their stores.
  auto stmt = database.connection().prepare(
      "SELECT cf.id, a.name, cf.name, s.station, s.store FROM configurations cf "
      "JOIN aircraft a ON a.id = cf.aircraft_id "
      "LEFT JOIN configuration_stores s ON s.configuration_id = cf.id "
      "WHERE (?1 IS NULL OR a.name = ?1) AND EXISTS (SELECT 1 FROM cases c JOIN runs r ON "
      "r.case_id = c.id WHERE c.configuration_id = cf.id AND c.kind = 'static' AND "
      "r.is_current = 1 AND r.status = 'ok') ORDER BY a.name, cf.name, cf.id, s.station, s.store");
  if (aircraft) {
    stmt.bind(1, *aircraft);
  } else {
    stmt.bind_null(1);
  }
  std::map<std::int64_t, StoreConfiguration> rows;
  while (stmt.step()) {
    StoreConfiguration& c = rows[stmt.column_int(0)];
    c.aircraft = stmt.column_text(1);
    c.name = stmt.column_text(2);
    if (!stmt.is_null(3)) c.stores.push_back(store_key(stmt.column_text(3), stmt.column_text(4)));
  }
  std::map<std::pair<std::string, std::string>, StoreConfiguration> by_name;
  for (auto& [id, c] : rows) {
    std::sort(c.stores.begin(), c.stores.end());
    const auto [it, fresh] = by_name.try_emplace({c.aircraft, c.name}, c);
    if (!fresh && it->second.stores != c.stores) {
      throw InputError({file, std::nullopt, std::nullopt, "configurations." + c.name},
                       fmt::format("configuration '{}' of {} has rows with different stores ({} "
                                   "and {}); a store increment needs one store set per name",
                                   c.name, c.aircraft, fmt::join(it->second.stores, ","),
                                   fmt::join(c.stores, ",")));
    }
  }
  std::vector<StoreConfiguration> out;
  for (auto& [key, c] : by_name) out.push_back(std::move(c));
  return out;
}

void add_mirror_images(Dataset& data) {
  const std::size_t n = data.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    StaticPoint p = data.points[i];
    if (p.input.beta_rad == 0.0 && p.input.controls.aileron_rad == 0.0 &&
        p.input.controls.rudder_rad == 0.0) {
      continue;
    }
    p.input.beta_rad = -p.input.beta_rad;
    p.input.controls.aileron_rad = -p.input.controls.aileron_rad;
    p.input.controls.rudder_rad = -p.input.controls.rudder_rad;
    for (int c : {1, 3, 5})
      p.value[static_cast<std::size_t>(c)] = -p.value[static_cast<std::size_t>(c)];
    data.points.push_back(p);
  }
}

}  // namespace vft::surrogate
