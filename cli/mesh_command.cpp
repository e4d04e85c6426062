// `vft mesh`: tetrahedral meshes with Gmsh (docs/geometry.md).
//   vft mesh AIRCRAFT.toml --config two_tanks --deflection flaperon=10 --level coarse -o f.msh
//   vft mesh --onera-m6 geom_oneram6.IGS --level coarse -o m6.msh
//   vft mesh --cad body.step --marker-map 1=wing,2=wing,3=flap --level medium -o body.msh
// Each writes OUT.msh (Gmsh v4.1), OUT.su2 next to it and OUT_surface.vtu (the body markers, for
// ParaView), an aircraft also OUT_surface.png (scripts/mesh-picture with Debian's python3-
// matplotlib, /usr/bin/python3), and
// prints the node and cell counts, each marker's area and the input hash.
// Exit status 0, or non-zero with one line naming the file and the problem.
#include <fmt/format.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/aircraft_file.hpp"
#include "solver/geometry/aircraft_mesh.hpp"
#include "solver/geometry/cad_mesh.hpp"
#include "solver/geometry/geometry_error.hpp"
#include "solver/geometry/mesh_level.hpp"
#include "solver/geometry/onera_m6.hpp"
#include "solver/geometry/surface_measures.hpp"
#include "solver/mesh/write_vtu.hpp"

