#include "sweeps/coupled_compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/atmosphere.hpp"
#include "core/error.hpp"
#include "flightsim/f16_models.hpp"
#include "flightsim/flcs/flcs_factory.hpp"
#include "flightsim/simulation/simulator.hpp"
#include "flightsim/simulation/trimmed_start.hpp"

namespace vft::sweeps {
namespace {

const std::vector<std::string>& compared_quantities() {
  static const std::vector<std::string> q{"alpha_rad", "beta_rad", "p_rad_s",
                                          "q_rad_s",   "r_rad_s",  "nz_g"};
  return q;
}

// Linear interpolation of column `c` of h at time t (held beyond the ends).
double interpolate_at(const flightsim::TimeHistory& h, std::size_t time_column, std::size_t c,
                      double t) {
  const std::size_t n = h.rows();
  if (t <= h.at(0, time_column)) return h.at(0, c);
  if (t >= h.at(n - 1, time_column)) return h.at(n - 1, c);
  std::size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (h.at(mid, time_column) <= t ? lo : hi) = mid;
  }
  const double t0 = h.at(lo, time_column), t1 = h.at(hi, time_column);
  const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return (1.0 - w) * h.at(lo, c) + w * h.at(hi, c);
}

}  // namespace

flightsim::TimeHistory read_history_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(SourceLocation{path.string(), std::nullopt, std::nullopt, ""},
                     "cannot be read (expected a CSV time history)");
  }
  std::string line;
  std::getline(in, line);
  std::vector<std::string> columns;
  {
    std::stringstream s(line);
    std::string name;
    while (std::getline(s, name, ',')) columns.push_back(name);
  }
  if (columns.empty() || columns.front() != "time_s") {
    throw InputError(SourceLocation{path.string(), 1, std::nullopt, ""},
                     "expected a header line starting with time_s");
  }
  flightsim::TimeHistory h(columns);
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) {
      try {
        std::size_t used = 0;
        row.push_back(std::stod(cell, &used));
        if (used != cell.size()) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        throw InputError(SourceLocation{path.string(), number, std::nullopt, ""},
                         fmt::format("'{}' is not a number", cell));
      }
    }
    if (row.size() != columns.size()) {
      throw InputError(SourceLocation{path.string(), number, std::nullopt, ""},
                       fmt::format("{} values, the header names {}", row.size(), columns.size()));
    }
    h.append(row);
  }
  if (h.rows() == 0) {
    throw InputError(SourceLocation{path.string(), std::nullopt, std::nullopt, ""},
                     "holds no rows");
  }
  return h;
}

flightsim::TimeHistory fast_simulation(const CoupledRunSpec& spec) {
  const auto aircraft = fast_aircraft(spec);
  auto flcs = flightsim::make_flcs(spec.flcs);
  const AtmosphereState air = standard_atmosphere(spec.altitude_m);
  trim::TrimTarget target;
  target.airspeed_m_s = spec.mach * air.speed_of_sound_m_s;
  target.altitude_m = spec.altitude_m;
  const auto trimmed = flightsim::trimmed_start(aircraft, *flcs, target);
  auto pilot = flightsim::make_maneuver(spec.maneuver, spec.maneuver_parameters, trimmed.pilot);
  flightsim::SimulationOptions options;
  options.step_s = spec.integration_step_s;
  options.duration_s = spec.duration_s;
  flightsim::Simulator sim(aircraft, *flcs, *pilot, options);
  return sim.run(trimmed.state).history;
}

CoupledComparison compare_histories(const flightsim::TimeHistory& coupled,
                                    const flightsim::TimeHistory& fast) {
  CoupledComparison r;
  r.quantities = compared_quantities();
  r.time_s = coupled.column("time_s");
  const std::size_t fast_time = fast.column_index("time_s");
  for (const auto& q : r.quantities) {
    std::vector<double> a;
    try {
      a = coupled.column(q);
    } catch (const std::out_of_range&) {
      throw InputError(SourceLocation{"coupled history", std::nullopt, std::nullopt, q},
                       "the coupled history has no column " + q);
    }
    const std::size_t c = fast.column_index(q);
    std::vector<double> b(r.time_s.size());
    CompareStatistic s;
    for (std::size_t k = 0; k < r.time_s.size(); ++k) {
      b[k] = interpolate_at(fast, fast_time, c, r.time_s[k]);
      const double d = a[k] - b[k];
      s.max_abs = std::max(s.max_abs, std::abs(d));
      s.rms += d * d;
    }
    s.rms = std::sqrt(s.rms / static_cast<double>(std::max<std::size_t>(1, r.time_s.size())));
    r.coupled[q] = std::move(a);
    r.fast[q] = std::move(b);
    r.statistics[q] = s;
  }
  return r;
}

void write_comparison_csv(const CoupledComparison& c, const std::filesystem::path& path) {
  std::ofstream out(path);
  out << "time_s";
  for (const auto& q : c.quantities)
    out << "," << q << "_coupled," << q << "_fast," << q << "_diff";
  out << "\n";
  for (std::size_t k = 0; k < c.time_s.size(); ++k) {
    out << fmt::format("{:.9g}", c.time_s[k]);
    for (const auto& q : c.quantities) {
      const double a = c.coupled.at(q)[k], b = c.fast.at(q)[k];
      out << fmt::format(",{:.9g},{:.9g},{:.9g}", a, b, a - b);
    }
    out << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace vft::sweeps
