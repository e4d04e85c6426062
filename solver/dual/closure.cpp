#include "solver/dual/closure.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace vft::solver {
namespace {

double closure_norm(const Vector3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace

ClosureReport check_closure(const DualMesh& dual) {
  const auto owned = static_cast<std::size_t>(dual.owned_count);
  std::vector<Vector3> sum(owned, Vector3{0, 0, 0});
  std::vector<double> area(owned, 0.0);
  const auto add = [&](LocalIndex node, const Vector3& outward) {
    if (node >= dual.owned_count) return;
    for (int d = 0; d < 3; ++d) sum[node][d] += outward[d];
    area[node] += closure_norm(outward);
  };
  for (std::size_t e = 0; e < dual.edge_count(); ++e) {
    const auto [i, j] = dual.edges[e];
    const Vector3& n = dual.edge_normals[e];
    add(i, n);
    add(j, Vector3{-n[0], -n[1], -n[2]});
  }
  for (const auto& boundary : dual.boundaries) {
    for (std::size_t r = 0; r < boundary.nodes.size(); ++r)
      add(boundary.nodes[r], boundary.normals[r]);
  }
  ClosureReport report;
  for (std::size_t node = 0; node < owned; ++node) {
    const double error = area[node] > 0 ? closure_norm(sum[node]) / area[node]
                                        : std::numeric_limits<double>::infinity();
    if (report.worst_node < 0 || error > report.max_relative_error) {
      report.max_relative_error = error;
      report.worst_node = static_cast<LocalIndex>(node);
    }
  }
  return report;
}

void require_closed(const DualMesh& dual, std::string_view source) {
  const ClosureReport report = check_closure(dual);
  if (report.worst_node < 0 || report.max_relative_error <= kClosureTolerance) return;
  const auto node = static_cast<std::size_t>(report.worst_node);
  const auto& x = dual.coordinates[node];
  const std::string what =
      std::isinf(report.max_relative_error)
          ? std::string("has no dual face (it belongs to no cell)")
          : fmt::format(
                "has an open control volume: |sum of outward area vectors| / total area = "
                "{:.3e} > {:.0e}",
                report.max_relative_error, kClosureTolerance);
  throw InputError(SourceLocation{std::string(source), std::nullopt, std::nullopt, ""},
                   fmt::format("median dual: node {} (global id {}) at ({:.6g}, {:.6g}, {:.6g}) {}",
                               node, dual.global_ids[node], x[0], x[1], x[2], what));
}

}  // namespace vft::solver
