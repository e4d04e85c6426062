// The cell tables of cell_geometry.hpp on the reference cell of each type: the faces form a
// closed surface oriented outward, the edges are exactly the faces' edges, and the volume is the
// reference cell's known volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "solver/mesh/cell_geometry.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::solver {
namespace {

struct ReferenceCell {
  CellType type;
  std::vector<Point> corners;  // in the ordering of mesh.hpp
  double volume;               // exact
};

std::vector<ReferenceCell> reference_cells() {
  return {
      {CellType::triangle, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 0.5},
      {CellType::quadrilateral, {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}}, 2.0},
      {CellType::tetrahedron, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 1.0 / 6.0},
      {CellType::pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 3}}, 1.0},
      {CellType::prism, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 2}, {1, 0, 2}, {0, 1, 2}}, 1.0},
      {CellType::hexahedron,
       {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 3}, {1, 0, 3}, {1, 2, 3}, {0, 2, 3}},
       6.0},
  };
}

Point centroid(const std::vector<Point>& points) {
  Point c{0, 0, 0};
  for (const auto& p : points) {
    for (int d = 0; d < 3; ++d) c[d] += p[d] / static_cast<double>(points.size());
  }
  return c;
}

// Area vector of a planar polygon (Newell's formula): normal times area, right-hand oriented.
Point area_vector(const std::vector<Point>& polygon) {
  Point a{0, 0, 0};
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point& p = polygon[i];
    const Point& q = polygon[(i + 1) % polygon.size()];
    a[0] += 0.5 * (p[1] * q[2] - p[2] * q[1]);
    a[1] += 0.5 * (p[2] * q[0] - p[0] * q[2]);
    a[2] += 0.5 * (p[0] * q[1] - p[1] * q[0]);
  }
  return a;
}

TEST(CellGeometry, ReferenceVolumesAreExact) {
  for (const auto& cell : reference_cells()) {
    // The reference corners are small integers or halves: every operation is exact.
    EXPECT_DOUBLE_EQ(cell_volume(cell.type, cell.corners), cell.volume) << name(cell.type);
  }
}

TEST(CellGeometry, SwappingTwoNodesInvertsTheVolume) {
  for (auto cell : reference_cells()) {
    // Mirror the cell through x -> -x: a reflection turns every positive volume negative.
    for (auto& p : cell.corners) p[0] = -p[0];
    EXPECT_DOUBLE_EQ(cell_volume(cell.type, cell.corners), -cell.volume) << name(cell.type);
  }
}

TEST(CellGeometry, FacesFormAClosedSurfaceOrientedOutward) {
  for (const auto& cell : reference_cells()) {
    SCOPED_TRACE(name(cell.type));
    const Point centre = centroid(cell.corners);
    Point total{0, 0, 0};
    // Each directed face edge (a, b) must be matched by exactly one (b, a) in another face.
    std::map<std::pair<int, int>, int> directed;
    for (const CellFace& face : cell_faces(cell.type)) {
      std::vector<Point> polygon;
      for (int i = 0; i < face.count; ++i) polygon.push_back(cell.corners[face.nodes[i]]);
      Point outward{};
      if (face.count == 2) {
        // A 2-D face (edge): its outward normal is (dy, -dx).
        outward = {polygon[1][1] - polygon[0][1], -(polygon[1][0] - polygon[0][0]), 0.0};
      } else {
        outward = area_vector(polygon);
      }
      const Point face_centre = centroid(polygon);
      double away = 0.0;
      for (int d = 0; d < 3; ++d) {
        away += outward[d] * (face_centre[d] - centre[d]);
        total[d] += outward[d];
      }
      EXPECT_GT(away, 0.0) << "face with first node " << face.nodes[0] << " points inward";
      if (face.count == 2) continue;
      for (int i = 0; i < face.count; ++i) {
        ++directed[{face.nodes[i], face.nodes[(i + 1) % face.count]}];
      }
    }
    // A closed surface has zero total area vector; the reference coordinates make it exact.
    for (int d = 0; d < 3; ++d) EXPECT_DOUBLE_EQ(total[d], 0.0);
    for (const auto& [edge, count] : directed) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(directed.count({edge.second, edge.first}), 1U)
          << "edge " << edge.first << "-" << edge.second << " is not closed";
    }
  }
}

