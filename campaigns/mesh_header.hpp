// What a campaign needs of a mesh file without reading the mesh: its node count (db's case
// identity states it next to the mesh hash, and the campaign must know a case's id before any
// run) and its marker names (a case file gets the [mesh] markers entries its own mesh has).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

namespace vft::campaigns {

// SU2 (NPOIN=), Gmsh 2.2 and 4 ($Nodes), UGRID (first header line). InputError naming the file
// when the count cannot be found.
std::int64_t mesh_node_count(const std::filesystem::path& path);

// The boundary marker names a mesh file declares: SU2 MARKER_TAG= lines, Gmsh $PhysicalNames
// (every dimension: a name that is not a boundary's is harmless to whoever filters by the set).
// nullopt where the file does not say (UGRID, whose names sit in a .mapbc beside it, a Gmsh file
// without physical names) or cannot be opened: the caller keeps every marker it was given.
std::optional<std::set<std::string>> mesh_marker_names(const std::filesystem::path& path);

}  // namespace vft::campaigns
