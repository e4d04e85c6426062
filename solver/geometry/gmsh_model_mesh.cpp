#include "solver/geometry/gmsh_model_mesh.hpp"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <unordered_map>

#include "solver/geometry/geometry_error.hpp"
#include "solver/geometry/gmsh_session.hpp"
#include "solver/geometry/node_triple.hpp"
#include "solver/mesh/check_mesh.hpp"
#include "solver/mesh/write_su2.hpp"

namespace vft::solver::geometry {
namespace {

constexpr int kGmshTriangle = 2;     // Gmsh element type: 3-node triangle
constexpr int kGmshTetrahedron = 4;  // Gmsh element type: 4-node tetrahedron

NodeTriple sorted(NodeTriple t) {
  std::sort(t.begin(), t.end());
  return t;
}

double orient3d(const Point& a, const Point& b, const Point& c, const Point& d) {
  const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const std::array<double, 3> v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const std::array<double, 3> w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

struct RawSurface {
  std::string name;
  std::vector<NodeTriple> triangles;  // Gmsh node tags
};

}  // namespace

Mesh mesh_from_gmsh_model(const std::string& source) {
  std::vector<std::size_t> tet_tags;  // Gmsh node tags, 4 per tetrahedron
  std::vector<RawSurface> surfaces;
  std::vector<std::size_t> node_tags;
  std::vector<double> coordinates;
  gmsh_step("reading the Gmsh mesh", [&] {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, 3);
    for (const auto& [dim, tag] : groups) {
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
      for (const int entity : entities) {
        std::vector<std::size_t> element_tags;
        std::vector<std::size_t> nodes;
        gmsh::model::mesh::getElementsByType(kGmshTetrahedron, element_tags, nodes, entity);
        tet_tags.insert(tet_tags.end(), nodes.begin(), nodes.end());
      }
    }
    groups.clear();
    gmsh::model::getPhysicalGroups(groups, 2);
    for (const auto& [dim, tag] : groups) {
      RawSurface& surface = surfaces.emplace_back();
      gmsh::model::getPhysicalName(dim, tag, surface.name);
      if (surface.name.empty()) {
        throw GeometryError("physical surface " + std::to_string(tag) + " has no name");
      }
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
      for (const int entity : entities) {
        std::vector<std::size_t> element_tags;
        std::vector<std::size_t> nodes;
        gmsh::model::mesh::getElementsByType(kGmshTriangle, element_tags, nodes, entity);
        for (std::size_t i = 0; i + 2 < nodes.size(); i += 3) {
          surface.triangles.push_back({static_cast<NodeIndex>(nodes[i]),
                                       static_cast<NodeIndex>(nodes[i + 1]),
                                       static_cast<NodeIndex>(nodes[i + 2])});
        }
      }
    }
    std::vector<double> parametric;
    gmsh::model::mesh::getNodes(node_tags, coordinates, parametric, -1, -1, false, false);
  });
  if (tet_tags.empty()) throw GeometryError(source + ": the mesh has no tetrahedra");

