#pragma once
// What the steady solver needs from the parallel layer: the communicator for reductions and a
// halo exchange of node-major arrays. On one rank without halo nodes the exchange is a no-op, so
// serial tests and parallel runs go through the same code.
#include <mpi.h>

#include <functional>
#include <span>

namespace vft::solver {

struct ParallelContext {
  MPI_Comm comm = MPI_COMM_SELF;
  // Fills the halo nodes of a node-major array of `width` values per node.
  std::function<void(std::span<double> values, int width)> exchange;

  [[nodiscard]] double sum(double local) const {
    double global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
    return global;
  }
  [[nodiscard]] double max(double local) const {
    double global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
    return global;
  }
  [[nodiscard]] long long sum(long long local) const {
    long long global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm);
    return global;
  }
  [[nodiscard]] int rank() const {
    int r = 0;
    MPI_Comm_rank(comm, &r);
    return r;
  }
  void exchange_halo(std::span<double> values, int width) const {
    if (exchange) exchange(values, width);
  }
  // Runs fn on every rank; true on every rank when fn threw an E on any (collective). For a
  // failure that is one rank's own, such as a singular pivot of its block of the ILU(0): that
  // rank throwing alone would leave the others waiting in their next collective for ever.
  template <class E, class F>
  [[nodiscard]] bool any_rank_throws(F&& fn) const {
    bool threw = false;
    try {
      fn();
    } catch (const E&) {
      threw = true;
    }
    return max(threw ? 1.0 : 0.0) > 0;
  }
};

}  // namespace vft::solver
