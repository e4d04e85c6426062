#include "cli/coupled_summary.hpp"

#include <numbers>

#include "cli/solve_summary.hpp"
#include "db/result_shard.hpp"
#include "solver/mesh/read_mesh.hpp"
#include "solver/steady/flow_setup.hpp"

namespace vft::cli {

void write_coupled_shard(const std::filesystem::path& path, const solver::SolverCase& c,
                         const sweeps::CoupledRunSpec& spec, const sweeps::CoupledRunResult& r,
                         const std::string& started_at) {
  db::ResultShard s;
  s.case_info =
      solve_shard_case(c, static_cast<std::int64_t>(solver::read_mesh(c.mesh_file).node_count()));
  s.case_info.kind = db::CaseKind::coupled;
  nlohmann::json motion = {{"maneuver", spec.maneuver},
                           {"flcs", spec.flcs},
                           {"aero", spec.aero},
                           {"duration_s", spec.duration_s},
                           {"time_step_s", spec.time_step_s},
                           {"corrector_passes", spec.corrector_passes},
                           {"control_increments", spec.control_increments}};
  if (!spec.maneuver_parameters.empty()) motion["parameters"] = spec.maneuver_parameters;
  s.case_info.motion = motion;
  s.case_info.condition.mach = spec.mach;
  s.case_info.condition.alpha_deg = r.trim_alpha_rad * 180.0 / std::numbers::pi;
  s.case_info.key = db::case_key(s.case_info);
  s.run.status = db::RunStatus::ok;
  s.run.started_at = started_at;
  s.run.finished_at = db::utc_timestamp_now();
  s.run.wall_time_s = r.wall_s;
  s.run.ranks = r.ranks;
  fill_run_provenance(s.run);
  s.run.convergence = {{"steps", r.steps},
                       {"steps_this_run", r.steps_this_run},
                       {"inner_iterations", r.inner_iterations},
                       {"steady_iterations", r.steady_iterations},
                       {"converged", r.steps > 0}};
  db::ShardResults results;
  results.reference = c.reference;
  results.reference.moment_reference_m =
      solver::body_from_mesh(c.mesh_axes) * c.reference.moment_reference_m;
  const auto& h = r.history;
  if (h.rows() > 0) {
    AeroCoefficients first;
    first.CX = h.at(0, h.column_index("CFD_CX"));
    first.CY = h.at(0, h.column_index("CFD_CY"));
    first.CZ = h.at(0, h.column_index("CFD_CZ"));
    first.Cl = h.at(0, h.column_index("CFD_Cl"));
    first.Cm = h.at(0, h.column_index("CFD_Cm"));
    first.Cn = h.at(0, h.column_index("CFD_Cn"));
    results.total = db::with_wind_axes(first, s.case_info.condition.alpha_deg, 0.0);
  }
  s.results = results;
  const auto folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  for (const auto& out : r.outputs) {
    if (out.filename() != "coupled.h5") continue;
    for (const auto& column : h.columns()) {
      s.hdf5.push_back(
          {"time_history", std::filesystem::relative(out, folder), "/time_history/" + column});
    }
  }
  db::write_result_shard(path, s);
}

}  // namespace vft::cli
