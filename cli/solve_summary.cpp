#include "cli/solve_summary.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>

#include "core/version.hpp"
#include "db/result_shard.hpp"
#include "db/sha256.hpp"
#include "solver/mesh/read_mesh.hpp"
#include "solver/steady/flow_setup.hpp"

namespace vft::cli {
namespace {

nlohmann::json coefficients_json(const solver::ComponentCoefficients& c) {
  const auto& b = c.body;
  const auto& m = b.reference.moment_reference_m;
  return {{"CX", b.CX},           {"CY", b.CY},
          {"CZ", b.CZ},           {"Cl", b.Cl},
          {"Cm", b.Cm},           {"Cn", b.Cn},
          {"CL", c.wind.CL},      {"CD", c.wind.CD},
          {"CY_wind", c.wind.CY}, {"moment_reference_m", {m(0), m(1), m(2)}}};
}

db::Coefficients shard_coefficients(const solver::ComponentCoefficients& c) {
  db::Coefficients s;
  s.CX = c.body.CX;
  s.CY = c.body.CY;
  s.CZ = c.body.CZ;
  s.Cl = c.body.Cl;
  s.Cm = c.body.Cm;
  s.Cn = c.body.Cn;
  s.CL = c.wind.CL;
  s.CD = c.wind.CD;
  s.CY_wind = c.wind.CY;
  return s;
}

std::string utc_timestamp(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string file_hash(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return db::sha256_hex(bytes.str());
}

nlohmann::json numerics_json(const solver::SolverCase& c) {
  const auto& n = c.numerics;
  return {{"flux", n.flux},
          {"order", n.order},
          {"limiter", n.limiter},
          {"venkatakrishnan_k", n.venkatakrishnan_k},
          {"freeze_limiter_after", n.freeze_limiter_after},
          {"entropy_fix", n.entropy_fix},
          {"cfl_start", n.cfl_start},
          {"cfl_max", n.cfl_max},
          {"first_order_iterations", n.first_order_iterations},
          {"residual_drop_orders", c.convergence.residual_drop_orders},
          {"max_iterations", c.convergence.max_iterations},
          {"extrude_2d_thickness", c.extrude_2d_thickness ? *c.extrude_2d_thickness : 0.0}};
}

}  // namespace

db::ShardCase solve_shard_case(const solver::SolverCase& c, std::int64_t node_count) {
  db::ShardCase k;
  k.kind = db::CaseKind::static_case;
  k.configuration.aircraft = c.identity.aircraft;
  k.configuration.name = c.identity.configuration;
  k.configuration.loadout = c.identity.loadout;
  k.configuration.deflections_deg = c.identity.deflections_deg;
  k.mesh.hash = file_hash(c.mesh_file);
  k.mesh.level = c.identity.mesh_level;
  k.mesh.node_count = node_count;
  k.condition.mach = c.flow.mach;
  k.condition.alpha_deg = c.flow.alpha_deg;
  k.condition.beta_deg = c.flow.beta_deg;
  // Inviscid: the altitude matters only through p and T, which the options record.
  k.condition.altitude_m = c.identity.altitude_m ? *c.identity.altitude_m : 0.0;
  k.motion = nullptr;
  k.solver_options = numerics_json(c);
  k.solver_options["pressure_pa"] = c.flow.pressure_Pa;
  k.solver_options["temperature_k"] = c.flow.temperature_K;
  k.code_version = std::string(vft::version());
  k.key = db::case_key(k);
  return k;
}

void write_solve_shard(const std::filesystem::path& path, const solver::SolverCase& c,
                       const solver::CaseRunResult& r) {
  db::ResultShard s;
  s.case_info = solve_shard_case(c, r.node_count);
  const auto now = std::chrono::system_clock::now();
  s.run.status = db::RunStatus::ok;
  s.run.finished_at = utc_timestamp(now);
  s.run.started_at =
      utc_timestamp(now - std::chrono::duration_cast<std::chrono::system_clock::duration>(
                              std::chrono::duration<double>(r.wall_s)));
  s.run.wall_time_s = r.wall_s;
  s.run.ranks = r.ranks;
  fill_run_provenance(s.run);
  s.run.convergence = {{"iterations", r.steady.iterations},
                       {"residual_drop_orders", r.steady.residual_drop_orders},
                       {"stop_reason", solver::name(r.steady.reason)},
                       {"converged", r.steady.reason != solver::StopReason::max_iterations}};
  db::ShardResults results;
  results.reference = r.loads.total.body.reference;
  results.total = shard_coefficients(r.loads.total);
  for (const auto& [name, coeffs] : r.loads.components) {
    results.components[name] = shard_coefficients(coeffs);
  }
  s.results = results;
  for (const auto& out : r.outputs) {
    if (out.filename() == "fields.h5") {
      s.hdf5.push_back({"surface_field", relative_to_shard(out, path), "/fields/cp"});
    }
  }
  db::write_result_shard(path, s);
}

void write_failed_solve_shard(const std::filesystem::path& path,
                              const std::filesystem::path& case_file, const std::string& reason) {
  const auto c = solver::read_case_file(case_file);
  db::ResultShard s;
  s.case_info =
      solve_shard_case(c, static_cast<std::int64_t>(solver::read_mesh(c.mesh_file).node_count()));
  const auto now = utc_timestamp(std::chrono::system_clock::now());
  s.run.status = db::RunStatus::failed;
  s.run.failure_reason = reason;
  s.run.started_at = now;
  s.run.finished_at = now;
  fill_run_provenance(s.run);
  db::write_result_shard(path, s);
}

void fill_run_provenance(db::ShardRun& run) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  run.host = host;
  run.vft_version = std::string(vft::version());
  run.git_sha = std::string(vft::git_sha());
}

db::ResultShard unsteady_shard(const solver::SolverCase& c, const UnsteadyCase& u,
                               const std::string& started_at, double wall_s, int ranks) {
  db::ResultShard s;
  s.case_info =
      solve_shard_case(c, static_cast<std::int64_t>(solver::read_mesh(c.mesh_file).node_count()));
  s.case_info.kind = u.kind;
  s.case_info.motion = u.motion;
  auto& condition = s.case_info.condition;
  if (u.mach) condition.mach = *u.mach;
  if (u.alpha_deg) condition.alpha_deg = *u.alpha_deg;
  if (u.beta_deg) condition.beta_deg = *u.beta_deg;
  s.case_info.key = db::case_key(s.case_info);
  s.run.status = db::RunStatus::ok;
  s.run.started_at = started_at;
  s.run.finished_at = db::utc_timestamp_now();
  s.run.wall_time_s = wall_s;
  s.run.ranks = ranks;
  fill_run_provenance(s.run);
  db::ShardResults results;
  results.reference = c.reference;
  results.reference.moment_reference_m =
      solver::body_from_mesh(c.mesh_axes) * c.reference.moment_reference_m;
  s.results = results;
  return s;
}

std::filesystem::path relative_to_shard(const std::filesystem::path& file,
                                        const std::filesystem::path& shard) {
  return std::filesystem::relative(
      file, shard.parent_path().empty() ? std::filesystem::path(".") : shard.parent_path());
}

nlohmann::json solve_summary_json(const solver::SolverCase& c, const solver::CaseRunResult& r) {
  nlohmann::json components = nlohmann::json::object();
  for (const auto& [name, coeffs] : r.loads.components)
    components[name] = coefficients_json(coeffs);
  nlohmann::json markers = nlohmann::json::object();
  for (const auto& [name, coeffs] : r.loads.markers) markers[name] = coefficients_json(coeffs);
  nlohmann::json outputs = nlohmann::json::array();
  for (const auto& p : r.outputs) outputs.push_back(p.string());
  const auto& h = r.steady.history;
  return {
      {"case", c.source.string()},
      {"mesh", {{"file", c.mesh_file.string()}, {"nodes", r.node_count}, {"cells", r.cell_count}}},
      {"condition",
       {{"mach", c.flow.mach},
        {"alpha_deg", c.flow.alpha_deg},
        {"beta_deg", c.flow.beta_deg},
        {"pressure_pa", c.flow.pressure_Pa},
        {"temperature_k", c.flow.temperature_K}}},
      {"reference",
       {{"area_m2", c.reference.area_m2},
        {"span_m", c.reference.span_m},
        {"chord_m", c.reference.chord_m}}},
      {"convergence",
       {{"stop_reason", solver::name(r.steady.reason)},
        {"iterations", r.steady.iterations},
        {"residual_drop_orders", r.steady.residual_drop_orders},
        {"final_density_residual", h.empty() ? 0.0 : h.back().residual_rms[0]},
        {"cfl_cutbacks", r.steady.cfl_cutbacks}}},
      {"total", coefficients_json(r.loads.total)},
      {"components", components},
      {"markers", markers},
      {"ranks", r.ranks},
      {"wall_s", r.wall_s},
      {"peak_memory_mb_rank0", r.peak_memory_mb},
      {"outputs", outputs}};
}

}  // namespace vft::cli
