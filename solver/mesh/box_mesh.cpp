#include "solver/mesh/box_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "solver/mesh/cell_geometry.hpp"

namespace vft::solver {
namespace {

[[noreturn]] void bad_option(const char* what, const std::string& key, const std::string& problem) {
  throw InputError(SourceLocation{what, std::nullopt, std::nullopt, key}, problem);
}

void check_axis(const char* what, int axis, int cells, double lower, double upper) {
  static constexpr std::array<const char*, 3> kAxis{"x", "y", "z"};
  if (cells < 1) {
    bad_option(what, fmt::format("cells[{}]", axis),
               fmt::format("expected at least one cell along {}, got {}", kAxis[axis], cells));
  }
  if (!(upper > lower)) {
    bad_option(what, fmt::format("upper[{}]", axis),
               fmt::format("expected upper > lower along {}, got lower {} and upper {}",
                           kAxis[axis], lower, upper));
  }
}

void check_jitter(const char* what, double jitter) {
  if (!(jitter >= 0.0 && jitter <= 0.3)) {
    bad_option(what, "jitter", fmt::format("expected a value in [0, 0.3], got {}", jitter));
  }
}

BoundaryMarker empty_marker(const char* marker_name) {
  BoundaryMarker marker;
  marker.name = marker_name;
  return marker;
}

// A random point of the unit ball (rejection from the cube keeps it uniform).
template <int Dim>
std::array<double, Dim> random_in_unit_ball(std::mt19937& engine) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (;;) {
    std::array<double, Dim> u{};
    double norm2 = 0.0;
    for (auto& value : u) {
      value = uniform(engine);
      norm2 += value * value;
    }
    if (norm2 <= 1.0) return u;
  }
}

// Lattice node numbering and the cell-building helpers of the box.
class BoxBuilder {
 public:
  explicit BoxBuilder(const BoxMeshOptions& options) : options_(options) {
    for (int d = 0; d < 3; ++d) {
      n_[d] = options.cells[d];
      h_[d] = (options.upper[d] - options.lower[d]) / n_[d];
    }
  }

  [[nodiscard]] NodeIndex node(int i, int j, int k) const {
    return i + static_cast<NodeIndex>(n_[0] + 1) * (j + static_cast<NodeIndex>(n_[1] + 1) * k);
  }

  void make_lattice() {
    std::mt19937 engine(options_.seed);
    for (int k = 0; k <= n_[2]; ++k) {
      for (int j = 0; j <= n_[1]; ++j) {
        for (int i = 0; i <= n_[0]; ++i) {
          const std::array<int, 3> index{i, j, k};
          Point p{};
          for (int d = 0; d < 3; ++d) {
            // The last layer is placed at `upper` itself, free of accumulated round-off.
            p[d] = index[d] == n_[d] ? options_.upper[d] : options_.lower[d] + index[d] * h_[d];
          }
          const bool interior = i > 0 && i < n_[0] && j > 0 && j < n_[1] && k > 0 && k < n_[2];
          if (interior && options_.jitter > 0.0) {
            const auto u = random_in_unit_ball<3>(engine);
            for (int d = 0; d < 3; ++d) p[d] += 0.5 * options_.jitter * h_[d] * u[d];
          }
          mesh_.nodes.push_back(p);
          lattice_.push_back(index);
        }
      }
    }
  }

  // The eight corners of block (i, j, k) in hexahedron order.
  [[nodiscard]] std::array<NodeIndex, 8> block(int i, int j, int k) const {
    return {
        node(i, j, k),     node(i + 1, j, k),     node(i + 1, j + 1, k),     node(i, j + 1, k),
        node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)};
  }

  void add(CellType type, std::initializer_list<NodeIndex> nodes) {
    mesh_.add_cell(type, std::span<const NodeIndex>(nodes.begin(), nodes.size()));
  }

  void add_hexahedron(const std::array<NodeIndex, 8>& c) {
    mesh_.add_cell(CellType::hexahedron, c);
  }

