#pragma once
// One steady CFD case from its case file to its outputs, on every rank of a communicator: the
// root reads and checks the mesh, partitions and distributes it; each rank builds its dual mesh
// and halo exchange; the implicit solver runs with a progress line; the loads are integrated and
// the outputs (history CSV, surface/volume VTU, HDF5 fields, checkpoint) written by the root.
// Errors are agreed on by all ranks: a bad mesh or case on the root is thrown on every rank, so
// no rank is left waiting in a collective.
#include <mpi.h>

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "solver/case/case_file.hpp"
#include "solver/mesh/mesh.hpp"
#include "solver/parallel/distribute.hpp"
#include "solver/parallel/halo_exchange.hpp"
#include "solver/steady/flow_setup.hpp"
#include "solver/steady/steady_solver.hpp"
#include "solver/steady/surface_loads.hpp"

namespace vft::solver {

// A case read, partitioned and set up on every rank of a communicator, ready for a solver: what
// run_solver_case and the unsteady drivers (sweeps/forced_oscillation.hpp) share. Not movable
// (the parallel context refers to the halo exchange).
struct PreparedCase {
  SolverCase solver_case;  // with the symmetry planes of an extruded 2-D mesh added
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0;
  int ranks = 1;
  Mesh global;  // the root's whole mesh (empty elsewhere)
  LocalMesh local;
  DualMesh dual;
  std::unique_ptr<HaloExchange> halo;
  ParallelContext parallel;
  Gas gas;
  Primitive freestream;
  std::vector<std::string> markers;
  std::vector<bool> is_wall;
  std::vector<BoundarySetup> setups;
  std::int64_t node_count = 0;
  std::int64_t cell_count = 0;

  PreparedCase() = default;
  PreparedCase(const PreparedCase&) = delete;
  PreparedCase& operator=(const PreparedCase&) = delete;

  // The loads of a state (5 per local node, halo current) about a moment reference point in
  // mesh coordinates, summed over all ranks.
  [[nodiscard]] std::vector<MeshLoads> loads(std::span<const double> u,
                                             const Eigen::Vector3d& reference_point) const;
};

// Collective; errors are agreed on by all ranks (see run_solver_case). `progress`: rank 0 prints
// the mesh line there.
std::unique_ptr<PreparedCase> prepare_case(const SolverCase& solver_case, MPI_Comm comm,
                                           std::ostream* progress);

struct CaseRunResult {
  SteadyResult steady;
  LoadsSummary loads;
  std::int64_t node_count = 0;
  std::int64_t cell_count = 0;
  int ranks = 1;
  double wall_s = 0;
  double peak_memory_mb = 0;                   // of the root's process (VmHWM)
  std::vector<std::filesystem::path> outputs;  // files written
};

// `progress`: where rank 0 prints the progress line (nullptr: silent).
CaseRunResult run_solver_case(const SolverCase& solver_case, MPI_Comm comm, std::ostream* progress);

}  // namespace vft::solver
