#include "solver/motion/rigid_motion.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace vft::solver {
namespace {

Eigen::Vector3d to_eigen(const Vector3& v) { return {v[0], v[1], v[2]}; }
Vector3 arr(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace

RigidMotionLaw harmonic_rotation(const Eigen::Vector3d& axis, const Eigen::Vector3d& pivot,
                                 double amplitude_rad, double omega_rad_s, double phase_rad) {
  if (!(axis.norm() > 0)) throw std::invalid_argument("harmonic_rotation: zero axis");
  const Eigen::Vector3d a = axis.normalized();
  return [=](double t) {
    const double angle = amplitude_rad * std::sin(omega_rad_s * t + phase_rad);
    const double rate = amplitude_rad * omega_rad_s * std::cos(omega_rad_s * t + phase_rad);
    RigidPose pose;
    pose.rotation = Eigen::AngleAxisd(angle, a).toRotationMatrix();
    pose.pivot = pivot;
    pose.angular_velocity = rate * a;
    return pose;
  };
}

RigidMeshMotion::RigidMeshMotion(const DualMesh& mesh) : reference_(mesh) {
  if (mesh.edge_moments.size() != mesh.edge_normals.size()) {
    throw std::invalid_argument("RigidMeshMotion: the dual mesh has no face moments");
  }
}

void RigidMeshMotion::move(const RigidPose& pose, DualMesh& mesh, GridFluxes& grid) const {
  const Eigen::Matrix3d& r = pose.rotation;
  const Eigen::Vector3d t = pose.pivot + pose.translation - r * pose.pivot;
  const Eigen::Vector3d& omega = pose.angular_velocity;
  const Eigen::Vector3d v0 = pose.velocity - omega.cross(pose.pivot + pose.translation);
  const auto place = [&](const Vector3& normal, const Vector3& moment, Vector3& n_out,
                         Vector3& m_out) {
    const Eigen::Vector3d n = r * to_eigen(normal);
    const Eigen::Vector3d m = r * to_eigen(moment) + t.cross(n);
    n_out = arr(n);
    m_out = arr(m);
    return v0.dot(n) + omega.dot(m);
  };

  for (std::size_t i = 0; i < reference_.coordinates.size(); ++i) {
    mesh.coordinates[i] = arr(r * to_eigen(reference_.coordinates[i]) + t);
  }
  grid.edges.resize(reference_.edge_normals.size());
  for (std::size_t e = 0; e < reference_.edge_normals.size(); ++e) {
    grid.edges[e] = place(reference_.edge_normals[e], reference_.edge_moments[e],
                          mesh.edge_normals[e], mesh.edge_moments[e]);
  }
  grid.boundaries.resize(reference_.boundaries.size());
  for (std::size_t b = 0; b < reference_.boundaries.size(); ++b) {
    const auto& ref = reference_.boundaries[b];
    auto& now = mesh.boundaries[b];
    grid.boundaries[b].resize(ref.normals.size());
    for (std::size_t k = 0; k < ref.normals.size(); ++k) {
      grid.boundaries[b][k] = place(ref.normals[k], ref.moments[k], now.normals[k], now.moments[k]);
    }
  }
}

}  // namespace vft::solver