  // Corners 0 and 2 are the block's lowest-index diagonal of its bottom (and top) face.
  void add_prism_pair(const std::array<NodeIndex, 8>& c) {
    add(CellType::prism, {c[0], c[1], c[2], c[4], c[5], c[6]});
    add(CellType::prism, {c[0], c[2], c[3], c[4], c[6], c[7]});
  }

  // Kuhn's six tetrahedra: one per path of unit steps from corner 0 to corner 6 of the block.
  void add_kuhn_tetrahedra(const std::array<NodeIndex, 8>& c) {
    // CellBlock corner of each offset (dx, dy, dz) in hexahedron order.
    const auto corner = [&](int dx, int dy, int dz) {
      static constexpr std::array<int, 4> kBottom{0, 1, 3, 2};  // (dx, dy) = 00, 10, 01, 11
      return c[static_cast<std::size_t>(kBottom[static_cast<std::size_t>(dx + 2 * dy)] + 4 * dz)];
    };
    std::array<int, 3> axes{0, 1, 2};
    do {
      std::array<int, 3> offset{0, 0, 0};
      std::array<NodeIndex, 4> tet{};
      tet[0] = corner(0, 0, 0);
      for (int step = 0; step < 3; ++step) {
        offset[axes[step]] = 1;
        tet[step + 1] = corner(offset[0], offset[1], offset[2]);
      }
      // The volume's sign is the sign of the permutation of the axes.
      const int inversions =
          int{axes[0] > axes[1]} + int{axes[1] > axes[2]} + int{axes[0] > axes[2]};
      const bool odd = inversions % 2 == 1;
      if (odd) std::swap(tet[1], tet[2]);
      mesh_.add_cell(CellType::tetrahedron, tet);
    } while (std::next_permutation(axes.begin(), axes.end()));
  }

  // Splits the block at its centre: a pyramid on each face where `triangulated` is false, two
  // tetrahedra (cut along the face's lowest-index diagonal) on each face where it is true.
  void add_centre_split(const std::array<NodeIndex, 8>& c,
                        const std::array<bool, 6>& triangulated) {
    Point centre{0.0, 0.0, 0.0};
    for (const NodeIndex n : c) {
      for (int d = 0; d < 3; ++d) centre[d] += 0.125 * mesh_.nodes[static_cast<std::size_t>(n)][d];
    }
    const auto apex = static_cast<NodeIndex>(mesh_.nodes.size());
    mesh_.nodes.push_back(centre);
    lattice_.push_back({-1, -1, -1});
    const auto faces = cell_faces(CellType::hexahedron);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      std::array<NodeIndex, 4> q{};
      for (std::size_t i = 0; i < 4; ++i) q[i] = c[static_cast<std::size_t>(faces[f].nodes[i])];
      // q runs counter-clockwise seen from outside, i.e. clockwise seen from the apex.
      if (!triangulated[f]) {
        add(CellType::pyramid, {q[0], q[3], q[2], q[1], apex});
        continue;
      }
      const auto m = static_cast<std::size_t>(std::min_element(q.begin(), q.end()) - q.begin());
      const auto at = [&](std::size_t i) { return q[(m + i) % 4]; };
      add(CellType::tetrahedron, {at(0), at(2), at(1), apex});
      add(CellType::tetrahedron, {at(0), at(3), at(2), apex});
    }
  }

  // Every cell face whose nodes all lie on one side of the box goes to that side's marker.
  void collect_markers() {
    static constexpr std::array<const char*, 6> kNames{"xmin", "xmax", "ymin",
                                                       "ymax", "zmin", "zmax"};
    for (const char* marker_name : kNames) mesh_.markers.push_back(empty_marker(marker_name));
    for (std::size_t cell = 0; cell < mesh_.cell_count(); ++cell) {
      const auto nodes = mesh_.cell(cell);
      for (const CellFace& face : cell_faces(mesh_.cell_types[cell])) {
        std::array<NodeIndex, 4> global{};
        for (int i = 0; i < face.count; ++i) {
          global[i] = nodes[static_cast<std::size_t>(face.nodes[static_cast<std::size_t>(i)])];
        }
        for (int side = 0; side < 6; ++side) {
          const int axis = side / 2;
          const int plane = side % 2 == 0 ? 0 : n_[axis];
          bool on_side = true;
          for (int i = 0; i < face.count && on_side; ++i) {
            on_side = lattice_[static_cast<std::size_t>(global[i])][axis] == plane;
          }
          if (on_side) {
            mesh_.markers[static_cast<std::size_t>(side)].add_face(
                face_type(face.count),
                std::span<const NodeIndex>(global.data(), static_cast<std::size_t>(face.count)));
          }
        }
      }
    }
  }

  [[nodiscard]] const std::array<int, 3>& cells() const { return n_; }
  Mesh take() { return std::move(mesh_); }
  Mesh& mesh() { return mesh_; }

 private:
  const BoxMeshOptions& options_;
  std::array<int, 3> n_{};
  std::array<double, 3> h_{};
  std::vector<std::array<int, 3>> lattice_;  // lattice index of each node, -1 for centre nodes
  Mesh mesh_;
};

