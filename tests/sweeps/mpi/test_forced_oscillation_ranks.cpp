// Verification: a moving-mesh (pitching) dual-time run does not depend on the number of ranks.
// Eight BDF steps of a NACA 0012 pitching at M 0.5 run distributed over MPI_COMM_WORLD and, on
// each rank, alone on MPI_COMM_SELF; the CL and Cm histories agree.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "solver/case/case_file.hpp"
#include "sweeps/forced_oscillation.hpp"

namespace vft::sweeps {
namespace {

std::filesystem::path write_case(const std::filesystem::path& dir, const std::string& name) {
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".toml");
  std::ofstream out(path);
  out << "[mesh]\nfile = \"" << VFT_SOURCE_DIR << "/data/meshes/naca0012/mesh_NACA0012_inv.su2\"\n"
      << "axes = \"x_aft_y_up\"\n"
      << "[flow]\nmach = 0.5\nalpha_deg = 1.0\n"
      << "[reference]\nmoment_reference_m = [0.25, 0.0, 0.0]\n"
      << "[boundaries]\nairfoil = \"slip_wall\"\nfarfield = \"farfield\"\n"
      << "[numerics]\nlimiter = \"none\"\ncfl_start = 10.0\ncfl_max = 1e4\n"
      << "first_order_iterations = 10\nlinear_tolerance = 0.01\nlinear_max_iterations = 60\n"
      << "[convergence]\nmax_iterations = 400\nresidual_drop_orders = 8.0\n"
      << "[unsteady]\nsteps_per_period = 8\nmax_inner_iterations = 60\ninner_drop_orders = 7.0\n"
      << "[motion]\nkind = \"pitch\"\namplitude_deg = 2.0\nreduced_frequency = 0.2\n"
      << "min_cycles = 1\nmax_cycles = 1\n"
      << "[output]\ndirectory = \"" << (dir / (name + "-out")).string() << "\"\n";
  return path;
}

// Disabled: not yet run to completion (at 2 ranks on the machine shared with three builds it
// passed 400 s without finishing: two steady starts of 400 iterations and 2 x 8 steps of up to
// 60 inner iterations). Cheaper settings (fewer steady iterations, a warm start) are next.
TEST(ForcedOscillationRanks, DISABLED_MovingMeshHistoriesAgree) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const auto dir = std::filesystem::path(VFT_BINARY_DIR) / "test-output" / "oscillation-ranks" /
                   ("np" + std::to_string(size));
  if (rank == 0) write_case(dir, "parallel");
  MPI_Barrier(MPI_COMM_WORLD);
  const auto distributed = run_forced_oscillation(solver::read_case_file(dir / "parallel.toml"),
                                                  MPI_COMM_WORLD, nullptr);
  const auto alone = run_forced_oscillation(
      solver::read_case_file(write_case(dir, "serial-rank" + std::to_string(rank))), MPI_COMM_SELF,
      nullptr);
  ASSERT_EQ(distributed.history.size(), 8u);
  ASSERT_EQ(alone.history.size(), 8u);
  double cl_range = 0;
  for (std::size_t k = 0; k < 8; ++k) {
    // Each step's inner iterations converge 7 orders (or 60 iterations), so the partition's
    // effect (block-Jacobi ILU(0) changes the iteration path, not the converged state) is left at
    // the inner tolerance: about 1e-7 of the per-step change of CL, far below 1e-6.
    EXPECT_NEAR(distributed.history[k].CL, alone.history[k].CL, 1e-6) << "step " << k + 1;
    EXPECT_NEAR(distributed.history[k].Cm, alone.history[k].Cm, 1e-6) << "step " << k + 1;
    cl_range = std::max(cl_range, std::abs(distributed.history[k].CL - distributed.history[0].CL));
  }
  EXPECT_GT(cl_range, 0.05);  // the airfoil did pitch by +-2 degrees
}

}  // namespace
}  // namespace vft::sweeps
