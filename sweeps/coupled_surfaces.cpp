#include "sweeps/coupled_surfaces.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vft::sweeps {
namespace {

// A point of a panel's chord plane, mesh axes (x aft, y right, z up; the aircraft file's datum
// is x forward, z down): span fraction eta (root 0, tip 1), chord fraction xc, on side -1 (left),
// +1 (right) or 0 (the vertical tail). The same construction as the mesher's Panel with zc = 0.
Eigen::Vector3d surface_chord_point(const LiftingSurfaceSpec& s, int side, double eta, double xc) {
  const auto at_end = [&](int end) {
    const double c = end == 0 ? s.root_chord_m : s.tip_chord_m;
    const double x_le = end == 0 ? 0 : s.span_m * std::tan(s.sweep_le_deg * std::numbers::pi / 180);
    const double theta = (s.incidence_deg + (end == 0 ? 0 : s.twist_deg)) * std::numbers::pi / 180;
    const double dx = xc * c - 0.25 * c;
    const double xi = 0.25 * c + dx * std::cos(theta);
    const double zeta = -dx * std::sin(theta);
    const double X = x_le + xi, Y = end == 0 ? 0 : s.span_m;
    const Eigen::Vector3d r0(-s.root_leading_edge_m.x(), s.root_leading_edge_m.y(),
                             -s.root_leading_edge_m.z());
    if (side == 0) return Eigen::Vector3d(r0 + Eigen::Vector3d(X, -zeta, Y));
    const double g = s.dihedral_deg * std::numbers::pi / 180;
    const double yd = Y * std::cos(g) - zeta * std::sin(g);
    const double zd = Y * std::sin(g) + zeta * std::cos(g);
    return Eigen::Vector3d(Eigen::Vector3d(r0.x(), side * std::abs(r0.y()), r0.z()) +
                           Eigen::Vector3d(X, side * yd, zd));
  };
  return (1 - eta) * at_end(0) + eta * at_end(1);
}

solver::Vector3 to_solver_vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::vector<solver::ControlSurface> aircraft_control_surfaces(const AircraftDefinition& a) {
  const std::string file = a.source_file.empty() ? a.name : a.source_file.string();
  if (!a.geometry) {
    throw std::invalid_argument(file + ": no [geometry] tables, so no control surfaces to map");
  }
  std::vector<solver::ControlSurface> out;
  for (const LiftingSurfaceSpec& s : a.geometry->surfaces) {
    const std::vector<int> sides = s.vertical ? std::vector<int>{0} : std::vector<int>{-1, 1};
    for (const int side : sides) {
      const auto marker = [side](const std::string& base) {
        return side == 0 ? base : base + (side < 0 ? "_left" : "_right");
      };
      if (s.all_moving) {
        if (!s.hinge_chord_fraction) {
          throw std::invalid_argument(file + ": the all-moving " + s.name + " has no hinge line");
        }
        // About the spanwise axis through the root section's hinge point (the mesher's): +y
        // turns the trailing edge (aft, +x) down (-z); the vertical tail's about +z would turn
        // it right, so -z makes + trailing edge left.
        const Eigen::Vector3d point = surface_chord_point(s, side, 0.0, *s.hinge_chord_fraction);
        const Eigen::Vector3d axis =
            side == 0 ? Eigen::Vector3d(0, 0, -1) : Eigen::Vector3d(0, 1, 0);
        out.push_back(
            {marker(s.name), {marker(s.name)}, {to_solver_vector(point), to_solver_vector(axis)}});
      }
      for (const ControlSurfaceSpec& c : s.control_surfaces) {
        if (!c.hinge_chord_fraction) {
          throw std::invalid_argument(file + ": control surface '" + c.name + "' of the " + s.name +
                                      " has no hinge line");
        }
        const auto& h = *c.hinge_chord_fraction;
        const Eigen::Vector3d A = surface_chord_point(s, side, c.span_from, h[0]);
        const Eigen::Vector3d B = surface_chord_point(s, side, c.span_to, h[1]);
        Eigen::Vector3d axis = (B - A).normalized();
        // Oriented along +y (a horizontal panel) or +z (the vertical one), then: trailing edge
        // down is + about +y; leading edge down is + about -y; trailing edge left is + about -z.
        if (side == 0 ? axis.z() < 0 : axis.y() < 0) axis = -axis;
        if (side == 0 || c.leading_edge) axis = -axis;
        out.push_back(
            {marker(c.name), {marker(c.name)}, {to_solver_vector(A), to_solver_vector(axis)}});
      }
    }
  }
  return out;
}

std::map<std::string, double> surface_deflections(
    const ControlDeflections& d, const std::vector<solver::ControlSurface>& surfaces) {
  std::map<std::string, double> out;
  for (const auto& s : surfaces) {
    const std::string& n = s.name;
    if (n == "htail_left" || n == "htail_right" || n == "htail") {
      out[n] = d.elevator_rad;
    } else if (n == "flaperon_right") {
      out[n] = d.trailing_edge_flap_rad + d.aileron_rad;
    } else if (n == "flaperon_left") {
      out[n] = d.trailing_edge_flap_rad - d.aileron_rad;
    } else if (n == "rudder") {
      out[n] = d.rudder_rad;
    } else if (n == "lef_left" || n == "lef_right") {
      out[n] = d.leading_edge_flap_rad;
    }
  }
  return out;
}

ControlsInFlow controls_moving(const std::string& n) {
  ControlsInFlow c;
  if (n == "htail_left" || n == "htail_right" || n == "htail") {
    c.elevator = true;
  } else if (n == "flaperon_right" || n == "flaperon_left") {
    c.aileron = c.trailing_edge_flap = true;
  } else if (n == "rudder") {
    c.rudder = true;
  } else if (n == "lef_left" || n == "lef_right") {
    c.leading_edge_flap = true;
  }
  return c;
}

ControlsInFlow controls_moving(const std::vector<solver::ControlSurface>& surfaces) {
  ControlsInFlow all;
  for (const auto& s : surfaces) {
    const ControlsInFlow c = controls_moving(s.name);
    all.elevator |= c.elevator;
    all.aileron |= c.aileron;
    all.rudder |= c.rudder;
    all.leading_edge_flap |= c.leading_edge_flap;
    all.trailing_edge_flap |= c.trailing_edge_flap;
  }
  return all;
}

ControlDeflections flow_deflections(const ControlDeflections& d, const ControlsInFlow& f,
                                    const ControlDeflections& rest) {
  ControlDeflections out = rest;
  if (f.elevator) out.elevator_rad = d.elevator_rad;
  if (f.aileron) out.aileron_rad = d.aileron_rad;
  if (f.rudder) out.rudder_rad = d.rudder_rad;
  if (f.leading_edge_flap) out.leading_edge_flap_rad = d.leading_edge_flap_rad;
  if (f.trailing_edge_flap) out.trailing_edge_flap_rad = d.trailing_edge_flap_rad;
  return out;
}

}  // namespace vft::sweeps
