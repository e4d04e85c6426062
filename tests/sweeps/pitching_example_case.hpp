// The NACA 0012 pitching example (examples/solver/naca0012_pitching_m020.toml: M 0.2, 0.5 deg about
// the quarter chord, k 0.1, BDF2 with 24 steps per period) on an O-grid the test writes into
// `dir` (tests/solver/naca_ogrid.hpp), with its outputs there and no field files: the case the
// sweeps tests change to what they check.
#pragma once

#include <filesystem>

#include "solver/case/case_file.hpp"
#include "tests/solver/naca_ogrid.hpp"

namespace vft::testing {

inline solver::SolverCase pitching_example_on(const std::filesystem::path& dir,
                                              const NacaOgrid& grid) {
  auto c = solver::read_case_file(std::filesystem::path(VFT_SOURCE_DIR) /
                                  "examples/solver/naca0012_pitching_m020.toml");
  std::filesystem::create_directories(dir);
  write_naca_ogrid(dir / "naca0012.su2", grid);
  c.mesh_file = dir / "naca0012.su2";
  c.output.directory = dir;
  c.output.hdf5_fields = false;
  c.output.surface_vtu = false;
  return c;
}

}  // namespace vft::testing
