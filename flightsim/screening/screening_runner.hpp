// The screening of every loadout at every condition on a pool of std::threads. Each (loadout,
// condition) task is independent and its result lands at its own index, so the results do not
// depend on the number of threads or on scheduling; flags are applied afterwards, on all
// results together.
#pragma once

#include <cstdint>
#include <functional>

#include "flightsim/screening/screen_condition.hpp"

namespace vft::flightsim::screening {

struct RunnerOptions {
  unsigned threads = 0;  // 0: std::thread::hardware_concurrency()
  // Called from the calling thread about every 100 ms and at the end with the tasks done so
  // far (progress bar); may be empty.
  std::function<void(std::int64_t done, std::int64_t total)> progress;
};

ScreeningResults run_screening(const ScreeningSpec& spec, const ScreeningModels& models,
                               const RunnerOptions& options = {});

// Flags by the spec's threshold and top-N (ties in risk broken by loadout, then condition).
void apply_flags(const FlagOptions& flags, ScreeningResults& results);

// The clean aero model and engine of a spec whose aero is an F-16 table model.
// std::invalid_argument for a surrogate spec (the caller loads those: flightsim never reads
// surrogate files).
ScreeningModels table_models(const ScreeningSpec& spec);

}  // namespace vft::flightsim::screening
