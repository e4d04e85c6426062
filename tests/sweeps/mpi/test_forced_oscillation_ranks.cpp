// Verification: a moving-mesh (pitching) dual-time run does not depend on the number of ranks.
// Eight BDF steps of a NACA 0012 pitching at M 0.5 on a small O-grid (32 x 8 quadrilaterals,
// written by the test) run distributed over MPI_COMM_WORLD and, on each rank, alone on
// MPI_COMM_SELF; the CL and Cm histories agree.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "solver/case/case_file.hpp"
#include "sweeps/forced_oscillation.hpp"

namespace vft::sweeps {
namespace {

// An O-grid of the NACA 0012 (the generator of examples/solver/naca0012_pitching_mesh.py at a
// small size): n points around (cosine-clustered in x), `layers` geometric layers out to a
// circle `radius` chords from mid-chord; counter-clockwise quadrilaterals.
void write_ogrid(const std::filesystem::path& path, int n, int layers, double radius, double d1) {
  const auto thickness = [](double x) {
    return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                  0.1036 * x * x * x * x);
  };
  double lo = 1.0 + 1e-9, hi = 2.0;  // growth g with d1 (g^layers - 1) / (g - 1) = radius
  for (int k = 0; k < 200; ++k) {
    const double g = 0.5 * (lo + hi);
    if ((std::pow(g, layers) - 1.0) / (g - 1.0) < radius / d1) {
      lo = g;
    } else {
      hi = g;
    }
  }
  const double g = 0.5 * (lo + hi);
  const auto id = [n](int i, int j) { return j * n + (i % n); };
  std::ofstream out(path);
  out.precision(17);
  out << "NDIME= 2\nNELEM= " << n * layers << "\n";
  for (int j = 0; j < layers; ++j) {
    for (int i = 0; i < n; ++i) {
      out << "9 " << id(i, j + 1) << " " << id(i + 1, j + 1) << " " << id(i + 1, j) << " "
          << id(i, j) << " " << j * n + i << "\n";
    }
  }
  out << "NPOIN= " << n * (layers + 1) << "\n";
  for (int j = 0; j <= layers; ++j) {
    const double s = j == layers ? 1.0 : d1 * (std::pow(g, j) - 1.0) / (g - 1.0) / radius;
    for (int i = 0; i < n; ++i) {
      const double th = 2.0 * std::numbers::pi * i / n;
      const double x = 0.5 * (1.0 + std::cos(th));
      const double y = (i == 0 || 2 * i == n) ? 0.0 : std::copysign(thickness(x), std::sin(th));
      out << x + s * (0.5 + radius * std::cos(th) - x) << " " << y + s * (radius * std::sin(th) - y)
          << " " << id(i, j) << "\n";
    }
  }
  out << "NMARK= 2\n";
  for (const auto& [tag, j] : {std::pair{"airfoil", 0}, std::pair{"farfield", layers}}) {
    out << "MARKER_TAG= " << tag << "\nMARKER_ELEMS= " << n << "\n";
    for (int i = 0; i < n; ++i) out << "3 " << id(i, j) << " " << id(i + 1, j) << "\n";
  }
}

std::filesystem::path write_case(const std::filesystem::path& dir, const std::string& name) {
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".toml");
  const auto mesh = dir / (name + ".su2");
  write_ogrid(mesh, 32, 8, 8.0, 0.03);
  std::ofstream out(path);
  out << "[mesh]\nfile = \"" << mesh.string() << "\"\n"
      << "axes = \"x_aft_y_up\"\n"
      << "[flow]\nmach = 0.5\nalpha_deg = 1.0\n"
      << "[reference]\nmoment_reference_m = [0.25, 0.0, 0.0]\n"
      << "[boundaries]\nairfoil = \"slip_wall\"\nfarfield = \"farfield\"\n"
      << "[numerics]\nlimiter = \"none\"\ncfl_start = 10.0\ncfl_max = 1e4\n"
      << "first_order_iterations = 10\nlinear_tolerance = 0.01\nlinear_max_iterations = 60\n"
      << "[convergence]\nmax_iterations = 1500\nresidual_drop_orders = 8.0\n"
      << "[unsteady]\nsteps_per_period = 8\nmax_inner_iterations = 250\ninner_drop_orders = 6.0\n"
      << "[motion]\nkind = \"pitch\"\namplitude_deg = 2.0\nreduced_frequency = 0.2\n"
      << "min_cycles = 1\nmax_cycles = 1\n"
      << "[output]\ndirectory = \"" << (dir / (name + "-out")).string() << "\"\n";
  return path;
}

// The SU2 regression mesh (5,233 nodes) took over 400 s at 2 ranks on the shared machine; this
// grid (288 nodes) runs in 10 s (np1) and 25 s (np2, loaded machine). The test was disabled for CL
// differences of 2.5e-6 to 5e-6 at np2: its inner iterations, then limited to 60, stopped after
// only 2.6 to 3.1 of the 7 orders asked for (the defect-correction rate of the first-order
// Jacobian, docs/solver.md), and at that level the block-Jacobi ILU(0) iteration paths of the
// two partitions differ. With 250 inner iterations (6.2 to 7.0 orders reached, measured
// 2026-12-21) and a steady start of up to 1,500 iterations the histories agree to 1e-6: the
// moving-mesh code (grid fluxes, moved normals and moments, ALE boundary fluxes, loads about the
// moving reference) does not depend on the partition.
TEST(ForcedOscillationRanks, MovingMeshHistoriesAgree) {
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
    // Each step's inner iterations converge 6 orders, so the partition's effect (block-Jacobi
    // ILU(0) changes the iteration path, not the converged state) is left at the inner tolerance:
    // about 1e-6 of the per-step change of CL (0.04), far below 1e-6.
    EXPECT_TRUE(distributed.history[k].inner_converged)
        << "step " << k + 1 << ": " << distributed.history[k].inner_iterations << " iterations, "
        << distributed.history[k].inner_drop_orders << " orders";
    EXPECT_TRUE(alone.history[k].inner_converged) << "step " << k + 1;
    EXPECT_NEAR(distributed.history[k].CL, alone.history[k].CL, 1e-6)
        << "step " << k + 1 << ": inner " << distributed.history[k].inner_iterations << " ("
        << distributed.history[k].inner_drop_orders << " orders) distributed, "
        << alone.history[k].inner_iterations << " (" << alone.history[k].inner_drop_orders
        << ") alone; steady start " << distributed.steady_iterations << ", "
        << alone.steady_iterations;
    EXPECT_NEAR(distributed.history[k].Cm, alone.history[k].Cm, 1e-6) << "step " << k + 1;
    cl_range = std::max(cl_range, std::abs(distributed.history[k].CL - distributed.history[0].CL));
  }
  EXPECT_GT(cl_range, 0.05);  // the airfoil did pitch by +-2 degrees
}

}  // namespace
}  // namespace vft::sweeps
