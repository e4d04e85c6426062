// The aircraft file (TOML): reference geometry, basic mass properties, store library, stations
// and named loadouts. The format is documented in docs/file-formats.md#aircraft; every error is
// an InputError naming file, line and key.
#pragma once

#include <filesystem>
#include <string>

#include "core/aircraft.hpp"
#include "core/toml_reader.hpp"

namespace vft {

AircraftDefinition read_aircraft_file(const std::filesystem::path& path);

// The same from an already parsed table (the aircraft section of a larger file, or a test).
// Does not check unknown keys: the caller owns the document. `source_file` resolves relative
// paths in it (an airfoil coordinate file).
AircraftDefinition read_aircraft(const TomlTable& root,
                                 const std::filesystem::path& source_file = {});

// "STATION=STORE" or "STATION=STORE@FUEL_FRACTION", as given on the command line.
// Throws std::invalid_argument with the expected form.
StoreLoad parse_store_load(const std::string& text);

}  // namespace vft
