#pragma once
// A minimal aircraft file (one unit-mass body, a two-station fuselage) with the wing the test
// gives: the text below "[geometry.wing]", which starts on line 15 of the returned text, so that
// tests can name the line numbers of their errors.
#include <string>

namespace vft::solver::geometry {

inline std::string aircraft_with_wing(const std::string& wing_lines) {
  return R"(
[aircraft]
name = "x"
[reference]
area_m2 = 1.0
span_m = 1.0
chord_m = 1.0
[mass]
mass_kg = 1.0
inertia_kg_m2 = { xx = 1.0, yy = 1.0, zz = 1.0 }
[geometry.fuselage]
nose_length_m = 1.0
stations = [{ x_m = 0.0, width_m = 1.0, height_m = 1.0 }, { x_m = -3.0, width_m = 0.5, height_m = 0.5 }]
[geometry.wing]
)" + wing_lines;
}

}  // namespace vft::solver::geometry
