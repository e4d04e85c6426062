// Static sweeps: continuation order, restart from the nearest converged neighbour, and a sweep
// that goes on past failed and unconverged points.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "sweeps/static_sweep.hpp"

namespace vft::sweeps {
namespace {

std::vector<StaticPoint> alpha_sweep(std::initializer_list<double> alphas, double mach = 0.6) {
  std::vector<StaticPoint> p;
  for (double a : alphas) p.push_back({mach, a, 0.0});
  return p;
}

TEST(StaticSweep, ContinuationStartsAtLeastIncidenceAndMarchesToNeighbours) {
  const auto points = alpha_sweep({-4, -2, 0, 2, 4, 6, 8});
  const auto order = continuation_order(points);
  ASSERT_EQ(order.size(), points.size());
  EXPECT_EQ(order.front(), 2u);  // alpha 0
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) EXPECT_EQ(sorted[i], i);  // a permutation
  // Every later point is one grid step (2 deg) from a point computed before it.
  for (std::size_t k = 1; k < order.size(); ++k) {
    double nearest = 1e9;
    for (std::size_t j = 0; j < k; ++j) {
      nearest = std::min(nearest, continuation_distance(points[order[k]], points[order[j]]));
    }
    EXPECT_DOUBLE_EQ(nearest, 2.0) << "point " << order[k];
  }
  // Ties (alpha -2 and +2 are both 2 deg from 0) go to the lower index: deterministic.
  EXPECT_EQ(order[1], 1u);
  EXPECT_EQ(continuation_order(points), order);
}

TEST(StaticSweep, DistanceWeighsMachAgainstDegrees) {
  // 0.05 in Mach is one degree: from (M 0.6, 4 deg) the point (M 0.65, 4 deg) is nearer than
  // (M 0.6, 6 deg).
  EXPECT_DOUBLE_EQ(continuation_distance({0.6, 4, 0}, {0.65, 4, 0}), 1.0);
  EXPECT_DOUBLE_EQ(continuation_distance({0.6, 4, 0}, {0.6, 6, 0}), 2.0);
  EXPECT_DOUBLE_EQ(continuation_distance({0.6, 4, 0}, {0.6, 4, -3}), 3.0);
  // On a Mach x alpha grid the order starts at the lowest Mach's alpha 0.
  std::vector<StaticPoint> grid;
  for (double m : {0.9, 0.6}) {
    for (double a : {4.0, 0.0}) grid.push_back({m, a, 0});
  }
  EXPECT_EQ(continuation_order(grid).front(), 3u);  // M 0.6, alpha 0
}

TEST(StaticSweep, AFailedPointNeverStopsTheSweepAndIsNeverARestartSource) {
  const auto points = alpha_sweep({0, 2, 4, 6, 8});
  std::vector<std::size_t> ran;
  const auto report = run_static_sweep(points, [&](std::size_t i, std::optional<std::size_t>) {
    ran.push_back(i);
    if (points[i].alpha_deg == 4) return PointOutcome{PointState::failed, "diverged"};
    if (points[i].alpha_deg == 6) throw std::runtime_error("solver crashed");
    if (points[i].alpha_deg == 8) return PointOutcome{PointState::unconverged, "max iterations"};
    return PointOutcome{PointState::converged, ""};
  });
  EXPECT_EQ(ran.size(), points.size());
  EXPECT_EQ(report.count(PointState::converged), 2u);
  EXPECT_EQ(report.count(PointState::failed), 2u);
  EXPECT_EQ(report.count(PointState::unconverged), 1u);
  EXPECT_EQ(report.outcomes[3].reason, "solver crashed");  // the exception, recorded
  EXPECT_FALSE(report.restarted_from[0].has_value());      // the first point: free stream
  EXPECT_EQ(report.restarted_from[1], 0u);
  EXPECT_EQ(report.restarted_from[2], 1u);
  // Past the failed alpha 4 and the crashed alpha 6, both restart from alpha 2.
  EXPECT_EQ(report.restarted_from[3], 1u);
  EXPECT_EQ(report.restarted_from[4], 1u);
}

TEST(StaticSweep, AnUnconvergedPointIsStoredButNotRestartedFrom) {
  const auto points = alpha_sweep({0, 2, 4});
  const auto report = run_static_sweep(points, [&](std::size_t i, std::optional<std::size_t>) {
    return points[i].alpha_deg == 2 ? PointOutcome{PointState::unconverged, "max iterations"}
                                    : PointOutcome{PointState::converged, ""};
  });
  EXPECT_EQ(report.restarted_from[2], 0u);  // alpha 4 from alpha 0, not from the unconverged 2
}

TEST(StaticSweep, DonePointsAreSkippedAndFailedOnesRunAgain) {
  const auto points = alpha_sweep({0, 2, 4, 6});
  const std::vector<PointState> before = {PointState::converged, PointState::failed,
                                          PointState::unconverged, PointState::pending};
  std::vector<std::size_t> ran;
  const auto report = run_static_sweep(
      points,
      [&](std::size_t i, std::optional<std::size_t>) {
        ran.push_back(i);
        return PointOutcome{PointState::converged, ""};
      },
      before);
  EXPECT_EQ(ran, (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(report.restarted_from[1], 0u);  // from the point converged in the earlier run
  EXPECT_EQ(report.outcomes[2].state, PointState::unconverged);  // kept as it was
  EXPECT_EQ(report.count(PointState::converged), 3u);
}

TEST(StaticSweep, AStopRequestLeavesTheRestPending) {
  const auto points = alpha_sweep({0, 2, 4});
  int runs = 0;
  const auto report = run_static_sweep(
      points,
      [&](std::size_t, std::optional<std::size_t>) {
        ++runs;
        return PointOutcome{PointState::converged, ""};
      },
      {}, [&] { return runs == 1; });
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(report.count(PointState::pending), 2u);
}

TEST(StaticSweep, MismatchedStatesAreAnError) {
  const auto points = alpha_sweep({0, 2});
  const std::vector<PointState> one = {PointState::pending};
  EXPECT_THROW(
      run_static_sweep(
          points, [](std::size_t, std::optional<std::size_t>) { return PointOutcome{}; }, one),
      std::invalid_argument);
  EXPECT_THROW(nearest_converged(points, one, 0), std::invalid_argument);
}

}  // namespace
}  // namespace vft::sweeps
