// The loadouts of a screening: every combination of the stores allowed at each station (each
// station empty or carrying one of its stores), optionally only those symmetric about the plane
// of symmetry; or an explicit list. Names are the canonical loadout key ("clean" when empty), so
// the same physical loadout always has the same name.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "core/aircraft.hpp"

namespace vft::flightsim::screening {

struct EnumerationOptions {
  // Station name -> stores allowed there for this screening (empty vector: the station's own
  // allowed stores, or the whole library when the station allows any). Stations not named stay
  // empty.
  std::map<std::string, std::vector<std::string>> stations;
  bool symmetric_only = false;  // mirrored stations (y -> -y) carry the same store
  double fuel_fraction = 1.0;   // of every tank
  std::size_t max_loadouts = 10000;
};

// In a stable order: by number of stores, then by canonical key. std::invalid_argument naming
// the station or store for a bad entry, or when more than max_loadouts would result.
std::vector<Loadout> enumerate_loadouts(const AircraftDefinition& aircraft,
                                        const EnumerationOptions& options);

// The station mirrored about the plane of symmetry (same x and z, y negated, within 1 mm), or
// nullptr; a station on the centreline is its own mirror.
const Station* mirror_station(const AircraftDefinition& aircraft, const Station& station);

// "clean" for no stores, else canonical_loadout_key().
std::string loadout_name(const Loadout& loadout);

}  // namespace vft::flightsim::screening
