#include "solver/physics/boundary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/physics/flux.hpp"
#include "solver/physics/gas.hpp"

namespace vft::solver {
namespace {

Vector3 unit(const Vector3& v) noexcept {
  const double n = std::sqrt(dot(v, v));
  return Vector3{v[0] / n, v[1] / n, v[2] / n};
}

// The velocity of `w` with its normal component replaced by vn.
Vector3 with_normal_velocity(const Vector3& velocity, const Vector3& nh, double vn) noexcept {
  const double dv = vn - dot(velocity, nh);
  return Vector3{velocity[0] + dv * nh[0], velocity[1] + dv * nh[1], velocity[2] + dv * nh[2]};
}

// Keeps a boundary speed of sound positive when the two Riemann invariants cross (a strong
// expansion): the state then is near vacuum, and a tiny c keeps it physical.
constexpr double min_sound_speed_fraction = 1e-6;

Primitive farfield_state(const Primitive& freestream, const Primitive& interior, const Vector3& nh,
                         const Gas& gas) noexcept {
  const double g1 = gas.gamma - 1.0;
  const double vn_i = dot(interior.velocity, nh);
  const double c_i = sound_speed(interior, gas);
  if (vn_i <= -c_i) return freestream;  // supersonic inflow: no information leaves
  if (vn_i >= c_i) return interior;     // supersonic outflow: none enters
  const double vn_inf = dot(freestream.velocity, nh);
  const double c_inf = sound_speed(freestream, gas);
  const double r_out = vn_i + 2.0 * c_i / g1;     // carried out of the domain
  const double r_in = vn_inf - 2.0 * c_inf / g1;  // carried in from the free stream
  const double vn_b = 0.5 * (r_out + r_in);
  const double c_b = std::max(0.25 * g1 * (r_out - r_in), min_sound_speed_fraction * c_inf);
  // Entropy and tangential velocity travel with the flow: from the upwind side.
  const Primitive& upwind = vn_b < 0 ? freestream : interior;
  const double entropy = upwind.pressure / std::pow(upwind.rho, gas.gamma);
  const double rho_b = std::pow(c_b * c_b / (gas.gamma * entropy), 1.0 / g1);
  const double p_b = rho_b * c_b * c_b / gas.gamma;
  return Primitive{rho_b, with_normal_velocity(upwind.velocity, nh, vn_b), p_b};
}

Primitive subsonic_inflow_state(const BoundaryData& data, const Primitive& interior,
                                const Vector3& nh, const Gas& gas) noexcept {
  const double g1 = gas.gamma - 1.0;
  const Vector3 d = unit(data.flow_direction);
  const double cos_t = dot(d, nh);  // < 0: the flow enters against the outward normal
  const double r_out = dot(interior.velocity, nh) + 2.0 * sound_speed(interior, gas) / g1;
  const double h0 = gas.gamma * gas.gas_constant / g1 * data.total_temperature;
  // H0 = c^2/(gamma-1) + V^2/2 with c = (gamma-1)/2 (R+ - V cos_t): a quadratic in the speed V,
  // whose larger root is the physical one (the smaller is negative whenever c0 < 0).
  const double a = 0.5 + 0.25 * g1 * cos_t * cos_t;
  const double b = -0.5 * g1 * r_out * cos_t;
  const double c0 = 0.25 * g1 * r_out * r_out - h0;
  const double disc = std::max(b * b - 4.0 * a * c0, 0.0);
  const double speed = std::max((-b + std::sqrt(disc)) / (2.0 * a), 0.0);
  const double t_b = std::max(h0 - 0.5 * speed * speed, 0.0) * g1 / (gas.gamma * gas.gas_constant);
  const double p_b = data.total_pressure * std::pow(t_b / data.total_temperature, gas.gamma / g1);
  const double rho_b = p_b / (gas.gas_constant * t_b);
  return Primitive{rho_b, {speed * d[0], speed * d[1], speed * d[2]}, p_b};
}

Primitive subsonic_outflow_state(const BoundaryData& data, const Primitive& interior,
                                 const Vector3& nh, const Gas& gas) noexcept {
  const double vn_i = dot(interior.velocity, nh);
  const double c_i = sound_speed(interior, gas);
  if (vn_i >= c_i) return interior;  // supersonic: the back pressure cannot reach upstream
  const double p_b = data.static_pressure;
  const double rho_b = interior.rho * std::pow(p_b / interior.pressure, 1.0 / gas.gamma);
  const double c_b = std::sqrt(gas.gamma * p_b / rho_b);
  const double vn_b = vn_i + 2.0 * (c_i - c_b) / (gas.gamma - 1.0);
  return Primitive{rho_b, with_normal_velocity(interior.velocity, nh, vn_b), p_b};
}

bool is_wall(BoundaryKind kind) noexcept {
  return kind == BoundaryKind::slip_wall || kind == BoundaryKind::symmetry;
}

}  // namespace

Primitive boundary_state(BoundaryKind kind, const BoundaryData& data, const Primitive& interior,
                         const Vector3& area_normal, const Gas& gas) noexcept {
  const Vector3 nh = unit(area_normal);
  switch (kind) {
    case BoundaryKind::slip_wall:
    case BoundaryKind::symmetry:
    case BoundaryKind::supersonic_outflow:
      return interior;
    case BoundaryKind::farfield:
      return farfield_state(data.freestream, interior, nh, gas);
    case BoundaryKind::subsonic_inflow:
      return subsonic_inflow_state(data, interior, nh, gas);
    case BoundaryKind::subsonic_outflow:
      return subsonic_outflow_state(data, interior, nh, gas);
    case BoundaryKind::supersonic_inflow:
      return data.freestream;
  }
  return interior;
}

State boundary_flux(BoundaryKind kind, const BoundaryData& data, const State& interior,
                    const Vector3& area_normal, const Gas& gas) noexcept {
  if (is_wall(kind)) {
    const double p = pressure(interior, gas);
    return State{0.0, p * area_normal[0], p * area_normal[1], p * area_normal[2], 0.0};
  }
  const Primitive w = to_primitive(interior, gas);
  return physical_flux(boundary_state(kind, data, w, area_normal, gas), area_normal, gas);
}

void boundary_flux_jacobian(BoundaryKind kind, const BoundaryData& data, const State& interior,
                            const Vector3& area_normal, const Gas& gas,
                            Block& d_interior) noexcept {
  d_interior.setZero();
  const Primitive w = to_primitive(interior, gas);
  if (is_wall(kind)) {
    // p = (gamma-1) (rho E - |m|^2 / (2 rho)).
    const double g1 = gas.gamma - 1.0;
    const double dp[5] = {0.5 * g1 * dot(w.velocity, w.velocity), -g1 * w.velocity[0],
                          -g1 * w.velocity[1], -g1 * w.velocity[2], g1};
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 5; ++k) d_interior(i + 1, k) = area_normal[i] * dp[k];
    }
    return;
  }
  const double momentum_scale =
      w.rho * (std::sqrt(dot(w.velocity, w.velocity)) + sound_speed(w, gas));
  const double scale[5] = {w.rho, momentum_scale, momentum_scale, momentum_scale, interior[4]};
  constexpr double relative_step = 1e-5;
  for (int k = 0; k < 5; ++k) {
    const double h = relative_step * scale[k];
    State plus = interior;
    State minus = interior;
    plus[k] += h;
    minus[k] -= h;
    const State fp = boundary_flux(kind, data, plus, area_normal, gas);
    const State fm = boundary_flux(kind, data, minus, area_normal, gas);
    for (int i = 0; i < 5; ++i) d_interior(i, k) = (fp[i] - fm[i]) / (2.0 * h);
  }
}

