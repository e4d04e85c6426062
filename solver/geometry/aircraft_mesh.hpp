#pragma once
// The parametric aircraft of an aircraft file's [geometry] tables (core/aircraft.hpp) as a
// tagged tetrahedral mesh: fuselage (superellipse stations, ogive nose, flat nozzle exit), wing,
// horizontal and vertical tails with their control surfaces, an inlet, and the stores and pylons
// of a loadout, fused in OpenCASCADE and cut out of a far-field sphere.
//
// Mesh axes: x aft, y right, z up ("x_aft_z_up" in a solver case), metres, origin at the body
// datum: a body-axis point (x, y, z) of the file is (-x, y, -z) in the mesh. Markers: fuselage,
// inlet, nozzle, <surface>_left / <surface>_right (wing, htail), vtail, <control>_left / _right
// (flaperon, lef, ...), rudder (a vtail control), store_<station>, pylon_<station>, farfield.
#include <map>
#include <string>

#include "core/aircraft.hpp"
#include "solver/geometry/mesh_level.hpp"
#include "solver/geometry/mesh_result.hpp"
#include "solver/geometry/mesh_sizing.hpp"

namespace vft::solver::geometry {

inline constexpr const char* kAircraftMeshAxes = "x_aft_z_up";

// Static deflections in degrees, by marker ("flaperon_left", "htail_right", "rudder") or by
// control name for both panels ("flaperon", "htail"); the marker wins. Surfaces not listed keep
// the deflection_deg of the aircraft file.
using Deflections = std::map<std::string, double>;

struct AircraftMeshRequest {
  std::string loadout = "clean";
  Deflections deflections_deg;
  MeshLevel level = MeshLevel::coarse;
};

// The size fields of a level, scaled by the reference chord (docs/geometry.md has the counts).
[[nodiscard]] MeshSizing aircraft_sizing(double reference_chord_m, MeshLevel level);

// The refusals, before any geometry is built: no [geometry] tables, an unknown loadout or one
// that does not fit (core's check_loadout), a control surface or all-moving surface without a
// hinge line, a deflection naming no surface, two stores whose bodies overlap (bounding
// cylinders), a store intersecting a lifting surface. Throws GeometryError naming the aircraft
// file, the loadout and the parts.
void check_aircraft_configuration(const AircraftDefinition& aircraft,
                                  const AircraftMeshRequest& request);

// The hash of everything that determines the mesh (geometry, loadout shapes and positions,
// deflections, level sizes, generator and Gmsh versions): MeshResult::input_hash.
[[nodiscard]] std::string aircraft_mesh_input_hash(const AircraftDefinition& aircraft,
                                                   const AircraftMeshRequest& request);

// Checks (above), builds, meshes and checks the mesh (check_mesh, quality). Throws
// GeometryError.
[[nodiscard]] MeshResult make_aircraft_mesh(const AircraftDefinition& aircraft,
                                            const AircraftMeshRequest& request,
                                            const MeshOutputOptions& output = {});

// One right panel of a lifting surface (its control surfaces and deflections ignored) alone in
// a sphere of 20 root chords: markers "surface" and "farfield". The check of the surface
// geometry against lifting_surface_panel_area.
[[nodiscard]] MeshResult make_lifting_surface_mesh(const LiftingSurfaceSpec& surface,
                                                   MeshLevel level,
                                                   const MeshOutputOptions& output = {});

// The exact area of one panel's parametric surface: the ruled surface between the root and tip
// sections of the analytic NACA section (upper and lower surfaces, by 2-D Gauss quadrature) plus
// the flat root and tip faces. NACA sections only (std::invalid_argument otherwise).
[[nodiscard]] double lifting_surface_panel_area(const LiftingSurfaceSpec& surface);

}  // namespace vft::solver::geometry
