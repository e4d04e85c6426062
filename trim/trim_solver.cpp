#include "trim/trim_solver.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "core/units.hpp"

namespace vft::trim {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct Bounds {
  FreeVector lo, hi;
};

Bounds bounds_for(const TrimmableAircraft& ac, const TrimTarget& t, const TrimOptions& o) {
  const ControlLimits c = ac.control_limits();
  const bool phi = t.kind == TrimKind::steady_heading_sideslip;
  return {{c.throttle_min, -c.elevator_rad, -c.aileron_rad, -c.rudder_rad, o.alpha_min_rad,
           phi ? -o.phi_max_rad : -o.beta_max_rad},
          {c.throttle_max, c.elevator_rad, c.aileron_rad, c.rudder_rad, o.alpha_max_rad,
           phi ? o.phi_max_rad : o.beta_max_rad}};
}

// The residual function with an evaluation counter.
class Problem {
 public:
  Problem(const TrimmableAircraft& ac, const TrimTarget& t) : ac_(ac), t_(t) {}
  Vec6 residual(const FreeVector& f) {
    ++evaluations;
    TrimState x;
    TrimControls u;
    assemble(t_, f, ac_, x, u);
    const auto r = residuals(t_, ac_.derivative(x, u));
    return Vec6(r.data());
  }
  // Central differences; steps 1e-6 (throttle, radians): the residuals are smooth on that scale
  // except at table breakpoints, where a one-sided slope is as good as any for Newton.
  Mat6 jacobian(const FreeVector& f, const Bounds& b) {
    Mat6 J;
    for (int j = 0; j < kTrimFreeCount; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const double h = 1e-6;
      FreeVector fp = f, fm = f;
      fp[k] = std::min(b.hi[k], f[k] + h);
      fm[k] = std::max(b.lo[k], f[k] - h);
      J.col(j) = (residual(fp) - residual(fm)) / (fp[k] - fm[k]);
    }
    return J;
  }
  int evaluations = 0;

 private:
  const TrimmableAircraft& ac_;
  const TrimTarget& t_;
};

FreeVector clamp_to(const FreeVector& f, const Bounds& b) {
  FreeVector out;
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::clamp(f[i], b.lo[i], b.hi[i]);
  return out;
}

double run_nlopt(nlopt::algorithm alg, Problem& p, const Bounds& b, FreeVector& f, int max_eval) {
  nlopt::opt opt(alg, kTrimFreeCount);
  opt.set_lower_bounds(std::vector<double>(b.lo.begin(), b.lo.end()));
  opt.set_upper_bounds(std::vector<double>(b.hi.begin(), b.hi.end()));
  struct Data {
    Problem* p;
    const Bounds* b;
  } data{&p, &b};
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>& grad, void* d) -> double {
        auto* dd = static_cast<Data*>(d);
        FreeVector point;
        std::copy(x.begin(), x.end(), point.begin());
        const Vec6 r = dd->p->residual(point);
        if (!grad.empty()) {
          const Vec6 g = 2.0 * dd->p->jacobian(point, *dd->b).transpose() * r;
          std::copy(g.data(), g.data() + 6, grad.begin());
        }
        return r.squaredNorm();
      },
      &data);
  opt.set_ftol_abs(1e-28);
  opt.set_xtol_rel(1e-14);
  opt.set_maxeval(max_eval);
  std::vector<double> x(f.begin(), f.end());
  double cost = std::numeric_limits<double>::infinity();
  try {
    opt.optimize(x, cost);
  } catch (const std::exception&) {
    // NLopt signals roundoff-limited or failed runs by exceptions; keep the best point it had.
    cost = opt.last_optimum_value();
    x = std::vector<double>(f.begin(), f.end());
    if (!std::isfinite(cost)) return std::numeric_limits<double>::infinity();
  }
  std::copy(x.begin(), x.end(), f.begin());
  return std::sqrt(std::max(0.0, p.residual(f).squaredNorm()));
}

