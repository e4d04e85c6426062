#include "solver/geometry/surface_measures.hpp"

#include <array>
#include <cmath>

#include "solver/geometry/vec3.hpp"

namespace vft::solver::geometry {
namespace {

// Area vector and centroid of a polygonal face, as triangles fanned from its first node.
template <class Visit>
void for_each_triangle(const Mesh& mesh, const BoundaryMarker& marker, Visit visit) {
  for (std::size_t f = 0; f < marker.face_count(); ++f) {
    const auto face = marker.face(f);
    const Point& p0 = mesh.nodes[static_cast<std::size_t>(face[0])];
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      const Point& p1 = mesh.nodes[static_cast<std::size_t>(face[k])];
      const Point& p2 = mesh.nodes[static_cast<std::size_t>(face[k + 1])];
      const Vec3 n = cross(sub(p1, p0), sub(p2, p0));
      const Vec3 centroid{(p0[0] + p1[0] + p2[0]) / 3, (p0[1] + p1[1] + p2[1]) / 3,
                          (p0[2] + p1[2] + p2[2]) / 3};
      visit(Vec3{0.5 * n[0], 0.5 * n[1], 0.5 * n[2]}, centroid);
    }
  }
}

}  // namespace

double marker_area(const Mesh& mesh, std::string_view marker_name) {
  const BoundaryMarker* marker = mesh.find_marker(marker_name);
  if (marker == nullptr) return 0;
  double area = 0;
  for_each_triangle(mesh, *marker, [&](const Vec3& n, const Vec3&) {
    area += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  });
  return area;
}

double boundary_enclosed_volume(const Mesh& mesh) {
  double volume = 0;
  for (const auto& marker : mesh.markers) {
    for_each_triangle(mesh, marker, [&](const Vec3& n, const Vec3& c) {
      volume += (c[0] * n[0] + c[1] * n[1] + c[2] * n[2]) / 3;
    });
  }
  return volume;
}

}  // namespace vft::solver::geometry
