#include "solver/mesh/extrude.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "solver/mesh/check_mesh.hpp"

namespace vft::solver {
Mesh extrude_2d(const Mesh& mesh, double thickness, std::string front, std::string back) {
  if (mesh.dimension != 2) {
    fail_mesh_input(
        mesh, "",
        fmt::format("only a 2-D mesh can be extruded, this one has dimension {}", mesh.dimension));
  }
  if (!(thickness > 0.0) || !std::isfinite(thickness)) {
    fail_mesh_input(mesh, "thickness",
                    fmt::format("expected a positive thickness, got {}", thickness));
  }
  for (const std::string* name : {&front, &back}) {
    if (name->empty())
      fail_mesh_input(mesh, "", "the symmetry-plane marker names must not be empty");
    if (mesh.find_marker(*name) != nullptr) {
      fail_mesh_input(mesh, *name,
                      "the 2-D mesh already has a marker of this name; choose another name for "
                      "the symmetry plane");
    }
  }
  if (front == back)
    fail_mesh_input(mesh, front, "the front and back markers need different names");

  Mesh out;
  out.dimension = 3;
  out.source = fmt::format("{} (extruded by {})", mesh.source, thickness);
  const auto n = static_cast<NodeIndex>(mesh.node_count());
  out.nodes = mesh.nodes;
  for (const Point& p : mesh.nodes) out.nodes.push_back({p[0], p[1], thickness});

  BoundaryMarker front_marker;
  front_marker.name = std::move(front);
  BoundaryMarker back_marker;
  back_marker.name = std::move(back);
  std::vector<NodeIndex> nodes;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto cell = mesh.cell(c);
    // Counter-clockwise seen from +z: the bottom of a prism or hexahedron seen from its top.
    nodes.assign(cell.begin(), cell.end());
    for (const NodeIndex i : cell) nodes.push_back(i + n);
    out.add_cell(mesh.cell_types[c] == CellType::triangle ? CellType::prism : CellType::hexahedron,
                 nodes);
    // At z = 0 the outward normal is -z: the reversed order.
    const std::vector<NodeIndex> bottom(cell.rbegin(), cell.rend());
    const FaceType type = cell.size() == 3 ? FaceType::triangle : FaceType::quadrilateral;
    front_marker.add_face(type, bottom);
    back_marker.add_face(type, std::span<const NodeIndex>(nodes).subspan(cell.size()));
  }
  for (const auto& marker : mesh.markers) {
    BoundaryMarker side;
    side.name = marker.name;
    for (std::size_t f = 0; f < marker.face_count(); ++f) {
      const auto line = marker.face(f);
      const std::array<NodeIndex, 4> quad{line[0], line[1], line[1] + n, line[0] + n};
      side.add_face(FaceType::quadrilateral, quad);
    }
    out.markers.push_back(std::move(side));
  }
  out.markers.push_back(std::move(front_marker));
  out.markers.push_back(std::move(back_marker));
  orient_markers_outward(out);
  check_mesh(out);
  return out;
}

}  // namespace vft::solver
