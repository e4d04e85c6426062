#pragma once
// Consistency of a mesh as every reader leaves it and as the dual mesh needs it.
#include <string>

#include "solver/mesh/mesh.hpp"

namespace vft::solver {

// Throws vft::InputError (file: the mesh's source) at the first of: a dimension other than 2 or
// 3; a cell type or boundary face type that does not belong to the dimension; a 2-D node off
// z = 0; a node index out of range; a cell of zero or negative volume (naming the cell, 0-based);
// a marker without a name, with no faces, or with the name of another marker; a boundary face
// that is no face of any cell.
void check_mesh(const Mesh& mesh);

// Reorders the nodes of each marker face to the orientation of the cell face it matches (outward,
// as cell_faces() lists them), so that downstream code can rely on outward boundary faces
// whatever convention the file used. Throws vft::InputError for a face that matches no cell face.
void orient_markers_outward(Mesh& mesh);

// Throws the InputError of a mesh that cannot be used: the mesh's file, the key (marker or
// entity) and what is wrong. The mesh checks and the mesh transformations report this way.
[[noreturn]] void fail_mesh_input(const Mesh& mesh, const std::string& key,
                                  const std::string& problem);

}  // namespace vft::solver
