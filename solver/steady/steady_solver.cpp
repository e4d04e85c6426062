#include "solver/steady/steady_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "solver/physics/gas.hpp"

namespace vft::solver {
namespace {

constexpr int kSolverStateWidth = state_width;
// A residual this many times the reference one is a runaway, not a transient: the first-to-
// second-order switch and shock motion raise it by one or two orders at most.
constexpr double kRunawayFactor = 1e5;
constexpr int kMaxCutbacks = 6;
constexpr double kCutbackFactor = 0.1;
// Per-node under-relaxation: no update may change rho or p by more than this fraction.
constexpr double kMaxRelativeChange = 0.5;
// The CFL ramp pauses while the density residual is above this multiple of R_0: the impulsive
// start of the ONERA M6 raises it to 1.5 R_0 (coarse mesh) and 2 R_0 (medium) at the switch to
// second order; ten times is a solution going wrong, where a larger CFL would only make it
// worse.
constexpr double kRampResidualBound = 10.0;

FluxScheme scheme_from(const std::string& name) {
  return name == "hllc" ? FluxScheme::hllc : FluxScheme::roe;
}

DiscretizationOptions discretization_from(const NumericsSpec& n) {
  DiscretizationOptions d;
  d.flux = scheme_from(n.flux);
  d.entropy_fix = n.entropy_fix;
  d.limiter = n.limiter != "none";
  d.venkatakrishnan_k = n.venkatakrishnan_k;
  return d;
}

}  // namespace

const char* name(StopReason reason) noexcept {
  switch (reason) {
    case StopReason::residual_drop:
      return "residual_drop";
    case StopReason::cauchy:
      return "cauchy";
    case StopReason::max_iterations:
      return "max_iterations";
  }
  return "?";
}

SteadySolver::SteadySolver(const DualMesh& mesh, const Gas& gas,
                           std::vector<BoundarySetup> boundaries, const NumericsSpec& numerics,
                           const ConvergenceSpec& convergence, const ParallelContext& parallel)
    : mesh_(mesh),
      gas_(gas),
      numerics_(numerics),
      convergence_(convergence),
      parallel_(parallel),
      residual_(mesh, gas, std::move(boundaries), discretization_from(numerics), parallel),
      jacobian_(mesh.owned_count, mesh.node_count(), mesh.edges),
      ilu_(numerics.preconditioner_precision == "single" ? IluPrecision::single_precision
                                                         : IluPrecision::double_precision) {
  const auto n = static_cast<std::size_t>(mesh.node_count());
  const auto owned = static_cast<std::size_t>(mesh.owned_count);
  u_.assign(n * kSolverStateWidth, 0.0);
  u_good_ = u_;
  r_.assign(owned * kSolverStateWidth, 0.0);
  du_.assign(n * kSolverStateWidth, 0.0);
  lambda_.assign(owned, 0.0);
  progress_.cfl = numerics.cfl_start;
  global_owned_ = parallel_.sum(static_cast<long long>(mesh.owned_count));
  distributed_.exchange_halo = [this](std::span<double> v) {
    parallel_.exchange_halo(v, kSolverStateWidth);
  };
  distributed_.global_sum = [this](double x) { return parallel_.sum(x); };
}

void SteadySolver::initialize_uniform(const Primitive& w) {
  const State s = to_conservative(w, gas_);
  for (std::size_t i = 0; i < u_.size() / kSolverStateWidth; ++i) {
    std::copy(s.begin(), s.end(), u_.begin() + static_cast<std::ptrdiff_t>(i * kSolverStateWidth));
  }
  u_good_ = u_;
}

void SteadySolver::restart_iterations(const NumericsSpec& numerics,
                                      const ConvergenceSpec& convergence) {
  numerics_ = numerics;
  convergence_ = convergence;
  progress_ = SolverProgress{};
  progress_.cfl = numerics.cfl_start;
  cutbacks_ = 0;
  operator_current_ = false;
  u_good_ = u_;
}

void SteadySolver::set_monitor(std::function<std::array<double, 3>(std::span<const double>)> m) {
  monitor_ = std::move(m);
}

void SteadySolver::set_observer(std::function<void(const IterationRecord&)> observer) {
  observer_ = std::move(observer);
}

std::array<double, 5> SteadySolver::residual_norms() const {
  std::array<double, 5> local{};
  for (std::size_t i = 0; i < r_.size(); ++i) local[i % kSolverStateWidth] += r_[i] * r_[i];
  std::array<double, 5> global{};
  MPI_Allreduce(local.data(), global.data(), kSolverStateWidth, MPI_DOUBLE, MPI_SUM,
                parallel_.comm);
  for (auto& g : global) g = std::sqrt(g / static_cast<double>(std::max(1LL, global_owned_)));
  return global;
}

bool SteadySolver::update_state(std::span<const double> du) {
  bool all_physical = true;
  for (LocalIndex i = 0; i < mesh_.owned_count; ++i) {
    const auto base = static_cast<std::size_t>(i) * kSolverStateWidth;
    State old{};
    std::copy_n(u_.begin() + static_cast<std::ptrdiff_t>(base), kSolverStateWidth, old.begin());
    const double rho0 = old[0], p0 = pressure(old, gas_);
    double omega = 1.0;
    State next{};
    bool ok = false;
    for (int attempt = 0; attempt < 6 && !ok; ++attempt, omega *= 0.5) {
      for (int k = 0; k < kSolverStateWidth; ++k) {
        next[static_cast<std::size_t>(k)] =
            old[static_cast<std::size_t>(k)] + omega * du[base + static_cast<std::size_t>(k)];
      }
      ok = is_physical(next, gas_) && std::abs(next[0] - rho0) <= kMaxRelativeChange * rho0 &&
           std::abs(pressure(next, gas_) - p0) <= kMaxRelativeChange * p0;
    }
    if (!ok) {
      if (!is_physical(old, gas_)) all_physical = false;
      continue;  // keep the old state at this node for this iteration
    }
    std::copy(next.begin(), next.end(), u_.begin() + static_cast<std::ptrdiff_t>(base));
  }
  return all_physical;
}

std::string SteadySolver::describe_largest(bool per_volume) const {
  double worst = -1;
  LocalIndex at = 0;
  for (LocalIndex i = 0; i < mesh_.owned_count; ++i) {
    const double v = r_[static_cast<std::size_t>(i) * kSolverStateWidth];
    double m = std::isfinite(v) ? std::abs(v) : std::numeric_limits<double>::infinity();
    if (per_volume) m /= mesh_.volumes[static_cast<std::size_t>(i)];
    if (m > worst) {
      worst = m;
      at = i;
    }
  }
  struct {
    double value;
    int rank;
  } mine{worst, parallel_.rank()}, owner{-1, 0};
  MPI_Allreduce(&mine, &owner, 1, MPI_DOUBLE_INT, MPI_MAXLOC, parallel_.comm);
  std::string where = "no owned node";
  if (owner.rank == mine.rank && mesh_.owned_count > 0) {
    const auto si = static_cast<std::size_t>(at);
    const auto& x = mesh_.coordinates[si];
    const auto base = si * kSolverStateWidth;
    std::string on;
    for (const auto& b : mesh_.boundaries) {
      if (std::find(b.nodes.begin(), b.nodes.end(), at) != b.nodes.end()) {
        on += (on.empty() ? "" : ", ") + b.name;
      }
    }
    where = fmt::format(
        "largest density residual{} on rank {} at node {} (x = {:.4g}, {:.4g}, {:.4g}; {}; "
        "volume {:.3g}) R = {:.3e}, with rho = {:.4g}, rho E = {:.4g}",
        per_volume ? " per unit volume" : "", mine.rank,
        mesh_.global_ids.empty() ? at : mesh_.global_ids[si], x[0], x[1], x[2],
        on.empty() ? "interior" : "on " + on, mesh_.volumes[si], r_[base], u_[base], u_[base + 4]);
  }
  int length = static_cast<int>(where.size());
  MPI_Bcast(&length, 1, MPI_INT, owner.rank, parallel_.comm);
  where.resize(static_cast<std::size_t>(length));
  MPI_Bcast(where.data(), length, MPI_CHAR, owner.rank, parallel_.comm);
  return where;
}

std::string SteadySolver::residual_report() const {
  std::string report = describe_largest(false) + "\n" + describe_largest(true) + "\n";
  double local_total = 0;
  for (LocalIndex i = 0; i < mesh_.owned_count; ++i) {
    const double v = r_[static_cast<std::size_t>(i) * kSolverStateWidth];
    local_total += v * v;
  }
  const double total = parallel_.sum(local_total);
  report += "share of the squared density residual by marker:";
  for (const auto& b : mesh_.boundaries) {
    double local = 0;
    for (const LocalIndex i : b.nodes) {
      const double v = r_[static_cast<std::size_t>(i) * kSolverStateWidth];
      local += v * v;
    }
    const double share = parallel_.sum(local);
    report += fmt::format(" {} {:.3g}", b.name, total > 0 ? share / total : 0.0);
  }
  return report;
}

void SteadySolver::diverged(const std::string& what) const {
  // The worst node over all ranks: the largest density residual (a non-finite one counts as
  // infinite). Its owner describes it and broadcasts the description, so that every rank throws
  // the same message and rank 0, which the user sees, names where the trouble really is.
  const std::string where = describe_largest(false);
  throw SolverDiverged(fmt::format(
      "the solution diverged at iteration {} ({}) after {} CFL cut-backs (CFL now {:.3g}); {}. "
      "Try a lower cfl_start/cfl_max, more first_order_iterations, or check the mesh and the "
      "boundary conditions",
      progress_.iteration, what, cutbacks_, progress_.cfl, where));
}

IterationRecord SteadySolver::cut_back(int iteration, const std::array<double, 5>& norms,
                                       const std::string& what) {
  if (cutbacks_ >= kMaxCutbacks) diverged(what);
  ++cutbacks_;
  operator_current_ = false;  // the retry needs the operator of its lower CFL
  u_ = u_good_;
  progress_.cfl = std::max(progress_.cfl * kCutbackFactor, 1e-3);
  IterationRecord rec;
  rec.iteration = iteration;
  rec.cfl = progress_.cfl;
  rec.residual_rms = norms;
  return rec;  // the iteration is redone from the last good state at the lower CFL
}

IterationRecord SteadySolver::iterate() {
  const auto start = std::chrono::steady_clock::now();
  const int it = progress_.iteration;
  const bool second_order = numerics_.order == 2 && it >= numerics_.first_order_iterations;
  const bool freeze = second_order && numerics_.freeze_limiter_after >= 0 &&
                      it >= numerics_.first_order_iterations + numerics_.freeze_limiter_after;
  if (freeze) progress_.limiter_frozen = true;

  parallel_.exchange_halo(u_, kSolverStateWidth);
  residual_.residual(u_, r_, second_order, !progress_.limiter_frozen);
  // Newton-Krylov where the residual is a smooth function of the state: second order with the
  // limiter held (frozen) or without one. While the limiter is recomputed every iteration the
  // residual changes with it from one iteration to the next, so a true Jacobian buys no
  // convergence there and costs a residual evaluation per Krylov iteration.
  const bool newton = second_order && numerics_.linear_operator == "newton_krylov" &&
                      (progress_.limiter_frozen || numerics_.limiter == "none");
  if (newton) r_base_ = r_;  // the spatial residual, the base of the difference products
  if (time_term_) {
    const double a = time_term_->coefficient;
    for (std::size_t k = 0; k < r_.size(); ++k) {
      r_[k] += mesh_.volumes[k / kSolverStateWidth] * (a * u_[k] + time_term_->offset[k]);
    }
  }
  auto norms = residual_norms();

  const bool finite =
      std::all_of(norms.begin(), norms.end(), [](double v) { return std::isfinite(v); });
  if (progress_.reference_residual <= 0 && finite && norms[0] > 0) {
    progress_.reference_residual = norms[0];
  }
  const bool runaway = !finite || (progress_.reference_residual > 0 &&
                                   norms[0] > kRunawayFactor * progress_.reference_residual);
  if (runaway) return cut_back(it, norms, finite ? "runaway residual" : "non-finite residual");
  u_good_ = u_;

  // Switched evolution relaxation, with at most a doubling per iteration; the optional
  // geometric ramp is a floor under it while the residual stays within kRampResidualBound R_0.
  if (progress_.reference_residual > 0 && norms[0] > 0) {
    double target = numerics_.cfl_start * std::pow(progress_.reference_residual / norms[0],
                                                   numerics_.cfl_growth_exponent);
    if (numerics_.cfl_ramp_factor > 1 &&
        norms[0] < kRampResidualBound * progress_.reference_residual) {
      target = std::max(target, numerics_.cfl_ramp_factor * progress_.cfl);
    }
    progress_.cfl = std::clamp(target, 0.1 * numerics_.cfl_start,
                               std::min(numerics_.cfl_max, 2.0 * progress_.cfl));
  }

  // The operator and its factorization are kept for jacobian_update_every iterations: the
  // iteration converges to the same steady state with a lagged (approximate) Jacobian, and the
  // assembly and ILU(0) factorization done every iteration are about half of the work (ONERA M6
  // coarse: every third iteration cut 60 iterations from 28 to 18 s of CPU).
  const int every = std::max(1, numerics_.jacobian_update_every);
  if (!operator_current_ || it % every == 0) {
    residual_.spectral_radii(u_, lambda_);
    residual_.assemble_jacobian(u_, lambda_, progress_.cfl, jacobian_);
    if (time_term_) {
      for (LocalIndex i = 0; i < mesh_.owned_count; ++i) {
        jacobian_.add_to_diagonal(
            i, time_term_->coefficient * mesh_.volumes[static_cast<std::size_t>(i)]);
      }
    }
    // The ILU(0) is each rank's own block (block Jacobi): a singular pivot is one rank's alone,
    // and that rank throwing alone would leave the others waiting in the next collective for
    // ever (it did: the two-tank fighter at M 0.8, rank 0 spinning until killed). Agreed by all
    // ranks, it is met like a runaway: the lower CFL's larger diagonal lambda / CFL makes the
    // pivot blocks better conditioned.
    if (parallel_.any_rank_throws<SingularPivotError>([this] { ilu_.factor(jacobian_); })) {
      return cut_back(it, norms, "a singular pivot block of the ILU(0) preconditioner");
    }
    operator_current_ = true;
  }
  std::vector<double>& rhs = r_;
  for (auto& v : rhs) v = -v;
  std::fill(du_.begin(), du_.end(), 0.0);
  GmresOptions options;
  options.restart = numerics_.linear_restart;
  options.max_iterations = numerics_.linear_max_iterations;
  options.relative_tolerance = numerics_.linear_tolerance;
  const auto linear = newton ? newton_krylov_solve(rhs, options)
                             : fgmres(jacobian_, ilu_, rhs, du_, options, distributed_, workspace_);
  for (auto& v : rhs) v = -v;

  // Agreed by all ranks: a rank alone in diverged() would leave the others in a collective.
  const bool physical = update_state(du_);
  if (parallel_.max(physical ? 0.0 : 1.0) > 0) diverged("a non-physical state (rho or p <= 0)");
  ++progress_.iteration;

  IterationRecord rec;
  rec.iteration = it;
  rec.cfl = progress_.cfl;
  rec.residual_rms = norms;
  rec.linear_iterations = linear.iterations;
  rec.linear_relative_residual =
      linear.initial_residual > 0 ? linear.final_residual / linear.initial_residual : 0.0;
  rec.second_order = second_order;
  if (monitor_) rec.monitor = monitor_(u_);
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (observer_) observer_(rec);
  return rec;
}

GmresResult SteadySolver::newton_krylov_solve(std::span<const double> rhs,
                                              const GmresOptions& options) {
  // Variable scales for the finite-difference step: the RMS density and total energy of the
  // state, and their geometric mean for the momenta (rho times a velocity of the order of the
  // speed of sound; never zero, unlike a momentum component of a 2-D flow).
  const auto owned = static_cast<std::size_t>(mesh_.owned_count);
  double local[2] = {0, 0};
  for (std::size_t i = 0; i < owned; ++i) {
    local[0] += u_[i * kSolverStateWidth] * u_[i * kSolverStateWidth];
    local[1] += u_[i * kSolverStateWidth + 4] * u_[i * kSolverStateWidth + 4];
  }
  const double count = static_cast<double>(std::max(1LL, global_owned_));
  const double rho_scale = std::sqrt(parallel_.sum(local[0]) / count);
  const double energy_scale = std::sqrt(parallel_.sum(local[1]) / count);
  const double momentum_scale = std::sqrt(rho_scale * energy_scale);
  const std::array<double, 5> inverse_scale{1 / rho_scale, 1 / momentum_scale, 1 / momentum_scale,
                                            1 / momentum_scale, 1 / energy_scale};
  u_perturbed_.resize(u_.size());
  r_perturbed_.resize(r_.size());
  const double cfl = progress_.cfl;
  const LinearOperator product = [&, this](std::span<const double> v, std::span<double> y) {
    // J v = (lambda / CFL + a V) v + (R(u + h v) - R(u)) / h with R the second-order spatial
    // residual, the limiter held, and a V the physical-time term's (linear, so exact): h makes the
    // scaled perturbation's RMS 1e-7, near the square root of the double precision, where the
    // truncation error (~h) and the cancellation
    // (~eps / h) of a forward difference balance (Knoll & Keyes 2004, section 2.2).
    double local_norm = 0;
    for (std::size_t k = 0; k < owned * kSolverStateWidth; ++k) {
      const double scaled = v[k] * inverse_scale[k % kSolverStateWidth];
      local_norm += scaled * scaled;
    }
    const double rms = std::sqrt(parallel_.sum(local_norm) / (count * kSolverStateWidth));
    if (!(rms > 0)) {
      std::fill(y.begin(), y.end(), 0.0);
      return;
    }
    const double h = 1e-7 / rms;
    for (std::size_t k = 0; k < u_.size(); ++k) u_perturbed_[k] = u_[k] + h * v[k];
    residual_.residual(u_perturbed_, r_perturbed_, true, false);
    for (std::size_t k = 0; k < y.size(); ++k) {
      const std::size_t i = k / kSolverStateWidth;
      double time = 0;
      if (time_term_) time = mesh_.volumes[i] * time_term_->coefficient * v[k];
      y[k] = lambda_[i] / cfl * v[k] + time + (r_perturbed_[k] - r_base_[k]) / h;
    }
  };
  const Preconditioner precondition = [this](std::span<const double> r, std::span<double> z) {
    ilu_.solve(r, z);
  };
  return fgmres(product, precondition, rhs, du_, options, distributed_, workspace_);
}

SteadyResult SteadySolver::run() {
  SteadyResult result;
  std::deque<std::array<double, 3>> window;
  while (progress_.iteration < convergence_.max_iterations) {
    const int before = progress_.iteration;
    const auto rec = iterate();
    if (progress_.iteration == before) continue;  // a CFL cut-back: redo
    result.history.push_back(rec);
    const double drop = progress_.reference_residual > 0 && rec.residual_rms[0] > 0
                            ? std::log10(progress_.reference_residual / rec.residual_rms[0])
                            : 0.0;
    result.residual_drop_orders = drop;
    // Only second-order iterations count towards convergence of a second-order run.
    const bool final_scheme = rec.second_order || numerics_.order == 1;
    if (final_scheme && drop >= convergence_.residual_drop_orders) {
      result.reason = StopReason::residual_drop;
      break;
    }
    if (final_scheme && convergence_.cauchy_window > 0) {
      window.push_back(rec.monitor);
      if (static_cast<int>(window.size()) > convergence_.cauchy_window) window.pop_front();
      if (static_cast<int>(window.size()) == convergence_.cauchy_window) {
        bool steady = true;
        for (std::size_t k = 0; k < 3; ++k) {
          double lo = window.front()[k], hi = lo;
          for (const auto& w : window) {
            lo = std::min(lo, w[k]);
            hi = std::max(hi, w[k]);
          }
          steady = steady && hi - lo <= convergence_.cauchy_tolerance;
        }
        if (steady) {
          result.reason = StopReason::cauchy;
          break;
        }
      }
    }
  }
  result.iterations = progress_.iteration;
  result.cfl_cutbacks = cutbacks_;
  return result;
}

}  // namespace vft::solver
