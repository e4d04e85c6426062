#pragma once
// Dual time stepping for the unsteady Euler equations, optionally on a rigidly moving mesh:
// each physical step n -> n+1 solves
//   V (a U + b) + R(U, x^(n+1), w^(n+1)) = 0,
// BDF2 (a = 3/(2 dt), b = (U^(n-1) - 4 U^n)/(2 dt)) after a BDF1 first step (a = 1/dt,
// b = -U^n/dt), by the steady solver's implicit pseudo-time iteration (the physical-time term
// enters the residual and the Jacobian diagonal, solver/steady/steady_solver.hpp). The inner
// iterations stop when the unsteady residual has dropped `inner_drop_orders` orders from its value
// at the start of the step, or after `max_inner_iterations`. The mesh is moved to its pose at
// t^(n+1) before the step and the grid fluxes of that pose are used (rigid motion keeps the dual
// volumes constant, so the geometric conservation law needs only closed grid fluxes; see
// solver/motion/rigid_motion.hpp).
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "solver/case/case_file.hpp"
#include "solver/motion/rigid_motion.hpp"
#include "solver/steady/control_surfaces.hpp"
#include "solver/steady/steady_solver.hpp"

namespace vft::solver {

struct DualTimeSpec {
  double time_step_s = 0;
  bool bdf2 = true;  // false: BDF1 throughout
  int max_inner_iterations = 40;
  double inner_drop_orders = 3.0;
  // The limiter is recomputed in the first this-many inner iterations of each step and held for
  // the rest of it (-1: recomputed in all). Held, the residual is a smooth function of the state,
  // so Newton-Krylov inner iterations (NumericsSpec::linear_operator) can converge the step where
  // the first-order operator's defect correction stalls (docs/solver.md, "Unsteady runs").
  int inner_freeze_limiter_after = -1;
};

struct StepRecord {
  int step = 0;       // 1 for the first step
  double time_s = 0;  // t^(n+1)
  int inner_iterations = 0;
  double inner_drop_orders = 0;  // achieved
  bool inner_converged = false;  // the drop was reached within the iteration limit
  int linear_iterations = 0;     // FGMRES iterations, summed over the inner iterations
  double wall_s = 0;
};

class DualTimeStepper {
 public:
  // `solver` holds U^0 (its state now) and works on `mesh`; `inner` are the numerics of the
  // inner iterations (second order from the first one: first_order_iterations is set to 0, and
  // the limiter is frozen only as spec.inner_freeze_limiter_after says, anew in each step).
  // `motion`: empty for a fixed mesh. Throws std::invalid_argument for a non-positive time step.
  DualTimeStepper(SteadySolver& solver, DualMesh& mesh, const DualTimeSpec& spec,
                  const NumericsSpec& inner, RigidMotionLaw motion);

  StepRecord step();  // t -> t + dt; throws SolverDiverged

  [[nodiscard]] double time() const noexcept { return spec_.time_step_s * steps_; }
  [[nodiscard]] int steps() const noexcept { return steps_; }
  [[nodiscard]] const RigidPose& pose() const noexcept { return pose_; }
  [[nodiscard]] bool moving() const noexcept { return static_cast<bool>(law_); }

  // Control surfaces deflected by transpiration (nullptr: none). Before each step the stepper
  // recomputes their flow-side normals and surface velocities on the mesh at t^(n+1) from the
  // deflections and rates set last (ControlSurfaceTranspiration::set_deflection: a coupled run
  // sets them before each step), and the residual uses them. The caller keeps it alive.
  void set_control_surfaces(ControlSurfaceTranspiration* surfaces) noexcept {
    surfaces_ = surfaces;
  }

  // The time levels a restart (or a repeated step of a predictor-corrector coupling,
  // solver/coupling/coupled_time_loop.hpp) needs: owned values of U^n and U^(n-1).
  [[nodiscard]] std::span<const double> level_n() const noexcept { return u_n_; }
  [[nodiscard]] std::span<const double> level_nm1() const noexcept { return u_nm1_; }
  // Continues from saved levels after `steps` steps: U^n and U^(n-1) (owned values, as
  // level_n/level_nm1 gave them) are taken, the solver's owned state is set to U^n and a moving
  // mesh is moved to its pose at t = steps dt (the motion law is asked again). Throws
  // std::invalid_argument for levels of the wrong size or a negative step count.
  void restore_levels(std::span<const double> u_n, std::span<const double> u_nm1, int steps);

 private:
  void move_to(double t);

  SteadySolver& solver_;
  DualMesh& mesh_;
  DualTimeSpec spec_;
  NumericsSpec inner_;
  RigidMotionLaw law_;
  std::optional<RigidMeshMotion> motion_;
  RigidPose pose_;
  ControlSurfaceTranspiration* surfaces_ = nullptr;
  GridFluxes grid_;
  PhysicalTimeTerm term_;
  std::vector<double> u_n_, u_nm1_;  // owned values of U^n and U^(n-1)
  int steps_ = 0;
};

}  // namespace vft::solver
