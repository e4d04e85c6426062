#include "solver/dual/build_dual_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "solver/mesh/cell_geometry.hpp"

namespace vft::solver {
namespace {

Vector3 operator-(const Vector3& a, const Vector3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vector3 operator+(const Vector3& a, const Vector3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vector3 operator*(double s, const Vector3& a) { return {s * a[0], s * a[1], s * a[2]}; }
Vector3& operator+=(Vector3& a, const Vector3& b) {
  a[0] += b[0];
  a[1] += b[1];
  a[2] += b[2];
  return a;
}
Vector3& operator-=(Vector3& a, const Vector3& b) {
  a[0] -= b[0];
  a[1] -= b[1];
  a[2] -= b[2];
  return a;
}
Vector3 cross(const Vector3& a, const Vector3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vector3& a, const Vector3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

[[noreturn]] void fail(const Mesh& mesh, std::string key, std::string problem) {
  throw InputError(SourceLocation{mesh.source, std::nullopt, std::nullopt, std::move(key)},
                   std::move(problem));
}

bool fits_dimension(CellType type, int dimension) {
  const bool planar = type == CellType::triangle || type == CellType::quadrilateral;
  return planar == (dimension == 2);
}

bool fits_dimension(FaceType type, int dimension) {
  return (type == FaceType::line) == (dimension == 2);
}

// Everything build_dual_mesh indexes is in range, so the loops below need no checks.
void validate(const Mesh& mesh, LocalIndex owned_count, std::size_t id_count) {
  const auto n = mesh.node_count();
  if (n >= static_cast<std::size_t>(std::numeric_limits<LocalIndex>::max())) {
    fail(mesh, "nodes",
         fmt::format("{} nodes on one rank; at most {} fit a local index", n,
                     std::numeric_limits<LocalIndex>::max() - 1));
  }
  if (mesh.dimension != 2 && mesh.dimension != 3) {
    fail(mesh, "dimension", fmt::format("expected 2 or 3, got {}", mesh.dimension));
  }
  if (owned_count < -1 || owned_count > static_cast<LocalIndex>(n)) {
    fail(mesh, "owned_count",
         fmt::format("expected -1 or 0 .. {} (the node count), got {}", n, owned_count));
  }
  if (id_count != 0 && id_count != n) {
    fail(mesh, "global_ids",
         fmt::format("expected none or one per node ({}), got {}", n, id_count));
  }
  const auto node_in_range = [&](NodeIndex node) {
    return node >= 0 && static_cast<std::size_t>(node) < n;
  };
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const CellType type = mesh.cell_types[c];
    const auto nodes = mesh.cell(c);
    if (!fits_dimension(type, mesh.dimension)) {
      fail(mesh, fmt::format("cells[{}]", c),
           fmt::format("a {} in a {}-D mesh", name(type), mesh.dimension));
    }
    if (static_cast<int>(nodes.size()) != node_count(type)) {
      fail(mesh, fmt::format("cells[{}]", c),
           fmt::format("a {} needs {} nodes, got {}", name(type), node_count(type), nodes.size()));
    }
    for (const NodeIndex node : nodes) {
      if (!node_in_range(node)) {
        fail(mesh, fmt::format("cells[{}]", c),
             fmt::format("node {} out of range 0 .. {}", node, n - 1));
      }
    }
  }
  for (const auto& marker : mesh.markers) {
    for (std::size_t f = 0; f < marker.face_count(); ++f) {
      const FaceType type = marker.face_types[f];
      const auto nodes = marker.face(f);
      const auto key = fmt::format("markers.{}.faces[{}]", marker.name, f);
      if (!fits_dimension(type, mesh.dimension)) {
        fail(mesh, key, fmt::format("a {} face in a {}-D mesh", name(type), mesh.dimension));
      }
      if (static_cast<int>(nodes.size()) != node_count(type)) {
        fail(
            mesh, key,
            fmt::format("a {} needs {} nodes, got {}", name(type), node_count(type), nodes.size()));
      }
      for (const NodeIndex node : nodes) {
        if (!node_in_range(node)) {
          fail(mesh, key, fmt::format("node {} out of range 0 .. {}", node, n - 1));
        }
      }
    }
  }
}

std::uint64_t edge_key(LocalIndex i, LocalIndex j) {
  return (static_cast<std::uint64_t>(i) << 32U) | static_cast<std::uint64_t>(j);
}

// The edges with at least one owned endpoint, i < j, sorted by (i, j), with row offsets by i so
// that an edge is found by a short scan of its lower node's row.
struct EdgeTable {
  std::vector<std::array<LocalIndex, 2>> edges;
  std::vector<std::size_t> row_start;  // node_count + 1

  [[nodiscard]] std::ptrdiff_t find(LocalIndex i, LocalIndex j) const {
    for (std::size_t e = row_start[i]; e < row_start[i + 1]; ++e) {
      if (edges[e][1] == j) return static_cast<std::ptrdiff_t>(e);
    }
    return -1;
  }
};

EdgeTable build_edge_table(const Mesh& mesh, LocalIndex owned_count) {
  std::vector<std::uint64_t> keys;
  keys.reserve(mesh.cell_nodes.size() * 2);
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto nodes = mesh.cell(c);
    for (const auto& [p, q] : cell_edges(mesh.cell_types[c])) {
      const auto a = static_cast<LocalIndex>(nodes[p]);
      const auto b = static_cast<LocalIndex>(nodes[q]);
      const LocalIndex i = std::min(a, b);
      if (i < owned_count) keys.push_back(edge_key(i, std::max(a, b)));
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  EdgeTable table;
  table.edges.resize(keys.size());
  table.row_start.assign(mesh.node_count() + 1, 0);
  for (std::size_t e = 0; e < keys.size(); ++e) {
    const auto i = static_cast<LocalIndex>(keys[e] >> 32U);
    const auto j = static_cast<LocalIndex>(keys[e] & 0xffffffffU);
    table.edges[e] = {i, j};
    ++table.row_start[static_cast<std::size_t>(i) + 1];
  }
  std::partial_sum(table.row_start.begin(), table.row_start.end(), table.row_start.begin());
  return table;
}

// Adds one cell's share to the volumes of its nodes and to the normals of its stored edges.
// Returns the cell's volume (area in 2-D) as the sum of its pieces.
double add_cell(const Mesh& mesh, std::size_t c, const EdgeTable& table, DualMesh& dual) {
  const auto nodes = mesh.cell(c);
  const Vector3 origin = mesh.nodes[nodes[0]];
  // Positions relative to the cell's first node: the differences are (nearly) exact, so the
  // areas below carry round-off relative to the cell size rather than to the distance from the
  // origin (which matters for small cells far from it).
  std::array<Vector3, 8> x{};
  for (std::size_t k = 0; k < nodes.size(); ++k) x[k] = mesh.nodes[nodes[k]] - mesh.nodes[nodes[0]];
  Vector3 centroid{0, 0, 0};
  for (std::size_t k = 0; k < nodes.size(); ++k) centroid += x[k];
  centroid = (1.0 / static_cast<double>(nodes.size())) * centroid;

  double cell_volume = 0;
  const auto add_edge_normal = [&](LocalIndex a, LocalIndex b, const Vector3& normal_a_to_b,
                                   const Vector3& moment_a_to_b) {
    const LocalIndex i = std::min(a, b);
    const LocalIndex j = std::max(a, b);
    const auto e = table.find(i, j);
    if (e < 0) return;  // both ends are halo nodes: no owned volume needs it
    if (a == i) {
      dual.edge_normals[e] += normal_a_to_b;
      dual.edge_moments[e] += moment_a_to_b;
    } else {
      dual.edge_normals[e] -= normal_a_to_b;
      dual.edge_moments[e] -= moment_a_to_b;
    }
  };

  // 3-D: each outward face loop, its consecutive pairs; each edge of the cell is run through by
  // two faces, once each way. 2-D: the faces are the edges (a, b), counter-clockwise.
  for (const CellFace& face : cell_faces(mesh.cell_types[c])) {
    const int size = face.count;
    Vector3 face_centroid{0, 0, 0};
    for (int k = 0; k < size; ++k) face_centroid += x[face.nodes[k]];
    face_centroid = (1.0 / size) * face_centroid;
    const int pairs = size == 2 ? 1 : size;
    for (int k = 0; k < pairs; ++k) {
      const auto a = static_cast<LocalIndex>(nodes[face.nodes[k]]);
      const auto b = static_cast<LocalIndex>(nodes[face.nodes[(k + 1) % size]]);
      const Vector3& xa = x[face.nodes[k]];
      const Vector3& xb = x[face.nodes[(k + 1) % size]];
      const Vector3 midpoint = 0.5 * (xa + xb);
      double piece = 0;
      Vector3 normal{};
      Vector3 facet_centroid{};
      if (mesh.dimension == 3) {
        // The face triangle (a, b, face centroid), outward, and the cone over it from the cell
        // centroid: a and b each own half of it (their triangles with the edge midpoint).
        const Vector3 face_area = 0.5 * cross(xb - xa, face_centroid - xa);
        piece = dot(face_centroid - centroid, face_area) / 3.0;
        // The dual triangle (midpoint, cell centroid, face centroid) continues node a's face
        // triangle (a, midpoint, face centroid) across their shared edge, so its right-hand
        // normal points out of a's volume, towards b.
        normal = 0.5 * cross(centroid - midpoint, face_centroid - midpoint);
        facet_centroid = (1.0 / 3.0) * (midpoint + centroid + face_centroid);
      } else {
        // The triangle (a, b, centroid) of the counter-clockwise cell, split at the midpoint;
        // the segment midpoint -> centroid bounds a's area counter-clockwise, so its right-hand
        // normal (dy, -dx) points out of a's area, towards b.
        const Vector3 ab = xb - xa;
        const Vector3 ac = centroid - xa;
        piece = 0.5 * (ab[0] * ac[1] - ab[1] * ac[0]);
        normal = {centroid[1] - midpoint[1], midpoint[0] - centroid[0], 0.0};
        facet_centroid = 0.5 * (midpoint + centroid);
      }
      dual.volumes[a] += 0.5 * piece;
      dual.volumes[b] += 0.5 * piece;
      cell_volume += piece;
      // In 3-D the other face through this edge adds the other triangle of the dual face.
      add_edge_normal(a, b, normal, cross(origin + facet_centroid, normal));
    }
  }
  return cell_volume;
}

// Node -> cells in compressed rows, to find the cell a boundary face belongs to.
struct NodeCells {
  std::vector<std::size_t> start;
  std::vector<std::size_t> cells;
};

NodeCells build_node_cells(const Mesh& mesh) {
  NodeCells result;
  result.start.assign(mesh.node_count() + 1, 0);
  for (const NodeIndex node : mesh.cell_nodes) ++result.start[static_cast<std::size_t>(node) + 1];
  std::partial_sum(result.start.begin(), result.start.end(), result.start.begin());
  result.cells.resize(mesh.cell_nodes.size());
  std::vector<std::size_t> fill(result.start.begin(), result.start.end() - 1);
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    for (const NodeIndex node : mesh.cell(c)) result.cells[fill[node]++] = c;
  }
  return result;
}

// +1 if `face` runs as one of the outward loops of some cell at face[0], -1 if reversed, 0 if it
// is no face of any cell.
int face_orientation(const Mesh& mesh, const NodeCells& node_cells,
                     std::span<const NodeIndex> face) {
  const auto first = static_cast<std::size_t>(face[0]);
  const std::size_t k = face.size();
  for (std::size_t r = node_cells.start[first]; r < node_cells.start[first + 1]; ++r) {
    const std::size_t c = node_cells.cells[r];
    const auto nodes = mesh.cell(c);
    for (const CellFace& loop : cell_faces(mesh.cell_types[c])) {
      if (static_cast<std::size_t>(loop.count) != k) continue;
      if (k == 2) {  // a 2-D boundary line against a counter-clockwise edge of the cell
        if (nodes[loop.nodes[0]] == face[0] && nodes[loop.nodes[1]] == face[1]) return 1;
        if (nodes[loop.nodes[0]] == face[1] && nodes[loop.nodes[1]] == face[0]) return -1;
        continue;
      }
      std::size_t at = k;
      for (std::size_t p = 0; p < k; ++p) {
        if (nodes[loop.nodes[p]] == face[0]) at = p;
      }
      if (at == k) continue;
      bool same = true;
      bool reversed = true;
      for (std::size_t q = 1; q < k; ++q) {
        same = same && nodes[loop.nodes[(at + q) % k]] == face[q];
        reversed = reversed && nodes[loop.nodes[(at + k - q) % k]] == face[q];
      }
      if (same) return 1;
      if (reversed) return -1;
    }
  }
  return 0;
}

void build_boundaries(const Mesh& mesh, LocalIndex owned_count, DualMesh& dual) {
  if (mesh.markers.empty()) return;
  const NodeCells node_cells = build_node_cells(mesh);
  const auto& x = mesh.nodes;
  std::vector<LocalIndex> slot(mesh.node_count(), -1);
  std::array<NodeIndex, 4> oriented{};
  std::array<Vector3, 4> shares{};
  std::array<Vector3, 4> moments{};  // of the shares, relative to the face's first node
  std::array<Vector3, 4> corner{};

  for (const auto& marker : mesh.markers) {
    DualBoundary& boundary = dual.boundaries.emplace_back();
    boundary.name = marker.name;
    boundary.faces.name = marker.name;
    for (std::size_t f = 0; f < marker.face_count(); ++f) {
      const auto face = marker.face(f);
      const std::size_t k = face.size();
      if (std::none_of(face.begin(), face.end(), [&](NodeIndex n) { return n < owned_count; })) {
        continue;  // the ranks owning its nodes account for it
      }
      const int orientation = face_orientation(mesh, node_cells, face);
      if (orientation == 0) {
        std::string list;
        for (const NodeIndex n : face) list += fmt::format(" {}", n);
        fail(mesh, fmt::format("markers.{}.faces[{}]", marker.name, f),
             fmt::format("boundary {} with nodes{} is not a face of any cell",
                         name(marker.face_types[f]), list));
      }
      // Outward order; a reversed polygon keeps its first node: (n0, n[k-1], ..., n1).
      for (std::size_t q = 0; q < k; ++q) {
        oriented[q] = face[orientation > 0 ? q : (k == 2 ? 1 - q : (k - q) % k)];
      }

      // Relative to the face's first node, for the same reason as in add_cell.
      for (std::size_t q = 0; q < k; ++q) corner[q] = x[oriented[q]] - x[oriented[0]];
      if (k == 2) {  // 2-D line: half of its outward normal (dy, -dx) to each node
        const Vector3 d = corner[1];
        shares[0] = shares[1] = Vector3{0.5 * d[1], -0.5 * d[0], 0.0};
        moments[0] = cross(0.25 * d, shares[0]);  // the half-segments' midpoints
        moments[1] = cross(0.75 * d, shares[1]);
      } else if (k == 3) {  // planar: the median split gives each node a third
        const Vector3 area = 0.5 * cross(corner[1], corner[2]);
        shares[0] = shares[1] = shares[2] = (1.0 / 3.0) * area;
        const Vector3 centre = (1.0 / 3.0) * (corner[0] + corner[1] + corner[2]);
        for (std::size_t q = 0; q < 3; ++q) {
          // The node's quadrilateral (node, next midpoint, centre, previous midpoint) is two
          // triangles of a sixth of the area each.
          const Vector3& node = corner[q];
          const Vector3 next = 0.5 * (node + corner[(q + 1) % 3]);
          const Vector3 previous = 0.5 * (node + corner[(q + 2) % 3]);
          const Vector3 c1 = (1.0 / 3.0) * (node + next + centre);
          const Vector3 c2 = (1.0 / 3.0) * (node + centre + previous);
          moments[q] = cross(c1 + c2, (1.0 / 6.0) * area);
        }
      } else {  // quadrilateral, possibly warped: each node's sub-quad of the median dual
        Vector3 centre{0, 0, 0};
        for (std::size_t q = 0; q < 4; ++q) centre += corner[q];
        centre = 0.25 * centre;
        for (std::size_t q = 0; q < 4; ++q) {
          const Vector3& node = corner[q];
          const Vector3 next = 0.5 * (node + corner[(q + 1) % 4]);
          const Vector3 previous = 0.5 * (node + corner[(q + 3) % 4]);
          // Vector area of the quad (node, next, centre, previous): half the diagonals' cross.
          shares[q] = 0.5 * cross(centre - node, previous - next);
          // Its moment as the two triangles (node, next, centre) and (node, centre, previous),
          // the facets the interior dual faces meet along (midpoint, centre).
          const Vector3 a1 = 0.5 * cross(next - node, centre - node);
          const Vector3 a2 = 0.5 * cross(centre - node, previous - node);
          moments[q] = cross((1.0 / 3.0) * (node + next + centre), a1) +
                       cross((1.0 / 3.0) * (node + centre + previous), a2);
        }
      }
      for (std::size_t q = 0; q < k; ++q) {
        const auto node = static_cast<LocalIndex>(oriented[q]);
        if (node >= owned_count) continue;
        if (slot[node] < 0) {
          slot[node] = static_cast<LocalIndex>(boundary.nodes.size());
          boundary.nodes.push_back(node);
          boundary.normals.push_back({0, 0, 0});
          boundary.moments.push_back({0, 0, 0});
        }
        boundary.normals[slot[node]] += shares[q];
        // Back to absolute positions: the integral of (x0 + r) cross n is x0 cross N + moment.
        boundary.moments[slot[node]] += cross(x[oriented[0]], shares[q]) + moments[q];
      }
      if (face[0] < owned_count) {
        boundary.faces.add_face(marker.face_types[f],
                                std::span<const NodeIndex>(oriented.data(), k));
      }
    }
    // Increasing node order (for locality and a result independent of face order).
    std::vector<std::size_t> order(boundary.nodes.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return boundary.nodes[a] < boundary.nodes[b]; });
    std::vector<LocalIndex> nodes(order.size());
    std::vector<Vector3> normals(order.size());
    std::vector<Vector3> moments_sorted(order.size());
    for (std::size_t r = 0; r < order.size(); ++r) {
      nodes[r] = boundary.nodes[order[r]];
      normals[r] = boundary.normals[order[r]];
      moments_sorted[r] = boundary.moments[order[r]];
      slot[nodes[r]] = -1;
    }
    boundary.nodes = std::move(nodes);
    boundary.normals = std::move(normals);
    boundary.moments = std::move(moments_sorted);
  }
}

}  // namespace

DualMesh build_dual_mesh(const Mesh& mesh, LocalIndex owned_count,
                         std::span<const std::int64_t> global_ids) {
  validate(mesh, owned_count, global_ids.size());
  const auto n = static_cast<LocalIndex>(mesh.node_count());
  if (owned_count < 0) owned_count = n;

  DualMesh dual;
  dual.dimension = mesh.dimension;
  dual.owned_count = owned_count;
  dual.coordinates = mesh.nodes;
  dual.volumes.assign(mesh.node_count(), 0.0);
  if (global_ids.empty()) {
    dual.global_ids.resize(mesh.node_count());
    std::iota(dual.global_ids.begin(), dual.global_ids.end(), std::int64_t{0});
  } else {
    dual.global_ids.assign(global_ids.begin(), global_ids.end());
  }

  EdgeTable table = build_edge_table(mesh, owned_count);
  dual.edge_normals.assign(table.edges.size(), Vector3{0, 0, 0});
  dual.edge_moments.assign(table.edges.size(), Vector3{0, 0, 0});
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const double volume = add_cell(mesh, c, table, dual);
    if (!(volume > 0)) {
      std::string list;
      for (const NodeIndex node : mesh.cell(c)) list += fmt::format(" {}", node);
      fail(mesh, fmt::format("cells[{}]", c),
           fmt::format("{} with nodes{} has volume {:.6g} <= 0: inverted, degenerate, or not in "
                       "VTK node order",
                       name(mesh.cell_types[c]), list, volume));
    }
  }
  dual.edges = std::move(table.edges);
  build_boundaries(mesh, owned_count, dual);
  return dual;
}

}  // namespace vft::solver
