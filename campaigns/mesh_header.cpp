#include "campaigns/mesh_header.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace vft::campaigns {

namespace {

std::int64_t positive_or_zero(const std::string& text) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    return v > 0 ? static_cast<std::int64_t>(v) : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

std::int64_t mesh_node_count(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string ext = path.extension().string();
  std::string line;
  std::int64_t count = 0;
  if (ext == ".ugrid") {
    // UGRID: "nodes tris quads tets pyramids prisms hexes" on the first line.
    if (std::getline(in, line)) count = positive_or_zero(line);
  } else if (ext == ".msh") {
    while (count == 0 && std::getline(in, line)) {
      if (line.rfind("$Nodes", 0) != 0) continue;
      if (!std::getline(in, line)) break;
      std::istringstream header(line);
      std::string first, second;
      header >> first >> second;
      // Gmsh 4: "numEntityBlocks numNodes minTag maxTag"; 2.2: "numNodes".
      count = positive_or_zero(second.empty() ? first : second);
    }
  } else {
    while (count == 0 && std::getline(in, line)) {
      const auto at = line.find("NPOIN=");
      if (at != std::string::npos) count = positive_or_zero(line.substr(at + 6));
    }
  }
  if (count <= 0) {
    throw InputError({path.string(), std::nullopt, std::nullopt, ""},
                     "cannot find the node count of this mesh (expected an SU2 file with NPOIN=, "
                     "a Gmsh .msh with $Nodes or a .ugrid header)");
  }
  return count;
}

std::optional<std::set<std::string>> mesh_marker_names(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string ext = path.extension().string();
  std::set<std::string> names;
  std::string line;
  if (ext == ".msh") {
    // "$PhysicalNames", a count, then `dim tag "name"` lines; it precedes the nodes.
    while (std::getline(in, line)) {
      if (line.rfind("$Nodes", 0) == 0) break;
      if (line.rfind("$PhysicalNames", 0) != 0) continue;
      while (std::getline(in, line) && line.rfind("$EndPhysicalNames", 0) != 0) {
        const auto open = line.find('"');
        const auto close = line.rfind('"');
        if (open != std::string::npos && close > open) {
          names.insert(line.substr(open + 1, close - open - 1));
        }
      }
      return names;
    }
    return std::nullopt;
  }
  if (ext == ".ugrid") return std::nullopt;
  // SU2: "MARKER_TAG= name" after the elements and points, one per marker.
  bool any = false;
  while (std::getline(in, line)) {
    const auto at = line.find("MARKER_TAG=");
    if (at == std::string::npos) continue;
    std::istringstream value(line.substr(at + 11));
    std::string name;
    value >> name;
    if (!name.empty()) names.insert(name);
    any = true;
  }
  if (!any) return std::nullopt;
  return names;
}

}  // namespace vft::campaigns
