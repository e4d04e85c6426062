// make_box_mesh and make_rectangle_mesh: every kind, with and without jitter, fills its box
// exactly with positive cells that conform, and its markers cover the box's sides.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "solver/mesh/box_mesh.hpp"
#include "solver/mesh/cell_geometry.hpp"
#include "tests/solver/mesh/mesh_test_support.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::solver {
namespace {

using vft::testing::Tolerance;

// The sum of cell volumes telescopes to the volume of the (planar, unjittered) boundary: only
// round-off remains, a few ulps per cell, here ~1e-16 relative times a few hundred cells.
constexpr Tolerance kBoxRoundOff{1e-13, 0.0};

std::map<CellType, std::size_t> count_types(const Mesh& mesh) {
  std::map<CellType, std::size_t> counts;
  for (const auto type : mesh.cell_types) ++counts[type];
  return counts;
}

// Sum of the marker's face area vectors (Newell) and of their magnitudes.
std::pair<Point, double> marker_area(const Mesh& mesh, const BoundaryMarker& marker) {
  Point vector{0, 0, 0};
  double magnitude = 0.0;
  for (std::size_t f = 0; f < marker.face_count(); ++f) {
    const auto nodes = marker.face(f);
    Point a{0, 0, 0};
    if (nodes.size() == 2) {
      const Point& p = mesh.nodes[nodes[0]];
      const Point& q = mesh.nodes[nodes[1]];
      a = {q[1] - p[1], -(q[0] - p[0]), 0.0};
    } else {
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        const Point& p = mesh.nodes[nodes[i]];
        const Point& q = mesh.nodes[nodes[(i + 1) % nodes.size()]];
        a[0] += 0.5 * (p[1] * q[2] - p[2] * q[1]);
        a[1] += 0.5 * (p[2] * q[0] - p[0] * q[2]);
        a[2] += 0.5 * (p[0] * q[1] - p[1] * q[0]);
      }
    }
    for (int d = 0; d < 3; ++d) vector[d] += a[d];
    magnitude += std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  }
  return {vector, magnitude};
}

class BoxMeshKinds : public ::testing::TestWithParam<BoxCells> {};

TEST_P(BoxMeshKinds, FillsTheBoxWithPositiveConformingCells) {
  for (const double jitter : {0.0, 0.3}) {
    for (const unsigned seed : {1U, 7U, 2024U}) {
      BoxMeshOptions options;
      options.cells = {5, 4, 3};
      options.lower = {-1.0, 0.5, 2.0};
      options.upper = {1.5, 1.25, 2.3};
      options.kind = GetParam();
      options.jitter = jitter;
      options.seed = seed;
      const Mesh mesh = make_box_mesh(options);
      SCOPED_TRACE(mesh.source);
      EXPECT_EQ(mesh.dimension, 3);
      EXPECT_GE(mesh.node_count(), 6U * 5U * 4U);
      const double box = 2.5 * 0.75 * 0.3;
      EXPECT_CLOSE(testing::total_volume(mesh), box, kBoxRoundOff);
      // At jitter 0.3 the smallest cell keeps a good part of its volume; at least 1 % of the
      // smallest unjittered cell (the centre-split tetrahedra: 1 / 24 of a block) is far from 0.
      const double block = box / 60.0;
      EXPECT_GT(testing::smallest_volume(mesh), 0.01 * block / 24.0);
      EXPECT_TRUE(testing::IsConforming(mesh));
    }
  }
}

TEST_P(BoxMeshKinds, MarkersCoverEachSideWithOutwardFaces) {
  BoxMeshOptions options;
  options.cells = {3, 2, 4};
  options.upper = {3.0, 2.0, 0.5};
  options.kind = GetParam();
  options.jitter = 0.2;
  const Mesh mesh = make_box_mesh(options);
  ASSERT_EQ(mesh.markers.size(), 6U);
  const std::array<const char*, 6> names{"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  const Point extent{3.0, 2.0, 0.5};
  for (int side = 0; side < 6; ++side) {
    const BoundaryMarker* marker = mesh.find_marker(names[side]);
    ASSERT_NE(marker, nullptr) << names[side];
    const int axis = side / 2;
    const double area = extent[(axis + 1) % 3] * extent[(axis + 2) % 3];
    const auto [vector, magnitude] = marker_area(mesh, *marker);
    // A planar side: the face areas add up to the side's area and all point the same way,
    // outward, to round-off (a few ulps of the side's area).
    const Tolerance tol{1e-13, 1e-15};
    EXPECT_CLOSE(magnitude, area, tol) << names[side];
    EXPECT_CLOSE(vector[axis], side % 2 == 0 ? -area : area, tol) << names[side];
  }
}

INSTANTIATE_TEST_SUITE_P(AllKinds, BoxMeshKinds,
                         ::testing::Values(BoxCells::tetrahedra, BoxCells::prisms,
                                           BoxCells::hexahedra, BoxCells::mixed),
                         [](const auto& param_info) {
                           return std::string(name(param_info.param));
                         });

TEST(BoxMesh, CellCountsOfEachKind) {
  BoxMeshOptions options;
  options.cells = {4, 3, 2};
  options.kind = BoxCells::hexahedra;
  EXPECT_EQ(count_types(make_box_mesh(options))[CellType::hexahedron], 24U);
  options.kind = BoxCells::prisms;
  EXPECT_EQ(count_types(make_box_mesh(options))[CellType::prism], 48U);
  options.kind = BoxCells::tetrahedra;
  const Mesh tets = make_box_mesh(options);
  EXPECT_EQ(count_types(tets)[CellType::tetrahedron], 144U);
  EXPECT_EQ(tets.node_count(), 5U * 4U * 3U);
}

TEST(BoxMesh, MixedHoldsAllFourCellTypes) {
  BoxMeshOptions options;
  options.cells = {3, 3, 3};
  options.kind = BoxCells::mixed;
  const auto counts = count_types(make_box_mesh(options));
  // Layer 0: 5 prism pairs ((i + j) even) and 4 hexahedra in a checkerboard of 3 x 3; layer 2:
  // 5 hexahedra ((i + j + 2) even). The other 9 + 4 blocks of layers 1 and 2 are centre-split.
  EXPECT_EQ(counts.at(CellType::prism), 10U);
  EXPECT_EQ(counts.at(CellType::hexahedron), 9U);
  EXPECT_GT(counts.at(CellType::pyramid), 0U);
  EXPECT_GT(counts.at(CellType::tetrahedron), 0U);
  // 13 centre-split blocks, each of 6 faces: a pyramid (1 cell) or two tetrahedra.
  EXPECT_EQ(counts.at(CellType::pyramid) + counts.at(CellType::tetrahedron) / 2, 13U * 6U);
}

TEST(BoxMesh, JitterMovesOnlyInteriorNodes) {
  BoxMeshOptions options;
  options.cells = {3, 3, 3};
  options.kind = BoxCells::hexahedra;
  const Mesh straight = make_box_mesh(options);
  options.jitter = 0.3;
  const Mesh jittered = make_box_mesh(options);
  ASSERT_EQ(straight.node_count(), jittered.node_count());
  int moved = 0;
  for (std::size_t n = 0; n < straight.node_count(); ++n) {
    const auto i = static_cast<int>(n % 4);
    const auto j = static_cast<int>((n / 4) % 4);
    const auto k = static_cast<int>(n / 16);
    const bool interior = i > 0 && i < 3 && j > 0 && j < 3 && k > 0 && k < 3;
    double distance2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double delta = jittered.nodes[n][d] - straight.nodes[n][d];
      distance2 += delta * delta;
    }
    if (interior) {
      ++moved;
      // At most jitter / 2 of the spacing (1/3): the semi-axis of the displacement ellipsoid.
      EXPECT_LE(std::sqrt(distance2), 0.15 / 3.0 + 1e-15);
      EXPECT_GT(distance2, 0.0);
    } else {
      EXPECT_EQ(distance2, 0.0);
    }
  }
  EXPECT_EQ(moved, 8);
}

