#pragma once
// The time loop of a coupled run: dual time stepping (solver/unsteady/dual_time.hpp) whose mesh
// motion is supplied step by step by an ExternalController
// (solver/coupling/external_controller.hpp) instead of a prescribed law. Each step t^n -> t^(n+1):
//   1. the controller gets the loads, pose and flow summaries at t^n and returns the pose at
//      t^(n+1), the deflections and the engine boundary values;
//   2. the engine values are put on the inlet/nozzle markers (the inlet's static pressure is
//      corrected once per step towards its target mass flow, update_outflow_pressure);
//   3. the mesh is moved to the pose and the dual-time step is solved;
//   4. predictor-corrector (corrector_passes > 0): the controller corrects the step knowing the
//      loads at t^(n+1), and the CFD step is solved again from t^n with the corrected pose.
// Control deflections reach the flow by transpiration for the surfaces of
// CoupledLoopSpec::surfaces; the others are recorded only.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/coupling/external_controller.hpp"
#include "solver/steady/control_surfaces.hpp"
#include "solver/steady/run_case.hpp"
#include "solver/unsteady/dual_time.hpp"

namespace vft::solver {

struct CoupledLoopSpec {
  DualTimeSpec time;
  int corrector_passes = 0;   // 0: loose coupling
  std::string inlet_marker;   // a subsonic_outflow marker (empty: no inlet)
  std::string nozzle_marker;  // a subsonic_inflow marker (empty: no nozzle)
  double inlet_pressure_relaxation = 0.5;
  // Control surfaces deflected by transpiration (solver/steady/control_surfaces.hpp; borrowed,
  // nullptr: none). Each step the controller's deflections and rates of the surfaces named here
  // are set before the CFD step; deflections of other names are recorded only.
  ControlSurfaceTranspiration* surfaces = nullptr;
};

struct CoupledStepRecord {
  StepRecord cfd;            // of the last CFD pass of the step
  int cfd_passes = 1;        // 1 + the corrector passes
  int inner_iterations = 0;  // of all the passes
  ControllerOutput output;   // what the controller returned (after correction)
  ControllerInput after;     // loads and summaries at t^(n+1)
};

class CoupledTimeLoop {
 public:
  // `prepared` and `solver` (holding U^0, e.g. the converged steady solution) are borrowed for
  // the loop's lifetime, as is the controller. The mesh is moved to the controller's initial
  // pose. InputError naming the case when an engine marker or a requested summary's marker is
  // not a marker of the mesh, or has the wrong boundary kind.
  CoupledTimeLoop(PreparedCase& prepared, SteadySolver& solver, ExternalController& controller,
                  const CoupledLoopSpec& spec);

  CoupledStepRecord step();  // throws SolverDiverged, or the controller's error

  [[nodiscard]] const ControllerInput& current() const noexcept { return now_; }
  [[nodiscard]] double time() const noexcept { return stepper_->time(); }
  [[nodiscard]] int steps() const noexcept { return stepper_->steps(); }

  // Checkpoint of everything the loop and its controller need to continue exactly: U^n and
  // U^(n-1) in global node order, the step count, the pose at t^n, the inlet's static
  // pressure and the controller's state (HDF5, written by the root, renamed when complete).
  // Collective.
  void write_checkpoint(const std::filesystem::path& path) const;
  // Continues from a checkpoint of the same case: the levels, pose, inlet pressure and the
  // controller's state are restored and the loads at t^n recomputed. Collective; throws naming
  // the file when it is not a coupled checkpoint of this mesh.
  void restore_checkpoint(const std::filesystem::path& path);

 private:
  ControllerInput observe(int step, double t);
  void apply_engine(const EngineBoundaryValues& engine);
  void run_cfd_step(const ControllerOutput& out, StepRecord& rec);

  PreparedCase& p_;
  SteadySolver& solver_;
  ExternalController& controller_;
  CoupledLoopSpec spec_;
  RigidPose next_pose_;  // what the motion law gives the stepper
  std::unique_ptr<DualTimeStepper> stepper_;
  ControllerInput now_;
  std::vector<std::string> summaries_;
  int inlet_ = -1, nozzle_ = -1;  // marker indices
};

}  // namespace vft::solver
