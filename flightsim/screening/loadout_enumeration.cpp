#include "flightsim/screening/loadout_enumeration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace vft::flightsim::screening {

const Station* mirror_station(const AircraftDefinition& aircraft, const Station& station) {
  const Eigen::Vector3d m(station.position_m.x(), -station.position_m.y(), station.position_m.z());
  for (const auto& s : aircraft.stations) {
    if ((s.position_m - m).norm() <= 1e-3) return &s;
  }
  return nullptr;
}

std::string loadout_name(const Loadout& loadout) {
  return loadout.stores.empty() ? std::string("clean") : canonical_loadout_key(loadout);
}

namespace {

bool loadout_is_symmetric(const AircraftDefinition& aircraft, const Loadout& loadout) {
  std::map<std::string, std::string> by_station;
  for (const auto& s : loadout.stores) by_station[s.station] = s.store;
  for (const auto& station : aircraft.stations) {
    const Station* m = mirror_station(aircraft, station);
    const auto a = by_station.find(station.name);
    const std::string here = a == by_station.end() ? "" : a->second;
    if (m == nullptr) {
      if (!here.empty()) return false;  // a store on a station without a mirror
      continue;
    }
    const auto b = by_station.find(m->name);
    const std::string there = b == by_station.end() ? "" : b->second;
    if (here != there) return false;
  }
  return true;
}

}  // namespace

std::vector<Loadout> enumerate_loadouts(const AircraftDefinition& aircraft,
                                        const EnumerationOptions& options) {
  // Choices per station, in the aircraft's station order.
  std::vector<std::pair<std::string, std::vector<std::string>>> choices;
  for (const auto& [name, stores] : options.stations) {
    const Station* st = aircraft.find_station(name);
    if (st == nullptr) throw std::invalid_argument(fmt::format("no station '{}'", name));
    std::vector<std::string> list = stores;
    if (list.empty()) list = st->allowed_stores;
    if (list.empty()) {
      for (const auto& [store, type] : aircraft.store_library) list.push_back(store);
    }
    for (const auto& store : list) {
      if (aircraft.find_store(store) == nullptr) {
        throw std::invalid_argument(fmt::format("station '{}': no store '{}'", name, store));
      }
      if (!st->allowed_stores.empty() &&
          std::find(st->allowed_stores.begin(), st->allowed_stores.end(), store) ==
              st->allowed_stores.end()) {
        throw std::invalid_argument(
            fmt::format("station '{}': store '{}' is not allowed there", name, store));
      }
    }
  }
  for (const auto& station : aircraft.stations) {
    const auto it = options.stations.find(station.name);
    if (it == options.stations.end()) continue;
    std::vector<std::string> list = it->second;
    if (list.empty()) list = station.allowed_stores;
    if (list.empty()) {
      for (const auto& [store, type] : aircraft.store_library) list.push_back(store);
    }
    choices.emplace_back(station.name, list);
  }
  // The product, counted first so that a too-large matrix fails before it is built.
  double count = 1;
  for (const auto& [station, list] : choices) count *= static_cast<double>(list.size() + 1);
  const std::size_t limit = std::max<std::size_t>(options.max_loadouts, 1);
  // Symmetric enumeration keeps far fewer; the cap applies to what is kept.
  if (!options.symmetric_only && count > static_cast<double>(limit)) {
    throw std::invalid_argument(fmt::format(
        "{:.0f} loadouts would result, more than max_loadouts = {}", count, options.max_loadouts));
  }
  if (count > 1e7) {
    throw std::invalid_argument(fmt::format("{:.0f} combinations: too many to enumerate", count));
  }
  std::vector<Loadout> out;
  std::vector<std::size_t> index(choices.size(), 0);
  for (;;) {
    Loadout l;
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (index[i] == 0) continue;
      const std::string& store = choices[i].second[index[i] - 1];
      const StoreType* type = aircraft.find_store(store);
      const double fuel = type != nullptr && type->fuel_capacity_kg > 0 ? options.fuel_fraction : 1;
      l.stores.push_back({choices[i].first, store, fuel});
    }
    if (!options.symmetric_only || loadout_is_symmetric(aircraft, l)) {
      l.name = loadout_name(l);
      out.push_back(std::move(l));
      if (out.size() > limit) {
        throw std::invalid_argument(
            fmt::format("more than max_loadouts = {} symmetric loadouts", options.max_loadouts));
      }
    }
    std::size_t i = 0;
    for (; i < choices.size(); ++i) {
      if (++index[i] <= choices[i].second.size()) break;
      index[i] = 0;
    }
    if (i == choices.size()) break;
  }
  std::stable_sort(out.begin(), out.end(), [](const Loadout& a, const Loadout& b) {
    if (a.stores.size() != b.stores.size()) return a.stores.size() < b.stores.size();
    return a.name < b.name;
  });
  return out;
}

}  // namespace vft::flightsim::screening