// Bounded Newton on the square system, accepting a step only when it lowers the residual.
double newton_polish(Problem& p, const Bounds& b, FreeVector& f, int iterations) {
  Vec6 r = p.residual(f);
  double norm = r.norm();
  for (int it = 0; it < iterations && norm > 0; ++it) {
    const Mat6 J = p.jacobian(f, b);
    const Vec6 step = J.fullPivLu().solve(-r);
    if (!step.allFinite()) break;
    double lambda = 1.0;
    bool improved = false;
    for (int ls = 0; ls < 8; ++ls, lambda *= 0.5) {
      FreeVector trial;
      for (int i = 0; i < 6; ++i) {
        trial[static_cast<std::size_t>(i)] = f[static_cast<std::size_t>(i)] + lambda * step(i);
      }
      trial = clamp_to(trial, b);
      const Vec6 rt = p.residual(trial);
      if (rt.norm() < norm) {
        f = trial;
        r = rt;
        norm = rt.norm();
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  return norm;
}

}  // namespace

std::string TrimOptions::validate() const {
  if (!(alpha_min_rad < alpha_max_rad)) return "alpha_min_rad must be below alpha_max_rad";
  if (!(beta_max_rad > 0) || !(phi_max_rad > 0)) return "beta and phi bounds must be positive";
  if (!(tolerance > 0)) return "tolerance must be positive";
  if (max_evaluations_per_start < 10) return "max_evaluations_per_start must be >= 10";
  return {};
}

TrimResult solve_trim(const TrimmableAircraft& aircraft, const TrimTarget& target,
                      const TrimOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) {
    throw std::invalid_argument("trim options: " + why);
  }
  if (!(target.airspeed_m_s > 0)) {
    throw std::invalid_argument(
        fmt::format("trim target: airspeed {} m/s (expected > 0)", target.airspeed_m_s));
  }
  const Bounds b = bounds_for(aircraft, target, options);
  Problem problem(aircraft, target);
  TrimResult result;
  result.target = target;

  FreeVector best{};
  double best_norm = std::numeric_limits<double>::infinity();
  std::string best_alg;
  // Multi-start: the F-16 has more than one local minimum of the squared residual near stall.
  for (double alpha_deg : {3.0, 8.0, 15.0, 25.0}) {
    for (double throttle : {0.2, 0.6}) {
      FreeVector f = clamp_to({throttle, 0, 0, 0, alpha_deg * units::deg, 0}, b);
      ++result.starts;
      double n = run_nlopt(nlopt::LD_SLSQP, problem, b, f, options.max_evaluations_per_start);
      n = newton_polish(problem, b, f, options.newton_iterations);
      if (n < best_norm) {
        best_norm = n;
        best = f;
        best_alg = "SLSQP + Newton";
      }
      if (best_norm <= options.tolerance) break;
    }
    if (best_norm <= options.tolerance) break;
  }
  if (best_norm > options.tolerance) {
    FreeVector f = best;
    ++result.starts;
    double n = run_nlopt(nlopt::LN_SBPLX, problem, b, f, 20 * options.max_evaluations_per_start);
    n = newton_polish(problem, b, f, options.newton_iterations);
    if (n < best_norm) {
      best_norm = n;
      best = f;
      best_alg = "Sbplx + Newton";
    }
  }

  assemble(target, best, aircraft, result.state, result.controls);
  result.derivative = aircraft.derivative(result.state, result.controls);
  result.residual_norm = best_norm;
  result.algorithm = best_alg;
  result.evaluations = problem.evaluations;
  const TrimDerivative& d = result.derivative;
  // Every derivative the target requires to vanish: all but the position rates, and psi_dot in
  // a turn (which must equal the turn rate instead).
  const double psi_err =
      d.psi_dot - (target.kind == TrimKind::coordinated_turn
                       ? target.turn_rate_rad_s
                       : (target.kind == TrimKind::steady_roll ? d.psi_dot : 0.0));
  const double climb_err =
      d.altitude_dot - target.airspeed_m_s * std::sin(target.flight_path_angle_rad);
  const bool rolling_or_pulling =
      target.kind == TrimKind::pull_up || target.kind == TrimKind::steady_roll;
  const double attitude_err =
      rolling_or_pulling ? 0.0 : std::hypot(d.phi_dot, d.theta_dot);  // instantaneous targets move
  result.derivative_norm =
      std::sqrt(d.airspeed_dot * d.airspeed_dot + d.alpha_dot * d.alpha_dot +
                d.beta_dot * d.beta_dot + d.p_dot * d.p_dot + d.q_dot * d.q_dot +
                d.r_dot * d.r_dot + d.engine_power_dot * d.engine_power_dot +
                attitude_err * attitude_err + psi_err * psi_err + climb_err * climb_err);
  const auto& names = free_variable_names(target.kind);
  for (std::size_t i = 0; i < best.size(); ++i) {
    const double span = b.hi[i] - b.lo[i];
    if (best[i] <= b.lo[i] + 1e-9 * span)
      result.active_constraints.push_back(std::string(names[i]) + " at min");
    if (best[i] >= b.hi[i] - 1e-9 * span)
      result.active_constraints.push_back(std::string(names[i]) + " at max");
  }
  result.success = best_norm <= options.tolerance;
  if (result.success) {
    result.message = fmt::format("trimmed {} (residual {:.2e}, {} evaluations)", target.describe(),
                                 best_norm, result.evaluations);
  } else {
    std::string why;
    for (const auto& a : result.active_constraints) {
      if (a == "alpha_rad at max")
        why += "; alpha is at its upper bound: too slow to fly (below stall speed)";
      if (a == "throttle at max") why += "; throttle is at full: not enough thrust";
      if (a == "throttle at min") why += "; throttle is at idle: too much thrust to hold the speed";
      if (a.rfind("elevator", 0) == 0)
        why += "; the elevator is at its stop: not enough pitch control";
      if (a.rfind("aileron", 0) == 0 || a.rfind("rudder", 0) == 0)
        why += "; a lateral control is at its stop";
    }
    result.message = fmt::format(
        "no trim exists for {}: residual {:.3g} remains{}", target.describe(), best_norm,
        why.empty() ? " (no variable at a bound: no equilibrium nearby)" : why);
  }
  return result;
}

std::string TrimResult::report() const {
  const auto& x = state;
  const auto& u = controls;
  std::string s = message + "\n";
  s += fmt::format("  throttle   {:10.6f}          elevator {:10.5f} deg\n", u.throttle,
                   u.elevator_rad / units::deg);
  s += fmt::format("  aileron    {:10.5f} deg      rudder   {:10.5f} deg\n",
                   u.aileron_rad / units::deg, u.rudder_rad / units::deg);
  s += fmt::format("  alpha      {:10.5f} deg      beta     {:10.5f} deg\n",
                   x.alpha_rad / units::deg, x.beta_rad / units::deg);
  s += fmt::format("  phi        {:10.5f} deg      theta    {:10.5f} deg\n", x.phi_rad / units::deg,
                   x.theta_rad / units::deg);
  s += fmt::format("  p q r      {:.6f} {:.6f} {:.6f} rad/s   engine power {:.4f}\n", x.p_rad_s,
                   x.q_rad_s, x.r_rad_s, x.engine_power);
  s += fmt::format(
      "  residual   {:.3e} (scaled)   derivative norm {:.3e} (SI)   evaluations {}   "
      "starts {}   {}\n",
      residual_norm, derivative_norm, evaluations, starts, algorithm);
  s += fmt::format("  active constraints: {}\n",
                   active_constraints.empty()
                       ? std::string("none")
                       : fmt::format("{}", fmt::join(active_constraints, ", ")));
  return s;
}

}  // namespace vft::trim