State boundary_flux_ale(BoundaryKind kind, const BoundaryData& data, const State& interior,
                        const Vector3& area_normal, double grid_flux, const Gas& gas) noexcept {
  if (is_wall(kind)) {
    const double p = pressure(interior, gas);
    return State{0.0, p * area_normal[0], p * area_normal[1], p * area_normal[2], p * grid_flux};
  }
  const double area2 = dot(area_normal, area_normal);
  // The face's velocity (normal component only matters): grid_flux / |n| along n / |n|.
  const Vector3 face{grid_flux * area_normal[0] / area2, grid_flux * area_normal[1] / area2,
                     grid_flux * area_normal[2] / area2};
  const auto shifted = [&](Primitive w, double sign) {
    for (int d = 0; d < 3; ++d) w.velocity[d] += sign * face[d];
    return w;
  };
  BoundaryData relative = data;
  relative.freestream = shifted(data.freestream, -1.0);
  const Primitive w = shifted(to_primitive(interior, gas), -1.0);
  const Primitive b = shifted(boundary_state(kind, relative, w, area_normal, gas), 1.0);
  State f = physical_flux(b, area_normal, gas);
  const State ub = to_conservative(b, gas);
  for (int k = 0; k < 5; ++k) f[k] -= grid_flux * ub[k];
  return f;
}

