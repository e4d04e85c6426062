#include "sweeps/coupled_run.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "core/aircraft_file.hpp"
#include "core/atmosphere.hpp"
#include "core/error.hpp"
#include "flightsim/f16_models.hpp"
#include "flightsim/flcs/flcs_factory.hpp"
#include "flightsim/simulation/trimmed_start.hpp"
#include "solver/coupling/coupled_time_loop.hpp"
#include "solver/coupling/shared_library_controller.hpp"
#include "solver/steady/run_case.hpp"
#include "sweeps/cfd_trim_point.hpp"
#include "sweeps/coupled_cfd_trim.hpp"
#include "sweeps/coupled_controls.hpp"
#include "sweeps/coupled_flight.hpp"

namespace vft::sweeps {
namespace {

InputError coupled_error(const solver::SolverCase& c, const std::string& key,
                         const std::string& what) {
  return InputError(SourceLocation{c.source.string(), std::nullopt, std::nullopt, key}, what);
}

void write_run_outputs(const solver::PreparedCase& p, CoupledRunResult& r,
                       const std::vector<std::array<double, 4>>& steps_log,
                       const std::filesystem::path& checkpoint) {
  if (p.rank != 0) return;
  const auto& dir = p.solver_case.output.directory;
  std::filesystem::create_directories(dir);
  r.history.write_hdf5(dir / "coupled.h5");
  r.history.write_csv(dir / "coupled.csv");
  std::ofstream log(dir / "coupled_steps.csv");
  log << "step,time_s,inner_iterations,inner_drop_orders\n";
  for (const auto& s : steps_log)
    log << fmt::format("{},{:.9g},{},{:.3f}\n", s[0], s[1], s[2], s[3]);
  r.outputs = {dir / "coupled.h5", dir / "coupled.csv", dir / "coupled_steps.csv", checkpoint};
}

// The CFD trim's iterations (rank 0): one row per CFD solution; the offset columns of the last
// row are what a restart trims with again (17 digits: the same trim to the last bit).
// The physical steps and their inner iterations, for both kinds of controller.
solver::DualTimeSpec dual_time_of(const CoupledRunSpec& spec) {
  solver::DualTimeSpec t;
  t.time_step_s = spec.time_step_s;
  t.max_inner_iterations = spec.max_inner_iterations;
  t.inner_drop_orders = spec.inner_drop_orders;
  t.inner_freeze_limiter_after = spec.inner_freeze_limiter_after;
  return t;
}

void write_cfd_trim_file(const std::filesystem::path& path, const CoupledCfdTrim& t) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream f(path);
  f << "solution,alpha_deg,elevator_deg,throttle,cfd_CX,cfd_CZ,cfd_Cm,model_CX,model_CZ,"
       "model_Cm,offset_CX,offset_CZ,offset_Cm,unbalanced_CX,unbalanced_CZ,unbalanced_Cm\n";
  for (std::size_t k = 0; k < t.iteration.steps.size(); ++k) {
    const auto& s = t.iteration.steps[k];
    f << fmt::format("{},{:.9g},{:.9g},{:.9g}", k + 1, s.x[0] * 180.0 / std::numbers::pi,
                     s.x[1] * 180.0 / std::numbers::pi, s.x[2]);
    for (const auto* v : {&s.cfd, &s.model, &s.offset, &s.mismatch}) {
      for (Eigen::Index i = 0; i < 3; ++i) f << fmt::format(",{:.17g}", (*v)[i]);
    }
    f << "\n";
  }
}

Eigen::Vector3d read_cfd_trim_offset(const solver::SolverCase& c,
                                     const std::filesystem::path& path) {
  std::ifstream f(path);
  std::string line, last;
  std::getline(f, line);  // header
  while (std::getline(f, line)) {
    if (!line.empty()) last = line;
  }
  std::vector<double> v;
  std::stringstream row(last);
  for (std::string cell; std::getline(row, cell, ',');)
    v.push_back(std::strtod(cell.c_str(), nullptr));
  if (v.size() != 16) {
    throw coupled_error(c, "cfd_trim",
                        "a restart of a CFD-trimmed run needs the run's " + path.string() +
                            " (a row of 16 numbers), found none");
  }
  return {v[10], v[11], v[12]};
}

// A user's controller from a shared library flies the mesh; the history is of what it saw.
CoupledRunResult run_with_library(const CoupledRunSpec& spec, const solver::SolverCase& c,
                                  MPI_Comm comm, std::ostream* progress) {
  using namespace vft::solver;
  const auto start = std::chrono::steady_clock::now();
  const auto prepared = prepare_case(c, comm, progress);
  PreparedCase& p = *prepared;
  CoupledRunResult r;
  r.ranks = p.ranks;
  SteadySolver solver(p.dual, p.gas, p.setups, c.numerics, c.convergence, p.parallel);
  solver.initialize_uniform(p.freestream);
  const auto checkpoint = c.output.directory / "coupled_checkpoint.h5";
  if (!spec.restart) r.steady_iterations = solver.run().iterations;
  SharedLibraryController controller(spec.controller_library, spec.controller_options);
  CoupledLoopSpec ls;
  ls.time = dual_time_of(spec);
  ls.corrector_passes = spec.corrector_passes;
  ls.inlet_marker = spec.inlet_marker;
  ls.nozzle_marker = spec.nozzle_marker;
  CoupledTimeLoop loop(p, solver, controller, ls);
  if (spec.restart) loop.restore_checkpoint(checkpoint);
  r.history = flightsim::TimeHistory({"time_s", "rotation_angle_rad", "force_x_N", "force_y_N",
                                      "force_z_N", "moment_x_Nm", "moment_y_Nm", "moment_z_Nm"});
  const auto row = [&](const ControllerInput& in) {
    const Eigen::AngleAxisd a(in.pose.rotation);
    r.history.append({in.time_s, a.angle(), in.total.force.x(), in.total.force.y(),
                      in.total.force.z(), in.total.moment.x(), in.total.moment.y(),
                      in.total.moment.z()});
  };
  row(loop.current());
  const int total = static_cast<int>(std::llround(spec.duration_s / spec.time_step_s));
  std::vector<std::array<double, 4>> steps_log;
  while (loop.steps() < total) {
    const auto rec = loop.step();
    ++r.steps_this_run;
    r.inner_iterations += rec.inner_iterations;
    steps_log.push_back({static_cast<double>(rec.cfd.step), rec.cfd.time_s,
                         static_cast<double>(rec.cfd.inner_iterations), rec.cfd.inner_drop_orders});
    row(rec.after);
  }
  loop.write_checkpoint(checkpoint);
  r.steps = loop.steps();
  write_run_outputs(p, r, steps_log, checkpoint);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace

flightsim::AircraftModel fast_aircraft(const CoupledRunSpec& spec) {
  if (spec.aero_model_file.empty()) {
    return flightsim::make_f16_aircraft(spec.aero, spec.engine, spec.xcg);
  }
  if (!spec.aero_model) {
    throw std::invalid_argument("the aero model file " + spec.aero_model_file.string() +
                                " was not loaded (the caller loads it: sweeps reads no model "
                                "files)");
  }
  return flightsim::make_f16_aircraft(spec.aero_model, spec.engine, spec.xcg);
}

CoupledRunResult run_coupled(const CoupledRunSpec& spec, const solver::SolverCase& case_in,
                             MPI_Comm comm, std::ostream* progress) {
  using namespace vft::solver;
  const auto start = std::chrono::steady_clock::now();
  if (!(spec.time_step_s > 0) || !(spec.duration_s > 0)) {
    throw coupled_error(case_in, "coupling.time_step_s",
                        "the coupling time step and the duration must be > 0 s");
  }
  if (!spec.controller_library.empty()) return run_with_library(spec, case_in, comm, progress);

  // The fast model, its trim and the FLCS initialized there.
  std::unique_ptr<flightsim::AircraftModel> fast;
  std::unique_ptr<flightsim::FlightControlSystem> flcs;
  try {
    fast = std::make_unique<flightsim::AircraftModel>(fast_aircraft(spec));
    flcs = flightsim::make_flcs(spec.flcs);
  } catch (const std::invalid_argument& e) {
    throw coupled_error(case_in, "flight", e.what());
  }
  const AtmosphereState air = standard_atmosphere(spec.altitude_m);
  trim::TrimTarget target;
  target.airspeed_m_s = spec.mach * air.speed_of_sound_m_s;
  target.altitude_m = spec.altitude_m;
  // The CFD case at the flight condition (alpha and beta are the trim's, set by each solution).
  SolverCase c = case_in;
  c.flow.mach = spec.mach;
  c.flow.pressure_Pa = air.pressure_Pa;
  c.flow.temperature_K = air.temperature_K;
  // How the deflections act: transpiration on the aircraft's surfaces that the mesh has, or the
  // fast model's increments (sweeps/coupled_controls.hpp).
  std::vector<ControlSurface> aircraft_surfaces = spec.surfaces;
  std::string aircraft_name = "the run's control surfaces";
  if (!spec.aircraft_file.empty()) {
    const AircraftDefinition a = read_aircraft_file(spec.aircraft_file);
    aircraft_name = spec.aircraft_file.string();
    if (a.geometry) {
      try {
        aircraft_surfaces = aircraft_control_surfaces(a);
      } catch (const std::invalid_argument& e) {
        throw coupled_error(case_in, "flight.aircraft", e.what());
      }
    }
  }
  const SourceLocation where{spec.source.empty() ? case_in.source.string() : spec.source.string(),
                             std::nullopt, std::nullopt, "coupling.control_surfaces"};
  const CoupledControls controls = choose_coupled_controls(
      spec.control_mode, spec.control_increments, aircraft_surfaces, aircraft_name, c, where);
  CfdTrimPoint point(c, comm, controls.surfaces, progress);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::ostream* out = rank == 0 ? progress : nullptr;
  if (out) *out << controls.note << "\n";
  CoupledFlightSpec fs;
  fs.mesh_axes = c.mesh_axes;
  fs.moment_reference_mesh_m = c.reference.moment_reference_m;
  fs.cg_mesh_m = spec.cg_mesh_m ? Eigen::Vector3d((*spec.cg_mesh_m)[0], (*spec.cg_mesh_m)[1],
                                                  (*spec.cg_mesh_m)[2])
                                : c.reference.moment_reference_m;
  fs.case_reference = c.reference;
  fs.integration_step_s = spec.integration_step_s;
  fs.surfaces = controls.surfaces;
  const auto trim_file = c.output.directory / "cfd_trim.csv";

  CoupledRunResult r;
  r.control_mode = controls.mode;
  for (const auto& s : controls.surfaces) r.transpired_surfaces.push_back(s.name);
  r.control_note = controls.note;
  flightsim::TrimmedStart trimmed;
  const auto steady_start = std::chrono::steady_clock::now();
  if (spec.cfd_trim && !spec.restart) {
    CoupledCfdTrimSpec ts;
    ts.max_iterations = spec.cfd_trim_max_iterations;
    ts.force_tolerance = spec.cfd_trim_force_tolerance;
    ts.cm_tolerance = spec.cfd_trim_cm_tolerance;
    ts.control_increments = spec.control_increments;
    ts.surfaces = controls.surfaces;
    ts.in_flow = controls.in_flow;
    const auto ct = coupled_cfd_trim(*fast, *flcs, target, point, fs, ts, out);
    trimmed = ct.start;
    r.cfd_trim_solutions = static_cast<int>(ct.iteration.steps.size());
    r.cfd_trim_converged = ct.iteration.converged;
    r.cfd_trim_unbalanced_x = ct.unbalanced_x_weights;
    r.cfd_trim_unbalanced_z = ct.unbalanced_z_weights;
    r.cfd_trim_unbalanced_cm = ct.unbalanced_cm;
    r.steady_iterations = static_cast<int>(point.iterations());
    if (rank == 0) write_cfd_trim_file(trim_file, ct);
    if (out) {
      *out << fmt::format(
          "{}: unbalanced force {:+.2e} W (body x), {:+.2e} W (body z), Cm {:+.2e}\n",
          ct.iteration.message, ct.unbalanced_x_weights, ct.unbalanced_z_weights, ct.unbalanced_cm);
    }
  } else if (spec.cfd_trim) {
    // A restart continues the run's own free stream: the fast trim with the CFD trim's final
    // offset (recorded in cfd_trim.csv) is the same trim, deterministically.
    trimmed = offset_trimmed_start(*fast, *flcs, target, read_cfd_trim_offset(case_in, trim_file));
  } else {
    trimmed = flightsim::trimmed_start(*fast, *flcs, target);
  }
  const flightsim::AircraftOutputs y0 = fast->outputs(trimmed.state, flightsim::SurfaceCommands{});
  c.flow.alpha_deg = y0.alpha_rad * 180.0 / std::numbers::pi;
  c.flow.beta_deg = y0.beta_rad * 180.0 / std::numbers::pi;
  // The trim's deflections of the transpiration surfaces (the flow of the steady start has them;
  // a restart's first step sets them again from the controller's restored state).
  const auto trim_deflections =
      surface_deflections(control_deflections_of(trimmed.state.surfaces), controls.surfaces);
  if (!spec.cfd_trim || spec.restart) {
    if (spec.restart) {
      point.prepare(c.flow.alpha_deg, c.flow.beta_deg, trim_deflections);
    } else {
      const auto steady = point.solve(c.flow.alpha_deg, c.flow.beta_deg, trim_deflections);
      r.steady_iterations = steady.steady.iterations;
      if (out) {
        *out << fmt::format(
            "steady start at the trim (alpha {:.3f} deg): {} iterations, {:.2f} "
            "orders ({})\n",
            c.flow.alpha_deg, steady.steady.iterations, steady.steady.residual_drop_orders,
            name(steady.steady.reason));
      }
    }
  }
  r.steady_wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - steady_start).count();
  // The maneuver is built now (an unknown one is the user's error before any coupled step).
  const flightsim::PilotInputs trim_pilot = trimmed.pilot;
  const auto make_pilot = [&spec, trim_pilot] {
    return flightsim::make_maneuver(spec.maneuver, spec.maneuver_parameters, trim_pilot);
  };
  try {
    (void)make_pilot();
  } catch (const std::invalid_argument& e) {
    throw coupled_error(case_in, "flight.maneuver", e.what());
  }
  PreparedCase& p = point.prepared();
  SteadySolver& solver = point.solver();
  r.ranks = p.ranks;
  r.trim_alpha_rad = y0.alpha_rad;
  r.trim_elevator_rad = trimmed.trim.controls.elevator_rad;
  r.trim_throttle = trimmed.trim.controls.throttle;
  const auto checkpoint = p.solver_case.output.directory / "coupled_checkpoint.h5";

  // The coupled aerodynamics and the aircraft that flies them.
  const CoupledAircraft flown = coupled_aircraft(*fast, spec.control_increments, controls.in_flow);

  const auto& v = p.freestream.velocity;
  fs.freestream_dynamic_pressure_Pa =
      0.5 * p.freestream.rho * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  CoupledFlightController controller(flown.model, flown.aero, *flcs, make_pilot, trimmed.state, fs);

  CoupledLoopSpec ls;
  ls.time = dual_time_of(spec);
  ls.corrector_passes = spec.corrector_passes;
  ls.inlet_marker = spec.inlet_marker;
  ls.nozzle_marker = spec.nozzle_marker;
  ls.surfaces = point.surfaces();  // nullptr when none transpire
  CoupledTimeLoop loop(p, solver, controller, ls);
  if (spec.restart) {
    loop.restore_checkpoint(checkpoint);
    if (out)
      *out << fmt::format("restarted from {} at step {}\n", checkpoint.string(), loop.steps());
  }

  const int total = static_cast<int>(std::llround(spec.duration_s / spec.time_step_s));
  std::vector<std::array<double, 4>> steps_log;  // step, time, inner iterations, drop
  while (loop.steps() < total) {
    const auto rec = loop.step();
    ++r.steps_this_run;
    r.inner_iterations += rec.inner_iterations;
    steps_log.push_back({static_cast<double>(rec.cfd.step), rec.cfd.time_s,
                         static_cast<double>(rec.cfd.inner_iterations), rec.cfd.inner_drop_orders});
    if (out) {
      const auto& h = controller.history();
      const std::size_t last = h.rows() - 1;
      *out << fmt::format(
          "step {:5d}  t {:.4f} s  alpha {:+.3f} deg  q {:+.4f} rad/s  nz {:+.3f}  CFD Cm "
          "{:+.5f}  inner {:3d} ({:.2f} orders)\n",
          rec.cfd.step, rec.cfd.time_s,
          h.at(last, h.column_index("alpha_rad")) * 180.0 / std::numbers::pi,
          h.at(last, h.column_index("q_rad_s")), h.at(last, h.column_index("nz_g")),
          h.at(last, h.column_index("CFD_Cm")), rec.cfd.inner_iterations,
          rec.cfd.inner_drop_orders);
      out->flush();
    }
    const bool stopping = spec.stop_after_steps > 0 && r.steps_this_run >= spec.stop_after_steps;
    if ((spec.checkpoint_every > 0 && loop.steps() % spec.checkpoint_every == 0) || stopping ||
        loop.steps() == total) {
      loop.write_checkpoint(checkpoint);
    }
    if (stopping) break;
  }
  r.steps = loop.steps();
  // The last instant's row (the loads after the last step).
  controller.observe(loop.current());
  r.history = controller.history();
  write_run_outputs(p, r, steps_log, checkpoint);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace vft::sweeps
