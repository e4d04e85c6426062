#pragma once
// Implicit backward Euler with local time steps towards the steady state of the Euler equations:
//   (V/dt + dR/dU) dU = -R(U),  V/dt = lambda / CFL per node,
// with the first-order approximate Jacobian (numerics.linear_operator = "first_order": a defect
// correction of the second-order residual) or, in second-order iterations with the limiter frozen
// or without a limiter, the Jacobian of the
// second-order residual itself as a finite-difference product ("newton_krylov": Jacobian-free
// Newton-Krylov, Knoll & Keyes 2004, with the limiter held at its value of the iteration, and the
// first-order operator's ILU(0) as the preconditioner), block ILU(0)-preconditioned FGMRES, the CFL
// ramped by switched evolution relaxation (CFL = CFL_start (R_0 / R)^exponent, at most doubling per
// iteration, capped at CFL_max), a robust start (first-order iterations before second order) and
// divergence control (a NaN, a non-physical state or a runaway residual restores the last good
// state and cuts the CFL; after repeated failures the run stops with a diagnosis).
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/case/case_file.hpp"
#include "solver/linalg/block_sparse_matrix.hpp"
#include "solver/linalg/gmres.hpp"
#include "solver/linalg/ilu0.hpp"
#include "solver/steady/euler_residual.hpp"
#include "solver/steady/parallel_context.hpp"

namespace vft::solver {

// The run stopped because the solution diverged and cutting the CFL did not help; what() says
// where and when (iteration, CFL, residual, the worst node and its state).
class SolverDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IterationRecord {
  int iteration = 0;
  double cfl = 0;
  std::array<double, 5> residual_rms{};  // RMS over owned nodes of all ranks, per equation
  int linear_iterations = 0;
  double linear_relative_residual = 0;
  bool second_order = false;
  std::array<double, 3> monitor{};  // CL, CD, Cm (from the monitor callback)
  double wall_s = 0;
};

enum class StopReason { residual_drop, cauchy, max_iterations };
[[nodiscard]] const char* name(StopReason reason) noexcept;

struct SteadyResult {
  StopReason reason = StopReason::max_iterations;
  int iterations = 0;
  double residual_drop_orders = 0;  // log10(R_0 / R_final) of the density residual
  int cfl_cutbacks = 0;
  std::vector<IterationRecord> history;
};

// What a restart needs to continue exactly where a run stopped.
struct SolverProgress {
  int iteration = 0;
  double cfl = 0;
  double reference_residual = 0;  // R_0 of the density equation (0: not yet set)
  bool limiter_frozen = false;
};

// The physical-time derivative of dual time stepping, added to the pseudo-time system: the
// residual of owned node i gains V_i (a U_i + b_i) and its Jacobian diagonal a V_i. BDF2:
// a = 3 / (2 dt), b = (U^(n-1) - 4 U^n) / (2 dt); BDF1: a = 1 / dt, b = -U^n / dt.
struct PhysicalTimeTerm {
  double coefficient = 0;      // a (1/s)
  std::vector<double> offset;  // b: 5 per owned node (state units / s)
};

class SteadySolver {
 public:
  SteadySolver(const DualMesh& mesh, const Gas& gas, std::vector<BoundarySetup> boundaries,
               const NumericsSpec& numerics, const ConvergenceSpec& convergence,
               const ParallelContext& parallel);

  void initialize_uniform(const Primitive& w);
  // 5 values per local node (owned and halo; the halo is refreshed before use).
  [[nodiscard]] std::span<double> state() noexcept { return u_; }
  [[nodiscard]] std::span<const double> state() const noexcept { return u_; }
  [[nodiscard]] EulerResidual& discretization() noexcept { return residual_; }
  [[nodiscard]] const SolverProgress& progress() const noexcept { return progress_; }
  void restore_progress(const SolverProgress& progress) { progress_ = progress; }

  // (CL, CD, Cm) of the current state for the Cauchy criterion and the progress line.
  void set_monitor(std::function<std::array<double, 3>(std::span<const double> u)> monitor);
  // Called on every rank after each iteration (rank 0 prints).
  void set_observer(std::function<void(const IterationRecord&)> observer);

  // Dual time stepping: the physical-time term of the current step (nullptr: none, the steady
  // path unchanged). The caller keeps it alive and current.
  void set_physical_time_term(const PhysicalTimeTerm* term) noexcept { time_term_ = term; }
  // Starts a fresh pseudo-time iteration (the inner iterations of one physical step): iteration
  // count, CFL, reference residual and cut-backs start afresh, under these numerics and
  // convergence limits (the discretization options fixed at construction are kept).
  void restart_iterations(const NumericsSpec& numerics, const ConvergenceSpec& convergence);

  // Iterates until a convergence criterion holds or max_iterations; throws SolverDiverged.
  SteadyResult run();
  // One nonlinear iteration (for tests); returns the record.
  IterationRecord iterate();

  // Where the residual of the last iteration is (collective; every rank gets the same text): the
  // node with the largest density residual and the one with the largest density residual per
  // unit volume (position, markers it lies on, state), and each marker's share of the squared
  // density residual. For a run that stalls: a wall that should not be one, a sliver, the far
  // field.
  [[nodiscard]] std::string residual_report() const;

 private:
  std::array<double, 5> residual_norms() const;
  bool update_state(std::span<const double> du);
  [[noreturn]] void diverged(const std::string& what) const;
  // The iteration abandoned (collective: every rank calls it together): the state back to the
  // last good one, the CFL cut, the operator to be rebuilt; diverged() after kMaxCutbacks.
  IterationRecord cut_back(int iteration, const std::array<double, 5>& norms,
                           const std::string& what);
  // The owner of the node with the largest `measure` of the density residual describes it; every
  // rank returns the description.
  [[nodiscard]] std::string describe_largest(bool per_volume) const;
  // FGMRES on the Jacobian of the second-order residual (finite-difference products about u_,
  // whose spatial residual is r_base_), preconditioned by ilu_.
  GmresResult newton_krylov_solve(std::span<const double> rhs, const GmresOptions& options);

  const DualMesh& mesh_;
  Gas gas_;
  NumericsSpec numerics_;
  ConvergenceSpec convergence_;
  ParallelContext parallel_;
  EulerResidual residual_;
  BlockSparseMatrix jacobian_;
  BlockIlu0 ilu_;
  GmresWorkspace workspace_;
  Distributed distributed_;
  std::vector<double> u_, u_good_, r_, du_, lambda_;
  std::vector<double> r_base_, u_perturbed_, r_perturbed_;  // newton_krylov
  SolverProgress progress_;
  std::function<std::array<double, 3>(std::span<const double>)> monitor_;
  std::function<void(const IterationRecord&)> observer_;
  const PhysicalTimeTerm* time_term_ = nullptr;
  long long global_owned_ = 0;
  int cutbacks_ = 0;
  // jacobian_ and ilu_ hold an operator to reuse (numerics.jacobian_update_every).
  bool operator_current_ = false;
};

}  // namespace vft::solver
