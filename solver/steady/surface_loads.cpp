#include "solver/steady/surface_loads.hpp"

#include <cmath>

#include "core/units.hpp"
#include "solver/steady/flow_setup.hpp"

namespace vft::solver {
namespace {

Eigen::Vector3d point_to_eigen(const Point& p) { return {p[0], p[1], p[2]}; }

// Adds the load of one plane triangle with linear gauge pressure (exact):
//   F = n mean(p),  M = (1/12) (sum p_i r_i + (sum p_i)(sum r_i)) x n,  n the area vector.
void add_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  double pa, double pb, double pc, const Eigen::Vector3d& ref, MeshLoads& loads) {
  const Eigen::Vector3d n = 0.5 * (b - a).cross(c - a);
  const Eigen::Vector3d ra = a - ref, rb = b - ref, rc = c - ref;
  loads.force += n * (pa + pb + pc) / 3.0;
  const Eigen::Vector3d first =
      (pa * ra + pb * rb + pc * rc + (pa + pb + pc) * (ra + rb + rc)) / 12.0;
  loads.moment += first.cross(n);
}

// A boundary line of a 2-D mesh (per unit depth), outward normal (dy, -dx) for the stored order.
void add_line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double pa, double pb,
              const Eigen::Vector3d& ref, MeshLoads& loads) {
  const Eigen::Vector3d d = b - a;
  const Eigen::Vector3d n(d(1), -d(0), 0.0);
  const Eigen::Vector3d ra = a - ref, rb = b - ref;
  loads.force += n * 0.5 * (pa + pb);
  const Eigen::Vector3d first = (2 * pa * ra + pa * rb + pb * ra + 2 * pb * rb) / 6.0;
  loads.moment += first.cross(n);
}

ComponentCoefficients coefficients(const MeshLoads& l, const SolverCase& c,
                                   const Eigen::Matrix3d& r, double q) {
  ComponentCoefficients out;
  auto& ref = out.body.reference;
  ref = c.reference;
  ref.moment_reference_m = r * c.reference.moment_reference_m;
  const Eigen::Vector3d f = r * l.force;
  const Eigen::Vector3d m = r * l.moment;
  const double qs = q * ref.area_m2;
  out.body.CX = f(0) / qs;
  out.body.CY = f(1) / qs;
  out.body.CZ = f(2) / qs;
  out.body.Cl = m(0) / (qs * ref.span_m);
  out.body.Cm = m(1) / (qs * ref.chord_m);
  out.body.Cn = m(2) / (qs * ref.span_m);
  out.wind = wind_from_body_forces(out.body.force(), c.flow.alpha_deg * units::deg,
                                   c.flow.beta_deg * units::deg);
  return out;
}

MeshLoads& operator+=(MeshLoads& a, const MeshLoads& b) {
  a.force += b.force;
  a.moment += b.moment;
  return a;
}

}  // namespace

std::vector<MeshLoads> marker_loads(const DualMesh& mesh, std::span<const double> pressure,
                                    double freestream_pressure,
                                    const Eigen::Vector3d& reference_point,
                                    const ParallelContext& parallel) {
  std::vector<MeshLoads> loads(mesh.boundaries.size());
  for (std::size_t b = 0; b < mesh.boundaries.size(); ++b) {
    const auto& faces = mesh.boundaries[b].faces;
    auto& l = loads[b];
    for (std::size_t f = 0; f < faces.face_count(); ++f) {
      const auto nodes = faces.face(f);
      const auto x = [&](std::size_t k) {
        return point_to_eigen(mesh.coordinates[static_cast<std::size_t>(nodes[k])]);
      };
      const auto p = [&](std::size_t k) {
        return pressure[static_cast<std::size_t>(nodes[k])] - freestream_pressure;
      };
      switch (faces.face_types[f]) {
        case FaceType::line:
          add_line(x(0), x(1), p(0), p(1), reference_point, l);
          break;
        case FaceType::triangle:
          add_triangle(x(0), x(1), x(2), p(0), p(1), p(2), reference_point, l);
          break;
        case FaceType::quadrilateral:
          add_triangle(x(0), x(1), x(2), p(0), p(1), p(2), reference_point, l);
          add_triangle(x(0), x(2), x(3), p(0), p(2), p(3), reference_point, l);
          break;
      }
    }
    std::array<double, 6> local{l.force(0),  l.force(1),  l.force(2),
                                l.moment(0), l.moment(1), l.moment(2)};
    std::array<double, 6> global{};
    MPI_Allreduce(local.data(), global.data(), 6, MPI_DOUBLE, MPI_SUM, parallel.comm);
    l.force = Eigen::Vector3d(global[0], global[1], global[2]);
    l.moment = Eigen::Vector3d(global[3], global[4], global[5]);
  }
  return loads;
}

LoadsSummary summarize_loads(const SolverCase& c, const std::vector<std::string>& marker_names,
                             const std::vector<bool>& is_wall, const std::vector<MeshLoads>& loads,
                             const Primitive& freestream) {
  const Eigen::Matrix3d r = body_from_mesh(c.mesh_axes);
  const auto& v = freestream.velocity;
  const double q = 0.5 * freestream.rho * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  LoadsSummary s;
  MeshLoads total;
  for (std::size_t m = 0; m < marker_names.size(); ++m) {
    if (!is_wall[m]) continue;
    total += loads[m];
    s.markers[marker_names[m]] = coefficients(loads[m], c, r, q);
  }
  s.total = coefficients(total, c, r, q);
  for (const auto& [name, markers] : c.components) {
    MeshLoads sum;
    for (const auto& m : markers) {
      for (std::size_t k = 0; k < marker_names.size(); ++k) {
        if (marker_names[k] == m) sum += loads[k];
      }
    }
    s.components[name] = coefficients(sum, c, r, q);
  }
  return s;
}

}  // namespace vft::solver
