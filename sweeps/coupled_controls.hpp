#pragma once
// How a flightsim coupled run's control deflections act (docs/coupled.md "Control surfaces"):
// by transpiration on the mesh's control-surface markers (the aircraft file's [geometry]
// surfaces, sweeps/coupled_surfaces.hpp), or through the fast model's increments added to the
// CFD coefficients (the stand-in when the mesh has no such markers), or not at all (recorded).
//   requested "auto" (the default): transpiration for every generalized control (elevator,
//     aileron, rudder, leading-edge flap) whose surfaces are all slip-wall markers of the mesh;
//     the others get increments; with no aircraft surfaces or none of their markers in the mesh,
//     increments for all (a NACA stand-in's mesh), said in `note`;
//   "transpiration": every surface of the aircraft must be a slip-wall marker of the mesh
//     (InputError at `where` naming the surface and marker otherwise);
//   "increments": no transpiration.
// `control_increments` false turns the increments off (the controls not in the flow are then
// recorded only).
#include <string>
#include <vector>

#include "core/error.hpp"
#include "solver/case/case_file.hpp"
#include "solver/steady/control_surfaces.hpp"
#include "sweeps/coupled_surfaces.hpp"

namespace vft::sweeps {

struct CoupledControls {
  std::vector<solver::ControlSurface> surfaces;  // those that transpire
  ControlsInFlow in_flow;                        // the controls the flow sees through them
  bool increments = true;  // the fast model's increments for the controls not in the flow
  std::string mode;        // "transpiration" (some surface transpires), "increments", "recorded"
  std::string note;        // one line for the run's output: what acts how, and why
};

// `aircraft_surfaces`: the aircraft file's (empty: none named); `aircraft_file` names it in
// messages; the mesh's markers are the case's boundaries (the solver checks that they are the
// mesh's). InputError at `where` for an unknown mode, transpiration without surfaces, or a
// surface marker that is not a slip wall of the case when transpiration is asked explicitly.
CoupledControls choose_coupled_controls(
    const std::string& requested, bool control_increments,
    const std::vector<solver::ControlSurface>& aircraft_surfaces, const std::string& aircraft_file,
    const solver::SolverCase& solver_case, const SourceLocation& where);

}  // namespace vft::sweeps
