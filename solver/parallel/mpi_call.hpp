#pragma once
// One MPI call's status turned into an exception naming who called it: the solver's parallel
// parts use MPI's default error handler replaced by these checks (so a failure unwinds and the
// driver reports it), all in the same words.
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

}  // namespace vft::solver
