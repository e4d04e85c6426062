#pragma once
// The aircraft's tagged control surfaces as transpiration surfaces of a coupled run, and
// flightsim's generalized deflections mapped onto them (issue 12: the FLCS's elevator, aileron
// and rudder in the CFD flow). Surfaces, named by their mesh markers (solver/geometry's
// <name>_left / <name>_right, or <name> for the vertical tail's):
//   htail_left, htail_right  all-moving: the whole panel about the spanwise axis (mesh +y)
//                            through hinge_chord_fraction of the root chord; both = elevator
//   flaperon_left/_right     about their hinge lines; right = +aileron, left = -aileron (the
//                            aileron's + is a left-wing-down rolling moment: right trailing edge
//                            down, left up), both + the trailing-edge flap
//   rudder                   about its hinge line; = rudder (+ trailing edge left)
//   lef_left, lef_right      leading-edge flaps; = leading-edge flap (+ leading edge down)
// Deflections are + trailing edge down (leading edge down for a leading-edge flap, trailing
// edge left for the rudder) as in the mesher (solver/geometry/aircraft_mesh.cpp), so each hinge
// axis is oriented to make that sense a right-handed rotation. The hinge lines are the aircraft
// file's, on the chord plane of each section (the mean line's offset of a cambered section,
// millimetres, is left out: it moves only the rate term's lever arm, not the rotated normals).
//
// Transpiration is a first-order model, and its error has either sign: for a 25 % flap on a
// NACA 0012 it matches the re-meshed flap to a few per cent; for an all-moving tail turned whole
// it overestimated the lift by 14 % at 1 deg on a NACA 0006 (docs/solver.md), while on the
// coarse fighter the htail at +5 deg gave dCL 0.926 and dCm 0.920 of the re-meshed tail's, 7-8 %
// LOW (bench/htail_transpiration_vs_remesh.sh, docs/validation.md). A coupled run that flies
// the elevator by transpiration carries that error in its control power.
#include <map>
#include <string>
#include <vector>

#include "core/aero_model.hpp"
#include "core/aircraft.hpp"
#include "solver/steady/control_surfaces.hpp"

namespace vft::sweeps {

// Every control surface of the aircraft file's [geometry] (std::invalid_argument naming the
// file when it has none, or a surface without a hinge line).
std::vector<solver::ControlSurface> aircraft_control_surfaces(const AircraftDefinition& aircraft);

// The deflection (rad) of each surface of `surfaces` by name for flightsim's deflections; a
// surface the mapping does not know (a name not listed above) gets none.
std::map<std::string, double> surface_deflections(
    const ControlDeflections& d, const std::vector<solver::ControlSurface>& surfaces);

// Which of flightsim's generalized controls the CFD flow sees (by transpiration): where it does,
// the coupled run adds no fast-model increment for it (no double counting).
struct ControlsInFlow {
  bool elevator = false, aileron = false, rudder = false, leading_edge_flap = false,
       trailing_edge_flap = false;
  [[nodiscard]] bool any() const noexcept {
    return elevator || aileron || rudder || leading_edge_flap || trailing_edge_flap;
  }
  [[nodiscard]] bool all() const noexcept {
    return elevator && aileron && rudder && leading_edge_flap && trailing_edge_flap;
  }
};

// The generalized controls that move the surface `name` in surface_deflections (none for a name
// the mapping does not know).
ControlsInFlow controls_moving(const std::string& name);

// The controls every surface of `surfaces` moves, or'ed.
ControlsInFlow controls_moving(const std::vector<solver::ControlSurface>& surfaces);

// `d` with the controls not in `in_flow` set to `rest` (the mesh's own deflections, 0 for an
// undeflected mesh): the deflections the flow already contains.
ControlDeflections flow_deflections(const ControlDeflections& d, const ControlsInFlow& in_flow,
                                    const ControlDeflections& rest = {});

}  // namespace vft::sweeps
