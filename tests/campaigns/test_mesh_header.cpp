// campaigns/mesh_header: what a campaign reads of a mesh file without reading the mesh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "campaigns/mesh_header.hpp"
#include "core/error.hpp"

namespace {

namespace fs = std::filesystem;
using vft::campaigns::mesh_marker_names;
using vft::campaigns::mesh_node_count;

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "vft_test_mesh_header";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// Two triangles' worth of SU2: the markers come after the elements and the points.
constexpr const char* kSu2 =
    "NDIME= 2\nNELEM= 1\n5 0 1 2 0\nNPOIN= 3\n0 0 0\n1 0 1\n0 1 2\nNMARK= 2\n"
    "MARKER_TAG= airfoil\nMARKER_ELEMS= 1\n3 0 1\nMARKER_TAG=farfield\nMARKER_ELEMS= 1\n3 1 2\n";

TEST(MeshHeader, Su2NodeCountAndMarkerNames) {
  const fs::path p = write_file("two.su2", kSu2);
  EXPECT_EQ(mesh_node_count(p), 3);
  const auto names = mesh_marker_names(p);
  ASSERT_TRUE(names.has_value());
  EXPECT_EQ(*names, (std::set<std::string>{"airfoil", "farfield"}));
}

TEST(MeshHeader, GmshPhysicalNamesAreTheMarkers) {
  const fs::path p = write_file(
      "named.msh",
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n3\n2 1 \"wing_left\"\n"
      "2 2 \"farfield\"\n3 3 \"fluid\"\n$EndPhysicalNames\n$Nodes\n1 7 1 7\n$EndNodes\n");
  EXPECT_EQ(mesh_node_count(p), 7);
  const auto names = mesh_marker_names(p);
  ASSERT_TRUE(names.has_value());
  EXPECT_EQ(*names, (std::set<std::string>{"wing_left", "farfield", "fluid"}));
}

TEST(MeshHeader, FilesThatDoNotNameTheirMarkersSayNothing) {
  // No physical names (the reader names such markers entity_N), a UGRID (names in a .mapbc), a
  // missing file: nullopt, so that a campaign keeps every marker it was given.
  EXPECT_FALSE(mesh_marker_names(write_file("plain.msh",
                                            "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n"
                                            "1 4 1 4\n$EndNodes\n"))
                   .has_value());
  EXPECT_FALSE(mesh_marker_names(write_file("box.ugrid", "8 0 6 0 0 0 1\n")).has_value());
  EXPECT_FALSE(mesh_marker_names(fs::temp_directory_path() / "vft_no_such_mesh.su2").has_value());
  EXPECT_FALSE(mesh_marker_names(write_file("nomarkers.su2", "NDIME= 3\nNPOIN= 2\n")).has_value());
}

TEST(MeshHeader, NodeCountMissingIsAnErrorNamingTheFile) {
  const fs::path p = write_file("empty.su2", "NDIME= 3\n");
  try {
    (void)mesh_node_count(p);
    FAIL() << "expected an InputError";
  } catch (const vft::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.su2"), std::string::npos) << e.what();
  }
}

}  // namespace
