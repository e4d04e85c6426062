#pragma once
// One MPI call's status turned into an exception naming who called it, in the same words for
// every part of the solver, and the small MPI queries several parts make.
#include <fmt/format.h>
#include <mpi.h>

#include <stdexcept>
#include <string_view>

namespace vft::solver {

// Throws std::runtime_error "<who>: <call> failed (MPI error <status>)" unless MPI_SUCCESS.
inline void check_mpi_call(int status, std::string_view who, const char* call) {
  if (status != MPI_SUCCESS) {
    throw std::runtime_error(fmt::format("{}: {} failed (MPI error {})", who, call, status));
  }
}

// This process's rank in `comm`.
inline int comm_rank(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

}  // namespace vft::solver
