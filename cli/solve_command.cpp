// `mpirun -n N vft solve CASE.toml`: one CFD case (docs/solver.md): steady, or with a [motion] a
// forced oscillation with its dynamic derivatives (sweeps/); a progress line per iteration on
// rank 0, the outputs of the case file, and a JSON summary (result.json in the
// output directory, or --summary FILE). Exit status: 0 converged or stopped at max_iterations
// (the summary says which), 2 bad input, 3 diverged (with the diagnosis on one line).
#include <fmt/format.h>
#include <mpi.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/coupled_aero_model.hpp"
#include "cli/coupled_summary.hpp"
#include "cli/maneuver_summary.hpp"
#include "cli/oscillation_summary.hpp"
#include "cli/solve_deflections.hpp"
#include "cli/solve_summary.hpp"
#include "core/aircraft_file.hpp"
#include "core/error.hpp"
#include "solver/case/case_file.hpp"
#include "solver/parallel/mpi_session.hpp"
#include "solver/steady/run_case.hpp"
#include "sweeps/cfd_trim_point.hpp"
#include "sweeps/coupled_run.hpp"
#include "sweeps/coupled_run_file.hpp"
#include "sweeps/coupled_surfaces.hpp"
#include "sweeps/forced_oscillation.hpp"
#include "sweeps/maneuver_replay.hpp"

namespace vft::cli {
namespace {

struct SolveOptions {
  std::string case_file;
  std::string summary;
  std::string shard;
  std::string coupled;   // a coupled-run file: the case flies (sweeps/coupled_run.hpp)
  std::string maneuver;  // a maneuver file: the case replays it (sweeps/maneuver_replay.hpp)
  std::string aircraft;  // the aircraft file whose hinge lines the --deflection surfaces turn about
  std::vector<std::string> deflections;  // NAME=DEG, steady only, by transpiration
  bool quiet = false;
  int max_iterations = 0;
};

// A case with a [motion]: the forced oscillation of sweeps/ (steady start, dual time steps to
// periodic loops, dynamic derivatives), its summary and shard.
void run_oscillation(const SolveOptions& o, const solver::SolverCase& c, int rank) {
  const std::string started_at = db::utc_timestamp_now();
  const auto r = sweeps::run_forced_oscillation(c, MPI_COMM_WORLD, o.quiet ? nullptr : &std::cout);
  if (rank != 0) return;
  const std::filesystem::path path =
      o.summary.empty() ? c.output.directory / "result.json" : std::filesystem::path(o.summary);
  {
    std::ofstream out(path);
    out << oscillation_summary_json(c, r).dump(2) << '\n';
  }
  if (!o.shard.empty()) write_oscillation_shard(o.shard, c, r, started_at);
  std::cout << fmt::format(
      "{} {} after {} cycle(s) ({}), {} inner iterations, wall {:.1f} s on {} "
      "rank(s)\n",
      r.kind, "oscillation", r.cycles, r.periodic ? "periodic" : "not periodic", r.inner_iterations,
      r.wall_s, r.ranks);
  for (const auto& [name, value] : r.derivatives) {
    std::cout << fmt::format("  {} = {:.6g} per rad\n", name, value);
  }
  std::cout << "summary: " << path.string() << '\n';
}

// `--coupled FILE`: the case's aircraft flies in the CFD (sweeps/coupled_run.hpp), its shard.
void run_coupled_case(const SolveOptions& o, const solver::SolverCase& c, int rank) {
  const std::string started_at = db::utc_timestamp_now();
  auto spec = sweeps::read_coupled_run_file(o.coupled);
  load_coupled_aero_model(spec);
  const auto r = sweeps::run_coupled(spec, c, MPI_COMM_WORLD, o.quiet ? nullptr : &std::cout);
  if (rank != 0) return;
  if (!o.shard.empty()) write_coupled_shard(o.shard, c, spec, r, started_at);
  std::cout << fmt::format(
      "coupled run: {} steps ({} this run), {} inner iterations, wall {:.1f} s on {} rank(s); "
      "{}\nhistories: {}\n",
      r.steps, r.steps_this_run, r.inner_iterations, r.wall_s, r.ranks,
      !spec.controller_library.empty()
          ? "control deflections of the library controller not applied to the flow (no surfaces "
            "mapped)"
          : r.control_note,
      r.outputs.empty() ? std::string("-") : r.outputs.front().string());
}

// `--maneuver FILE`: the case's mesh replays a prescribed maneuver (sweeps/maneuver_replay.hpp).
void run_maneuver_case(const SolveOptions& o, const solver::SolverCase& c, int rank) {
  const std::string started_at = db::utc_timestamp_now();
  const auto spec = sweeps::read_maneuver_file(o.maneuver);
  const auto r =
      sweeps::run_maneuver_replay(c, spec, MPI_COMM_WORLD, o.quiet ? nullptr : &std::cout);
  if (rank != 0) return;
  if (!o.shard.empty()) write_maneuver_shard(o.shard, c, spec, r, started_at);
  std::cout << fmt::format(
      "maneuver replay: {} steps of {} s from t = {} s, {} inner iterations, wall {:.1f} s on {} "
      "rank(s); {} surface(s) by transpiration\nhistories: {}\n",
      r.steps, r.time_step_s, r.start_time_s, r.inner_iterations, r.wall_s, r.ranks,
      r.surfaces.size(), r.outputs.empty() ? std::string("-") : r.outputs.front().string());
}

// `--aircraft FILE --deflection NAME=DEG`: the steady case with those surfaces deflected by
// transpiration (the CFD trim's solution, sweeps/cfd_trim_point.hpp), no field outputs.
solver::CaseRunResult run_transpired_case(const SolveOptions& o, const solver::SolverCase& c,
                                          std::map<std::string, double>* deflections_rad) {
  const auto surfaces = sweeps::aircraft_control_surfaces(read_aircraft_file(o.aircraft));
  std::vector<std::string> names;
  for (const auto& s : surfaces) names.push_back(s.name);
  *deflections_rad = parse_solve_deflections(o.deflections, names);
  // Only the deflected surfaces transpire: the others stay plain walls, as in the clean solve.
  std::vector<solver::ControlSurface> used;
  for (const auto& s : surfaces) {
    if (deflections_rad->count(s.name) != 0) used.push_back(s);
  }
  const double t0 = MPI_Wtime();
  sweeps::CfdTrimPoint point(c, MPI_COMM_WORLD, used, o.quiet ? nullptr : &std::cout);
  const auto r = point.solve(c.flow.alpha_deg, c.flow.beta_deg, *deflections_rad);
  solver::CaseRunResult out;
  out.steady = r.steady;
  out.loads = r.loads;
  MPI_Comm_size(MPI_COMM_WORLD, &out.ranks);
  out.wall_s = MPI_Wtime() - t0;
  // run_solver_case makes the output directory when it writes its files; this path writes none
  // but result.json.
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0 && o.summary.empty()) std::filesystem::create_directories(c.output.directory);
  return out;
}

void run_solve(const SolveOptions& o) {
  // MPI for the duration of the command (the other commands never start it).
  solver::MpiSession mpi;
  const int rank = mpi.rank();
  try {
    auto c = solver::read_case_file(o.case_file);
    if (o.max_iterations > 0) c.convergence.max_iterations = o.max_iterations;
    if (!o.deflections.empty() && o.aircraft.empty()) {
      throw std::invalid_argument(
          "--deflection needs --aircraft FILE (the aircraft file with the hinge lines)");
    }
    if (!o.deflections.empty() && c.motion) {
      throw std::invalid_argument(o.case_file +
                                  ": --deflection is for a steady case, this one has a [motion]");
    }
    if (!o.coupled.empty()) {
      run_coupled_case(o, c, rank);
      return;
    }
    if (!o.maneuver.empty()) {
      run_maneuver_case(o, c, rank);
      return;
    }
    if (c.motion) {
      run_oscillation(o, c, rank);
      return;
    }
    std::map<std::string, double> deflections_rad;
    const auto result =
        o.deflections.empty()
            ? solver::run_solver_case(c, MPI_COMM_WORLD, o.quiet ? nullptr : &std::cout)
            : run_transpired_case(o, c, &deflections_rad);
    if (rank == 0) {
      auto summary = solve_summary_json(c, result);
      if (!o.deflections.empty()) {
        nlohmann::json d = nlohmann::json::object();
        for (const auto& [name, rad] : deflections_rad) d[name] = rad * 180.0 / M_PI;
        summary["transpiration_deflections_deg"] = d;
        summary["aircraft"] = o.aircraft;
      }
      const std::filesystem::path path =
          o.summary.empty() ? c.output.directory / "result.json" : std::filesystem::path(o.summary);
      {
        std::ofstream out(path);
        out << summary.dump(2) << '\n';
      }
      if (!o.shard.empty()) write_solve_shard(o.shard, c, result);
      const auto& t = result.loads.total;
      std::cout << fmt::format(
          "{} after {} iterations (density residual down {:.2f} orders): CL {:.6f}  CD {:.6f}  "
          "Cm {:.6f}  wall {:.1f} s on {} rank(s)\nsummary: {}\n",
          solver::name(result.steady.reason), result.steady.iterations,
          result.steady.residual_drop_orders, t.wind.CL, t.wind.CD, t.body.Cm, result.wall_s,
          result.ranks, path.string());
    }
  } catch (const solver::SolverDiverged& e) {
    if (rank == 0) {
      std::cerr << "vft solve: diverged: " << e.what() << '\n';
      if (!o.shard.empty()) write_failed_solve_shard(o.shard, o.case_file, e.what());
    }
    throw CommandExit(3);
  } catch (const std::exception&) {
    if (rank != 0) throw CommandExit(2);  // rank 0 reports it (every rank saw the same error)
    throw;
  }
}

}  // namespace

