#include "solver/steady/control_surfaces.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vft::solver {

DeflectionHistory::DeflectionHistory(std::vector<double> times_s,
                                     std::vector<double> deflections_rad)
    : t_(std::move(times_s)), d_(std::move(deflections_rad)) {
  if (t_.empty() || t_.size() != d_.size()) {
    throw std::invalid_argument(fmt::format(
        "deflection history: expected one deflection per time and at least one sample, got {} "
        "times and {} deflections",
        t_.size(), d_.size()));
  }
  for (std::size_t k = 0; k < t_.size(); ++k) {
    if (!std::isfinite(t_[k]) || !std::isfinite(d_[k])) {
      throw std::invalid_argument(
          fmt::format("deflection history: sample {} is not finite ({}, {})", k, t_[k], d_[k]));
    }
    if (k > 0 && !(t_[k] > t_[k - 1])) {
      throw std::invalid_argument(
          fmt::format("deflection history: times must increase strictly (sample {}: {} after {})",
                      k, t_[k], t_[k - 1]));
    }
  }
}

double DeflectionHistory::deflection_rad(double t) const {
  if (t <= t_.front()) return d_.front();
  if (t >= t_.back()) return d_.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  const double s = (t - t_[k - 1]) / (t_[k] - t_[k - 1]);
  return d_[k - 1] + s * (d_[k] - d_[k - 1]);
}

double DeflectionHistory::rate_rad_s(double t) const {
  if (t < t_.front() || t >= t_.back() || t_.size() < 2) return 0.0;
  const auto k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  return (d_[k] - d_[k - 1]) / (t_[k] - t_[k - 1]);
}

ControlSurfaceTranspiration::ControlSurfaceTranspiration(const DualMesh& mesh,
                                                         std::vector<ControlSurface> surfaces)
    : surfaces_(std::move(surfaces)) {
  for (const auto& s : surfaces_) {
    if (s.markers.empty()) {
      throw std::invalid_argument(
          fmt::format("control surface '{}': it names no mesh marker", s.name));
    }
    const Eigen::Vector3d axis(s.hinge.axis[0], s.hinge.axis[1], s.hinge.axis[2]);
    if (!(axis.norm() > 0) || !axis.allFinite()) {
      throw std::invalid_argument(
          fmt::format("control surface '{}': the hinge axis must be a non-zero vector", s.name));
    }
    std::vector<std::size_t> indices;
    for (const auto& m : s.markers) {
      const auto it = std::find_if(mesh.boundaries.begin(), mesh.boundaries.end(),
                                   [&](const DualBoundary& b) { return b.name == m; });
      if (it == mesh.boundaries.end()) {
        throw std::invalid_argument(
            fmt::format("control surface '{}': the mesh has no marker '{}'", s.name, m));
      }
      indices.push_back(static_cast<std::size_t>(it - mesh.boundaries.begin()));
    }
    marker_indices_.push_back(std::move(indices));
  }
  deflection_.assign(surfaces_.size(), 0.0);
  rate_.assign(surfaces_.size(), 0.0);
  field_.normals.resize(mesh.boundaries.size());
  field_.velocities.resize(mesh.boundaries.size());
}

std::size_t ControlSurfaceTranspiration::index(const std::string& name) const {
  for (std::size_t k = 0; k < surfaces_.size(); ++k) {
    if (surfaces_[k].name == name) return k;
  }
  std::string known;
  for (const auto& s : surfaces_) known += (known.empty() ? "" : ", ") + s.name;
  throw std::invalid_argument(
      fmt::format("control surface '{}' is not defined (defined: {})", name, known));
}

void ControlSurfaceTranspiration::set_deflection(const std::string& name, double deflection_rad,
                                                 double rate_rad_s) {
  const std::size_t k = index(name);
  if (!std::isfinite(deflection_rad) || !std::isfinite(rate_rad_s)) {
    throw std::invalid_argument(
        fmt::format("control surface '{}': deflection {} rad and rate {} rad/s must be finite",
                    name, deflection_rad, rate_rad_s));
  }
  deflection_[k] = deflection_rad;
  rate_[k] = rate_rad_s;
}

double ControlSurfaceTranspiration::deflection_rad(const std::string& name) const {
  return deflection_[index(name)];
}

void ControlSurfaceTranspiration::update(const DualMesh& mesh, const Eigen::Matrix3d& rotation,
                                         const Eigen::Vector3d& translation) {
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    const HingeLine& h = surfaces_[s].hinge;
    const Eigen::Vector3d axis =
        rotation * Eigen::Vector3d(h.axis[0], h.axis[1], h.axis[2]).normalized();
    const Eigen::Vector3d point =
        rotation * Eigen::Vector3d(h.point[0], h.point[1], h.point[2]) + translation;
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(deflection_[s], axis).toRotationMatrix();
    for (const std::size_t b : marker_indices_[s]) {
      const DualBoundary& boundary = mesh.boundaries[b];
      auto& normals = field_.normals[b];
      auto& velocities = field_.velocities[b];
      normals.resize(boundary.nodes.size());
      velocities.resize(boundary.nodes.size());
      for (std::size_t k = 0; k < boundary.nodes.size(); ++k) {
        const Vector3& n = boundary.normals[k];
        const Eigen::Vector3d m = turn * Eigen::Vector3d(n[0], n[1], n[2]).normalized();
        const Point& x = mesh.coordinates[static_cast<std::size_t>(boundary.nodes[k])];
        const Eigen::Vector3d v = rate_[s] * axis.cross(Eigen::Vector3d(x[0], x[1], x[2]) - point);
        normals[k] = {m[0], m[1], m[2]};
        velocities[k] = {v[0], v[1], v[2]};
      }
    }
  }
}

}  // namespace vft::solver
