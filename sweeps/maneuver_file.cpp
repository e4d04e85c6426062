// The maneuver file of a prescribed-maneuver replay (sweeps/maneuver_replay.hpp).
#include "core/toml_reader.hpp"
#include "sweeps/maneuver_replay.hpp"

namespace vft::sweeps {

ManeuverSpec read_maneuver_file(const std::filesystem::path& path) {
  const TomlDocument doc = TomlDocument::parse_file(path);
  const TomlTable root = doc.root();
  ManeuverSpec s;
  s.source = path;
  const TomlTable m = root.table("maneuver");
  const std::filesystem::path history = m.string("history");
  s.history = history.is_absolute() ? history : path.parent_path() / history;
  s.time_step_s = m.number("time_step_s", NumberBounds::closed(1e-6, 1.0));
  s.start_time_s = m.optional_number("start_time_s");
  s.end_time_s = m.optional_number("end_time_s");
  s.max_inner_iterations = static_cast<int>(
      m.integer_or("max_inner_iterations", s.max_inner_iterations, NumberBounds::closed(1, 1000)));
  s.inner_drop_orders =
      m.number_or("inner_drop_orders", s.inner_drop_orders, NumberBounds::closed(0.1, 14));
  s.inner_freeze_limiter_after = static_cast<int>(m.integer_or(
      "inner_freeze_limiter_after", s.inner_freeze_limiter_after, NumberBounds::closed(-1, 1000)));
  s.bdf2 = m.choice_or("time_scheme", {"bdf2", "bdf1"}, "bdf2") == "bdf2";
  for (const TomlTable& t : root.table_array("surfaces")) {
    ReplaySurface r;
    r.name = t.string("name");
    if (r.name.empty()) throw t.error("name", "expected a surface name");
    r.markers = t.string_array("markers");
    if (r.markers.empty()) throw t.error("markers", "expected at least one wall marker");
    const auto point = t.number_array("hinge_point_m", 3);
    const auto axis = t.number_array("hinge_axis", 3);
    for (int k = 0; k < 3; ++k) {
      r.hinge_point_m[k] = point[k];
      r.hinge_axis[k] = axis[k];
    }
    if (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2] < 1e-24) {
      throw t.error("hinge_axis", "expected a nonzero direction");
    }
    r.column = t.string("column");
    s.surfaces.push_back(r);
  }
  doc.reject_unknown_keys();
  return s;
}

}  // namespace vft::sweeps
