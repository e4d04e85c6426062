#include "solver/geometry/mesh_quality.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <vector>

#include "solver/geometry/geometry_error.hpp"
#include "solver/geometry/node_triple.hpp"
#include "solver/geometry/vec3.hpp"
#include "solver/mesh/cell_geometry.hpp"

namespace vft::solver::geometry {
namespace {

// The six dihedral angles (degrees) of a tetrahedron: at the edge shared by the faces opposite
// nodes k and l, pi minus the angle between those faces' outward normals.
std::array<double, 6> dihedral_angles(const std::array<Point, 4>& p) {
  std::array<Vec3, 4> n{};
  constexpr std::array<std::array<int, 3>, 4> kOpposite{
      {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& f = kOpposite[k];
    n[k] = cross(sub(p[static_cast<std::size_t>(f[1])], p[static_cast<std::size_t>(f[0])]),
                 sub(p[static_cast<std::size_t>(f[2])], p[static_cast<std::size_t>(f[0])]));
    // Outward: away from node k.
    if (dot(n[k], sub(p[k], p[static_cast<std::size_t>(f[0])])) > 0) {
      n[k] = {-n[k][0], -n[k][1], -n[k][2]};
    }
  }
  std::array<double, 6> angles{};
  std::size_t e = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    for (std::size_t l = k + 1; l < 4; ++l) {
      const double c = dot(n[k], n[l]) / std::sqrt(dot(n[k], n[k]) * dot(n[l], n[l]));
      angles[e++] = 180.0 - std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    }
  }
  return angles;
}

}  // namespace

std::string MeshQualityReport::summary() const {
  return fmt::format(
      "tetrahedra {}, other cells {}\n"
      "dihedral angles {:.2f} .. {:.2f} deg (worst cell {})\n"
      "slivers (min dihedral < {} deg) {}\n"
      "inverted cells {}\n"
      "tetrahedron volumes {:.3e} .. {:.3e} m^3, largest neighbour ratio {:.1f}\n",
      tetrahedra, other_cells, min_dihedral_deg, max_dihedral_deg, worst_cell, kSliverDihedralDeg,
      slivers, inverted, min_volume, max_volume, max_neighbour_volume_ratio);
}

MeshQualityReport assess_mesh_quality(const Mesh& mesh) {
  MeshQualityReport r;
  std::vector<double> volume(mesh.cell_count(), 0.0);
  std::unordered_map<NodeTriple, std::size_t, NodeTripleHash> first_cell;
  first_cell.reserve(2 * mesh.cell_count());
  bool any_tet = false;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    volume[c] = cell_volume(mesh, c);
    if (!(volume[c] > 0)) ++r.inverted;
    if (mesh.cell_types[c] != CellType::tetrahedron) {
      ++r.other_cells;
      continue;
    }
    ++r.tetrahedra;
    const auto cell = mesh.cell(c);
    std::array<Point, 4> p{};
    for (std::size_t k = 0; k < 4; ++k) p[k] = mesh.nodes[static_cast<std::size_t>(cell[k])];
    const auto angles = dihedral_angles(p);
    const double lo = *std::min_element(angles.begin(), angles.end());
    const double hi = *std::max_element(angles.begin(), angles.end());
    if (lo < r.min_dihedral_deg) {
      r.min_dihedral_deg = lo;
      r.worst_cell = c;
    }
    r.max_dihedral_deg = std::max(r.max_dihedral_deg, hi);
    if (lo < kSliverDihedralDeg) ++r.slivers;
    if (!any_tet) {
      r.min_volume = r.max_volume = volume[c];
      any_tet = true;
    }
    r.min_volume = std::min(r.min_volume, volume[c]);
    r.max_volume = std::max(r.max_volume, volume[c]);
    constexpr std::array<std::array<std::size_t, 3>, 4> kFaces{
        {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};
    for (const auto& f : kFaces) {
      NodeTriple key{cell[f[0]], cell[f[1]], cell[f[2]]};
      std::sort(key.begin(), key.end());
      const auto [it, inserted] = first_cell.emplace(key, c);
      if (!inserted) {
        const double a = std::abs(volume[it->second]);
        const double b = std::abs(volume[c]);
        const double ratio = std::max(a, b) / std::max(std::min(a, b), 1e-300);
        r.max_neighbour_volume_ratio = std::max(r.max_neighbour_volume_ratio, ratio);
        first_cell.erase(it);  // a face has at most two cells
      }
    }
  }
  return r;
}

void require_usable(const Mesh& mesh, const MeshQualityReport& r, const MeshQualityLimits& limits) {
  std::vector<std::string> problems;
  if (r.inverted > 0)
    problems.push_back(fmt::format("{} cells of non-positive volume", r.inverted));
  if (r.tetrahedra > 0 && r.min_dihedral_deg < limits.min_dihedral_deg) {
    problems.push_back(fmt::format("smallest dihedral angle {:.3g} deg < {} deg",
                                   r.min_dihedral_deg, limits.min_dihedral_deg));
  }
  if (r.max_dihedral_deg > limits.max_dihedral_deg) {
    problems.push_back(fmt::format("largest dihedral angle {:.4g} deg > {} deg", r.max_dihedral_deg,
                                   limits.max_dihedral_deg));
  }
  const double fraction =
      r.tetrahedra > 0 ? static_cast<double>(r.slivers) / static_cast<double>(r.tetrahedra) : 0;
  if (fraction > limits.max_sliver_fraction) {
    problems.push_back(fmt::format("{} slivers ({:.3g}% of the tetrahedra, at most {:.3g}%)",
                                   r.slivers, 100 * fraction, 100 * limits.max_sliver_fraction));
  }
  if (r.max_neighbour_volume_ratio > limits.max_neighbour_volume_ratio) {
    problems.push_back(fmt::format("neighbouring cells differ {:.3g} times in volume (at most {})",
                                   r.max_neighbour_volume_ratio,
                                   limits.max_neighbour_volume_ratio));
  }
  if (problems.empty()) return;
  std::string where;
  if (r.tetrahedra > 0 && r.worst_cell < mesh.cell_count()) {
    const NodeIndex n = mesh.cell(r.worst_cell)[0];
    const Point& p = mesh.nodes[static_cast<std::size_t>(n)];
    where =
        fmt::format("; worst cell {} at ({:.4g}, {:.4g}, {:.4g})", r.worst_cell, p[0], p[1], p[2]);
  }
  throw GeometryError(
      fmt::format("{}: unusable mesh: {}{}", mesh.source, fmt::join(problems, "; "), where));
}

}  // namespace vft::solver::geometry
