// Running the real vft executable on a scratch campaign of 8 static cases in 4 tasks: two
// configurations, one on the NACA 0012 mesh of data/meshes (a real, cheap solver run) and one
// ("broken") on a file that is no mesh, so that its cases fail whatever the solver does.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "campaign_test_support.hpp"
#include "campaigns/campaign_file.hpp"
#include "campaigns/campaign_status.hpp"
#include "campaigns/subprocess.hpp"

namespace vft::campaigns::testing {

inline CapturedRun vft(const std::vector<std::string>& args) {
  std::vector<std::string> argv{VFT_EXECUTABLE};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_capturing(argv);
}

// Whether `vft solve` exists in this build (the solver issue); the tests that need successful
// cases skip without it and say so.
inline bool solver_available() { return vft({"solve", "--help"}).status.ok(); }

// A campaign on the NACA 0012 mesh of data/meshes (copied into `dir` as naca0012.su2, extruded,
// its two markers mapped), named `name`, its database out/<database>, written as dir/<file>:
// `rest` is the TOML after [mesh] (configurations, sweeps, solver, resources).
inline std::filesystem::path write_naca0012_campaign(const ScratchDir& dir, const std::string& file,
                                                     const std::string& name,
                                                     const std::string& database,
                                                     const std::string& rest) {
  std::filesystem::copy_file(source_dir() / "data/meshes/naca0012/mesh_NACA0012_inv.su2",
                             dir.path() / "naca0012.su2",
                             std::filesystem::copy_options::overwrite_existing);
  return dir.write(file, "[campaign]\nname = \"" + name + "\"\naircraft = \"" +
                             example_aircraft().string() + "\"\ndatabase = \"out/" + database +
                             R"toml("

[mesh]
file = "naca0012.su2"
axes = "x_aft_y_up"
extrude_2d_thickness = 0.1
markers = { airfoil = "slip_wall", farfield = "farfield" }

)toml" + rest);
}

inline std::filesystem::path write_eight_case_campaign(const ScratchDir& dir,
                                                       const std::string& resources) {
  // A mesh whose header is fine (so the campaign can plan it) but whose body is truncated: the
  // solver refuses it, so every case of that configuration fails at run time.
  dir.write("broken.su2", "NDIME= 2\nNELEM= 1\n5 0 1 2 0\nNPOIN= 3\n0.0 0.0\n");
  return write_naca0012_campaign(dir, "eight.toml", "eight cases", "eight.db",
                                 R"toml([[configurations]]
name = "good"

[[configurations]]
name = "broken 'one' $(x)"
mesh_file = "broken.su2"

[[sweeps]]
kind = "static"
mach = 0.5
alpha_deg = [0.0, 1.0, 2.0, 3.0]

[solver]
max_iterations = 30
residual_drop_orders = 2.0

[resources]
max_cases_per_task = 2
)toml" + resources);
}

struct Loaded {
  CampaignSpec spec;
  CampaignPlan plan;
};
inline Loaded load(const std::filesystem::path& file) {
  CampaignSpec spec = read_campaign_file(file);
  CampaignPlan plan = expand_campaign(spec);
  return {std::move(spec), std::move(plan)};
}

}  // namespace vft::campaigns::testing
