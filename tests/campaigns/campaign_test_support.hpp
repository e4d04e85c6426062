// Shared set-up of the campaign tests: a scratch folder with a campaign file, the example
// aircraft and a small stand-in mesh file (the reader only hashes a mesh; nothing here meshes).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace vft::campaigns::testing {

inline std::filesystem::path source_dir() { return VFT_SOURCE_DIR; }
inline std::filesystem::path example_aircraft() {
  return source_dir() / "examples/aircraft/generic_fighter.toml";
}

// A fresh folder under the build tree, removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(VFT_BINARY_DIR) / "test-scratch" / "campaigns" /
            (std::string(info->test_suite_name()) + "." + info->name() + "." + name + "." +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

// A campaign text over `body` (configurations, sweeps, options) with the [campaign] and [mesh]
// sections filled in for a scratch folder holding "mesh.su2".
inline std::string campaign_text(const std::string& body, const std::string& extra_campaign = "") {
  return "[campaign]\nname = \"test\"\naircraft = \"" + example_aircraft().string() +
         "\"\ndatabase = \"out/test.db\"\n" + extra_campaign +
         "\n[mesh]\nfile = \"mesh.su2\"\nmarkers = { wall = \"slip_wall\", far = \"farfield\" "
         "}\n\n" +
         body;
}

// The reader hashes a mesh and reads its node count from the header (SU2's NPOIN=).
inline const char* kTestMesh = "NDIME= 2\nNPOIN= 4\n";

inline const char* kOneStaticSweep = R"(
[[configurations]]
name = "clean"

[[sweeps]]
kind = "static"
mach = [0.6, 0.8]
alpha_deg = { start = -4.0, stop = 8.0, step = 2.0 }
)";

// examples/campaigns as the unit tests read it: a scratch copy of examples/ (data/ linked beside
// it) in which every fighter mesh a campaign names under ../../demo-output is a header stand-in
// (the coarse clean mesh's NPOIN). Those meshes are `vft mesh`'s output, minutes at medium, and
// reading and planning a campaign need only that each exists and its node count. Made once per
// process, removed at its exit.
inline std::filesystem::path example_campaigns() {
  namespace fs = std::filesystem;
  struct Copy {
    fs::path root;
    Copy() {
      root = fs::path(VFT_BINARY_DIR) / "test-scratch" / "campaigns" /
             ("example-campaigns." + std::to_string(::getpid()));
      fs::remove_all(root);
      fs::create_directories(root);
      fs::copy(source_dir() / "examples", root / "examples", fs::copy_options::recursive);
      fs::create_directory_symlink(source_dir() / "data", root / "data");
      const fs::path campaigns = root / "examples/campaigns";
      const std::regex mesh(R"re("(\.\./\.\./demo-output/[^"]+\.su2)")re");
      for (const auto& e : fs::directory_iterator(campaigns)) {
        if (e.path().extension() != ".toml") continue;
        std::ifstream in(e.path());
        std::stringstream text;
        text << in.rdbuf();
        const std::string t = text.str();
        for (std::sregex_iterator m(t.begin(), t.end(), mesh), end; m != end; ++m) {
          const fs::path stand_in = (campaigns / (*m)[1].str()).lexically_normal();
          fs::create_directories(stand_in.parent_path());
          std::ofstream(stand_in) << "NDIME= 3\nNPOIN= 23503\n";
        }
      }
    }
    ~Copy() {
      std::error_code ec;
      fs::remove_all(root, ec);
    }
  };
  static const Copy copy;
  return copy.root / "examples/campaigns";
}

}  // namespace vft::campaigns::testing