void register_solve_command(CLI::App& app) {
  auto opt = std::make_shared<SolveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "solve",
      "Run a CFD case, steady or a forced oscillation (mpirun -n N vft solve CASE.toml); see "
      "docs/solver.md");
  cmd->add_option("case", opt->case_file, "case file (TOML)")->required();
  cmd->add_option("--summary", opt->summary, "JSON summary path (default OUTPUT_DIR/result.json)");
  cmd->add_option("--shard", opt->shard, "also write a database result shard (docs/database.md)");
  cmd->add_option("--max-iterations", opt->max_iterations, "override convergence.max_iterations");
  cmd->add_option("--coupled", opt->coupled,
                  "coupled-run file: fly the aircraft in the CFD (docs/coupled.md)");
  cmd->add_option("--maneuver", opt->maneuver,
                  "maneuver file: replay a prescribed maneuver's time history (docs/campaigns.md)")
      ->excludes("--coupled");
  cmd->add_option("--aircraft", opt->aircraft,
                  "aircraft file whose hinge lines --deflection turns the surfaces about");
  cmd->add_option("--deflection", opt->deflections,
                  "NAME=DEG (repeatable): deflect a control surface by transpiration, steady "
                  "only; NAME a surface (htail_left) or a pair (htail); + trailing edge down")
      ->excludes("--coupled")
      ->excludes("--maneuver")
      // A database shard has no field for transpired deflections: it would file the deflected
      // solution as the clean one.
      ->excludes("--shard");
  cmd->add_flag("--quiet", opt->quiet, "no progress line");
  cmd->callback([opt] { run_solve(*opt); });
}

}  // namespace vft::cli
