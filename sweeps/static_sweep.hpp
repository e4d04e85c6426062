// Static sweeps: the order in which the points of one configuration and mesh are computed, and
// which converged neighbour each point restarts from (continuation in alpha, beta and Mach).
//
// A sweep never stops at a failed point: the point is recorded failed and the next one restarts
// from the nearest point that did converge (or from free stream when none has yet).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vft::sweeps {

// A flow condition of the sweep (the configuration, mesh and altitude are the sweep's own).
struct StaticPoint {
  double mach = 0;
  double alpha_deg = 0;
  double beta_deg = 0;
};

// Distance in continuation terms: how far the flow of one point is from the other's. One degree
// of alpha or beta counts as 0.05 in Mach (at subsonic Mach numbers both change the
// lift-curve and the pressure field by a similar few per cent); a restart across a larger
// distance saves less.
double continuation_distance(const StaticPoint& a, const StaticPoint& b);
constexpr double kMachPerDegree = 0.05;

enum class PointState {
  pending,      // not run yet
  converged,    // the solver met its convergence criterion: a restart source
  unconverged,  // the solver stopped at its iteration limit: stored, flagged, never a source
  failed,       // no result (solver error, divergence, crash)
};
const char* name(PointState s);

struct PointOutcome {
  PointState state = PointState::pending;
  std::string reason;  // why it failed or did not converge; empty when converged
};

// The order of computation: the point nearest the easiest flow first (smallest |alpha| + |beta|,
// then lowest Mach), then always the pending point nearest to one already ordered, so that
// every point after the first has a close neighbour to restart from. Ties go to the lower index,
// so the order is deterministic.
std::vector<std::size_t> continuation_order(std::span<const StaticPoint> points);

// The converged point nearest to points[i] among those whose state is converged, or none.
std::optional<std::size_t> nearest_converged(std::span<const StaticPoint> points,
                                             std::span<const PointState> states, std::size_t i);

// Runs one point: index of the point, and the index of the converged point to restart from
// (none: start from free stream). An exception is recorded as a failed point.
using RunPoint = std::function<PointOutcome(std::size_t point, std::optional<std::size_t> from)>;

struct SweepReport {
  std::vector<PointOutcome> outcomes;                      // per point, in the points' own order
  std::vector<std::size_t> order;                          // the order they ran in
  std::vector<std::optional<std::size_t>> restarted_from;  // per point
  std::size_t count(PointState s) const;
};

// Runs every point in continuation order. `initial` gives states known beforehand (from an
// earlier run): converged and unconverged points are done and not run again (the converged ones
// are restart sources); failed and pending points run. Empty means all pending. `stop` is asked
// before each point (e.g. after Ctrl-C): the remaining points stay pending.
SweepReport run_static_sweep(std::span<const StaticPoint> points, const RunPoint& run,
                             std::span<const PointState> initial = {},
                             const std::function<bool()>& stop = {});

}  // namespace vft::sweeps
