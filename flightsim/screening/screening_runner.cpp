#include "flightsim/screening/screening_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "flightsim/f16_models.hpp"

namespace vft::flightsim::screening {

ScreeningModels table_models(const ScreeningSpec& spec) {
  if (spec.surrogate_file) {
    throw std::invalid_argument("the screening's aero is a surrogate model file: load it first");
  }
  return {make_f16_aero(spec.aero_model), make_f16_engine(spec.engine), nullptr};
}

ScreeningResults run_screening(const ScreeningSpec& spec, const ScreeningModels& models,
                               const RunnerOptions& options) {
  ScreeningResults out;
  for (const auto& l : spec.loadouts)
    out.loadouts.push_back(summarize_loadout(spec, l.loadout, models));
  const std::size_t nc = spec.conditions.size();
  const std::size_t total = spec.loadouts.size() * nc;
  out.conditions.resize(total);

  std::atomic<std::size_t> next{0};
  std::atomic<std::int64_t> done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= total) return;
      try {
        out.conditions[i] = screen_condition(spec, models, i / nc, i % nc);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = total;  // stop handing out tasks
      }
      done.fetch_add(1);
    }
  };
  unsigned n = options.threads ? options.threads : std::thread::hardware_concurrency();
  n = std::max(1u, std::min<unsigned>(n, static_cast<unsigned>(std::max<std::size_t>(total, 1))));
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < n; ++k) pool.emplace_back(worker);
  const auto total_i = static_cast<std::int64_t>(total);
  while (options.progress && done.load() < total_i) {
    {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (failure) break;
    }
    options.progress(done.load(), total_i);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (options.progress) options.progress(done.load(), total_i);
  return out;
}

void apply_flags(const FlagOptions& flags, ScreeningResults& results) {
  auto& c = results.conditions;
  for (auto& r : c) {
    r.flagged = r.risk >= flags.risk_threshold;
    r.flag_reason = r.flagged ? "threshold" : "";
  }
  if (flags.top_n <= 0) return;
  std::vector<std::size_t> order(c.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return ranks_above(c[a].risk, c[a].severity, c[b].risk, c[b].severity);
  });
  const auto n = std::min(order.size(), static_cast<std::size_t>(flags.top_n));
  for (std::size_t k = 0; k < n; ++k) {
    auto& r = c[order[k]];
    if (!r.flagged) {
      r.flagged = true;
      r.flag_reason = "top_n";
    }
  }
}

}  // namespace vft::flightsim::screening