namespace vft::cli {
namespace {

namespace geo = solver::geometry;

struct MeshOptions {
  std::string aircraft;
  std::string config = "clean";
  std::vector<std::string> stores;  // STATION=STORE[@FUEL] entries: a loadout not in the file
  std::vector<std::string> deflections;
  bool picture = true;
  std::string onera_m6;
  std::string cad;
  std::vector<std::string> marker_map;
  std::string default_marker = "wall";
  bool full = false;
  double scale_to_m = 1e-3;
  double sew_tolerance_m = 2e-5;
  double drop_faces_larger_than_m = 0;
  double reference_length_m = 0;
  double farfield_factor = 20;
  std::string level = "coarse";
  std::string output;
  bool verbose = false;
  int threads = 1;
};

// "FACE=MARKER" -> (face, marker); std::invalid_argument naming the expected form.
std::pair<int, std::string> parse_marker_entry(const std::string& text) {
  const auto eq = text.find('=');
  std::size_t used = 0;
  int face = 0;
  try {
    face = std::stoi(text.substr(0, eq), &used);
  } catch (const std::exception&) {
    used = std::string::npos;
  }
  if (eq == std::string::npos || used != eq || eq + 1 >= text.size() || face < 1) {
    throw std::invalid_argument(fmt::format(
        "--marker-map '{}': expected FACE=MARKER with FACE a face number >= 1, e.g. 3=flap", text));
  }
  return {face, text.substr(eq + 1)};
}

geo::CadMeshOptions cad_options(const MeshOptions& o, geo::MeshLevel level) {
  if (!o.onera_m6.empty()) return geo::onera_m6_options(level, o.onera_m6);
  geo::CadMeshOptions c;
  c.file = o.cad;
  c.scale_to_m = o.scale_to_m;
  c.sew_tolerance_m = o.sew_tolerance_m;
  c.drop_faces_larger_than_m = o.drop_faces_larger_than_m;
  for (const auto& entry : o.marker_map) {
    const auto [face, marker] = parse_marker_entry(entry);
    if (!c.marker_by_face.emplace(face, marker).second) {
      throw std::invalid_argument(fmt::format("--marker-map: face {} is given twice", face));
    }
  }
  c.default_marker = o.default_marker;
  c.half_model = !o.full;
  c.reference_length_m = o.reference_length_m;
  c.farfield_radius_factor = o.farfield_factor;
  // The ONERA M6 level's sizes, scaled from its root chord to this body's reference length.
  if (!(o.reference_length_m > 0)) {
    throw std::invalid_argument(
        "vft mesh --cad: give --reference-length (metres): the mesh "
        "sizes and the far-field radius scale with it");
  }
  geo::MeshSizing& z = c.sizing;
  z = geo::onera_m6_options(level, "").sizing;
  const double k = o.reference_length_m / geo::kOneraM6RootChord;
  for (double* length : {&z.surface_size_m, &z.edge_size_m, &z.edge_distance_m, &z.edge_blend_m,
                         &z.farfield_size_m}) {
    *length *= k;
  }
  c.description = fmt::format("{} {}", o.cad, geo::name(level));
  return c;
}

// "NAME=DEG" -> (name, degrees); std::invalid_argument naming the expected form.
std::pair<std::string, double> parse_deflection(const std::string& text) {
  const auto eq = text.find('=');
  std::size_t used = 0;
  double deg = 0;
  if (eq != std::string::npos && eq > 0) {
    try {
      deg = std::stod(text.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
  }
  if (eq == std::string::npos || eq == 0 || used == 0 || eq + 1 + used != text.size()) {
    throw std::invalid_argument(fmt::format(
        "--deflection '{}': expected SURFACE=DEGREES, e.g. flaperon_left=10 or htail=-5", text));
  }
  return {text.substr(0, eq), deg};
}

geo::MeshResult mesh_aircraft(const MeshOptions& o, geo::MeshLevel level,
                              const geo::MeshOutputOptions& output) {
  AircraftDefinition aircraft = read_aircraft_file(o.aircraft);
  geo::AircraftMeshRequest request;
  request.loadout = o.config;
  if (!o.stores.empty()) {
    // A loadout given store by store (as campaigns' and the screening's `stores = [...]`): named by
    // its entries, so the mesh says what it carries; the mesh's input hash depends on the placed
    // stores only, so it is the same mesh as a named loadout with the same stores.
    Loadout l;
    l.name.clear();
    for (const auto& text : o.stores) {
      try {
        l.stores.push_back(parse_store_load(text));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("--stores '{}': {}", text, e.what()));
      }
      l.name += (l.name.empty() ? "" : ",") + text;
    }
    aircraft.loadouts[l.name] = l;
    request.loadout = l.name;
  }
  request.level = level;
  for (const auto& entry : o.deflections) {
    const auto [surface, deg] = parse_deflection(entry);
    if (!request.deflections_deg.emplace(surface, deg).second) {
      throw std::invalid_argument(fmt::format("--deflection: '{}' is given twice", surface));
    }
  }
  try {
    return geo::make_aircraft_mesh(aircraft, request, output);
  } catch (const geo::GeometryError& e) {
    // A refused configuration or an unusable mesh is the user's to fix: "vft: error", status 2.
    throw std::invalid_argument(e.what());
  }
}

void run_mesh(const MeshOptions& o) {
  if (int(!o.aircraft.empty()) + int(!o.onera_m6.empty()) + int(!o.cad.empty()) != 1) {
    throw std::invalid_argument(
        "vft mesh: give exactly one of AIRCRAFT.toml, --onera-m6 IGES or --cad FILE");
  }
  const geo::MeshLevel level = geo::parse_mesh_level(o.level);
  geo::MeshOutputOptions output;
  output.msh_path = o.output;
  output.verbose = o.verbose;
  output.threads = o.threads;
  const geo::MeshResult r = o.aircraft.empty() ? geo::mesh_cad_file(cad_options(o, level), output)
                                               : mesh_aircraft(o, level, output);

  std::vector<std::string> body;
  for (const auto& marker : r.mesh.markers) {
    if (marker.name != "farfield" && marker.name != "symmetry") body.push_back(marker.name);
  }
  std::filesystem::path surface = o.output;
  surface.replace_extension();
  surface += "_surface.vtu";
  solver::write_surface_vtu(surface, r.mesh, body);

  std::filesystem::path su2 = o.output;
  su2.replace_extension(".su2");
  std::cout << fmt::format("{}: {} nodes, {} tetrahedra ({}, {:.1f} s geometry, {:.1f} s mesh)\n",
                           r.mesh.source, r.mesh.node_count(), r.mesh.cell_count(), o.level,
                           r.geometry_seconds, r.meshing_seconds);
  std::cout << fmt::format("far field radius {:.3f} m = {:.1f} reference lengths of {:.4f} m\n",
                           r.farfield_radius_m, r.farfield_radius_m / r.reference_length_m,
                           r.reference_length_m);
  for (const auto& marker : r.mesh.markers) {
    std::cout << fmt::format(
        "  marker {:<12} {:>7} faces  area {:.6g} m^2 (geometry {:.6g})\n", marker.name,
        marker.face_count(), geo::marker_area(r.mesh, marker.name),
        r.exact_area_m2.count(marker.name) ? r.exact_area_m2.at(marker.name) : 0.0);
  }
  std::cout << r.quality.summary();
  std::cout << fmt::format("input hash {}\nwrote {}, {}, {}\n", r.input_hash, o.output,
                           su2.string(), surface.string());
  if (!o.aircraft.empty() && o.picture) {
    std::filesystem::path png = surface;
    png.replace_extension(".png");
    std::string names;
    for (const auto& m : r.mesh.markers) names += (names.empty() ? "" : ",") + m.name;
    const std::string command = fmt::format(
        "/usr/bin/python3 '{}/scripts/mesh-picture' '{}' '{}' --names '{}' --title '{}'",
        VFT_SOURCE_DIR, surface.string(), png.string(), names, r.mesh.source);
    if (std::system(command.c_str()) != 0) {
      throw std::runtime_error("vft mesh: the picture failed: " + command);
    }
    std::cout << fmt::format("wrote {}\n", png.string());
  }
}

}  // namespace

void register_mesh_command(CLI::App& app) {
  auto opt = std::make_shared<MeshOptions>();
  CLI::App* cmd = app.add_subcommand(
      "mesh",
      "Tetrahedral mesh with Gmsh: a parametric aircraft, the ONERA M6 validation wing or a "
      "STEP/IGES body");
  cmd->add_option("aircraft", opt->aircraft,
                  "Aircraft file with [geometry] tables (examples/aircraft/generic_fighter.toml)");
  auto* config = cmd->add_option("--config", opt->config, "Aircraft: the loadout to mesh")
                     ->capture_default_str();
  cmd->add_option("--stores", opt->stores,
                  "Aircraft: the stores to mesh instead of a named loadout, STATION=STORE[@FUEL] "
                  "comma-separated (4=tank_370gal@1,9=aim9), as campaigns' stores = [...]")
      ->delimiter(',')
      ->excludes(config);
  cmd->add_option("--deflection", opt->deflections,
                  "Aircraft: SURFACE=DEG static deflections, comma-separated (flaperon_left=10, "
                  "htail=-5, rudder=5)")
      ->delimiter(',');
  cmd->add_flag("--picture,!--no-picture", opt->picture,
                "Aircraft: a PNG picture of the surface (default; --no-picture: none)");
  cmd->add_option("--onera-m6", opt->onera_m6,
                  "The ONERA M6 IGES (data/meshes/onera_m6/geom_oneram6.IGS, copied from "
                  "../shared/validation/onera_m6)");
  cmd->add_option("--cad", opt->cad, "A STEP or IGES body to mesh");
  cmd->add_option("--marker-map", opt->marker_map,
                  "FACE=MARKER, comma-separated: face numbers as Gmsh imports the file")
      ->delimiter(',');
  cmd->add_option("--default-marker", opt->default_marker, "Marker of unmapped body faces")
      ->capture_default_str();
  cmd->add_flag("--full", opt->full, "A full body in a sphere (default: half model on y = 0)");
  cmd->add_option("--scale", opt->scale_to_m, "File length unit in metres (Gmsh gives mm)")
      ->capture_default_str();
  cmd->add_option("--sew-tolerance", opt->sew_tolerance_m, "Gap between faces to sew, metres")
      ->capture_default_str();
  cmd->add_option("--drop-faces-larger-than", opt->drop_faces_larger_than_m,
                  "Ignore faces larger than this (a far field in the file), metres");
  cmd->add_option("--reference-length", opt->reference_length_m,
                  "Reference length, metres (--cad: required; sizes scale with it)");
  cmd->add_option("--farfield", opt->farfield_factor, "Far-field radius / reference length (>= 20)")
      ->capture_default_str();
  cmd->add_option("--level", opt->level, "coarse, medium or fine")->capture_default_str();
  cmd->add_option("-o,--output", opt->output, "Output .msh (the .su2 and _surface.vtu beside it)")
      ->required();
  cmd->add_flag("--verbose", opt->verbose, "Gmsh's progress on the terminal");
  cmd->add_option("--threads", opt->threads, "Gmsh threads (1: reproducible)")
      ->capture_default_str();
  cmd->callback([opt] { run_mesh(*opt); });
}

}  // namespace vft::cli
