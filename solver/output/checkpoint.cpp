#include "solver/output/checkpoint.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "solver/output/gather.hpp"
#include "solver/output/hdf5_file.hpp"
#include "solver/parallel/mpi_call.hpp"

namespace vft::solver {
namespace {

// Runs fn on the root; every rank throws if it failed there (no rank is left waiting).
template <class F>
void on_root(MPI_Comm comm, F&& fn) {
  std::string message;
  if (comm_rank(comm) == 0) {
    try {
      fn();
    } catch (const std::exception& e) {
      message = e.what();
    }
  }
  int length = static_cast<int>(message.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, 0, comm);
  if (length > 0) throw std::runtime_error(message);
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const DualMesh& mesh,
                      std::int64_t global_node_count, std::span<const double> state,
                      std::span<const double> limiter, const SolverProgress& progress,
                      MPI_Comm comm) {
  const auto u = gather_owned(mesh, state, 5, global_node_count, comm);
  const auto phi = gather_owned(mesh, limiter, 5, global_node_count, comm);
  on_root(comm, [&] {
    auto tmp = path;
    tmp += ".tmp";
    {
      Hdf5Writer h5(tmp);
      h5.create_group("/checkpoint");
      const auto n = static_cast<std::size_t>(global_node_count);
      h5.write("/checkpoint/state", u, n, 5, "SI conservative: kg/m^3, kg/(m^2 s) x3, J/m^3");
      h5.write("/checkpoint/limiter", phi, n, 5, "1");
      h5.attribute("/checkpoint", "iteration", static_cast<std::int64_t>(progress.iteration));
      h5.attribute("/checkpoint", "cfl", progress.cfl);
      h5.attribute("/checkpoint", "reference_residual", progress.reference_residual);
      h5.attribute("/checkpoint", "limiter_frozen",
                   static_cast<std::int64_t>(progress.limiter_frozen ? 1 : 0));
      h5.attribute("/checkpoint", "node_count", global_node_count);
      h5.close();
    }
    std::filesystem::rename(tmp, path);
  });
}

SolverProgress read_checkpoint(const std::filesystem::path& path, const DualMesh& mesh,
                               std::int64_t global_node_count, std::span<double> state,
                               std::span<double> limiter, MPI_Comm comm) {
  std::vector<double> u, phi;
  std::array<double, 4> p{};
  on_root(comm, [&] {
    Hdf5Reader h5(path);
    const auto nodes = h5.attribute_integer("/checkpoint", "node_count");
    if (nodes != global_node_count) {
      throw std::runtime_error(
          fmt::format("{}: the checkpoint is of a mesh with {} nodes, the case's "
                      "mesh has {}",
                      path.string(), nodes, global_node_count));
    }
    std::size_t rows = 0, cols = 0;
    u = h5.read("/checkpoint/state", rows, cols);
    phi = h5.read("/checkpoint/limiter", rows, cols);
    p = {static_cast<double>(h5.attribute_integer("/checkpoint", "iteration")),
         h5.attribute_double("/checkpoint", "cfl"),
         h5.attribute_double("/checkpoint", "reference_residual"),
         static_cast<double>(h5.attribute_integer("/checkpoint", "limiter_frozen"))};
  });
  scatter_owned(mesh, u, 5, state, comm);
  scatter_owned(mesh, phi, 5, limiter, comm);
  MPI_Bcast(p.data(), 4, MPI_DOUBLE, 0, comm);
  SolverProgress progress;
  progress.iteration = static_cast<int>(p[0]);
  progress.cfl = p[1];
  progress.reference_residual = p[2];
  progress.limiter_frozen = p[3] != 0.0;
  return progress;
}

}  // namespace vft::solver
