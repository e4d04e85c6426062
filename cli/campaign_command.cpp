// `vft campaign plan|run|submit|run-task|status|resubmit|ingest`: campaign files expanded into
// cases and tasks, run locally or as a SLURM job array (docs/campaigns.md). Every executor runs a
// task as its own process `vft campaign run-task FILE --index I`; run_case() below is the one
// place where a case of each kind becomes a solver run.
#include <fmt/format.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "campaigns/campaign_file.hpp"
#include "campaigns/campaign_status.hpp"
#include "campaigns/case_expansion.hpp"
#include "campaigns/cost_model.hpp"
#include "campaigns/database_state.hpp"
#include "campaigns/local_executor.hpp"
#include "campaigns/mesh_header.hpp"
#include "campaigns/shell_quote.hpp"
#include "campaigns/slurm_script.hpp"
#include "campaigns/subprocess.hpp"
#include "campaigns/work_dir.hpp"
#include "cli/commands.hpp"
#include "core/atmosphere.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "db/result_shard.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "sweeps/static_sweep.hpp"

namespace vft::cli {

namespace {

namespace fs = std::filesystem;
using namespace vft::campaigns;

// Exit statuses beyond main()'s 0/1/2: some case failed; interrupted (as shells report SIGINT).
constexpr int kExitCasesFailed = 3;
constexpr int kExitInterrupted = 130;

struct Loaded {
  CampaignSpec spec;
  CampaignPlan plan;
  WorkDir work;
};

// A coupled sweep's maneuver is one of flightsim's built-ins (vft sim --list-maneuvers): checked
// when the campaign is read (campaigns/ knows no flightsim), so that a misspelt one is the
// file's error at plan time, not a failed case hours into a run.
void check_coupled_maneuvers(const CampaignSpec& spec) {
  const auto& builtins = flightsim::builtin_maneuvers();
  for (const Sweep& sweep : spec.sweeps) {
    if (sweep.kind != SweepKind::coupled) continue;
    const bool known = std::any_of(builtins.begin(), builtins.end(),
                                   [&](const auto& m) { return m.name == sweep.maneuver; });
    if (known) continue;
    std::vector<std::string> names;
    for (const auto& m : builtins) names.push_back(m.name);
    throw InputError({spec.source.string(), std::nullopt, std::nullopt,
                      fmt::format("sweeps[{}].maneuver", sweep.index)},
                     fmt::format("unknown maneuver '{}' (expected one of: {})", sweep.maneuver,
                                 fmt::join(names, ", ")));
  }
}

Loaded load(const std::string& file) {
  CampaignSpec spec = read_campaign_file(file);
  check_coupled_maneuvers(spec);
  CampaignPlan plan = expand_campaign(spec);
  WorkDir work(spec.work_dir);
  return {std::move(spec), std::move(plan), std::move(work)};
}

fs::path vft_executable() { return fs::read_symlink("/proc/self/exe"); }

std::string host_name() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

std::string short_id(const std::string& id) { return id.substr(0, 12); }

std::string deflections_text(const std::map<std::string, double>& d) {
  std::string s;
  for (const auto& [surface, deg] : d)
    s += fmt::format("{}{}={:g}", s.empty() ? "" : ",", surface, deg);
  return s.empty() ? "-" : s;
}

// ---- one case ------------------------------------------------------------------------------

// The moment reference point in mesh coordinates (the solver case file states it so).
std::array<double, 3> body_to_mesh(const CampaignSpec& spec, const Eigen::Vector3d& body_m) {
  const double s = spec.mesh.scale;
  if (spec.mesh.axes == "x_aft_z_up") return {-body_m.x() / s, body_m.y() / s, -body_m.z() / s};
  if (spec.mesh.axes == "x_aft_y_up") return {-body_m.x() / s, -body_m.z() / s, -body_m.y() / s};
  return {body_m.x() / s, body_m.y() / s, body_m.z() / s};
}

// Whether the mesh has this marker. One [mesh] markers table serves every configuration, but the
// meshes of loadouts bring markers the clean one lacks (store_<station>, pylon_<station>), and the
// solver refuses a boundary naming a marker its mesh does not have: each case file gets the
// entries its own mesh has. A marker of the mesh without an entry stays the solver's error, which
// names it, so a misspelt entry cannot pass unseen. A mesh that cannot be read keeps every entry:
// the solver then reports the mesh's own error, as for any case.
bool mesh_has_marker(const fs::path& mesh_file, const std::string& marker) {
  // A task scans a mesh's header once; nullopt: the file does not name its markers.
  static std::map<fs::path, std::optional<std::set<std::string>>> markers_of;
  auto [it, added] = markers_of.try_emplace(mesh_file);
  if (added) it->second = mesh_marker_names(mesh_file);
  return !it->second || it->second->contains(marker);
}

// The solver's case file of a static or forced-oscillation case (keys of
// solver/case/case_file.hpp, docs/solver.md).
void write_solver_case_file(const CampaignSpec& spec, const Case& c, const fs::path& file,
                            const fs::path& output_dir, const std::optional<fs::path>& warm_from) {
  const AtmosphereState air = standard_atmosphere(c.altitude_m);
  const auto& ref = spec.aircraft.reference;
  const auto mrp = body_to_mesh(spec, ref.moment_reference_m);
  toml::table boundaries;
  for (const auto& [marker, kind] : spec.mesh.markers) {
    if (mesh_has_marker(c.mesh_file, marker)) boundaries.insert(marker, kind);
  }
  toml::table mesh{
      {"file", c.mesh_file.string()}, {"axes", spec.mesh.axes}, {"scale", spec.mesh.scale}};
  if (spec.mesh.extrude_2d_thickness) {
    mesh.insert("extrude_2d_thickness", *spec.mesh.extrude_2d_thickness);
  }
  toml::table output{{"directory", output_dir.string()}};
  if (warm_from) output.insert("warm_start_from", (*warm_from / "checkpoint.h5").string());
  toml::table deflections;
  for (const auto& [surface, deg] : c.deflections_deg) deflections.insert(surface, deg);
  const auto& id = c.shard_case.configuration;
  toml::table identity{{"aircraft", id.aircraft},    {"configuration", id.name},
                       {"loadout", id.loadout},      {"mesh_level", c.shard_case.mesh.level},
                       {"altitude_m", c.altitude_m}, {"deflections_deg", deflections}};
  toml::table doc{
      {"mesh", mesh},
      {"flow", toml::table{{"mach", c.mach},
                           {"alpha_deg", c.alpha_deg},
                           {"beta_deg", c.beta_deg},
                           {"pressure_pa", air.pressure_Pa},
                           {"temperature_k", air.temperature_K}}},
      {"reference", toml::table{{"area_m2", ref.area_m2},
                                {"span_m", ref.span_m},
                                {"chord_m", ref.chord_m},
                                {"moment_reference_m", toml::array{mrp[0], mrp[1], mrp[2]}}}},
      {"boundaries", boundaries},
      {"identity", identity},
      {"numerics", toml::table{{"flux", spec.solver.flux},
                               {"order", spec.solver.order},
                               {"limiter", spec.solver.limiter},
                               {"cfl_start", spec.solver.cfl_start},
                               {"cfl_max", spec.solver.cfl_max},
                               {"freeze_limiter_after", spec.solver.freeze_limiter_after},
                               {"linear_operator", spec.solver.linear_operator},
                               {"venkatakrishnan_k", spec.solver.venkatakrishnan_k},
                               {"cfl_ramp_factor", spec.solver.cfl_ramp_factor},
                               {"first_order_iterations", spec.solver.first_order_iterations},
                               {"jacobian_update_every", spec.solver.jacobian_update_every},
                               {"preconditioner_precision", spec.solver.preconditioner_precision}}},
      {"convergence", toml::table{{"max_iterations", spec.solver.max_iterations},
                                  {"residual_drop_orders", spec.solver.residual_drop_orders}}},
      {"output", output}};
  if (c.kind == SweepKind::forced_oscillation) {
    // sweeps/forced_oscillation.hpp through `vft solve`: the sweep's motion (its keys in the
    // case identity's motion JSON), dual time steps of steps_per_cycle per period, and at most
    // `cycles` cycles (at least 2, to judge periodicity).
    const auto& m = c.shard_case.motion;
    const int cycles = m.at("cycles").get<int>();
    toml::table unsteady{
        {"steps_per_period", m.at("steps_per_cycle").get<int>()},
        {"max_inner_iterations", m.value("max_inner_iterations", kDefaultInnerIterations)}};
    if (m.contains("inner_freeze_limiter_after")) {
      unsteady.insert("inner_freeze_limiter_after", m.at("inner_freeze_limiter_after").get<int>());
    }
    doc.insert("unsteady", unsteady);
    doc.insert("motion", toml::table{{"kind", m.at("axis").get<std::string>()},
                                     {"amplitude_deg", m.at("amplitude_deg").get<double>()},
                                     {"reduced_frequency", m.at("reduced_frequency").get<double>()},
                                     {"min_cycles", std::min(2, cycles)},
                                     {"max_cycles", cycles}});
  }
  std::ostringstream text;
  text << "# Written by `vft campaign run-task` for case " << c.id << "\n" << doc << "\n";
  write_file_atomically(file, text.str());
}

// The coupled-run file of a coupled case (sweeps/coupled_run_file.hpp, docs/coupled.md) from
// the sweep's keys as the case identity holds them; the coupling keeps its defaults. The aircraft
// file goes with it: its control surfaces whose markers the mesh has then move in the CFD flow by
// transpiration (docs/coupled.md, `control_surfaces = "auto"`); a mesh without them (a stand-in)
// flies on the fast model's control increments, as the run's output says.
void write_coupled_run_file(const CampaignSpec& spec, const Case& c, const fs::path& file) {
  const auto& m = c.shard_case.motion;
  toml::table flight{{"mach", c.mach},
                     {"altitude_m", c.altitude_m},
                     {"maneuver", m.at("maneuver").get<std::string>()},
                     {"aircraft", spec.aircraft_file.string()}};
  if (const auto flcs = m.at("flcs").get<std::string>(); !flcs.empty()) flight.insert("flcs", flcs);
  if (m.contains("parameters")) {
    toml::table parameters;
    for (const auto& [name, value] : m.at("parameters").items()) {
      parameters.insert(name, value.get<double>());
    }
    flight.insert("maneuver_parameters", parameters);
  }
  toml::table doc{{"flight", flight}};
  toml::table coupling;
  if (const double d = m.at("duration_s").get<double>(); d > 0) coupling.insert("duration_s", d);
  if (m.contains("inner_freeze_limiter_after")) {
    coupling.insert("inner_freeze_limiter_after", m.at("inner_freeze_limiter_after").get<int>());
  }
  if (!coupling.empty()) doc.insert("coupling", coupling);
  if (m.contains("cfd_trim_max_iterations")) {
    doc.insert("cfd_trim",
               toml::table{{"enabled", true},
                           {"max_iterations", m.at("cfd_trim_max_iterations").get<int>()}});
  }
  std::ostringstream text;
  text << "# Written by `vft campaign run-task` for coupled case " << c.id << "\n" << doc << "\n";
  write_file_atomically(file, text.str());
}

// The maneuver file of a prescribed-maneuver case (sweeps/maneuver_replay.hpp): the sweep's time
// history (absolute path) over its whole length, at the sweep's time step. No control surfaces:
// a campaign mesh has no hinge lines to give them (the history's deflections are not replayed).
void write_maneuver_file(const Sweep& sweep, const fs::path& file) {
  toml::table maneuver{{"history", fs::absolute(*sweep.time_history).string()},
                       {"time_step_s", sweep.time_step_s},
                       {"max_inner_iterations", sweep.max_inner_iterations}};
  if (sweep.inner_freeze_limiter_after >= 0) {
    maneuver.insert("inner_freeze_limiter_after", sweep.inner_freeze_limiter_after);
  }
  std::ostringstream text;
  text << "# Written by `vft campaign run-task` for a prescribed-maneuver case\n"
       << toml::table{{"maneuver", maneuver}} << "\n";
  write_file_atomically(file, text.str());
}

// Runs one case to a result shard (ok or failed). The one place where case kinds are dispatched.
db::ResultShard run_case(const CampaignSpec& spec, const Case& c, const WorkDir& work,
                         const std::optional<fs::path>& warm_from) {
  const auto start = std::chrono::steady_clock::now();
  db::ResultShard shard;
  shard.case_info = c.shard_case;
  shard.run.started_at = db::utc_timestamp_now();
  shard.run.ranks = spec.resources.ranks_per_case;
  shard.run.host = host_name();
  shard.run.vft_version = std::string(vft::version());
  shard.run.git_sha = std::string(vft::git_sha());
  auto fail = [&](std::string reason) {
    shard.run.status = db::RunStatus::failed;
    shard.run.failure_reason = std::move(reason);
    shard.results.reset();
  };

  const fs::path dir = work.case_dir(c.id);
  fs::create_directories(dir);
  const Configuration* config = nullptr;
  for (const auto& k : spec.configurations) {
    if (k.name == c.configuration) config = &k;
  }
  if (config && c.deflections_deg != config->deflections_deg) {
    fail("a deflection grid point needs a re-meshed geometry (solver/geometry), not available yet");
  } else {
    const fs::path case_file = dir / "case.toml";
    const fs::path solver_shard = dir / "solver.shard.json";
    std::error_code ec;
    fs::remove(solver_shard, ec);
    write_solver_case_file(spec, c, case_file, dir / "output", warm_from);
    std::vector<std::string> extra;  // a coupled case flies: its coupled-run file
    if (c.kind == SweepKind::coupled) {
      write_coupled_run_file(spec, c, dir / "coupled.toml");
      extra = {"--coupled", (dir / "coupled.toml").string()};
    } else if (c.kind == SweepKind::prescribed_maneuver) {
      write_maneuver_file(spec.sweeps.at(c.sweep), dir / "maneuver.toml");
      extra = {"--maneuver", (dir / "maneuver.toml").string()};
    }
    std::vector<std::string> argv;
    if (spec.resources.ranks_per_case > 1) {
      argv = {"mpiexec", "-n", std::to_string(spec.resources.ranks_per_case)};
    }
    for (const std::string& a :
         {vft_executable().string(), std::string("solve"), case_file.string(),
          std::string("--shard"), solver_shard.string()}) {
      argv.push_back(a);
    }
    argv.insert(argv.end(), extra.begin(), extra.end());
    SpawnOptions options;
    options.output = dir / "solve.log";
    const ExitStatus exit = wait_process(spawn_process(argv, options), InterruptGuard::flag());
    if (InterruptGuard::requested()) {
      fail("interrupted");
    } else if (!exit.ok()) {
      fail(fmt::format("vft solve exited with status {}; log: {}", exit.code,
                       options.output->string()));
    } else {
      try {
        db::ResultShard solved = db::read_result_shard(solver_shard);
        if (solved.run.status != db::RunStatus::ok || !solved.results) {
          fail("vft solve: " + solved.run.failure_reason);
        } else {
          shard.results = solved.results;
          shard.derivatives = solved.derivatives;
          shard.run.convergence = solved.run.convergence;
          // HDF5 pointers are relative to the shard's folder: re-base them on the campaign's.
          for (auto p : solved.hdf5) {
            p.file = fs::relative(dir / p.file, work.shards_dir());
            shard.hdf5.push_back(p);
          }
        }
      } catch (const std::exception& e) {
        fail(fmt::format("vft solve wrote no readable shard: {}", e.what()));
      }
    }
  }
  if (shard.run.status == db::RunStatus::ok) {
    shard.run.convergence["warm_started"] = warm_from.has_value();
  }
  shard.run.finished_at = db::utc_timestamp_now();
  shard.run.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return shard;
}

// ---- commands ------------------------------------------------------------------------------

int run_task(const std::string& file, std::size_t index) {
  const Loaded l = load(file);
  if (index >= l.plan.tasks.size()) {
    throw std::invalid_argument(
        fmt::format("{}: task index {} out of range (the campaign has {} "
                    "tasks, 0 to {})",
                    file, index, l.plan.tasks.size(), l.plan.tasks.size() - 1));
  }
  l.work.create();
  InterruptGuard guard;
  std::optional<TaskLock> lock;
  lock.emplace(l.work.task_lock(index), TaskLock::Mode::try_once);
  if (!lock->held()) {
    std::cout << fmt::format("task {} is being run by another process: waiting for it\n", index)
              << std::flush;
    lock.reset();
    lock.emplace(l.work.task_lock(index), TaskLock::Mode::wait);
    if (!lock->held()) return kExitInterrupted;
  }
  const auto in_database = database_current_runs(l.spec);
  const Task& task = l.plan.tasks[index];
  // The task's cases are one static chain (or one unsteady case): sweeps/ orders them for
  // continuation and restarts each from its nearest converged neighbour; a failed case never
  // stops the others.
  std::vector<sweeps::StaticPoint> points;
  std::vector<sweeps::PointState> initial;
  for (std::size_t i : task.cases) {
    const Case& c = l.plan.cases[i];
    points.push_back({c.mach, c.alpha_deg, c.beta_deg});
    const CaseStatus before = case_status(l.work, c, index, in_database);
    if (before.state != CaseState::done) {
      initial.push_back(sweeps::PointState::pending);
      continue;
    }
    std::cout << fmt::format("case {}: done already\n", c.id);
    // Done from an earlier run: a restart source only while its flow solution is still on disk
    // (a case known only from the database has none).
    const bool restartable =
        l.spec.solver.warm_start && fs::exists(l.work.case_dir(c.id) / "output" / "checkpoint.h5");
    initial.push_back(restartable ? sweeps::PointState::converged
                                  : sweeps::PointState::unconverged);
  }
  const sweeps::RunPoint run_point = [&](std::size_t k, std::optional<std::size_t> from) {
    const Case& c = l.plan.cases[task.cases[k]];
    std::optional<fs::path> warm_from;
    if (from && l.spec.solver.warm_start) {
      warm_from = l.work.case_dir(l.plan.cases[task.cases[*from]].id) / "output";
    }
    write_file_atomically(
        l.work.running_marker(c.id),
        fmt::format("pid {} on {} since {}\n", ::getpid(), host_name(), db::utc_timestamp_now()));
    std::cout << fmt::format("case {}: {} {} mach {:g} alpha {:g} beta {:g}{}\n", c.id,
                             sweep_kind_name(c.kind), c.configuration, c.mach, c.alpha_deg,
                             c.beta_deg, warm_from ? " (warm start)" : "")
              << std::flush;
    const db::ResultShard shard = run_case(l.spec, c, l.work, warm_from);
    db::write_result_shard(l.work.shard(c.id), shard);
    std::error_code ec;
    fs::remove(l.work.running_marker(c.id), ec);
    const bool ok = shard.run.status == db::RunStatus::ok;
    // The solver's own verdict (stopped at the residual drop, or at its iteration limit).
    const bool converged = ok && shard.run.convergence.value("converged", true);
    std::cout << fmt::format("case {}: {}{}\n", c.id,
                             !ok ? "failed: " : (converged ? "ok" : "ok, not converged"),
                             shard.run.failure_reason)
              << std::flush;
    if (!ok) return sweeps::PointOutcome{sweeps::PointState::failed, shard.run.failure_reason};
    if (!converged) return sweeps::PointOutcome{sweeps::PointState::unconverged, "iteration limit"};
    return sweeps::PointOutcome{sweeps::PointState::converged, ""};
  };
  const sweeps::SweepReport report = sweeps::run_static_sweep(
      points, run_point, initial, [] { return InterruptGuard::requested(); });
  if (InterruptGuard::requested()) return kExitInterrupted;
  return report.count(sweeps::PointState::failed) > 0 ? kExitCasesFailed : 0;
}

void print_plan(const Loaded& l, const std::vector<fs::path>& calibrate_from) {
  const CampaignSpec& spec = l.spec;
  std::cout << fmt::format("campaign \"{}\" ({})\n", spec.name, spec.source.string());
  std::cout << fmt::format("aircraft {} ({}), {} configuration(s), {} mesh\n", spec.aircraft.name,
                           spec.aircraft_file.string(), spec.configurations.size(),
                           mesh_level_name(spec.mesh.level));
  std::cout << fmt::format("database {}\nwork directory {}\n\n", spec.database.string(),
                           spec.work_dir.string());
  std::vector<std::size_t> task_of(l.plan.cases.size());
  for (const auto& t : l.plan.tasks) {
    for (std::size_t i : t.cases) task_of[i] = t.index;
  }
  std::cout << fmt::format("{:>5} {:12} {:>5} {:19} {:20} {:>6} {:>8} {:>8} {:>9} {}\n", "case",
                           "id", "task", "kind", "configuration", "mach", "alpha", "beta", "alt_m",
                           "deflections_deg");
  for (std::size_t i = 0; i < l.plan.cases.size(); ++i) {
    const Case& c = l.plan.cases[i];
    std::cout << fmt::format("{:>5} {:12} {:>5} {:19} {:20} {:>6g} {:>8g} {:>8g} {:>9g} {}\n", i,
                             short_id(c.id), task_of[i], sweep_kind_name(c.kind), c.configuration,
                             c.mach, c.alpha_deg, c.beta_deg, c.altitude_m,
                             deflections_text(c.deflections_deg));
  }
  std::vector<fs::path> dirs = calibrate_from;
  dirs.push_back(l.work.shards_dir());
  CostModel model(spec);
  model.calibrate(recorded_runs(dirs), l.plan);
  const CostEstimate cost =
      estimate_cost(model, l.plan, spec.resources.ranks_per_case, spec.solver.warm_start);
  std::size_t largest = 0;
  for (const auto& t : l.plan.tasks) largest = std::max(largest, t.cases.size());
  std::cout << fmt::format("\n{} case(s) in {} task(s) (largest {} case(s)), {} rank(s) per case\n",
                           l.plan.cases.size(), l.plan.tasks.size(), largest,
                           spec.resources.ranks_per_case);
  double longest = 0;
  for (double h : cost.task_wall_hours) longest = std::max(longest, h);
  std::cout << fmt::format("estimated cost: {:.3g} core-hours; longest task {:.3g} h wall\n",
                           cost.core_hours, longest);
  if (model.calibration_runs() == 0) {
    std::cout << fmt::format(
        "cost model: default (no recorded runs): {:g} core-s per cold static "
        "case on the coarse mesh, x{:g} per mesh level, warm start x{:g}\n",
        kStaticCoarseCoreSeconds, kLevelFactor, kWarmStartFraction);
  } else {
    std::cout << fmt::format("cost model: calibrated on {} recorded run(s); static scale {:.3g}\n",
                             model.calibration_runs(), model.scale("static"));
  }
}

void print_status(const Loaded& l, const CampaignStatus& status, bool all_cases) {
  std::vector<std::size_t> task_of(l.plan.cases.size());
  for (const auto& t : l.plan.tasks) {
    for (std::size_t i : t.cases) task_of[i] = t.index;
  }
  std::cout << fmt::format("{:>5} {:12} {:>5} {:8} {:19} {:20} {:>6} {:>8} {:>8}  {}\n", "case",
                           "id", "task", "state", "kind", "configuration", "mach", "alpha", "beta",
                           "detail");
  for (std::size_t i = 0; i < l.plan.cases.size(); ++i) {
    const Case& c = l.plan.cases[i];
    const CaseStatus& s = status.cases[i];
    if (!all_cases && s.state == CaseState::done) continue;
    std::cout << fmt::format("{:>5} {:12} {:>5} {:8} {:19} {:20} {:>6g} {:>8g} {:>8g}  {}\n", i,
                             short_id(c.id), task_of[i], case_state_name(s.state),
                             sweep_kind_name(c.kind), c.configuration, c.mach, c.alpha_deg,
                             c.beta_deg, s.detail);
  }
  std::cout << fmt::format("{} case(s): {} done, {} running, {} failed, {} pending\n",
                           l.plan.cases.size(), status.count(CaseState::done),
                           status.count(CaseState::running), status.count(CaseState::failed),
                           status.count(CaseState::pending));
}

CampaignStatus current_status(const Loaded& l) {
  return campaign_status(l.work, l.plan, database_current_runs(l.spec));
}

void ingest(const Loaded& l) {
  const db::IngestReport r = ingest_campaign(l.spec, l.work);
  std::cout << fmt::format("ingested {} shard(s) into {}: {} new run(s), {} already there\n",
                           r.shards, l.spec.database.string(), r.runs_added, r.runs_present);
}

// Whether every case is done and its current run in the database is ok: nothing to do at all.
bool finished(const Loaded& l, const CampaignStatus& status) {
  if (status.count(CaseState::done) != l.plan.cases.size()) return false;
  const auto in_database = database_current_runs(l.spec);
  for (const auto& c : l.plan.cases) {
    auto it = in_database.find(c.id);
    if (it == in_database.end() || it->second != db::RunStatus::ok) return false;
  }
  return true;
}

int run_locally(const std::string& file, int jobs) {
  const Loaded l = load(file);
  l.work.create();
  const CampaignStatus before = current_status(l);
  if (finished(l, before)) {
    std::cout << fmt::format("nothing to do: all {} case(s) are done and in {}\n",
                             l.plan.cases.size(), l.spec.database.string());
    return 0;
  }
  const std::vector<std::size_t> tasks = before.tasks_not_done(l.plan);
  std::cout << fmt::format("running {} task(s) of {} ({} case(s) done already), -j {}\n",
                           tasks.size(), l.plan.tasks.size(), before.count(CaseState::done), jobs)
            << std::flush;
  LocalRunOptions options{vft_executable(), l.spec.source, jobs};
  const LocalRunResult result = run_tasks_locally(l.plan, l.work, tasks, options, std::cout);
  ingest(l);
  const CampaignStatus after = current_status(l);
  print_status(l, after, /*all_cases=*/false);
  if (result.interrupted) {
    std::cout << "interrupted: run the same command again to resume\n";
    return kExitInterrupted;
  }
  return after.count(CaseState::done) == l.plan.cases.size() ? 0 : kExitCasesFailed;
}

std::string submit_job(const std::vector<std::string>& argv) {
  const CapturedRun run = run_capturing(argv);
  if (!run.status.ok()) {
    throw std::runtime_error(fmt::format("sbatch exited with status {}", run.status.code));
  }
  // --parsable prints "jobid" or "jobid;cluster".
  std::string id = run.output.substr(0, run.output.find_first_of(";\n"));
  if (id.empty()) throw std::runtime_error("sbatch printed no job id");
  return id;
}

int submit(const std::string& file, bool dry_run, bool only_unfinished) {
  const Loaded l = load(file);
  std::vector<std::size_t> tasks;
  if (only_unfinished || fs::exists(l.work.root())) {
    const CampaignStatus status = current_status(l);
    if (finished(l, status)) {
      std::cout << fmt::format("nothing to do: all {} case(s) are done and in {}\n",
                               l.plan.cases.size(), l.spec.database.string());
      return 0;
    }
    tasks = status.unfinished_tasks(l.plan);
  } else {
    for (const auto& t : l.plan.tasks) tasks.push_back(t.index);
  }
  const SlurmScripts scripts = slurm_scripts(l.spec, tasks, vft_executable());
  const fs::path tasks_script = l.work.slurm_dir() / "tasks.sbatch";
  const fs::path ingest_script = l.work.slurm_dir() / "ingest.sbatch";
  auto command_line = [](const std::vector<std::string>& argv) {
    std::string s;
    for (const auto& a : argv) s += (s.empty() ? "" : " ") + shell_quote(a);
    return s;
  };
  if (dry_run) {
    std::cout << "# " << command_line(sbatch_argv(l.spec, tasks_script, "")) << "\n"
              << scripts.tasks << "\n# "
              << command_line(sbatch_argv(l.spec, ingest_script, "afterany:<array job id>")) << "\n"
              << scripts.ingest;
    return 0;
  }
  if (tasks.empty()) {
    // Every unfinished case is running: only the ingest is missing.
    std::cout << "every unfinished case is running; nothing submitted\n";
    return 0;
  }
  l.work.create();
  write_file_atomically(tasks_script, scripts.tasks);
  write_file_atomically(ingest_script, scripts.ingest);
  const std::string array_id = submit_job(sbatch_argv(l.spec, tasks_script, ""));
  const std::string ingest_id =
      submit_job(sbatch_argv(l.spec, ingest_script, "afterany:" + array_id));
  std::cout << fmt::format("submitted array job {} ({} task(s): --array={}) and ingest job {}\n",
                           array_id, tasks.size(),
                           array_spec(tasks, l.spec.resources.array_throttle), ingest_id);
  std::cout << fmt::format("task logs: {}\n", (l.work.slurm_dir()).string());
  return 0;
}

void exit_with(int code) {
  std::cout.flush();
  if (code != 0) throw CommandExit{code};
}

}  // namespace

void register_campaign_commands(CLI::App& app) {
  CLI::App* campaign = app.add_subcommand("campaign",
                                          "campaigns: expand into cases, run locally or on SLURM, "
                                          "status, resubmit (docs/campaigns.md)");
  campaign->require_subcommand(1);

  struct Options {
    std::string file;
    int jobs = 0;
    std::size_t index = 0;
    bool dry_run = false;
    bool failed = false;
    bool all = false;
    std::vector<std::string> calibrate_from;
  };
  auto opts = std::make_shared<Options>();

  CLI::App* plan = campaign->add_subcommand(
      "plan", "print the cases, the tasks and the estimated cost; runs nothing");
  plan->add_option("FILE", opts->file, "campaign file (TOML)")->required();
  plan->add_option("--calibrate-from", opts->calibrate_from,
                   "folders of recorded result shards to calibrate the cost model on");
  plan->callback([opts] {
    std::vector<fs::path> dirs(opts->calibrate_from.begin(), opts->calibrate_from.end());
    print_plan(load(opts->file), dirs);
  });

  CLI::App* run = campaign->add_subcommand(
      "run", "run the unfinished cases on this machine, then ingest them into the database");
  run->add_option("FILE", opts->file, "campaign file (TOML)")->required();
  run->add_option("-j,--jobs", opts->jobs, "tasks at once (default: resources.local_jobs)")
      ->check(CLI::Range(1, 1024));
  run->callback([opts] {
    int jobs = opts->jobs;
    if (jobs == 0) jobs = read_campaign_file(opts->file).resources.local_jobs;
    exit_with(run_locally(opts->file, jobs));
  });

  CLI::App* submit_cmd = campaign->add_subcommand(
      "submit", "submit the unfinished tasks as a SLURM job array, and a dependent ingest job");
  submit_cmd->add_option("FILE", opts->file, "campaign file (TOML)")->required();
  submit_cmd->add_flag("--dry-run", opts->dry_run, "print the sbatch scripts; submit nothing");
  submit_cmd->callback([opts] { exit_with(submit(opts->file, opts->dry_run, false)); });

  CLI::App* task = campaign->add_subcommand(
      "run-task", "run one task (what each executor runs per task; skips cases already done)");
  task->add_option("FILE", opts->file, "campaign file (TOML)")->required();
  task->add_option("--index", opts->index, "task index, 0-based")->required();
  task->callback([opts] { exit_with(run_task(opts->file, opts->index)); });

  CLI::App* status = campaign->add_subcommand(
      "status", "done/running/failed/pending per case, from the shards and the database");
  status->add_option("FILE", opts->file, "campaign file (TOML)")->required();
  status->add_flag("--all", opts->all, "list done cases too");
  status->callback([opts] {
    const Loaded l = load(opts->file);
    print_status(l, current_status(l), opts->all);
  });

  CLI::App* resubmit = campaign->add_subcommand(
      "resubmit", "run again only what failed or is missing, with the campaign's executor");
  resubmit->add_option("FILE", opts->file, "campaign file (TOML)")->required();
  resubmit->add_flag("--failed", opts->failed, "the failed and missing cases (required)")
      ->required();
  resubmit->add_option("-j,--jobs", opts->jobs, "local executor: tasks at once")
      ->check(CLI::Range(1, 1024));
  resubmit->add_flag("--dry-run", opts->dry_run, "SLURM: print the scripts; submit nothing");
  resubmit->callback([opts] {
    const CampaignSpec spec = read_campaign_file(opts->file);
    if (spec.resources.executor == ExecutorKind::slurm) {
      exit_with(submit(opts->file, opts->dry_run, true));
    } else {
      exit_with(run_locally(opts->file, opts->jobs ? opts->jobs : spec.resources.local_jobs));
    }
  });

  CLI::App* ingest_cmd = campaign->add_subcommand(
      "ingest", "merge the campaign's result shards into its database (idempotent)");
  ingest_cmd->add_option("FILE", opts->file, "campaign file (TOML)")->required();
  ingest_cmd->callback([opts] { ingest(load(opts->file)); });
}

}  // namespace vft::cli
