#include "cli/coupled_summary.hpp"

#include <numbers>

#include "cli/solve_summary.hpp"
#include "db/result_shard.hpp"

namespace vft::cli {

void write_coupled_shard(const std::filesystem::path& path, const solver::SolverCase& c,
                         const sweeps::CoupledRunSpec& spec, const sweeps::CoupledRunResult& r,
                         const std::string& started_at) {
  UnsteadyCase u;
  u.kind = db::CaseKind::coupled;
  u.motion = {{"maneuver", spec.maneuver},
              {"flcs", spec.flcs},
              {"aero", spec.aero_model_file.empty() ? spec.aero : "aero_model"},
              {"duration_s", spec.duration_s},
              {"time_step_s", spec.time_step_s},
              {"corrector_passes", spec.corrector_passes},
              {"control_increments", spec.control_increments}};
  if (!spec.aero_model_file.empty()) u.motion["aero_model"] = spec.aero_model_file.string();
  if (!spec.maneuver_parameters.empty()) u.motion["parameters"] = spec.maneuver_parameters;
  // The aircraft flies from its trim at the run's Mach, not from the case file's flow.
  u.mach = spec.mach;
  u.alpha_deg = r.trim_alpha_rad * 180.0 / std::numbers::pi;
  db::ResultShard s = unsteady_shard(c, u, started_at, r.wall_s, r.ranks);
  s.run.convergence = {{"steps", r.steps},
                       {"steps_this_run", r.steps_this_run},
                       {"inner_iterations", r.inner_iterations},
                       {"steady_iterations", r.steady_iterations},
                       {"converged", r.steps > 0}};
  const auto& h = r.history;
  if (h.rows() > 0) {
    AeroCoefficients first;
    first.CX = h.at(0, h.column_index("CFD_CX"));
    first.CY = h.at(0, h.column_index("CFD_CY"));
    first.CZ = h.at(0, h.column_index("CFD_CZ"));
    first.Cl = h.at(0, h.column_index("CFD_Cl"));
    first.Cm = h.at(0, h.column_index("CFD_Cm"));
    first.Cn = h.at(0, h.column_index("CFD_Cn"));
    s.results->total = db::with_wind_axes(first, s.case_info.condition.alpha_deg, 0.0);
  }
  for (const auto& out : r.outputs) {
    if (out.filename() != "coupled.h5") continue;
    for (const auto& column : h.columns()) {
      s.hdf5.push_back({"time_history", relative_to_shard(out, path), "/time_history/" + column});
    }
  }
  db::write_result_shard(path, s);
}

}  // namespace vft::cli
