// The example fighter's coarse meshes for the tests that fly the examples: `vft mesh` is
// deterministic (the same input hash, the same nodes), so each configuration is meshed once per
// build tree, into build/test-scratch/fighter-meshes, under a lock (tests run side by side), and
// a test's scratch folder links the files where its example expects them. Half a minute to a
// minute each, saved for every later test that needs the same mesh.
#pragma once

#include <string>

namespace vft::testing {

// A shell command line that makes (once) and links the coarse mesh of `mesh_args` (the `vft mesh`
// options after the aircraft file, e.g. "--config ferry --deflection htail=-2") as `link_su2`,
// relative to the directory the command runs in; the .msh beside it is linked too.
inline std::string fighter_mesh_command(const std::string& vft, const std::string& source_dir,
                                        const std::string& binary_dir, const std::string& stem,
                                        const std::string& mesh_args, const std::string& link_su2) {
  const std::string cache = binary_dir + "/test-scratch/fighter-meshes";
  const std::string cached = cache + "/" + stem;
  const std::string link_stem = link_su2.substr(0, link_su2.size() - 4);  // without ".su2"
  return "mkdir -p '" + cache + "' \"$(dirname '" + link_su2 + "')\" && flock '" + cache +
         "/lock' sh -c \"[ -s '" + cached + ".su2' ] || '" + vft + "' mesh '" + source_dir +
         "/examples/aircraft/generic_fighter.toml' " + mesh_args +
         " --level coarse --no-picture -o '" + cached + ".msh' >/dev/null\" && ln -sf '" + cached +
         ".su2' '" + link_su2 + "' && ln -sf '" + cached + ".msh' '" + link_stem + ".msh'";
}

}  // namespace vft::testing
