#include "cli/maneuver_summary.hpp"

#include <numbers>

#include "cli/solve_summary.hpp"
#include "db/result_shard.hpp"

namespace vft::cli {

void write_maneuver_shard(const std::filesystem::path& path, const solver::SolverCase& c,
                          const sweeps::ManeuverSpec& spec, const sweeps::ManeuverReplayResult& r,
                          const std::string& started_at) {
  UnsteadyCase u;
  u.kind = db::CaseKind::prescribed_maneuver;
  u.motion = {{"time_history", spec.history.filename().string()},
              {"start_time_s", r.start_time_s},
              {"time_step_s", r.time_step_s},
              {"steps", r.steps},
              {"surfaces", r.surfaces}};
  // The replay starts at the history's first sample, not at the case file's flow angles.
  if (!r.history.empty()) {
    u.alpha_deg = r.history.front().alpha_rad * 180.0 / std::numbers::pi;
    u.beta_deg = r.history.front().beta_rad * 180.0 / std::numbers::pi;
  }
  db::ResultShard s = unsteady_shard(c, u, started_at, r.wall_s, r.ranks);
  s.run.convergence = {{"steps", r.steps},
                       {"inner_iterations", r.inner_iterations},
                       {"steady_iterations", r.steady_iterations},
                       {"converged", r.steps > 0}};
  if (!r.history.empty()) {
    const auto& f = r.history.front();
    AeroCoefficients first;
    first.CX = f.CX;
    first.CY = f.CY;
    first.CZ = f.CZ;
    first.Cl = f.Cl;
    first.Cm = f.Cm;
    first.Cn = f.Cn;
    s.results->total =
        db::with_wind_axes(first, s.case_info.condition.alpha_deg, s.case_info.condition.beta_deg);
  }
  for (const auto& out : r.outputs) {
    if (out.filename() != "maneuver.h5") continue;
    std::vector<std::string> datasets = {"time", "alpha", "beta", "p",  "q",  "r",  "CL",
                                         "CD",   "CX",    "CY",   "CZ", "Cl", "Cm", "Cn"};
    for (const auto& name : r.surfaces) datasets.push_back("deflection_" + name);
    for (const auto& d : datasets) {
      s.hdf5.push_back({"time_history", relative_to_shard(out, path), "/history/" + d});
    }
  }
  db::write_result_shard(path, s);
}

}  // namespace vft::cli