enum class CellBlock { hexahedron, prisms, centre_split };

// The mixed kind's layout (see box_mesh.hpp).
CellBlock mixed_block(int i, int j, int k) {
  if (k == 0) return (i + j) % 2 == 0 ? CellBlock::prisms : CellBlock::hexahedron;
  if (k == 1) return CellBlock::centre_split;
  return (i + j + k) % 2 == 0 ? CellBlock::hexahedron : CellBlock::centre_split;
}

}  // namespace

const char* name(BoxCells kind) noexcept {
  switch (kind) {
    case BoxCells::tetrahedra:
      return "tetrahedra";
    case BoxCells::prisms:
      return "prisms";
    case BoxCells::hexahedra:
      return "hexahedra";
    case BoxCells::mixed:
      return "mixed";
  }
  return "?";
}

const char* name(RectangleCells kind) noexcept {
  switch (kind) {
    case RectangleCells::triangles:
      return "triangles";
    case RectangleCells::quadrilaterals:
      return "quadrilaterals";
    case RectangleCells::mixed:
      return "mixed";
  }
  return "?";
}

Mesh make_box_mesh(const BoxMeshOptions& options) {
  static constexpr const char* kWhat = "box mesh options";
  for (int d = 0; d < 3; ++d) {
    check_axis(kWhat, d, options.cells[d], options.lower[d], options.upper[d]);
  }
  check_jitter(kWhat, options.jitter);
  if (options.kind == BoxCells::mixed &&
      (options.cells[2] < 2 || options.cells[0] * options.cells[1] < 2)) {
    bad_option(kWhat, "cells",
               fmt::format("a mixed box needs cells[2] >= 2 and cells[0] * cells[1] >= 2 to hold "
                           "all four cell types, got {} x {} x {}",
                           options.cells[0], options.cells[1], options.cells[2]));
  }
  BoxBuilder builder(options);
  builder.make_lattice();
  const auto& n = builder.cells();
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        const auto c = builder.block(i, j, k);
        switch (options.kind) {
          case BoxCells::hexahedra:
            builder.add_hexahedron(c);
            break;
          case BoxCells::prisms:
            builder.add_prism_pair(c);
            break;
          case BoxCells::tetrahedra:
            builder.add_kuhn_tetrahedra(c);
            break;
          case BoxCells::mixed: {
            const CellBlock block = mixed_block(i, j, k);
            if (block == CellBlock::hexahedron) {
              builder.add_hexahedron(c);
            } else if (block == CellBlock::prisms) {
              builder.add_prism_pair(c);
            } else {
              // Hexahedron face order: bottom, top, y-min, x-max, y-max, x-min.
              static constexpr std::array<std::array<int, 3>, 6> kStep{
                  {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}}};
              std::array<bool, 6> triangulated{};
              for (std::size_t f = 0; f < 6; ++f) {
                const int ni = i + kStep[f][0];
                const int nj = j + kStep[f][1];
                const int nk = k + kStep[f][2];
                const bool outside =
                    ni < 0 || nj < 0 || nk < 0 || ni >= n[0] || nj >= n[1] || nk >= n[2];
                triangulated[f] = outside || mixed_block(ni, nj, nk) == CellBlock::prisms;
              }
              builder.add_centre_split(c, triangulated);
            }
            break;
          }
        }
      }
    }
  }
  builder.collect_markers();
  Mesh mesh = builder.take();
  mesh.dimension = 3;
  mesh.source = fmt::format("box mesh ({} {} x {} x {}, jitter {}, seed {})", name(options.kind),
                            n[0], n[1], n[2], options.jitter, options.seed);
  return mesh;
}

