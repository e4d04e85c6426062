#pragma once
// The mesh of the current Gmsh model (inside a GmshSession) as a vft::solver::Mesh, and the same
// mesh written as files. Internal to solver/geometry.
#include <filesystem>
#include <string>

#include "solver/geometry/mesh_result.hpp"
#include "solver/mesh/mesh.hpp"

namespace vft::solver::geometry {

// Linear tetrahedra of every 3-D physical group, ordered so that each has positive volume (VTK
// order, mesh.hpp); one marker per named 2-D physical group holding its triangles, oriented
// outward of the domain (their right-hand normal points out of the fluid). Nodes are those of
// the tetrahedra, numbered in increasing Gmsh tag (deterministic for a deterministic mesh).
// Throws GeometryError for a physical surface without a name, a boundary triangle that is no
// face of a tetrahedron, or a model without tetrahedra.
[[nodiscard]] Mesh mesh_from_gmsh_model(const std::string& source);

// Writes the current model's mesh (physical groups only) as Gmsh v4.1 ASCII at `msh_path`.
// Creates the parent folder. Throws GeometryError.
void write_gmsh_model_file(const std::filesystem::path& msh_path);

// The generator's common ending: the current model's mesh into result.mesh, checked
// (check_mesh) and its quality assessed into result.quality and required usable (refused with
// GeometryError otherwise); with `msh_path` set, then the .msh file and, from the Mesh, the .su2
// file next to it (mesh/write_su2.hpp).
void finish_generated_mesh(const std::string& source, const std::filesystem::path& msh_path,
                           MeshResult& result, const MeshQualityLimits& limits = {});

}  // namespace vft::solver::geometry
