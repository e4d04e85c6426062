// Verification of checkpoint/restart: a run stopped at iteration 40 and restarted from its
// checkpoint reaches, at iteration 80, the same state as a run that went to 80 without a stop.
// The case is the transonic NACA 0012 with the Venkatakrishnan limiter frozen at iteration 30,
// so the restart has to bring back the state, the iteration count, the CFL of the switched
// evolution relaxation, the reference residual and the frozen limiter values: leave any one out
// and the two runs part. Both runs use all ranks of MPI_COMM_WORLD (same partition).
#include <gtest/gtest.h>
#include <mpi.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "solver/case/case_file.hpp"
#include "solver/steady/run_case.hpp"

namespace vft::solver {
namespace {

namespace fs = std::filesystem;

fs::path write_restart_case(const fs::path& dir, const std::string& name, int max_iterations,
                            const std::string& restart_from) {
  const auto path = dir / (name + ".toml");
  std::ofstream out(path);
  out << "[mesh]\nfile = \"" << VFT_SOURCE_DIR << "/data/meshes/naca0012/mesh_NACA0012_inv.su2\"\n"
      << "axes = \"x_aft_y_up\"\n"
      << "[flow]\nmach = 0.8\nalpha_deg = 1.25\n"
      << "[reference]\nmoment_reference_m = [0.25, 0.0, 0.0]\n"
      << "[boundaries]\nairfoil = \"slip_wall\"\nfarfield = \"farfield\"\n"
      << "[numerics]\nlimiter = \"venkatakrishnan\"\ncfl_start = 5.0\ncfl_max = 200.0\n"
      << "first_order_iterations = 10\nfreeze_limiter_after = 20\n"
      << "[convergence]\nmax_iterations = " << max_iterations
      << "\nresidual_drop_orders = 14.0\n"  // never reached: both runs stop at max_iterations
      << "[output]\ndirectory = \"" << (dir / (name + "-out")).string() << "\"\n"
      << "surface_vtu = false\nhdf5_fields = false\n";
  if (!restart_from.empty()) out << "restart_from = \"" << restart_from << "\"\n";
  return path;
}

TEST(RestartEquality, RestartedRunEqualsUninterruptedRun) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const fs::path dir =
      fs::path(VFT_BINARY_DIR) / "test-output" / "restart-equality" / ("np" + std::to_string(size));
  if (rank == 0) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_restart_case(dir, "straight", 80, "");
    write_restart_case(dir, "first-half", 40, "");
    write_restart_case(dir, "second-half", 80, (dir / "first-half-out" / "checkpoint.h5").string());
  }
  MPI_Barrier(MPI_COMM_WORLD);

  const auto straight =
      run_solver_case(read_case_file(dir / "straight.toml"), MPI_COMM_WORLD, nullptr);
  const auto first =
      run_solver_case(read_case_file(dir / "first-half.toml"), MPI_COMM_WORLD, nullptr);
  const auto second =
      run_solver_case(read_case_file(dir / "second-half.toml"), MPI_COMM_WORLD, nullptr);

  ASSERT_EQ(straight.steady.reason, StopReason::max_iterations);
  ASSERT_EQ(first.steady.iterations, 40);
  ASSERT_EQ(second.steady.iterations, 80);
  ASSERT_EQ(second.steady.history.size(), 40u);  // only the iterations after the restart
  ASSERT_EQ(straight.steady.history.size(), 80u);

  // Iteration by iteration, the restarted run repeats the uninterrupted one: same operations on
  // the same numbers in the same order, so equal to round-off (1e-12 relative allows for
  // nothing but the last bits; a missing piece of state shows at 1e-3 or more within a few
  // iterations, seen when the CFL was not restored).
  for (std::size_t k = 0; k < 40; ++k) {
    const auto& a = straight.steady.history[40 + k];
    const auto& b = second.steady.history[k];
    ASSERT_EQ(a.iteration, b.iteration);
    EXPECT_NEAR(a.cfl, b.cfl, 1e-12 * a.cfl) << "iteration " << a.iteration;
    for (std::size_t e = 0; e < 5; ++e) {
      EXPECT_NEAR(a.residual_rms[e], b.residual_rms[e], 1e-12 * a.residual_rms[e])
          << "iteration " << a.iteration << " equation " << e;
    }
  }
  EXPECT_NEAR(second.loads.total.wind.CL, straight.loads.total.wind.CL, 1e-12);
  EXPECT_NEAR(second.loads.total.wind.CD, straight.loads.total.wind.CD, 1e-12);
  EXPECT_NEAR(second.loads.total.body.Cm, straight.loads.total.body.Cm, 1e-12);
  // A transonic lifting solution on its way, not a trivial state.
  EXPECT_GT(straight.loads.total.wind.CL, 0.1);
}

}  // namespace
}  // namespace vft::solver
