#pragma once
// Control surfaces deflected by transpiration: tagged wall markers whose geometry stays while the
// flow sees their normals rotated about the hinge line by the deflection and the surface moving
// with the velocity of the deflection rate (physics/boundary.hpp, transpiration_wall_flux). This
// is the linearized (first order in the deflection) model of a deflected surface that needs no
// re-meshing, so a deflection can change every time step of an unsteady or coupled run.
//
// Sign: a positive deflection is a right-handed rotation about the hinge axis (mesh axes); give
// the axis so that the wanted sense (e.g. trailing edge down) is positive.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "solver/dual/dual_mesh.hpp"
#include "solver/steady/euler_residual.hpp"

namespace vft::solver {

struct HingeLine {
  Vector3 point{};              // on the hinge line, mesh axes (m), reference (unmoved) pose
  Vector3 axis{0.0, 1.0, 0.0};  // direction, normalized where used
};

struct ControlSurface {
  std::string name;                  // how the caller refers to it (e.g. "htail")
  std::vector<std::string> markers;  // the mesh's slip-wall markers that deflect together
  HingeLine hinge;
};

// A prescribed deflection time history: piecewise linear between (time, deflection) samples,
// constant outside them; the rate is the slope of the segment (0 outside).
class DeflectionHistory {
 public:
  // times strictly increasing, at least one sample, all finite; std::invalid_argument otherwise.
  DeflectionHistory(std::vector<double> times_s, std::vector<double> deflections_rad);
  [[nodiscard]] double deflection_rad(double t) const;
  [[nodiscard]] double rate_rad_s(double t) const;

 private:
  std::vector<double> t_, d_;
};

class ControlSurfaceTranspiration {
 public:
  // Every marker of every surface must be a marker of `mesh` (std::invalid_argument naming the
  // surface and marker otherwise; a marker with no node on this rank is fine). Deflections start
  // at 0.
  ControlSurfaceTranspiration(const DualMesh& mesh, std::vector<ControlSurface> surfaces);

  // The call for coupled runs and prescribed histories: the deflection (rad) and its rate (rad/s)
  // of the surface `name` from now on; they reach the flow at the next update(). Unknown name:
  // std::invalid_argument listing the known ones.
  void set_deflection(const std::string& name, double deflection_rad, double rate_rad_s);
  [[nodiscard]] double deflection_rad(const std::string& name) const;
  [[nodiscard]] const std::vector<ControlSurface>& surfaces() const noexcept { return surfaces_; }

  // Recomputes the flow-side normals and surface velocities from the mesh as it is now (its
  // boundary normals and coordinates, moved or not), the hinge lines carried by the rigid pose
  // x = rotation X + translation of a moving mesh (identity and zero for a fixed one).
  void update(const DualMesh& mesh, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity(),
              const Eigen::Vector3d& translation = Eigen::Vector3d::Zero());

  // What EulerResidual::set_transpiration takes (valid after the first update()).
  [[nodiscard]] const WallTranspiration& field() const noexcept { return field_; }

 private:
  [[nodiscard]] std::size_t index(const std::string& name) const;

  std::vector<ControlSurface> surfaces_;
  std::vector<std::vector<std::size_t>> marker_indices_;  // per surface, DualMesh::boundaries
  std::vector<double> deflection_, rate_;
  WallTranspiration field_;
};

}  // namespace vft::solver
