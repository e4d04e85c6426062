#include "solver/steady/euler_residual.hpp"

#include <algorithm>
#include <cmath>

#include "solver/physics/boundary.hpp"
#include "solver/physics/gas.hpp"
#include "solver/physics/limiter.hpp"

namespace vft::solver {
namespace {

constexpr int kWidth = state_width;

State load_state(std::span<const double> u, LocalIndex n) {
  const auto* p = u.data() + static_cast<std::size_t>(n) * kWidth;
  return {p[0], p[1], p[2], p[3], p[4]};
}

void add_to(std::span<double> r, LocalIndex n, const State& f, double sign) {
  auto* p = r.data() + static_cast<std::size_t>(n) * kWidth;
  for (int k = 0; k < kWidth; ++k) p[k] += sign * f[static_cast<std::size_t>(k)];
}

// MUSCL: the primitive state at the edge midpoint seen from node `n`, moving by `half_step`
// (half the edge vector, signed) with the limited gradient.
Primitive reconstruct(const double* w, const double* grad, const double* phi,
                      const std::array<double, 3>& half_step) {
  std::array<double, 5> v{};
  for (int k = 0; k < kWidth; ++k) {
    const double* g = grad + k * 3;
    const double delta = g[0] * half_step[0] + g[1] * half_step[1] + g[2] * half_step[2];
    v[static_cast<std::size_t>(k)] = w[k] + phi[k] * delta;
  }
  return primitive_from_array(v.data());
}

}  // namespace

EulerResidual::EulerResidual(const DualMesh& mesh, const Gas& gas,
                             std::vector<BoundarySetup> boundaries,
                             const DiscretizationOptions& options, const ParallelContext& parallel)
    : mesh_(mesh),
      gas_(gas),
      boundaries_(std::move(boundaries)),
      options_(options),
      parallel_(parallel),
      gradients_op_(mesh) {
  const auto n = static_cast<std::size_t>(mesh.node_count());
  primitive_.assign(n * kWidth, 0.0);
  gradient_.assign(n * kWidth * 3, 0.0);
  phi_.assign(n * kWidth, 1.0);
}

void EulerResidual::set_source(std::function<State(const Point&)> source) {
  source_ = std::move(source);
}

bool EulerResidual::transpired(std::size_t marker) const noexcept {
  return transpiration_ != nullptr && marker < transpiration_->normals.size() &&
         !transpiration_->normals[marker].empty() &&
         boundaries_[marker].kind == BoundaryKind::slip_wall;
}

void EulerResidual::update_geometry() { gradients_op_ = LeastSquaresGradients(mesh_); }

void EulerResidual::set_limiter(std::span<const double> phi) {
  std::copy(phi.begin(), phi.end(), phi_.begin());
  have_limiter_ = true;
}

void EulerResidual::compute_primitives(std::span<const double> u) {
  const auto n = mesh_.node_count();
  for (LocalIndex i = 0; i < n; ++i) {
    const auto w = as_array(to_primitive(load_state(u, i), gas_));
    std::copy(w.begin(), w.end(), primitive_.begin() + static_cast<std::ptrdiff_t>(i) * kWidth);
  }
}

void EulerResidual::compute_gradients_and_limiter(bool update_limiter) {
  const auto owned = static_cast<std::size_t>(mesh_.owned_count);
  gradients_op_.compute(mesh_, primitive_, kWidth,
                        std::span<double>(gradient_).first(owned * kWidth * 3));
  parallel_.exchange_halo(gradient_, kWidth * 3);
  if (!options_.limiter) return;  // phi_ stays 1: unlimited reconstruction
  if (update_limiter || !have_limiter_) {
    venkatakrishnan_limiter(
        mesh_, primitive_, kWidth, std::span<const double>(gradient_).first(owned * kWidth * 3),
        options_.venkatakrishnan_k, std::span<double>(phi_).first(owned * kWidth));
    parallel_.exchange_halo(phi_, kWidth);
    have_limiter_ = true;
  }
}

void EulerResidual::residual(std::span<const double> u, std::span<double> r, bool second_order,
                             bool update_limiter) {
  const LocalIndex owned = mesh_.owned_count;
  std::fill(r.begin(), r.end(), 0.0);
  compute_primitives(u);
  if (second_order) compute_gradients_and_limiter(update_limiter);

  const double* w = primitive_.data();
  const double* grad = gradient_.data();
  const double* phi = phi_.data();
  for (std::size_t e = 0; e < mesh_.edges.size(); ++e) {
    const auto [i, j] = mesh_.edges[e];
    const auto& normal = mesh_.edge_normals[e];
    Primitive left = primitive_from_array(w + static_cast<std::size_t>(i) * kWidth);
    Primitive right = primitive_from_array(w + static_cast<std::size_t>(j) * kWidth);
    if (second_order) {
      const auto& xi = mesh_.coordinates[static_cast<std::size_t>(i)];
      const auto& xj = mesh_.coordinates[static_cast<std::size_t>(j)];
      const std::array<double, 3> half{0.5 * (xj[0] - xi[0]), 0.5 * (xj[1] - xi[1]),
                                       0.5 * (xj[2] - xi[2])};
      const std::array<double, 3> minus_half{-half[0], -half[1], -half[2]};
      const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
      const Primitive l2 =
          reconstruct(w + si * kWidth, grad + si * kWidth * 3, phi + si * kWidth, half);
      const Primitive r2 =
          reconstruct(w + sj * kWidth, grad + sj * kWidth * 3, phi + sj * kWidth, minus_half);
      // Positivity fallback: a reconstruction that makes rho or p non-positive is dropped to
      // first order on this edge (both sides, to keep the flux symmetric).
      if (is_physical(l2) && is_physical(r2)) {
        left = l2;
        right = r2;
      }
    }
    const State f =
        grid_ ? numerical_flux_ale(options_.flux, left, right, normal, grid_->edges[e], gas_,
                                   options_.entropy_fix)
              : numerical_flux(options_.flux, left, right, normal, gas_, options_.entropy_fix);
    if (i < owned) add_to(r, i, f, 1.0);
    if (j < owned) add_to(r, j, f, -1.0);
  }

  for (std::size_t b = 0; b < mesh_.boundaries.size(); ++b) {
    const auto& boundary = mesh_.boundaries[b];
    const auto& setup = boundaries_[b];
    for (std::size_t k = 0; k < boundary.nodes.size(); ++k) {
      const LocalIndex i = boundary.nodes[k];
      if (transpired(b)) {
        add_to(r, i,
               transpiration_wall_flux(
                   load_state(u, i), boundary.normals[k], grid_ ? grid_->boundaries[b][k] : 0.0,
                   transpiration_->normals[b][k], transpiration_->velocities[b][k], gas_),
               1.0);
        continue;
      }
      const State f = grid_ ? boundary_flux_ale(setup.kind, setup.data, load_state(u, i),
                                                boundary.normals[k], grid_->boundaries[b][k], gas_)
                            : boundary_flux(setup.kind, setup.data, load_state(u, i),
                                            boundary.normals[k], gas_);
      add_to(r, i, f, 1.0);
    }
  }

  if (source_) {
    for (LocalIndex i = 0; i < owned; ++i) {
      const State s = source_(mesh_.coordinates[static_cast<std::size_t>(i)]);
      add_to(r, i, s, -mesh_.volumes[static_cast<std::size_t>(i)]);
    }
  }
}

void EulerResidual::spectral_radii(std::span<const double> u, std::span<double> lambda) const {
  const LocalIndex owned = mesh_.owned_count;
  std::fill(lambda.begin(), lambda.end(), 0.0);
  for (std::size_t e = 0; e < mesh_.edges.size(); ++e) {
    const auto [i, j] = mesh_.edges[e];
    const State ui = load_state(u, i), uj = load_state(u, j);
    State mean{};
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] = 0.5 * (ui[k] + uj[k]);
    // A moving face: |u.n - w| + c|n| <= spectral radius + |w|.
    const double s = spectral_radius(mean, mesh_.edge_normals[e], gas_) +
                     (grid_ ? std::abs(grid_->edges[e]) : 0.0);
    if (i < owned) lambda[static_cast<std::size_t>(i)] += s;
    if (j < owned) lambda[static_cast<std::size_t>(j)] += s;
  }
  for (std::size_t b = 0; b < mesh_.boundaries.size(); ++b) {
    const auto& boundary = mesh_.boundaries[b];
    for (std::size_t k = 0; k < boundary.nodes.size(); ++k) {
      const LocalIndex i = boundary.nodes[k];
      lambda[static_cast<std::size_t>(i)] +=
          spectral_radius(load_state(u, i), boundary.normals[k], gas_) +
          (grid_ ? std::abs(grid_->boundaries[b][k]) : 0.0);
    }
  }
}