Mesh make_rectangle_mesh(const RectangleMeshOptions& options) {
  static constexpr const char* kWhat = "rectangle mesh options";
  for (int d = 0; d < 2; ++d) {
    check_axis(kWhat, d, options.cells[d], options.lower[d], options.upper[d]);
  }
  check_jitter(kWhat, options.jitter);
  const int nx = options.cells[0];
  const int ny = options.cells[1];
  const std::array<double, 2> h{(options.upper[0] - options.lower[0]) / nx,
                                (options.upper[1] - options.lower[1]) / ny};
  const auto node = [&](int i, int j) { return i + static_cast<NodeIndex>(nx + 1) * j; };

  Mesh mesh;
  mesh.dimension = 2;
  std::vector<std::array<int, 2>> lattice;
  std::mt19937 engine(options.seed);
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const std::array<int, 2> index{i, j};
      Point p{0.0, 0.0, 0.0};
      for (int d = 0; d < 2; ++d) {
        p[d] = index[d] == options.cells[d] ? options.upper[d] : options.lower[d] + index[d] * h[d];
      }
      if (i > 0 && i < nx && j > 0 && j < ny && options.jitter > 0.0) {
        const auto u = random_in_unit_ball<2>(engine);
        for (int d = 0; d < 2; ++d) p[d] += 0.5 * options.jitter * h[d] * u[d];
      }
      mesh.nodes.push_back(p);
      lattice.push_back(index);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::array<NodeIndex, 4> c{node(i, j), node(i + 1, j), node(i + 1, j + 1),
                                       node(i, j + 1)};
      const bool quad = options.kind == RectangleCells::quadrilaterals ||
                        (options.kind == RectangleCells::mixed && (i + j) % 2 == 0);
      if (quad) {
        mesh.add_cell(CellType::quadrilateral, c);
      } else {
        // Split along the diagonal through the block's lowest-index node, c[0].
        const std::array<NodeIndex, 3> first{c[0], c[1], c[2]};
        const std::array<NodeIndex, 3> second{c[0], c[2], c[3]};
        mesh.add_cell(CellType::triangle, first);
        mesh.add_cell(CellType::triangle, second);
      }
    }
  }
  static constexpr std::array<const char*, 4> kNames{"xmin", "xmax", "ymin", "ymax"};
  for (const char* marker_name : kNames) mesh.markers.push_back(empty_marker(marker_name));
  for (std::size_t cell = 0; cell < mesh.cell_count(); ++cell) {
    const auto nodes = mesh.cell(cell);
    for (const CellFace& face : cell_faces(mesh.cell_types[cell])) {
      const std::array<NodeIndex, 2> line{nodes[static_cast<std::size_t>(face.nodes[0])],
                                          nodes[static_cast<std::size_t>(face.nodes[1])]};
      for (int side = 0; side < 4; ++side) {
        const int axis = side / 2;
        const int plane = side % 2 == 0 ? 0 : options.cells[axis];
        if (lattice[static_cast<std::size_t>(line[0])][axis] == plane &&
            lattice[static_cast<std::size_t>(line[1])][axis] == plane) {
          mesh.markers[static_cast<std::size_t>(side)].add_face(FaceType::line, line);
        }
      }
    }
  }
  mesh.source = fmt::format("rectangle mesh ({} {} x {}, jitter {}, seed {})", name(options.kind),
                            nx, ny, options.jitter, options.seed);
  return mesh;
}

}  // namespace vft::solver
