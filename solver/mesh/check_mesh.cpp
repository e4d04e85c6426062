#include "solver/mesh/check_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <set>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "solver/mesh/cell_geometry.hpp"

namespace vft::solver {
namespace {

// A face's nodes sorted, padded with the largest index: equal for every ordering of one face.
using FaceKey = std::array<NodeIndex, 4>;

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& key) const noexcept {
    std::size_t h = 0;
    for (const NodeIndex n : key) {
      h ^= std::hash<NodeIndex>{}(n) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return h;
  }
};

FaceKey make_key(std::span<const NodeIndex> nodes) {
  FaceKey key;
  key.fill(std::numeric_limits<NodeIndex>::max());
  std::copy(nodes.begin(), nodes.end(), key.begin());
  std::sort(key.begin(), key.end());
  return key;
}

// Each cell face's outward node order, by key (the first cell's, for faces of two cells).
std::unordered_map<FaceKey, FaceKey, FaceKeyHash> cell_face_index(const Mesh& mesh) {
  std::unordered_map<FaceKey, FaceKey, FaceKeyHash> index;
  index.reserve(mesh.cell_count() * 4);
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto nodes = mesh.cell(c);
    for (const CellFace& face : cell_faces(mesh.cell_types[c])) {
      FaceKey order;
      order.fill(std::numeric_limits<NodeIndex>::max());
      for (int i = 0; i < face.count; ++i) order[i] = nodes[face.nodes[i]];
      index.try_emplace(make_key(std::span<const NodeIndex>(order.data(), face.count)), order);
    }
  }
  return index;
}

std::string node_list(std::span<const NodeIndex> nodes) {
  return fmt::format("{}", fmt::join(nodes, " "));
}

}  // namespace

void check_mesh(const Mesh& mesh) {
  if (mesh.dimension != 2 && mesh.dimension != 3) {
    fail_mesh_input(mesh, "",
                    fmt::format("expected a 2-D or 3-D mesh, got dimension {}", mesh.dimension));
  }
  const auto nodes = static_cast<NodeIndex>(mesh.node_count());
  if (mesh.dimension == 2) {
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      if (mesh.nodes[n][2] != 0.0) {
        fail_mesh_input(
            mesh, "",
            fmt::format("node {} of a 2-D mesh has z = {}, expected 0", n, mesh.nodes[n][2]));
      }
    }
  }
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const CellType type = mesh.cell_types[c];
    if (cell_dimension(type) != mesh.dimension) {
      fail_mesh_input(
          mesh, "",
          fmt::format("cell {} is a {}, not a cell of a {}-D mesh", c, name(type), mesh.dimension));
    }
    const auto cell = mesh.cell(c);
    if (static_cast<int>(cell.size()) != node_count(type)) {
      fail_mesh_input(mesh, "",
                      fmt::format("cell {} ({}) has {} nodes, expected {}", c, name(type),
                                  cell.size(), node_count(type)));
    }
    for (const NodeIndex n : cell) {
      if (n < 0 || n >= nodes) {
        fail_mesh_input(mesh, "",
                        fmt::format("cell {} ({}) refers to node {}, outside [0, {})", c,
                                    name(type), n, nodes));
      }
    }
    const double volume = cell_volume(mesh, c);
    if (!(volume > 0.0)) {
      fail_mesh_input(
          mesh, "",
          fmt::format("cell {} ({}, nodes {}) has volume {:.6g}: expected a positive volume "
                      "(inverted or degenerate cell)",
                      c, name(type), node_list(cell), volume));
    }
  }
  std::set<std::string> names;
  const auto faces = cell_face_index(mesh);
  for (const auto& marker : mesh.markers) {
    if (marker.name.empty()) fail_mesh_input(mesh, "", "a boundary marker has no name");
    if (!names.insert(marker.name).second) {
      fail_mesh_input(mesh, marker.name,
                      "two boundary markers have this name; expected unique names");
    }
    if (marker.face_count() == 0)
      fail_mesh_input(mesh, marker.name, "the boundary marker has no faces");
    for (std::size_t f = 0; f < marker.face_count(); ++f) {
      const FaceType type = marker.face_types[f];
      const auto face = marker.face(f);
      const bool fits = mesh.dimension == 2 ? type == FaceType::line : type != FaceType::line;
      if (!fits || static_cast<int>(face.size()) != node_count(type)) {
        fail_mesh_input(
            mesh, marker.name,
            fmt::format("face {} is a {} of {} nodes, not a boundary face of a {}-D mesh", f,
                        name(type), face.size(), mesh.dimension));
      }
      for (const NodeIndex n : face) {
        if (n < 0 || n >= nodes) {
          fail_mesh_input(mesh, marker.name,
                          fmt::format("face {} refers to node {}, outside [0, {})", f, n, nodes));
        }
      }
      if (faces.find(make_key(face)) == faces.end()) {
        fail_mesh_input(
            mesh, marker.name,
            fmt::format("face {} (nodes {}) is no face of any cell", f, node_list(face)));
      }
    }
  }
}

void orient_markers_outward(Mesh& mesh) {
  const auto faces = cell_face_index(mesh);
  for (auto& marker : mesh.markers) {
    for (std::size_t f = 0; f < marker.face_count(); ++f) {
      const auto begin = static_cast<std::size_t>(marker.face_offsets[f]);
      const auto end = static_cast<std::size_t>(marker.face_offsets[f + 1]);
      const std::span<const NodeIndex> face(marker.face_nodes.data() + begin, end - begin);
      const auto it = faces.find(make_key(face));
      if (it == faces.end()) {
        fail_mesh_input(
            mesh, marker.name,
            fmt::format("face {} (nodes {}) is no face of any cell", f, node_list(face)));
      }
      std::copy(it->second.begin(), it->second.begin() + static_cast<std::ptrdiff_t>(end - begin),
                marker.face_nodes.begin() + static_cast<std::ptrdiff_t>(begin));
    }
  }
}

void fail_mesh_input(const Mesh& mesh, const std::string& key, const std::string& problem) {
  throw InputError(SourceLocation{mesh.source, std::nullopt, std::nullopt, key}, problem);
}

}  // namespace vft::solver
