// One loadout at one flight condition: trim (a failed trim is a finding), bare-airframe linear
// modes and flying-qualities levels, departure parameters, the maneuver set with the FLCS
// engaged and its limit checks, the departure criteria over the alpha range the maneuvers
// reached, and the risk. Independent of every other task (results do not depend on order or
// threads).
#pragma once

#include <memory>

#include "core/aero_model.hpp"
#include "flightsim/propulsion/engine.hpp"
#include "flightsim/screening/screening_result.hpp"
#include "flightsim/screening/screening_spec.hpp"
#include "flightsim/screening/store_increments.hpp"
#include "flightsim/simulation/time_history.hpp"

namespace vft::flightsim::screening {

// What every task shares (read-only): the clean aero model, the engine and, when the store
// increments do not come from the loadout matrix file's tables, their source (then the file's
// [[increments]] are not used).
struct ScreeningModels {
  std::shared_ptr<const AeroModel> clean_aero;
  std::shared_ptr<const Engine> engine;
  std::shared_ptr<const StoreIncrementSource> increments;
};

LoadoutSummary summarize_loadout(const ScreeningSpec& spec, const Loadout& loadout,
                                 const ScreeningModels& models = {});

ConditionResult screen_condition(const ScreeningSpec& spec, const ScreeningModels& models,
                                 std::size_t loadout, std::size_t condition);

// The time history of one maneuver of a task, flown again exactly as the screening flew it
// (for strip charts of the worst maneuvers). std::runtime_error when the trim fails.
TimeHistory fly_maneuver(const ScreeningSpec& spec, const ScreeningModels& models,
                         std::size_t loadout, std::size_t condition, std::size_t maneuver);

}  // namespace vft::flightsim::screening