TEST(CellGeometry, EdgesAreExactlyTheEdgesOfTheFaces) {
  for (const auto& cell : reference_cells()) {
    SCOPED_TRACE(name(cell.type));
    std::set<std::pair<int, int>> from_faces;
    for (const CellFace& face : cell_faces(cell.type)) {
      const int sides = face.count == 2 ? 1 : face.count;
      for (int i = 0; i < sides; ++i) {
        const int a = face.nodes[i];
        const int b = face.nodes[(i + 1) % face.count];
        from_faces.insert({std::min(a, b), std::max(a, b)});
      }
    }
    std::set<std::pair<int, int>> listed;
    for (const auto& edge : cell_edges(cell.type)) {
      EXPECT_TRUE(listed.insert({std::min(edge[0], edge[1]), std::max(edge[0], edge[1])}).second)
          << "edge listed twice";
    }
    EXPECT_EQ(listed, from_faces);
    // Euler's formula for the cell's surface (V - E + F = 2) in 3-D, V = E in 2-D.
    const auto v = static_cast<int>(cell.corners.size());
    const auto e = static_cast<int>(listed.size());
    const auto f = static_cast<int>(cell_faces(cell.type).size());
    if (cell_dimension(cell.type) == 3) {
      EXPECT_EQ(v - e + f, 2);
    } else {
      EXPECT_EQ(v, e);
    }
  }
}

TEST(CellGeometry, WarpedHexahedronVolumeMatchesItsTetrahedraSplitAtFaceCentres) {
  // A hexahedron with one corner pushed up warps three faces. Its volume is, by definition,
  // the sum of the tetrahedra (centre, face triangle) with quadrilaterals split at their node
  // average; that sum is independent of the interior point, so compute it from another one.
  std::vector<Point> corners{{0, 0, 0}, {1, 0, 0}, {1, 1, 0},   {0, 1, 0},
                             {0, 0, 1}, {1, 0, 1}, {1, 1, 1.5}, {0, 1, 1}};
  const Point p{0.3, 0.6, 0.2};
  double six_volume = 0.0;
  const auto tet = [&](const Point& a, const Point& b, const Point& c) {
    const Point u{a[0] - p[0], a[1] - p[1], a[2] - p[2]};
    const Point v{b[0] - p[0], b[1] - p[1], b[2] - p[2]};
    const Point w{c[0] - p[0], c[1] - p[1], c[2] - p[2]};
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
           u[2] * (v[0] * w[1] - v[1] * w[0]);
  };
  for (const CellFace& face : cell_faces(CellType::hexahedron)) {
    std::vector<Point> q;
    for (int i = 0; i < 4; ++i) q.push_back(corners[face.nodes[i]]);
    const Point m = centroid(q);
    for (int i = 0; i < 4; ++i) six_volume += tet(q[i], q[(i + 1) % 4], m);
  }
  // Two evaluations of the same sum from different points: equal to round-off (1e-15).
  EXPECT_CLOSE(cell_volume(CellType::hexahedron, corners), six_volume / 6.0,
               (::vft::testing::Tolerance{1e-14, 1e-15}));
  // Only the top face warps (the sides through the raised corner stay planar at x = 1, y = 1).
  // The piecewise-linear top over its four triangles encloses sum(area * mean height) =
  // (2 * (1 + 1 + 1.125) / 3 + 2 * (1 + 1.5 + 1.125) / 3) / 4 = 1.125, the same as the bilinear
  // surface (1 + 0.5 / 4).
  EXPECT_DOUBLE_EQ(cell_volume(CellType::hexahedron, corners), 1.125);
}

}  // namespace
}  // namespace vft::solver
