#include "sweeps/static_sweep.hpp"

#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

namespace vft::sweeps {

double continuation_distance(const StaticPoint& a, const StaticPoint& b) {
  const double dm = (a.mach - b.mach) / kMachPerDegree;
  return std::sqrt(std::pow(a.alpha_deg - b.alpha_deg, 2) + std::pow(a.beta_deg - b.beta_deg, 2) +
                   dm * dm);
}

const char* name(PointState s) {
  switch (s) {
    case PointState::pending:
      return "pending";
    case PointState::converged:
      return "converged";
    case PointState::unconverged:
      return "unconverged";
    case PointState::failed:
      return "failed";
  }
  return "?";
}

std::size_t SweepReport::count(PointState s) const {
  std::size_t n = 0;
  for (const auto& o : outcomes) n += o.state == s ? 1 : 0;
  return n;
}

std::vector<std::size_t> continuation_order(std::span<const StaticPoint> points) {
  const std::size_t n = points.size();
  std::vector<std::size_t> order;
  if (n == 0) return order;
  order.reserve(n);
  // The easiest flow: least incidence, then lowest Mach (strict comparisons: lower index wins).
  std::size_t first = 0;
  auto easier = [&](const StaticPoint& a, const StaticPoint& b) {
    const double ia = std::abs(a.alpha_deg) + std::abs(a.beta_deg);
    const double ib = std::abs(b.alpha_deg) + std::abs(b.beta_deg);
    if (ia != ib) return ia < ib;
    return a.mach < b.mach;
  };
  for (std::size_t i = 1; i < n; ++i) {
    if (easier(points[i], points[first])) first = i;
  }
  // Prim's order: each next point is the pending one closest to any point already ordered.
  std::vector<bool> placed(n, false);
  std::vector<double> gap(n, std::numeric_limits<double>::infinity());
  std::size_t next = first;
  for (std::size_t k = 0; k < n; ++k) {
    placed[next] = true;
    order.push_back(next);
    std::size_t best = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (placed[i]) continue;
      gap[i] = std::min(gap[i], continuation_distance(points[i], points[next]));
      if (best == n || gap[i] < gap[best]) best = i;
    }
    next = best;
  }
  return order;
}

std::optional<std::size_t> nearest_converged(std::span<const StaticPoint> points,
                                             std::span<const PointState> states, std::size_t i) {
  if (states.size() != points.size() || i >= points.size()) {
    throw std::invalid_argument("nearest_converged: one state per point, and i a point's index");
  }
  std::optional<std::size_t> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < points.size(); ++j) {
    if (j == i || states[j] != PointState::converged) continue;
    const double d = continuation_distance(points[i], points[j]);
    if (d < best_distance) {
      best_distance = d;
      best = j;
    }
  }
  return best;
}

SweepReport run_static_sweep(std::span<const StaticPoint> points, const RunPoint& run,
                             std::span<const PointState> initial,
                             const std::function<bool()>& stop) {
  if (!initial.empty() && initial.size() != points.size()) {
    throw std::invalid_argument("run_static_sweep: initial states must be one per point");
  }
  SweepReport report;
  report.order = continuation_order(points);
  report.outcomes.resize(points.size());
  report.restarted_from.resize(points.size());
  std::vector<PointState> states(points.size(), PointState::pending);
  for (std::size_t i = 0; i < initial.size(); ++i) {
    states[i] = initial[i];
    report.outcomes[i].state = initial[i];
  }
  for (const std::size_t i : report.order) {
    if (states[i] == PointState::converged || states[i] == PointState::unconverged) continue;
    if (stop && stop()) break;
    const std::optional<std::size_t> from = nearest_converged(points, states, i);
    report.restarted_from[i] = from;
    PointOutcome outcome;
    try {
      outcome = run(i, from);
      if (outcome.state == PointState::pending) {
        outcome = {PointState::failed, "the point's runner returned without a result"};
      }
    } catch (const std::exception& e) {
      outcome = {PointState::failed, e.what()};
    }
    states[i] = outcome.state;
    report.outcomes[i] = std::move(outcome);
  }
  return report;
}

}  // namespace vft::sweeps
