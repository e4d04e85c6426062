#include "solver/physics/flux.hpp"

#include <algorithm>
#include <cmath>

#include "solver/physics/gas.hpp"

namespace vft::solver {
namespace {

double norm(const Vector3& v) noexcept { return std::sqrt(dot(v, v)); }

// Roe's averages of two states (weights sqrt(rho)): velocity, total enthalpy, speed of sound.
struct RoeAverage {
  double rho;
  Vector3 velocity;
  double enthalpy;
  double sound_speed;
};

RoeAverage roe_average(const Primitive& left, const Primitive& right, const Gas& gas) noexcept {
  const double sl = std::sqrt(left.rho);
  const double sr = std::sqrt(right.rho);
  const double wl = sl / (sl + sr);
  const double wr = 1.0 - wl;
  RoeAverage avg{};
  avg.rho = sl * sr;
  for (int d = 0; d < 3; ++d) {
    avg.velocity[d] = wl * left.velocity[d] + wr * right.velocity[d];
  }
  avg.enthalpy = wl * total_enthalpy(left, gas) + wr * total_enthalpy(right, gas);
  // The Roe-averaged c^2 is positive for any two physical states; the floor only keeps a
  // round-off case at near-vacuum from producing a NaN.
  const double c2 = (gas.gamma - 1.0) * (avg.enthalpy - 0.5 * dot(avg.velocity, avg.velocity));
  avg.sound_speed = std::sqrt(std::max(c2, 1e-300));
  return avg;
}

// Harten's entropy fix: |lambda| smoothed to a parabola within delta of zero.
double harten(double lambda, double delta) noexcept {
  const double a = std::fabs(lambda);
  if (a >= delta) return a;
  return 0.5 * (lambda * lambda + delta * delta) / delta;
}

State add(const State& a, const State& b, double scale) noexcept {
  State r{};
  for (int k = 0; k < 5; ++k) r[k] = a[k] + scale * b[k];
  return r;
}

}  // namespace

State physical_flux(const State& u, const Vector3& normal, const Gas& gas) noexcept {
  return physical_flux(to_primitive(u, gas), normal, gas);
}

State physical_flux(const Primitive& w, const Vector3& normal, const Gas& gas) noexcept {
  const double vn = dot(w.velocity, normal);
  const double mass = w.rho * vn;
  const double rho_h = w.rho * total_enthalpy(w, gas);
  return State{mass, mass * w.velocity[0] + w.pressure * normal[0],
               mass * w.velocity[1] + w.pressure * normal[1],
               mass * w.velocity[2] + w.pressure * normal[2], rho_h * vn};
}

State numerical_flux(FluxScheme scheme, const Primitive& left, const Primitive& right,
                     const Vector3& area_normal, const Gas& gas, double entropy_fix) noexcept {
  switch (scheme) {
    case FluxScheme::roe:
      return roe_flux(left, right, area_normal, gas, entropy_fix);
    case FluxScheme::hllc:
      return hllc_flux(left, right, area_normal, gas);
  }
  return roe_flux(left, right, area_normal, gas, entropy_fix);
}

State roe_flux(const Primitive& left, const Primitive& right, const Vector3& area_normal,
               const Gas& gas, double entropy_fix) noexcept {
  const double area = norm(area_normal);
  const Vector3 nh{area_normal[0] / area, area_normal[1] / area, area_normal[2] / area};
  const RoeAverage avg = roe_average(left, right, gas);
  const double c = avg.sound_speed;
  const double vn = dot(avg.velocity, nh);

  const double d_rho = right.rho - left.rho;
  const double d_p = right.pressure - left.pressure;
  const Vector3 d_u{right.velocity[0] - left.velocity[0], right.velocity[1] - left.velocity[1],
                    right.velocity[2] - left.velocity[2]};
  const double d_vn = dot(d_u, nh);

  // Wave strengths of the acoustic (-, +) and entropy waves; the shear wave is rho (du - dvn n).
  const double c2 = c * c;
  const double alpha_minus = (d_p - avg.rho * c * d_vn) / (2.0 * c2);
  const double alpha_plus = (d_p + avg.rho * c * d_vn) / (2.0 * c2);
  const double alpha_entropy = d_rho - d_p / c2;

  const double delta = entropy_fix * (std::fabs(vn) + c);
  const double l_minus = entropy_fix > 0 ? harten(vn - c, delta) : std::fabs(vn - c);
  const double l_plus = entropy_fix > 0 ? harten(vn + c, delta) : std::fabs(vn + c);
  const double l_zero = std::fabs(vn);

  const double q2 = dot(avg.velocity, avg.velocity);
  const double h = avg.enthalpy;
  State diss{};
  diss[0] = l_minus * alpha_minus + l_zero * alpha_entropy + l_plus * alpha_plus;
  for (int d = 0; d < 3; ++d) {
    diss[d + 1] = l_minus * alpha_minus * (avg.velocity[d] - c * nh[d]) +
                  l_zero * (alpha_entropy * avg.velocity[d] + avg.rho * (d_u[d] - d_vn * nh[d])) +
                  l_plus * alpha_plus * (avg.velocity[d] + c * nh[d]);
  }
  diss[4] = l_minus * alpha_minus * (h - c * vn) +
            l_zero * (alpha_entropy * 0.5 * q2 + avg.rho * (dot(avg.velocity, d_u) - vn * d_vn)) +
            l_plus * alpha_plus * (h + c * vn);

  const State fl = physical_flux(left, area_normal, gas);
  const State fr = physical_flux(right, area_normal, gas);
  State f{};
  for (int k = 0; k < 5; ++k) f[k] = 0.5 * (fl[k] + fr[k]) - 0.5 * area * diss[k];
  return f;
}

namespace {

// Roe's flux through a face moving with normal speed grid_speed (m/s): with grid_speed = 0 the
// arithmetic is that of roe_flux.
State roe_flux_moving(const Primitive& left, const Primitive& right, const Vector3& area_normal,
                      double grid_flux, const Gas& gas, double entropy_fix) noexcept {
  const double area = norm(area_normal);
  const Vector3 nh{area_normal[0] / area, area_normal[1] / area, area_normal[2] / area};
  const RoeAverage avg = roe_average(left, right, gas);
  const double c = avg.sound_speed;
  const double vn = dot(avg.velocity, nh);
  const double vr = vn - grid_flux / area;  // relative to the face

  const double d_rho = right.rho - left.rho;
  const double d_p = right.pressure - left.pressure;
  const Vector3 d_u{right.velocity[0] - left.velocity[0], right.velocity[1] - left.velocity[1],
                    right.velocity[2] - left.velocity[2]};
  const double d_vn = dot(d_u, nh);
  const double c2 = c * c;
  const double alpha_minus = (d_p - avg.rho * c * d_vn) / (2.0 * c2);
  const double alpha_plus = (d_p + avg.rho * c * d_vn) / (2.0 * c2);
  const double alpha_entropy = d_rho - d_p / c2;

  const double delta = entropy_fix * (std::fabs(vr) + c);
  const double l_minus = entropy_fix > 0 ? harten(vr - c, delta) : std::fabs(vr - c);
  const double l_plus = entropy_fix > 0 ? harten(vr + c, delta) : std::fabs(vr + c);
  const double l_zero = std::fabs(vr);

  const double q2 = dot(avg.velocity, avg.velocity);
  const double h = avg.enthalpy;
  State diss{};
  diss[0] = l_minus * alpha_minus + l_zero * alpha_entropy + l_plus * alpha_plus;
  for (int d = 0; d < 3; ++d) {
    diss[d + 1] = l_minus * alpha_minus * (avg.velocity[d] - c * nh[d]) +
                  l_zero * (alpha_entropy * avg.velocity[d] + avg.rho * (d_u[d] - d_vn * nh[d])) +
                  l_plus * alpha_plus * (avg.velocity[d] + c * nh[d]);
  }
  diss[4] = l_minus * alpha_minus * (h - c * vn) +
            l_zero * (alpha_entropy * 0.5 * q2 + avg.rho * (dot(avg.velocity, d_u) - vn * d_vn)) +
            l_plus * alpha_plus * (h + c * vn);

  const State fl = physical_flux(left, area_normal, gas);
  const State fr = physical_flux(right, area_normal, gas);
  const State ul = to_conservative(left, gas);
  const State ur = to_conservative(right, gas);
  State f{};
  for (int k = 0; k < 5; ++k) {
    f[k] = 0.5 * (fl[k] + fr[k]) - 0.5 * grid_flux * (ul[k] + ur[k]) - 0.5 * area * diss[k];
  }
  return f;
}

State hllc_flux_moving(const Primitive& left, const Primitive& right, const Vector3& area_normal,
                       double grid_flux, const Gas& gas) noexcept {
  const double area = norm(area_normal);
  const Vector3 nh{area_normal[0] / area, area_normal[1] / area, area_normal[2] / area};
  const double wn = grid_flux / area;
  const double vn_l = dot(left.velocity, nh);
  const double vn_r = dot(right.velocity, nh);
  const double c_l = sound_speed(left, gas);
  const double c_r = sound_speed(right, gas);
  const RoeAverage avg = roe_average(left, right, gas);
  const double vn_roe = dot(avg.velocity, nh);
  const double s_l = std::min(vn_l - c_l, vn_roe - avg.sound_speed);
  const double s_r = std::max(vn_r + c_r, vn_roe + avg.sound_speed);
  const State ul = to_conservative(left, gas);
  const State ur = to_conservative(right, gas);
  if (s_l >= wn) return add(physical_flux(left, area_normal, gas), ul, -grid_flux);
  if (s_r <= wn) return add(physical_flux(right, area_normal, gas), ur, -grid_flux);
  const double m_l = left.rho * (s_l - vn_l);
  const double m_r = right.rho * (s_r - vn_r);
  const double s_star = (right.pressure - left.pressure + m_l * vn_l - m_r * vn_r) / (m_l - m_r);
  const auto star_flux = [&](const Primitive& w, const State& u, double vn, double s, double m) {
    const double rho_star = m / (s - s_star);
    const double energy = u[4] / w.rho;
    State u_star{};
    u_star[0] = rho_star;
    for (int d = 0; d < 3; ++d) {
      u_star[d + 1] = rho_star * (w.velocity[d] + (s_star - vn) * nh[d]);
    }
    u_star[4] = rho_star * (energy + (s_star - vn) * (s_star + w.pressure / m));
    const State f = physical_flux(w, area_normal, gas);
    State du{};
    for (int k = 0; k < 5; ++k) du[k] = u_star[k] - u[k];
    return add(add(f, du, s * area), u_star, -grid_flux);
  };
  if (s_star >= wn) return star_flux(left, ul, vn_l, s_l, m_l);
  return star_flux(right, ur, vn_r, s_r, m_r);
}

}  // namespace

State numerical_flux_ale(FluxScheme scheme, const Primitive& left, const Primitive& right,
                         const Vector3& area_normal, double grid_flux, const Gas& gas,
                         double entropy_fix) noexcept {
  if (scheme == FluxScheme::hllc) return hllc_flux_moving(left, right, area_normal, grid_flux, gas);
  return roe_flux_moving(left, right, area_normal, grid_flux, gas, entropy_fix);
}

State hllc_flux(const Primitive& left, const Primitive& right, const Vector3& area_normal,
                const Gas& gas) noexcept {
  const double area = norm(area_normal);
  const Vector3 nh{area_normal[0] / area, area_normal[1] / area, area_normal[2] / area};
  const double vn_l = dot(left.velocity, nh);
  const double vn_r = dot(right.velocity, nh);
  const double c_l = sound_speed(left, gas);
  const double c_r = sound_speed(right, gas);
  const RoeAverage avg = roe_average(left, right, gas);
  const double vn_roe = dot(avg.velocity, nh);

  const double s_l = std::min(vn_l - c_l, vn_roe - avg.sound_speed);
  const double s_r = std::max(vn_r + c_r, vn_roe + avg.sound_speed);
  if (s_l >= 0) return physical_flux(left, area_normal, gas);
  if (s_r <= 0) return physical_flux(right, area_normal, gas);

  const double m_l = left.rho * (s_l - vn_l);  // mass flux relative to the left wave
  const double m_r = right.rho * (s_r - vn_r);
  const double s_star = (right.pressure - left.pressure + m_l * vn_l - m_r * vn_r) / (m_l - m_r);

  // Star state of side K (Batten et al. 1997): pressure continuous, normal velocity s_star,
  // tangential velocity and entropy those of side K.
  const auto star_flux = [&](const Primitive& w, double vn, double s, double m) {
    const State u = to_conservative(w, gas);
    const double rho_star = m / (s - s_star);
    const double energy = u[4] / w.rho;
    State u_star{};
    u_star[0] = rho_star;
    for (int d = 0; d < 3; ++d) {
      u_star[d + 1] = rho_star * (w.velocity[d] + (s_star - vn) * nh[d]);
    }
    u_star[4] = rho_star * (energy + (s_star - vn) * (s_star + w.pressure / m));
    const State f = physical_flux(w, area_normal, gas);
    State du{};
    for (int k = 0; k < 5; ++k) du[k] = u_star[k] - u[k];
    return add(f, du, s * area);
  };
  if (s_star >= 0) return star_flux(left, vn_l, s_l, m_l);
  return star_flux(right, vn_r, s_r, m_r);
}

Block convective_jacobian(const State& u, const Vector3& n, const Gas& gas) noexcept {
  const Primitive w = to_primitive(u, gas);
  const double g1 = gas.gamma - 1.0;
  const Vector3& v = w.velocity;
  const double theta = dot(v, n);
  const double phi2 = 0.5 * g1 * dot(v, v);
  const double h = total_enthalpy(w, gas);
  Block a = Block::Zero();
  for (int j = 0; j < 3; ++j) a(0, j + 1) = n[j];
  for (int i = 0; i < 3; ++i) {
    a(i + 1, 0) = -v[i] * theta + phi2 * n[i];
    for (int j = 0; j < 3; ++j) {
      a(i + 1, j + 1) = v[i] * n[j] - g1 * v[j] * n[i] + (i == j ? theta : 0.0);
    }
    a(i + 1, 4) = g1 * n[i];
  }
  a(4, 0) = theta * (phi2 - h);
  for (int j = 0; j < 3; ++j) a(4, j + 1) = h * n[j] - g1 * v[j] * theta;
  a(4, 4) = gas.gamma * theta;
  return a;
}

double spectral_radius(const State& u, const Vector3& normal, const Gas& gas) noexcept {
  const Primitive w = to_primitive(u, gas);
  return std::fabs(dot(w.velocity, normal)) + sound_speed(w, gas) * norm(normal);
}

void flux_jacobians(FluxScheme /*scheme: both use the same linearization*/, const State& left,
                    const State& right, const Vector3& area_normal, const Gas& gas, Block& d_left,
                    Block& d_right) noexcept {
  const double lambda =
      std::max(spectral_radius(left, area_normal, gas), spectral_radius(right, area_normal, gas));
  d_left = 0.5 * convective_jacobian(left, area_normal, gas);
  d_right = 0.5 * convective_jacobian(right, area_normal, gas);
  d_left.diagonal().array() += 0.5 * lambda;
  d_right.diagonal().array() -= 0.5 * lambda;
}

}  // namespace vft::solver
