#include "solver/unsteady/dual_time.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace vft::solver {

DualTimeStepper::DualTimeStepper(SteadySolver& solver, DualMesh& mesh, const DualTimeSpec& spec,
                                 const NumericsSpec& inner, RigidMotionLaw motion)
    : solver_(solver), mesh_(mesh), spec_(spec), inner_(inner), law_(std::move(motion)) {
  if (!(spec.time_step_s > 0)) {
    throw std::invalid_argument("dual time stepping: the time step must be > 0 s");
  }
  inner_.first_order_iterations = 0;
  // Counted from each step's first inner iteration (restart_iterations starts the count and
  // releases a held limiter), so every step recomputes it before holding it.
  inner_.freeze_limiter_after = spec.inner_freeze_limiter_after;
  const auto owned = static_cast<std::size_t>(mesh.owned_count) * state_width;
  const auto u = solver.state();
  u_n_.assign(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(owned));
  u_nm1_ = u_n_;
  term_.offset.assign(owned, 0.0);
  if (law_) {
    motion_.emplace(mesh);
    move_to(0.0);
  }
}

void DualTimeStepper::move_to(double t) {
  pose_ = law_(t);
  motion_->move(pose_, mesh_, grid_);
  solver_.discretization().update_geometry();
  solver_.discretization().set_grid_fluxes(&grid_);
}

void DualTimeStepper::restore_levels(std::span<const double> u_n, std::span<const double> u_nm1,
                                     int steps) {
  if (u_n.size() != u_n_.size() || u_nm1.size() != u_nm1_.size() || steps < 0) {
    throw std::invalid_argument("dual time stepping: restored levels of the wrong size");
  }
  std::copy(u_n.begin(), u_n.end(), u_n_.begin());
  std::copy(u_nm1.begin(), u_nm1.end(), u_nm1_.begin());
  steps_ = steps;
  std::copy(u_n_.begin(), u_n_.end(), solver_.state().begin());
  if (law_) move_to(time());
}

StepRecord DualTimeStepper::step() {
  const auto start = std::chrono::steady_clock::now();
  const double dt = spec_.time_step_s;
  const double t_next = dt * (steps_ + 1);
  if (law_) move_to(t_next);
  if (surfaces_) {
    surfaces_->update(mesh_, pose_.rotation,
                      pose_.pivot + pose_.translation - pose_.rotation * pose_.pivot);
    solver_.discretization().set_transpiration(&surfaces_->field());
  }

  const bool second = spec_.bdf2 && steps_ > 0;
  if (second) {
    term_.coefficient = 1.5 / dt;
    for (std::size_t k = 0; k < u_n_.size(); ++k) {
      term_.offset[k] = (u_nm1_[k] - 4.0 * u_n_[k]) / (2.0 * dt);
    }
  } else {
    term_.coefficient = 1.0 / dt;
    for (std::size_t k = 0; k < u_n_.size(); ++k) term_.offset[k] = -u_n_[k] / dt;
  }
  ConvergenceSpec convergence;
  convergence.max_iterations = spec_.max_inner_iterations;
  convergence.residual_drop_orders = spec_.inner_drop_orders;
  convergence.cauchy_window = 0;
  solver_.restart_iterations(inner_, convergence);
  solver_.set_physical_time_term(&term_);
  const SteadyResult inner = solver_.run();
  solver_.set_physical_time_term(nullptr);

  u_nm1_.swap(u_n_);
  const auto u = solver_.state();
  std::copy(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(u_n_.size()), u_n_.begin());
  ++steps_;

  StepRecord rec;
  rec.step = steps_;
  rec.time_s = t_next;
  rec.inner_iterations = inner.iterations;
  rec.inner_drop_orders = inner.residual_drop_orders;
  rec.inner_converged = inner.reason == StopReason::residual_drop;
  for (const auto& h : inner.history) rec.linear_iterations += h.linear_iterations;
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rec;
}

}  // namespace vft::solver
