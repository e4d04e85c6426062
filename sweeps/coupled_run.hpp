#pragma once
// A coupled virtual flight test: the aircraft flies in the CFD under its own loads. The fast
// model (flightsim's F-16 aero and engine tables) trims the aircraft at the run's Mach and
// altitude; the CFD case is set to that condition (Mach, alpha, beta, p and T of the US
// Standard Atmosphere) and converged steady; the FLCS is initialized at the trim; then the
// coupled time loop (solver/coupling/coupled_time_loop.hpp) advances the CFD and the 6-DoF +
// FLCS + pilot + engine (sweeps/coupled_flight.hpp) together, step by step. Outputs in the
// case's output directory: coupled.h5 (/time_history, one dataset per column with units, the
// columns of `vft sim` plus the CFD's own coefficients) and coupled.csv, coupled_steps.csv
// (inner iterations per step), the checkpoint coupled_checkpoint.h5 (every checkpoint_every
// steps and at the end).
#include <mpi.h>

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/aero_model.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/simulation/time_history.hpp"
#include "flightsim/vehicle/aircraft_model.hpp"
#include "solver/case/case_file.hpp"
#include "solver/steady/control_surfaces.hpp"

namespace vft::sweeps {

struct CoupledRunSpec {
  // The flight.
  double mach = 0.5;
  double altitude_m = 3000.0;
  std::string maneuver = "pitch_doublet";  // a built-in maneuver (vft sim --list-maneuvers)
  flightsim::ManeuverParameters maneuver_parameters;
  std::string flcs = "f16";            // f16 | lqr | none
  std::string aero = "stevens_lewis";  // the fast model: trim and control increments
  // Instead of `aero`: a model file ([flight] aero_model, e.g. a surrogate of the meshed aircraft
  // fitted from its own sweeps by `vft surrogate fit`) and the model it holds. sweeps never reads
  // model files (surrogate/ is not among its parts, docs/architecture.md): the caller loads it
  // into `aero_model` (cli/coupled_aero_model.hpp); fast_aircraft() refuses a file not loaded.
  std::filesystem::path aero_model_file;
  std::shared_ptr<const AeroModel> aero_model;
  std::string engine = "stevens_lewis";
  double xcg = 0.35;
  // The coupling.
  double duration_s = 1.0;
  double time_step_s = 0.01;
  int corrector_passes = 0;  // 0: loose; 1: predictor-corrector
  // How the deflections act (sweeps/coupled_controls.hpp): "auto" (transpiration on the mesh's
  // control-surface markers where it has them, else increments), "transpiration" (every surface
  // of the aircraft must be in the mesh) or "increments".
  std::string control_mode = "auto";
  // The fast model's increments for the controls the flow does not see (false: recorded only).
  bool control_increments = true;
  // The aircraft file whose [geometry] control surfaces (hinge lines) transpire; empty: none,
  // unless `surfaces` is given (a caller's own, e.g. a test's flap named as an elevator).
  std::filesystem::path aircraft_file;
  std::vector<solver::ControlSurface> surfaces;
  std::filesystem::path source;  // the coupled-run file (its errors' file; empty: the case's)
  double integration_step_s = 1.0 / 200.0;
  int max_inner_iterations = 30;
  double inner_drop_orders = 3.0;
  // Inner iterations of each step with the limiter recomputed before it is held for the rest
  // (-1: recomputed throughout), so that with Newton-Krylov numerics the rest converge the step
  // (solver/unsteady/dual_time.hpp).
  int inner_freeze_limiter_after = -1;
  std::optional<std::array<double, 3>> cg_mesh_m;  // default: the case's moment reference
  int checkpoint_every = 0;                        // steps; 0: only at the end
  bool restart = false;  // continue from the output directory's coupled_checkpoint.h5
  // Stop after this many steps of the run (a test interrupting it); 0: run to the end.
  int stop_after_steps = 0;
  std::string inlet_marker, nozzle_marker;  // engine boundaries (optional)
  // Trim in CFD (sweeps/coupled_cfd_trim.hpp): the fast model's trim corrected by steady CFD
  // solutions until the CFD loads balance; false: the fast model's trim is the start.
  bool cfd_trim = false;
  int cfd_trim_max_iterations = 6;
  double cfd_trim_force_tolerance = 2e-3;  // of the weight
  double cfd_trim_cm_tolerance = 2e-4;
  // A user's controller (a shared library with the C ABI of solver/coupling/vft_controller.h)
  // flies the mesh instead of flightsim: the case's flow is taken as given (no trim) and the
  // history holds the loads the controller saw (coupled.csv: time, pose, total force and
  // moment). Empty: flightsim flies.
  std::string controller_library;
  std::string controller_options;
};

struct CoupledRunResult {
  flightsim::TimeHistory history{std::vector<std::string>{"time_s"}};
  int steps = 0;  // done in all, with those before a restart
  int steps_this_run = 0;
  long long inner_iterations = 0;  // this run
  int steady_iterations = 0;
  double trim_alpha_rad = 0, trim_elevator_rad = 0, trim_throttle = 0;
  // The CFD trim (when asked for): CFD solutions, converged or not, and what is left unbalanced
  // at the start (force along body x and z in weights, Cm about the cg).
  int cfd_trim_solutions = 0;
  bool cfd_trim_converged = false;
  double cfd_trim_unbalanced_x = 0, cfd_trim_unbalanced_z = 0, cfd_trim_unbalanced_cm = 0;
  // How the deflections acted: "transpiration", "increments" or "recorded"; the surfaces that
  // transpired; the one-line statement the run printed.
  std::string control_mode;
  std::vector<std::string> transpired_surfaces;
  std::string control_note;
  double wall_s = 0;
  double steady_wall_s = 0;  // of the steady start
  int ranks = 1;
  std::vector<std::filesystem::path> outputs;
};

// The fast model the spec names: the F-16's mass properties at `xcg`, actuators and engine, with
// the aero model `aero` or, when `aero_model_file` is set, the loaded `aero_model`.
// std::invalid_argument for an unknown model or a model file that was not loaded.
flightsim::AircraftModel fast_aircraft(const CoupledRunSpec& spec);

// Collective over comm. InputError for a bad spec (unknown maneuver, FLCS, model) naming the
// key; std::runtime_error when the trim fails.
CoupledRunResult run_coupled(const CoupledRunSpec& spec, const solver::SolverCase& solver_case,
                             MPI_Comm comm, std::ostream* progress);

}  // namespace vft::sweeps