void EulerResidual::assemble_jacobian(std::span<const double> u, std::span<const double> lambda,
                                      double cfl, BlockSparseMatrix& a) const {
  a.set_zero();
  Block d_left, d_right;
  for (std::size_t e = 0; e < mesh_.edges.size(); ++e) {
    const auto [i, j] = mesh_.edges[e];
    flux_jacobians(options_.flux, load_state(u, i), load_state(u, j), mesh_.edge_normals[e], gas_,
                   d_left, d_right);
    if (grid_) {
      // The grid term -w U: d_left stays >= 0 and d_right <= 0 with |w| added to the
      // dissipation (the Rusanov linearization of the moving face).
      const double w = grid_->edges[e];
      d_left.diagonal().array() += 0.5 * (std::abs(w) - w);
      d_right.diagonal().array() -= 0.5 * (std::abs(w) + w);
    }
    const auto& slots = a.edge_slots(e);
    if (slots.ii >= 0) {
      a.block(slots.ii) += d_left;
      a.block(slots.ij) += d_right;
    }
    if (slots.jj >= 0) {
      a.block(slots.ji) -= d_left;
      a.block(slots.jj) -= d_right;
    }
  }
  Block d_boundary;
  for (std::size_t b = 0; b < mesh_.boundaries.size(); ++b) {
    const auto& boundary = mesh_.boundaries[b];
    const auto& setup = boundaries_[b];
    for (std::size_t k = 0; k < boundary.nodes.size(); ++k) {
      const LocalIndex i = boundary.nodes[k];
      if (transpired(b)) {
        transpiration_wall_flux_jacobian(
            load_state(u, i), boundary.normals[k], grid_ ? grid_->boundaries[b][k] : 0.0,
            transpiration_->normals[b][k], transpiration_->velocities[b][k], gas_, d_boundary);
      } else if (grid_) {
        boundary_flux_jacobian_ale(setup.kind, setup.data, load_state(u, i), boundary.normals[k],
                                   grid_->boundaries[b][k], gas_, d_boundary);
      } else {
        boundary_flux_jacobian(setup.kind, setup.data, load_state(u, i), boundary.normals[k], gas_,
                               d_boundary);
      }
      a.diagonal(i) += d_boundary;
    }
  }
  for (LocalIndex i = 0; i < mesh_.owned_count; ++i) {
    a.add_to_diagonal(i, lambda[static_cast<std::size_t>(i)] / cfl);
  }
}

double EulerResidual::mass_flow(std::size_t marker, std::span<const double> u) const {
  const auto& boundary = mesh_.boundaries[marker];
  const auto& setup = boundaries_[marker];
  double flow = 0;
  for (std::size_t k = 0; k < boundary.nodes.size(); ++k) {
    const State s = load_state(u, boundary.nodes[k]);
    flow += (grid_ ? boundary_flux_ale(setup.kind, setup.data, s, boundary.normals[k],
                                       grid_->boundaries[marker][k], gas_)
                   : boundary_flux(setup.kind, setup.data, s, boundary.normals[k], gas_))[0];
  }
  return parallel_.sum(flow);
}

}  // namespace vft::solver
