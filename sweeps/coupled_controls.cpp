#include "sweeps/coupled_controls.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace vft::sweeps {
namespace {

bool is_slip_wall(const solver::SolverCase& c, const std::string& marker) {
  return std::any_of(c.boundaries.begin(), c.boundaries.end(), [&](const auto& b) {
    return b.marker == marker && b.kind == solver::BoundaryKindName::slip_wall;
  });
}

bool all_markers_walls(const solver::SolverCase& c, const solver::ControlSurface& s) {
  return std::all_of(s.markers.begin(), s.markers.end(),
                     [&](const std::string& m) { return is_slip_wall(c, m); });
}

// A control is in the flow when every aircraft surface it moves transpires: half an elevator in
// the flow and the other half as an increment would be neither model.
ControlsInFlow wholly_present(const std::vector<solver::ControlSurface>& aircraft,
                              const std::vector<solver::ControlSurface>& present) {
  const ControlsInFlow wanted = controls_moving(aircraft);
  std::vector<solver::ControlSurface> absent;
  for (const auto& s : aircraft) {
    const bool here = std::any_of(present.begin(), present.end(),
                                  [&](const auto& p) { return p.name == s.name; });
    if (!here) absent.push_back(s);
  }
  const ControlsInFlow missing = controls_moving(absent);
  ControlsInFlow f;
  f.elevator = wanted.elevator && !missing.elevator;
  f.aileron = wanted.aileron && !missing.aileron;
  f.rudder = wanted.rudder && !missing.rudder;
  f.leading_edge_flap = wanted.leading_edge_flap && !missing.leading_edge_flap;
  f.trailing_edge_flap = wanted.trailing_edge_flap && !missing.trailing_edge_flap;
  return f;
}

std::string control_list(const ControlsInFlow& f, bool in) {
  std::vector<std::string> names;
  if (f.elevator == in) names.emplace_back("elevator");
  if (f.aileron == in) names.emplace_back("aileron");
  if (f.rudder == in) names.emplace_back("rudder");
  if (f.leading_edge_flap == in) names.emplace_back("leading-edge flap");
  return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace

CoupledControls choose_coupled_controls(const std::string& requested, bool control_increments,
                                        const std::vector<solver::ControlSurface>& aircraft,
                                        const std::string& aircraft_file,
                                        const solver::SolverCase& c, const SourceLocation& where) {
  if (requested != "auto" && requested != "transpiration" && requested != "increments") {
    throw InputError(
        where, fmt::format("expected auto, transpiration or increments, found '{}'", requested));
  }
  CoupledControls out;
  out.increments = control_increments;
  const std::string stand_in =
      control_increments ? "the fast model's increments" : "nothing (recorded only)";
  if (requested == "transpiration") {
    if (aircraft.empty()) {
      throw InputError(where,
                       "transpiration needs the aircraft file with [geometry] control surfaces "
                       "([flight] aircraft)");
    }
    for (const auto& s : aircraft) {
      for (const auto& m : s.markers) {
        if (!is_slip_wall(c, m)) {
          throw InputError(
              where,
              fmt::format("transpiration of {}'s control surface {}: its marker {} is not "
                          "a slip_wall marker of the case {} (mesh {})",
                          aircraft_file, s.name, m, c.source.string(), c.mesh_file.string()));
        }
      }
    }
  }
  std::vector<solver::ControlSurface> present;
  if (requested != "increments") {
    for (const auto& s : aircraft) {
      if (all_markers_walls(c, s)) present.push_back(s);
    }
  }
  out.in_flow = wholly_present(aircraft, present);
  for (const auto& s : present) {
    const ControlsInFlow moves = controls_moving(s.name);
    const bool in = (moves.elevator && out.in_flow.elevator) ||
                    (moves.aileron && out.in_flow.aileron) ||
                    (moves.rudder && out.in_flow.rudder) ||
                    (moves.leading_edge_flap && out.in_flow.leading_edge_flap);
    if (in) out.surfaces.push_back(s);
  }
  if (out.surfaces.empty()) {
    out.in_flow = {};
    out.mode = control_increments ? "increments" : "recorded";
    const std::string why =
        requested == "increments" ? "asked for (coupling.control_surfaces = \"increments\")"
        : aircraft.empty()
            ? "no aircraft file with control surfaces named"
            : "the mesh has none of " + aircraft_file + "'s control-surface markers as slip walls";
    out.note =
        fmt::format("control deflections act through {}, not in the CFD flow: {}", stand_in, why);
    return out;
  }
  out.mode = "transpiration";
  std::vector<std::string> names;
  for (const auto& s : out.surfaces) names.push_back(s.name);
  out.note = fmt::format("control deflections by transpiration on {} ({})", fmt::join(names, ", "),
                         control_list(out.in_flow, true));
  if (!out.in_flow.all()) {
    const std::string rest = control_list(out.in_flow, false);
    if (!rest.empty()) out.note += fmt::format("; {} through {}", rest, stand_in);
  }
  return out;
}

}  // namespace vft::sweeps
