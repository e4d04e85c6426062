// CAD import refuses what it cannot mesh well before meshing, with a message naming the file
// and what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "solver/geometry/cad_mesh.hpp"
#include "solver/geometry/geometry_error.hpp"
#include "solver/geometry/mesh_level.hpp"
#include "solver/geometry/onera_m6.hpp"

namespace vft::solver::geometry {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kM6Iges =
    std::filesystem::path(VFT_SOURCE_DIR) / "data/meshes/onera_m6/geom_oneram6.IGS";

std::string cad_refusal(const CadMeshOptions& options) {
  try {
    (void)mesh_cad_file(options);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CadMeshRefusals, MissingFile) {
  CadMeshOptions o = onera_m6_options(MeshLevel::coarse, "/nonexistent/wing.igs");
  EXPECT_THAT(cad_refusal(o), HasSubstr("/nonexistent/wing.igs: no such CAD file"));
}

TEST(CadMeshRefusals, NotStepOrIges) {
  const auto path = std::filesystem::path(VFT_BINARY_DIR) / "test-output/geometry/wing.stl";
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << "solid x\nendsolid x\n";
  CadMeshOptions o = onera_m6_options(MeshLevel::coarse, path);
  EXPECT_THAT(cad_refusal(o),
              HasSubstr("expected a STEP (.step, .stp) or IGES (.iges, .igs) file"));
}

TEST(CadMeshRefusals, FarFieldCloserThanTwentyReferenceLengths) {
  CadMeshOptions o = onera_m6_options(MeshLevel::coarse, kM6Iges);
  o.farfield_radius_factor = 13.6;  // the far field the IGES file itself carries
  EXPECT_THAT(cad_refusal(o), HasSubstr("far-field radius of 13.6 reference lengths; at least 20"));
}

TEST(CadMeshRefusals, MarkerMapNamingAFaceTheFileDoesNotHave) {
  CadMeshOptions o = onera_m6_options(MeshLevel::coarse, kM6Iges);
  o.marker_by_face = {{5, "wing_upper"}, {12, "flap"}};
  EXPECT_THAT(cad_refusal(o),
              HasSubstr("the marker map names face 12 (marker 'flap'); the file has "
                        "faces 1 to 7"));
}

TEST(CadMeshRefusals, FacesThatDoNotSewAreNamed) {
  CadMeshOptions o = onera_m6_options(MeshLevel::coarse, kM6Iges);
  // The tip caps stand 0.01 mm off the wing: 1e-9 m does not close them.
  o.sew_tolerance_m = 1e-9;
  EXPECT_THAT(cad_refusal(o), HasSubstr("the faces do not close into a body"));
}

TEST(MeshLevel, ParsesItsNamesAndRefusesOthers) {
  EXPECT_EQ(parse_mesh_level("coarse"), MeshLevel::coarse);
  EXPECT_EQ(parse_mesh_level("medium"), MeshLevel::medium);
  EXPECT_EQ(parse_mesh_level("fine"), MeshLevel::fine);
  EXPECT_THROW((void)parse_mesh_level("Fine"), std::invalid_argument);
}

}  // namespace
}  // namespace vft::solver::geometry
