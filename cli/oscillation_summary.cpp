#include "cli/oscillation_summary.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cli/solve_summary.hpp"
#include "db/result_shard.hpp"

namespace vft::cli {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Mean of each coefficient over the last cycle: samples equally spaced over one period, so the
// arithmetic mean is the zeroth harmonic.
db::Coefficients last_cycle_mean(const sweeps::ForcedOscillationResult& r) {
  db::Coefficients m;
  const std::size_t n =
      std::min<std::size_t>(static_cast<std::size_t>(r.steps_per_cycle), r.history.size());
  if (n == 0) return m;
  for (std::size_t k = r.history.size() - n; k < r.history.size(); ++k) {
    const auto& s = r.history[k];
    m.CX += s.CX;
    m.CY += s.CY;
    m.CZ += s.CZ;
    m.Cl += s.Cl;
    m.Cm += s.Cm;
    m.Cn += s.Cn;
    m.CL += s.CL;
    m.CD += s.CD;
  }
  const double inv = 1.0 / static_cast<double>(n);
  for (double* v : {&m.CX, &m.CY, &m.CZ, &m.Cl, &m.Cm, &m.Cn, &m.CL, &m.CD}) *v *= inv;
  return m;
}

nlohmann::json motion_json(const sweeps::ForcedOscillationResult& r) {
  return {{"axis", r.kind},
          {"amplitude_deg", r.amplitude_rad * kDeg},
          {"reduced_frequency", r.reduced_frequency},
          {"omega_rad_s", r.omega_rad_s},
          {"steps_per_cycle", r.steps_per_cycle}};
}

}  // namespace

nlohmann::json oscillation_summary_json(const solver::SolverCase& c,
                                        const sweeps::ForcedOscillationResult& r) {
  nlohmann::json harmonics = nlohmann::json::object();
  for (const auto& [name, f] : r.harmonics) {
    harmonics[name] = {
        {"mean", f.mean}, {"in_phase", f.in_phase}, {"out_of_phase", f.out_of_phase}};
  }
  return {{"case", c.source.string()},
          {"kind", "forced_oscillation"},
          {"motion", motion_json(r)},
          {"mach", c.flow.mach},
          {"mean_alpha_deg", r.mean_alpha_rad * kDeg},
          {"cycles", r.cycles},
          {"periodic", r.periodic},
          {"cycle_change", r.cycle_change},
          {"cycle_harmonic_change", r.cycle_harmonic_change},
          {"steady_iterations", r.steady_iterations},
          {"inner_iterations", r.inner_iterations},
          {"harmonics", harmonics},
          {"derivatives_per_rad", r.derivatives},
          {"wall_s", r.wall_s},
          {"ranks", r.ranks}};
}

void write_oscillation_shard(const std::filesystem::path& path, const solver::SolverCase& c,
                             const sweeps::ForcedOscillationResult& r,
                             const std::string& started_at) {
  UnsteadyCase u;
  u.kind = db::CaseKind::forced_oscillation;
  u.motion = motion_json(r);
  db::ResultShard s = unsteady_shard(c, u, started_at, r.wall_s, r.ranks);
  s.run.convergence = {{"cycles", r.cycles},
                       {"periodic", r.periodic},
                       {"last_cycle_change", r.cycle_change.empty() ? 0.0 : r.cycle_change.back()},
                       {"last_cycle_harmonic_change",
                        r.cycle_harmonic_change.empty() ? 0.0 : r.cycle_harmonic_change.back()},
                       {"steady_iterations", r.steady_iterations},
                       {"inner_iterations", r.inner_iterations},
                       {"converged", r.periodic}};
  s.results->total = last_cycle_mean(r);
  for (const auto& [name, value] : r.derivatives) {
    s.derivatives.push_back({name, value, r.reduced_frequency, r.amplitude_rad * kDeg});
  }
  for (const auto& out : r.outputs) {
    if (out.filename() != "oscillation.h5") continue;
    for (const char* coefficient : {"CL", "Cm"}) {
      s.hdf5.push_back(
          {"time_history", relative_to_shard(out, path), std::string("/history/") + coefficient});
    }
  }
  db::write_result_shard(path, s);
}

}  // namespace vft::cli