void boundary_flux_jacobian_ale(BoundaryKind kind, const BoundaryData& data, const State& interior,
                                const Vector3& area_normal, double grid_flux, const Gas& gas,
                                Block& d_interior) noexcept {
  if (is_wall(kind)) {  // the fixed wall's rows, and the energy row gains w dp/dU
    boundary_flux_jacobian(kind, data, interior, area_normal, gas, d_interior);
    const Primitive w = to_primitive(interior, gas);
    const double g1 = gas.gamma - 1.0;
    const double dp[5] = {0.5 * g1 * dot(w.velocity, w.velocity), -g1 * w.velocity[0],
                          -g1 * w.velocity[1], -g1 * w.velocity[2], g1};
    for (int k = 0; k < 5; ++k) d_interior(4, k) = grid_flux * dp[k];
    return;
  }
  const Primitive w = to_primitive(interior, gas);
  const double momentum_scale =
      w.rho * (std::sqrt(dot(w.velocity, w.velocity)) + sound_speed(w, gas));
  const double scale[5] = {w.rho, momentum_scale, momentum_scale, momentum_scale, interior[4]};
  constexpr double relative_step = 1e-5;
  for (int k = 0; k < 5; ++k) {
    const double h = relative_step * scale[k];
    State plus = interior;
    State minus = interior;
    plus[k] += h;
    minus[k] -= h;
    const State fp = boundary_flux_ale(kind, data, plus, area_normal, grid_flux, gas);
    const State fm = boundary_flux_ale(kind, data, minus, area_normal, grid_flux, gas);
    for (int i = 0; i < 5; ++i) d_interior(i, k) = (fp[i] - fm[i]) / (2.0 * h);
  }
}

State transpiration_wall_flux(const State& interior, const Vector3& area_normal, double grid_flux,
                              const Vector3& deflected_normal, const Vector3& surface_velocity,
                              const Gas& gas) noexcept {
  const double area2 = dot(area_normal, area_normal);
  Primitive b = to_primitive(interior, gas);
  Vector3 relative{};
  for (int d = 0; d < 3; ++d) {
    relative[d] = b.velocity[d] - grid_flux * area_normal[d] / area2 - surface_velocity[d];
  }
  const double vm = dot(relative, deflected_normal);
  for (int d = 0; d < 3; ++d) b.velocity[d] -= vm * deflected_normal[d];
  State f = physical_flux(b, area_normal, gas);
  if (grid_flux != 0.0) {
    const State ub = to_conservative(b, gas);
    for (int k = 0; k < 5; ++k) f[k] -= grid_flux * ub[k];
  }
  return f;
}

void transpiration_wall_flux_jacobian(const State& interior, const Vector3& area_normal,
                                      double grid_flux, const Vector3& deflected_normal,
                                      const Vector3& surface_velocity, const Gas& gas,
                                      Block& d_interior) noexcept {
  const Primitive w = to_primitive(interior, gas);
  const double momentum_scale =
      w.rho * (std::sqrt(dot(w.velocity, w.velocity)) + sound_speed(w, gas));
  const double scale[5] = {w.rho, momentum_scale, momentum_scale, momentum_scale, interior[4]};
  constexpr double relative_step = 1e-5;
  for (int k = 0; k < 5; ++k) {
    const double h = relative_step * scale[k];
    State plus = interior;
    State minus = interior;
    plus[k] += h;
    minus[k] -= h;
    const State fp = transpiration_wall_flux(plus, area_normal, grid_flux, deflected_normal,
                                             surface_velocity, gas);
    const State fm = transpiration_wall_flux(minus, area_normal, grid_flux, deflected_normal,
                                             surface_velocity, gas);
    for (int i = 0; i < 5; ++i) d_interior(i, k) = (fp[i] - fm[i]) / (2.0 * h);
  }
}

double update_outflow_pressure(double current_pressure, double measured_mass_flow,
                               double target_mass_flow, double relaxation) {
  if (!(std::isfinite(current_pressure) && current_pressure > 0)) {
    throw std::runtime_error(
        fmt::format("update_outflow_pressure: current pressure must be a finite number > 0, got {}",
                    current_pressure));
  }
  if (!(std::isfinite(target_mass_flow) && target_mass_flow > 0)) {
    throw std::runtime_error(fmt::format(
        "update_outflow_pressure: target mass flow must be a finite number > 0 kg/s, got {}",
        target_mass_flow));
  }
  if (!std::isfinite(measured_mass_flow)) {
    throw std::runtime_error(fmt::format(
        "update_outflow_pressure: measured mass flow must be finite, got {}", measured_mass_flow));
  }
  if (!(relaxation > 0 && relaxation <= 1)) {
    throw std::runtime_error(
        fmt::format("update_outflow_pressure: relaxation must be in (0, 1], got {}", relaxation));
  }
  const double factor = 1.0 + relaxation * (measured_mass_flow / target_mass_flow - 1.0);
  return current_pressure * std::clamp(factor, 0.5, 2.0);
}

}  // namespace vft::solver
