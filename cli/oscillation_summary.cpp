#include "cli/oscillation_summary.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cli/solve_summary.hpp"
#include "core/version.hpp"
#include "db/result_shard.hpp"
#include "solver/mesh/read_mesh.hpp"
#include "solver/steady/flow_setup.hpp"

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
  db::ResultShard s;
  s.case_info =
      solve_shard_case(c, static_cast<std::int64_t>(solver::read_mesh(c.mesh_file).node_count()));
  s.case_info.kind = db::CaseKind::forced_oscillation;
  s.case_info.motion = motion_json(r);
  s.case_info.key = db::case_key(s.case_info);
  s.run.status = db::RunStatus::ok;
  s.run.started_at = started_at;
  s.run.finished_at = db::utc_timestamp_now();
  s.run.wall_time_s = r.wall_s;
  s.run.ranks = r.ranks;
  fill_run_provenance(s.run);
  s.run.convergence = {{"cycles", r.cycles},
                       {"periodic", r.periodic},
                       {"last_cycle_change", r.cycle_change.empty() ? 0.0 : r.cycle_change.back()},
                       {"steady_iterations", r.steady_iterations},
                       {"inner_iterations", r.inner_iterations},
                       {"converged", r.periodic}};
  db::ShardResults results;
  // The moment reference in body axes, as every other result states it.
  results.reference = c.reference;
  results.reference.moment_reference_m =
      solver::body_from_mesh(c.mesh_axes) * c.reference.moment_reference_m;
  results.total = last_cycle_mean(r);
  s.results = results;
  for (const auto& [name, value] : r.derivatives) {
    s.derivatives.push_back({name, value, r.reduced_frequency, r.amplitude_rad * kDeg});
  }
  const auto folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  for (const auto& out : r.outputs) {
    if (out.filename() != "oscillation.h5") continue;
    for (const char* coefficient : {"CL", "Cm"}) {
      s.hdf5.push_back({"time_history", std::filesystem::relative(out, folder),
                        std::string("/history/") + coefficient});
    }
  }
  db::write_result_shard(path, s);
}

}  // namespace vft::cli
