#pragma once
// The edge-based finite-volume discretization of the steady Euler equations on the median dual:
// the residual R(U) (net flux out of each owned control volume, minus an optional source), the
// local spectral radii for the time steps, and the first-order approximate Jacobian dR/dU for
// the implicit operator. Second order: MUSCL reconstruction of the primitive variables with
// weighted least-squares gradients and the Venkatakrishnan limiter; the limiter may be frozen
// (kept from the last evaluation) so that limiter chatter cannot stall convergence.
#include <functional>
#include <span>
#include <vector>

#include "solver/dual/dual_mesh.hpp"
#include "solver/linalg/block_sparse_matrix.hpp"
#include "solver/physics/flux.hpp"
#include "solver/physics/gradients.hpp"
#include "solver/steady/flow_setup.hpp"
#include "solver/steady/parallel_context.hpp"

namespace vft::solver {

// A moving mesh (ALE): the grid flux (m^3/s, the integral of the grid velocity's normal
// component) of each edge's dual face, from i to j, and of each boundary entry of each marker,
// in the order of DualMesh::boundaries[m].nodes. solver/motion/rigid_motion.hpp computes them.
struct GridFluxes {
  std::vector<double> edges;
  std::vector<std::vector<double>> boundaries;
};

// Control surfaces deflected by transpiration (solver/steady/control_surfaces.hpp fills it): per
// marker, either empty (an ordinary boundary) or one entry per entry of DualBoundary::nodes: the
// unit wall normal the flow sees and the surface velocity (m/s) of the deflection rate. Only
// slip_wall markers use it (physics/boundary.hpp, transpiration_wall_flux).
struct WallTranspiration {
  std::vector<std::vector<Vector3>> normals;
  std::vector<std::vector<Vector3>> velocities;
};

struct DiscretizationOptions {
  FluxScheme flux = FluxScheme::roe;
  double entropy_fix = default_entropy_fix;
  bool limiter = true;
  double venkatakrishnan_k = 5.0;
};

class EulerResidual {
 public:
  EulerResidual(const DualMesh& mesh, const Gas& gas, std::vector<BoundarySetup> boundaries,
                const DiscretizationOptions& options, const ParallelContext& parallel);

  // A volume source s(x) (per unit volume) subtracted from the residual: manufactured solutions.
  void set_source(std::function<State(const Point&)> source);

  // R = net flux out of each owned control volume (5 * owned values). u: 5 * node_count values
  // with the halo current. second_order: MUSCL reconstruction; update_limiter false keeps the
  // limiter of the last second-order evaluation (frozen).
  void residual(std::span<const double> u, std::span<double> r, bool second_order,
                bool update_limiter = true);

  // A moving mesh: the residual, spectral radii and Jacobian use these grid fluxes (the caller
  // keeps them current; nullptr: a fixed mesh, the steady code path unchanged).
  void set_grid_fluxes(const GridFluxes* grid) noexcept { grid_ = grid; }
  // Transpiration on wall markers (nullptr: none, the steady code path unchanged); the caller
  // keeps it alive and current.
  void set_transpiration(const WallTranspiration* transpiration) noexcept {
    transpiration_ = transpiration;
  }
  // The mesh's coordinates changed (a moved mesh): the least-squares gradient coefficients are
  // rebuilt from them.
  void update_geometry();

  // Sum over each owned node's faces of the spectral radius (|u.n| + c|n|): V/dt = lambda / CFL.
  void spectral_radii(std::span<const double> u, std::span<double> lambda) const;

  // A = diag(lambda / cfl) + dR/dU (first order, approximate; see flux_jacobians).
  void assemble_jacobian(std::span<const double> u, std::span<const double> lambda, double cfl,
                         BlockSparseMatrix& a) const;

  // Mass flow (kg/s) out through a marker, summed over all ranks.
  [[nodiscard]] double mass_flow(std::size_t marker, std::span<const double> u) const;

  std::vector<BoundarySetup>& boundaries() noexcept { return boundaries_; }
  [[nodiscard]] const DualMesh& mesh() const noexcept { return mesh_; }
  [[nodiscard]] const Gas& gas() const noexcept { return gas_; }
  // Limiter values of the last second-order evaluation (5 per local node).
  [[nodiscard]] std::span<const double> limiter() const noexcept { return phi_; }
  void set_limiter(std::span<const double> phi);

 private:
  [[nodiscard]] bool transpired(std::size_t marker) const noexcept;
  void compute_primitives(std::span<const double> u);
  void compute_gradients_and_limiter(bool update_limiter);

  const DualMesh& mesh_;
  Gas gas_;
  std::vector<BoundarySetup> boundaries_;
  DiscretizationOptions options_;
  ParallelContext parallel_;
  LeastSquaresGradients gradients_op_;
  std::function<State(const Point&)> source_;
  const GridFluxes* grid_ = nullptr;
  const WallTranspiration* transpiration_ = nullptr;
  std::vector<double> primitive_;  // 5 per local node: rho, u, v, w, p
  std::vector<double> gradient_;   // 15 per local node
  std::vector<double> phi_;        // 5 per local node
  bool have_limiter_ = false;
};

}  // namespace vft::solver