  // Gmsh tag -> coordinates, then tags used by tetrahedra -> 0-based indices in tag order.
  std::size_t max_tag = 0;
  for (const std::size_t tag : node_tags) max_tag = std::max(max_tag, tag);
  std::vector<Point> position(max_tag + 1);
  std::vector<bool> known(max_tag + 1, false);
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    position[node_tags[i]] = {coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]};
    known[node_tags[i]] = true;
  }
  std::vector<NodeIndex> index(max_tag + 1, -1);
  for (const std::size_t tag : tet_tags) {
    if (tag > max_tag || !known[tag]) {
      throw GeometryError(source + ": a tetrahedron references unknown node " +
                          std::to_string(tag));
    }
    index[tag] = 0;
  }
  Mesh mesh;
  mesh.dimension = 3;
  mesh.source = source;
  for (std::size_t tag = 0; tag <= max_tag; ++tag) {
    if (index[tag] < 0) continue;
    index[tag] = static_cast<NodeIndex>(mesh.nodes.size());
    mesh.nodes.push_back(position[tag]);
  }

  const std::size_t tet_count = tet_tags.size() / 4;
  mesh.cell_types.reserve(tet_count);
  mesh.cell_nodes.reserve(tet_tags.size());
  mesh.cell_offsets.reserve(tet_count + 1);
  for (std::size_t t = 0; t < tet_count; ++t) {
    std::array<NodeIndex, 4> c{};
    for (std::size_t k = 0; k < 4; ++k) c[k] = index[tet_tags[4 * t + k]];
    const auto& x = mesh.nodes;
    if (orient3d(x[static_cast<std::size_t>(c[0])], x[static_cast<std::size_t>(c[1])],
                 x[static_cast<std::size_t>(c[2])], x[static_cast<std::size_t>(c[3])]) < 0) {
      std::swap(c[1], c[2]);
    }
    mesh.add_cell(CellType::tetrahedron, c);
  }

  // The node opposite each boundary triangle in its tetrahedron decides the outward order.
  std::unordered_map<NodeTriple, NodeIndex, NodeTripleHash> opposite;
  for (auto& surface : surfaces) {
    for (auto& tri : surface.triangles) {
      for (auto& node : tri) {
        const auto tag = static_cast<std::size_t>(node);
        if (tag > max_tag || index[tag] < 0) {
          throw GeometryError(source + ": boundary '" + surface.name +
                              "' has a node that is in no tetrahedron");
        }
        node = index[tag];
      }
      opposite.emplace(sorted(tri), -1);
    }
  }
  constexpr std::array<std::array<int, 4>, 4> kFaces{
      {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}}};
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto cell = mesh.cell(c);
    for (const auto& f : kFaces) {
      const auto it = opposite.find(
          sorted({cell[static_cast<std::size_t>(f[0])], cell[static_cast<std::size_t>(f[1])],
                  cell[static_cast<std::size_t>(f[2])]}));
      if (it != opposite.end()) it->second = cell[static_cast<std::size_t>(f[3])];
    }
  }
  for (const auto& surface : surfaces) {
    BoundaryMarker& marker = mesh.markers.emplace_back();
    marker.name = surface.name;
    for (NodeTriple tri : surface.triangles) {
      const NodeIndex d = opposite.at(sorted(tri));
      if (d < 0) {
        throw GeometryError(source + ": a triangle of boundary '" + surface.name +
                            "' is no face of any tetrahedron");
      }
      const auto& x = mesh.nodes;
      // Positive orient3d: d lies on the normal's side, i.e. the normal points into the fluid.
      if (orient3d(x[static_cast<std::size_t>(tri[0])], x[static_cast<std::size_t>(tri[1])],
                   x[static_cast<std::size_t>(tri[2])], x[static_cast<std::size_t>(d)]) > 0) {
        std::swap(tri[1], tri[2]);
      }
      marker.add_face(FaceType::triangle, tri);
    }
  }
  return mesh;
}

void write_gmsh_model_file(const std::filesystem::path& msh_path) {
  if (msh_path.has_parent_path()) std::filesystem::create_directories(msh_path.parent_path());
  gmsh_step("writing " + msh_path.string(), [&] {
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.SaveAll", 0);
    gmsh::option::setNumber("Mesh.Binary", 0);
    gmsh::write(msh_path.string());
  });
}

void finish_generated_mesh(const std::string& source, const std::filesystem::path& msh_path,
                           MeshResult& result, const MeshQualityLimits& limits) {
  result.mesh = mesh_from_gmsh_model(source);
  const Mesh& mesh = result.mesh;
  check_mesh(mesh);  // what every reader guarantees, so a generated mesh is no exception
  result.quality = assess_mesh_quality(mesh);
  require_usable(mesh, result.quality, limits);
  if (!msh_path.empty()) {
    write_gmsh_model_file(msh_path);
    std::filesystem::path su2_path = msh_path;
    su2_path.replace_extension(".su2");
    write_su2(mesh, su2_path);
  }
}

}  // namespace vft::solver::geometry
