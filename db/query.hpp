// Reading results back: filters on configuration, kind, Mach, alpha, beta, deflections and run
// status, always as bound parameters (a filter value is data, never SQL).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "db/result_shard.hpp"

namespace vft::db {

// A closed interval; a single value v is [v - tol, v + tol] (see exactly()).
struct Range {
  double min = 0;
  double max = 0;
  // Values read from shards round-trip exactly; the tolerance only absorbs decimal printing.
  static Range exactly(double v, double tol = 1e-9) { return {v - tol, v + tol}; }
  bool contains(double x) const { return x >= min && x <= max; }
};

// "0.8" (a value) or "0.6:0.9" (an interval); `what` names the option in the error.
Range parse_range(const std::string& text, const std::string& what);

struct QueryFilter {
  std::optional<std::string> aircraft;
  std::optional<std::string> configuration;
  std::optional<std::string> loadout;
  std::optional<CaseKind> kind;
  std::optional<Range> mach, alpha_deg, beta_deg;
  std::map<std::string, Range> deflections_deg;  // the configuration has this surface in range
  std::optional<RunStatus> status;
  std::string component = "total";
  bool all_runs = false;  // every run instead of the current run of each case
};

struct ResultRow {
  std::string case_key;
  std::string aircraft, configuration, loadout;
  std::map<std::string, double> deflections_deg;
  CaseKind kind = CaseKind::static_case;
  double mach = 0, alpha_deg = 0, beta_deg = 0;
  std::int64_t run_id = 0;
  bool is_current = false;
  RunStatus status = RunStatus::ok;
  std::string failure_reason;
  std::optional<Coefficients> coefficients;  // absent for failed runs
  std::optional<ReferenceGeometry> reference;
};

// Ordered by aircraft, configuration, loadout, Mach, beta, alpha, run id.
std::vector<ResultRow> query_results(Database& db, const QueryFilter& filter);

// The dynamic derivatives of the runs query_results finds (one row per derivative, by name within
// a run), in the same order.
struct DerivativeRow {
  ResultRow result;
  DynamicDerivative derivative;
};
std::vector<DerivativeRow> query_derivatives(Database& db, const QueryFilter& filter);

// The coefficient names a ResultRow and reference data know: CX CY CZ Cl Cm Cn CL CD CY_wind.
const std::vector<std::string>& coefficient_names();
double coefficient(const Coefficients& c, const std::string& name);  // invalid_argument if unknown

}  // namespace vft::db