TEST(BoxMesh, BadOptionsAreInputErrors) {
  const auto message = [](const BoxMeshOptions& options) {
    try {
      (void)make_box_mesh(options);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  BoxMeshOptions options;
  options.cells = {4, 0, 4};
  EXPECT_EQ(message(options),
            "box mesh options: key 'cells[1]': expected at least one cell along y, got 0");
  options = {};
  options.upper = {1, 1, -1};
  EXPECT_EQ(message(options),
            "box mesh options: key 'upper[2]': expected upper > lower along z, "
            "got lower 0 and upper -1");
  options = {};
  options.jitter = 0.4;
  EXPECT_EQ(message(options),
            "box mesh options: key 'jitter': expected a value in [0, 0.3], got 0.4");
  options = {};
  options.kind = BoxCells::mixed;
  options.cells = {4, 4, 1};
  EXPECT_NE(message(options).find("needs cells[2] >= 2"), std::string::npos);
}

class RectangleMeshKinds : public ::testing::TestWithParam<RectangleCells> {};

TEST_P(RectangleMeshKinds, FillsTheRectangleWithPositiveConformingCells) {
  for (const double jitter : {0.0, 0.3}) {
    RectangleMeshOptions options;
    options.cells = {6, 5};
    options.lower = {-2.0, 1.0};
    options.upper = {1.0, 1.5};
    options.kind = GetParam();
    options.jitter = jitter;
    const Mesh mesh = make_rectangle_mesh(options);
    SCOPED_TRACE(mesh.source);
    EXPECT_EQ(mesh.dimension, 2);
    for (const auto& p : mesh.nodes) EXPECT_EQ(p[2], 0.0);
    EXPECT_CLOSE(testing::total_volume(mesh), 1.5, kBoxRoundOff);
    EXPECT_GT(testing::smallest_volume(mesh), 0.0);
    EXPECT_TRUE(testing::IsConforming(mesh));
    ASSERT_EQ(mesh.markers.size(), 4U);
    const std::array<double, 2> extent{3.0, 0.5};
    for (int side = 0; side < 4; ++side) {
      const auto& marker = mesh.markers[static_cast<std::size_t>(side)];
      const int axis = side / 2;
      const auto [vector, magnitude] = marker_area(mesh, marker);
      for (std::size_t f = 0; f < marker.face_count(); ++f) {
        EXPECT_EQ(marker.face_types[f], FaceType::line);
      }
      EXPECT_CLOSE(magnitude, extent[1 - axis], (Tolerance{1e-13, 0.0})) << marker.name;
      EXPECT_CLOSE(vector[axis], side % 2 == 0 ? -extent[1 - axis] : extent[1 - axis],
                   (Tolerance{1e-13, 0.0}))
          << marker.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllKinds, RectangleMeshKinds,
                         ::testing::Values(RectangleCells::triangles,
                                           RectangleCells::quadrilaterals, RectangleCells::mixed),
                         [](const auto& param_info) {
                           return std::string(name(param_info.param));
                         });

TEST(RectangleMesh, MixedHoldsBothCellTypes) {
  RectangleMeshOptions options;
  options.cells = {3, 2};
  options.kind = RectangleCells::mixed;
  const auto counts = count_types(make_rectangle_mesh(options));
  EXPECT_EQ(counts.at(CellType::quadrilateral), 3U);
  EXPECT_EQ(counts.at(CellType::triangle), 6U);
}

}  // namespace
}  // namespace vft::solver
