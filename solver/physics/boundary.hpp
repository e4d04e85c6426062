#pragma once
// Boundary conditions as boundary fluxes at a node: given the node's interior state (nodal or
// reconstructed) and its outward area-weighted boundary normal n, the flux leaving the control
// volume through its share of the boundary.
//
//   slip_wall, symmetry   pressure only: (0, p n, 0) with p the interior pressure. No mass or
//                         energy crosses the face whatever the interior velocity, so the wall is
//                         impermeable exactly (the tangency is imposed weakly through the flux).
//   farfield              characteristic: a boundary state from the 1-D Riemann invariants
//                         normal to the face, R+ = u.n + 2c/(gamma-1) from the interior and
//                         R- = u.n - 2c/(gamma-1) from the free stream when subsonic, entropy and
//                         tangential velocity from the upwind side; all from the free stream for
//                         supersonic inflow, all from the interior for supersonic outflow.
//   subsonic_inflow       total pressure, total temperature and flow direction fixed, R+ from
//                         the interior (an engine nozzle exit, a wind-tunnel inlet).
//   subsonic_outflow      static pressure fixed; entropy and R+ from the interior (so the normal
//                         velocity adapts to the pressure drop), tangential velocity extrapolated.
//                         An interior that is already supersonic outward is extrapolated whole.
//   supersonic_inflow     everything from the free stream.
//   supersonic_outflow    everything from the interior.
// Every kind except the walls returns the physical flux of its boundary state. The boundary state
// is already the upwind solution of the face's linearized Riemann problem (incoming information
// from outside, outgoing from inside), so a second Riemann solve between interior and boundary
// state would only add dissipation; and the free stream passes through a far field exactly.
#include <limits>

#include "solver/physics/state.hpp"

namespace vft::solver {

enum class BoundaryKind {
  slip_wall,
  symmetry,
  farfield,
  subsonic_inflow,
  subsonic_outflow,
  supersonic_inflow,
  supersonic_outflow
};

struct BoundaryData {
  Primitive freestream;  // farfield, supersonic_inflow
  // subsonic_inflow: total pressure (Pa), total temperature (K), the direction of the incoming
  // flow (into the domain; normalized where it is used).
  double total_pressure = 0;
  double total_temperature = 0;
  Vector3 flow_direction{1, 0, 0};
  double static_pressure = 0;  // subsonic_outflow (Pa)
  // subsonic_outflow: if set (kg/s), the driver adjusts static_pressure with
  // update_outflow_pressure until the boundary's mass flow matches it.
  double target_mass_flow = std::numeric_limits<double>::quiet_NaN();
};

// The state on the boundary side of the face (the walls return the interior state).
[[nodiscard]] Primitive boundary_state(BoundaryKind kind, const BoundaryData& data,
                                       const Primitive& interior, const Vector3& area_normal,
                                       const Gas& gas) noexcept;

[[nodiscard]] State boundary_flux(BoundaryKind kind, const BoundaryData& data,
                                  const State& interior, const Vector3& area_normal,
                                  const Gas& gas) noexcept;

// The boundary flux through a moving face (ALE), grid_flux = the integral of the grid velocity's
// normal component over the face (m^3/s). Walls: (0, p n, p w), impermeable to the moving face.
// The other kinds: the boundary state of the fixed-face relations solved in the frame of the face
// (interior and free-stream velocities less the face's normal velocity, then added back), and
// F(U_b).n - w U_b. The far field is then the characteristic condition relative to the face, and a
// uniform free stream passes through it exactly. Total and static conditions of the in/outflow
// kinds are taken as given in that frame (meant for fixed inlets and nozzles; the forced
// oscillations move walls and far fields only).
[[nodiscard]] State boundary_flux_ale(BoundaryKind kind, const BoundaryData& data,
                                      const State& interior, const Vector3& area_normal,
                                      double grid_flux, const Gas& gas) noexcept;
// d boundary_flux_ale / d interior: exact for the walls, central differences otherwise (as
// boundary_flux_jacobian).
void boundary_flux_jacobian_ale(BoundaryKind kind, const BoundaryData& data, const State& interior,
                                const Vector3& area_normal, double grid_flux, const Gas& gas,
                                Block& d_interior) noexcept;

// A slip wall deflected by transpiration (a control surface): the geometry stays, but the flow
// sees the wall's unit normal rotated to `deflected_normal` and the wall moving with
// `surface_velocity` (m/s, from the deflection rate). The boundary state keeps the interior
// density and pressure and takes the interior velocity less its component along the deflected
// normal relative to the wall, u_b = u - ((u - v_face - v_s) . m) m (m the deflected unit normal,
// v_face = grid_flux n / |n|^2 the face's own normal velocity), so the flow is tangent to the
// deflected moving wall; the flux is that state's F(U_b).n - w U_b through the actual face: the
// transpiration mass flux rho u_b . n, which makes the undeflected face act as the deflected one
// to first order in the deflection. With m = n / |n| and v_s = 0 it is exactly the (ALE) slip
// wall's (0, p n, p w). Only the face's normal velocity is known here, so on a moving mesh the
// tangential grid velocity's share of (v_face . m) is left out: an error of order deflection x
// tangential grid speed.
[[nodiscard]] State transpiration_wall_flux(const State& interior, const Vector3& area_normal,
                                            double grid_flux, const Vector3& deflected_normal,
                                            const Vector3& surface_velocity,
                                            const Gas& gas) noexcept;
// d transpiration_wall_flux / d interior by central differences (as boundary_flux_jacobian).
void transpiration_wall_flux_jacobian(const State& interior, const Vector3& area_normal,
                                      double grid_flux, const Vector3& deflected_normal,
                                      const Vector3& surface_velocity, const Gas& gas,
                                      Block& d_interior) noexcept;

// d boundary_flux / d interior. Exact for the walls (d(p n)/dU = n (dp/dU)^T); central finite
// differences for the other kinds, whose boundary states involve branches (sub/supersonic,
// in/outflow) that make an analytic linearization long and fragile. Boundary nodes are few, so
// the 10 extra flux evaluations per node cost little. Each conservative variable is stepped by
// h = 1e-5 times its own scale (rho; rho (|u| + c) for momenta; rho E): the central difference
// error ~ h^2 |f'''| + eps |f| / h is smallest near h ~ eps^(1/3) ~ 6e-6 of the scale.
void boundary_flux_jacobian(BoundaryKind kind, const BoundaryData& data, const State& interior,
                            const Vector3& area_normal, const Gas& gas, Block& d_interior) noexcept;

// The next static pressure of a mass-flow-controlled outflow: raising the back pressure lowers
// the mass flow, so p_new = p (1 + relaxation (measured / target - 1)), with the change limited to
// a factor of 2 either way so that one bad measurement cannot drive p to zero or infinity.
// relaxation in (0, 1]; target_mass_flow > 0 and every value finite, else std::runtime_error.
[[nodiscard]] double update_outflow_pressure(double current_pressure, double measured_mass_flow,
                                             double target_mass_flow, double relaxation);

}  // namespace vft::solver
