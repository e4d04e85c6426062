// Small helpers for writing JSON text by hand (flightsim has no JSON library): string escaping
// and numbers in shortest round-trip form, non-finite numbers as null.
#pragma once

#include <string>
#include <string_view>

namespace vft::flightsim::screening {

std::string json_string(std::string_view s);  // with the quotes
std::string json_number(double v);            // "null" for NaN and infinities

}  // namespace vft::flightsim::screening
