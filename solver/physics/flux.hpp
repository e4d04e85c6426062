#pragma once
// Convective fluxes of the Euler equations through a dual face with area-weighted normal n
// (|n| is the face area; the flux is per face, not per unit area).
//
// Numerical fluxes:
//   roe:  Roe's approximate Riemann solver with Harten's entropy fix on the two acoustic waves
//         u.n +- c only. Those are the genuinely nonlinear fields where a sonic expansion would
//         otherwise become an expansion shock; leaving the linearly degenerate (entropy and shear)
//         waves unfixed keeps the exact resolution of stationary contacts and shear layers.
//         An acoustic eigenvalue |lambda| < delta is replaced by (lambda^2 + delta^2) / (2 delta)
//         with delta = entropy_fix * (|u.n| + c)|n| (Roe-averaged): a fraction of the face's
//         spectral radius, so the fix scales with the flow and needs no dimensional constant.
//   hllc: Toro's HLLC (Batten et al. 1997 star states) with Einfeldt's wave speeds
//         S_L = min(u_L.n - c_L, u_roe.n - c_roe), S_R = max(u_R.n + c_R, u_roe.n + c_roe),
//         which bound the physical signal speeds (positively conservative, entropy satisfying).
#include "solver/physics/state.hpp"

namespace vft::solver {

enum class FluxScheme { roe, hllc };

// 0.05 of the spectral radius: wide enough to remove expansion shocks at sonic points, narrow
// enough that only acoustic waves within 5 % of the face's largest wave speed of being sonic get
// extra dissipation (a shock standing exactly on a face is one of them: it is smeared slightly
// more than with the raw Roe flux, the usual price of the fix).
inline constexpr double default_entropy_fix = 0.05;

// F(U).n for the area-weighted normal n.
[[nodiscard]] State physical_flux(const State& u, const Vector3& normal, const Gas& gas) noexcept;
[[nodiscard]] State physical_flux(const Primitive& w, const Vector3& normal,
                                  const Gas& gas) noexcept;

// The numerical flux from left to right through the face with area normal n (pointing from the
// left state to the right one). entropy_fix applies to roe only (see above); 0 switches it off.
[[nodiscard]] State numerical_flux(FluxScheme scheme, const Primitive& left, const Primitive& right,
                                   const Vector3& area_normal, const Gas& gas,
                                   double entropy_fix = default_entropy_fix) noexcept;
[[nodiscard]] State roe_flux(const Primitive& left, const Primitive& right,
                             const Vector3& area_normal, const Gas& gas,
                             double entropy_fix = default_entropy_fix) noexcept;
[[nodiscard]] State hllc_flux(const Primitive& left, const Primitive& right,
                              const Vector3& area_normal, const Gas& gas) noexcept;

// The numerical flux through a moving face (ALE): F(U).n - w U with w = the integral of the grid
// velocity's normal component over the face (m^3/s, the face's swept-volume rate). Roe: the
// same waves with the eigenvalues shifted by -w/|n| (the Roe matrix of the ALE flux is A - w I);
// HLLC: the wave speeds shifted likewise, each region's flux less w times its state. For two equal
// states both reduce to F(U).n - w U exactly, so a uniform flow through a moving mesh whose grid
// fluxes close (the geometric conservation law) has a zero residual. w = 0 gives the fixed-face
// flux's value.
[[nodiscard]] State numerical_flux_ale(FluxScheme scheme, const Primitive& left,
                                       const Primitive& right, const Vector3& area_normal,
                                       double grid_flux, const Gas& gas,
                                       double entropy_fix = default_entropy_fix) noexcept;

// The exact Jacobian d(F(U).n)/dU.
[[nodiscard]] Block convective_jacobian(const State& u, const Vector3& normal,
                                        const Gas& gas) noexcept;

// |u.n| + c |n|: the largest wave speed through the face times its area, for local time steps.
[[nodiscard]] double spectral_radius(const State& u, const Vector3& normal,
                                     const Gas& gas) noexcept;

// The first-order approximate Jacobians of the flux for the implicit operator, the same for
// both schemes (the Rusanov / local Lax-Friedrichs linearization):
//   d_left  = 0.5 (A(U_L).n + lambda I),   d_right = 0.5 (A(U_R).n - lambda I),
//   lambda  = max(spectral_radius(U_L, n), spectral_radius(U_R, n)).
// Every eigenvalue of d_left is >= 0 and every one of d_right <= 0, so the implicit matrix
// (V/dt + sum over faces) is diagonally dominant in the sense that keeps backward Euler stable at
// large CFL; and d_left + d_right = A(U) when U_L = U_R, the exact derivative of the consistent
// flux. It over-estimates the dissipation of the Roe and HLLC fluxes, which slows the Newton-like
// convergence a little but never destabilizes it.
void flux_jacobians(FluxScheme scheme, const State& left, const State& right,
                    const Vector3& area_normal, const Gas& gas, Block& d_left,
                    Block& d_right) noexcept;

}  // namespace vft::solver
