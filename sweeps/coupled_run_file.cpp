#include "sweeps/coupled_run_file.hpp"

#include "core/toml_reader.hpp"

namespace vft::sweeps {
namespace {

// The file `table.key` names, relative to the coupled-run file's folder unless absolute; the
// error names the key and says what was expected when there is no such file.
std::filesystem::path existing_file_beside(const TomlTable& table, const std::string& key,
                                           const std::filesystem::path& run_file,
                                           const std::string& expected) {
  std::filesystem::path f(table.string(key));
  if (f.is_relative()) f = std::filesystem::absolute(run_file).parent_path() / f;
  if (!std::filesystem::is_regular_file(f)) {
    throw table.error(key,
                      "expected " + expected + ", found no file " + f.lexically_normal().string());
  }
  return f.lexically_normal();
}

}  // namespace

CoupledRunSpec read_coupled_run_file(const std::filesystem::path& path) {
  const TomlDocument doc = TomlDocument::parse_file(path);
  const TomlTable root = doc.root();
  CoupledRunSpec s;
  s.source = path;
  // [flight] is what flightsim flies; a [controller] library flies the mesh without it.
  if (!root.contains("flight") && !root.contains("controller")) {
    throw root.error("expected a [flight] table (or a [controller] library)");
  }
  if (const auto flight = root.optional_table("flight")) {
    s.mach = flight->number("mach", NumberBounds::closed(0.05, 0.95));
    s.altitude_m = flight->number_or("altitude_m", s.altitude_m, NumberBounds::closed(-500, 20000));
    s.maneuver = flight->string_or("maneuver", s.maneuver);
    if (const auto p = flight->optional_table("maneuver_parameters")) {
      for (const auto& key : p->keys()) s.maneuver_parameters[key] = p->number(key);
    }
    s.flcs = flight->choice_or("flcs", {"f16", "lqr", "none"}, s.flcs);
    s.aero = flight->string_or("aero", s.aero);
    if (flight->contains("aero_model")) {
      if (flight->contains("aero")) {
        throw flight->error("aero_model",
                            "give either aero (a built-in model) or aero_model (a model file), "
                            "not both");
      }
      s.aero_model_file = existing_file_beside(*flight, "aero_model", path,
                                               "an aero model file (JSON, `vft surrogate fit`)");
    }
    s.engine = flight->string_or("engine", s.engine);
    s.xcg = flight->number_or("xcg", s.xcg, NumberBounds::closed(0.1, 0.6));
    if (flight->contains("aircraft")) {
      s.aircraft_file = existing_file_beside(
          *flight, "aircraft", path, "the aircraft file (TOML with [geometry] control surfaces)");
    }
  }
  if (const auto c = root.optional_table("coupling")) {
    s.duration_s = c->number_or("duration_s", s.duration_s, NumberBounds::positive());
    s.time_step_s = c->number_or("time_step_s", s.time_step_s, NumberBounds::closed(1e-5, 0.1));
    s.corrector_passes =
        static_cast<int>(c->integer_or("corrector_passes", 0, NumberBounds::closed(0, 5)));
    s.control_mode =
        c->choice_or("control_surfaces", {"auto", "transpiration", "increments"}, s.control_mode);
    if (s.control_mode == "transpiration" && s.aircraft_file.empty()) {
      throw c->error("control_surfaces",
                     "transpiration needs [flight] aircraft (the aircraft file with the hinge "
                     "lines of the mesh's control surfaces)");
    }
    s.control_increments = c->boolean_or("control_increments", s.control_increments);
    s.integration_step_s =
        c->number_or("integration_step_s", s.integration_step_s, NumberBounds::closed(1e-5, 0.1));
    s.max_inner_iterations = static_cast<int>(c->integer_or(
        "max_inner_iterations", s.max_inner_iterations, NumberBounds::closed(1, 500)));
    s.inner_drop_orders =
        c->number_or("inner_drop_orders", s.inner_drop_orders, NumberBounds::closed(0.5, 12));
    s.inner_freeze_limiter_after = static_cast<int>(c->integer_or(
        "inner_freeze_limiter_after", s.inner_freeze_limiter_after, NumberBounds::closed(-1, 500)));
    if (const auto cg = c->optional_number_array("cg_mesh_m", 3)) {
      s.cg_mesh_m = std::array<double, 3>{(*cg)[0], (*cg)[1], (*cg)[2]};
    }
    s.checkpoint_every =
        static_cast<int>(c->integer_or("checkpoint_every", 0, NumberBounds::nonnegative()));
    s.restart = c->boolean_or("restart", false);
    s.inlet_marker = c->string_or("inlet_marker", "");
    s.nozzle_marker = c->string_or("nozzle_marker", "");
  }
  if (const auto t = root.optional_table("cfd_trim")) {
    s.cfd_trim = t->boolean_or("enabled", true);
    s.cfd_trim_max_iterations = static_cast<int>(
        t->integer_or("max_iterations", s.cfd_trim_max_iterations, NumberBounds::closed(1, 50)));
    s.cfd_trim_force_tolerance = t->number_or("force_tolerance", s.cfd_trim_force_tolerance,
                                              NumberBounds::closed(1e-8, 0.5));
    s.cfd_trim_cm_tolerance =
        t->number_or("cm_tolerance", s.cfd_trim_cm_tolerance, NumberBounds::closed(1e-9, 0.1));
  }
  if (const auto c = root.optional_table("controller")) {
    s.controller_library = c->string("library");
    std::filesystem::path lib(s.controller_library);
    // Relative to this file, made absolute: dlopen searches the system's library paths, not the
    // working directory, for a bare file name.
    if (lib.is_relative()) lib = std::filesystem::absolute(path).parent_path() / lib;
    if (!std::filesystem::is_regular_file(lib)) {
      throw c->error("library", "expected a controller shared library, found no file " +
                                    lib.lexically_normal().string());
    }
    s.controller_library = lib.lexically_normal().string();
    s.controller_options = c->string_or("options", "");
  }
  doc.reject_unknown_keys();
  return s;
}

}  // namespace vft::sweeps
