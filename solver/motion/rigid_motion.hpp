#pragma once
// Rigid-body motion of a whole mesh (ALE), and its grid fluxes with the geometric conservation
// law exact.
//
// A pose maps reference positions X to x = R (X - X0) + X0 + d: rotation R about the pivot X0,
// then translation d; the grid velocity is v(x) = d' + omega x (x - X0 - d), omega the angular
// velocity (mesh axes). Dual volumes do not change. The grid flux of a dual face (its
// swept-volume rate) is the exact integral of v.n over it, from the face's area normal and first
// moment (DualMesh::edge_moments, DualBoundary::moments):
//   w = (d' - omega x (X0 + d)) . n + omega . (integral of x cross n dA),
//   n = R N,  integral of x cross n dA = R M + t x n,  t = X0 + d - R X0.
// Both the normals and the moments of a control volume close, so the grid fluxes of every owned
// node sum to zero to round-off: with the volumes constant this is the discrete geometric
// conservation law of any time scheme (BDF1, BDF2), and a uniform flow stays uniform.
#include <Eigen/Core>
#include <functional>

#include "solver/dual/dual_mesh.hpp"
#include "solver/steady/euler_residual.hpp"

namespace vft::solver {

struct RigidPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();        // X0 (reference position)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // d
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();     // d'
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();

  // Where a reference point is now.
  [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& reference) const {
    return rotation * (reference - pivot) + pivot + translation;
  }
};

// A prescribed motion: the pose at time t (s).
using RigidMotionLaw = std::function<RigidPose(double t)>;

// A harmonic rotation about a fixed axis (unit vector, mesh axes) through a pivot:
// angle(t) = amplitude sin(omega t + phase) (right-handed about the axis).
[[nodiscard]] RigidMotionLaw harmonic_rotation(const Eigen::Vector3d& axis,
                                               const Eigen::Vector3d& pivot, double amplitude_rad,
                                               double omega_rad_s, double phase_rad = 0.0);

class RigidMeshMotion {
 public:
  // Keeps the reference geometry of `mesh` (its positions, normals and moments now).
  explicit RigidMeshMotion(const DualMesh& mesh);

  // Moves `mesh` (of the same layout as the reference) to the pose: coordinates, edge and
  // boundary normals and moments; fills the grid fluxes.
  void move(const RigidPose& pose, DualMesh& mesh, GridFluxes& grid) const;

 private:
  DualMesh reference_;
};

}  // namespace vft::solver
