#include "campaigns/cost_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vft::campaigns {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

const Sweep* sweep_of(const CampaignSpec& spec, std::size_t index) {
  return index < spec.sweeps.size() ? &spec.sweeps[index] : nullptr;
}

}  // namespace

CostModel::CostModel(const CampaignSpec& spec) : spec_(spec) {}

double CostModel::modelled_core_seconds(const Case& c, bool warm_started) const {
  const double level = std::pow(kLevelFactor, c.shard_case.mesh.level);
  const double static_solve = kStaticCoarseCoreSeconds * level;
  const Sweep* sweep = sweep_of(spec_, c.sweep);
  switch (c.kind) {
    case SweepKind::static_sweep:
      return static_solve * (warm_started ? kWarmStartFraction : 1.0);
    case SweepKind::forced_oscillation: {
      const double steps = sweep ? sweep->cycles * sweep->steps_per_cycle : 192.0;
      return static_solve * (1.0 + steps / kStepsPerStaticSolve);
    }
    case SweepKind::prescribed_maneuver:
      // The length of the time history is not known before the run: three 64-step cycles.
      return static_solve * (1.0 + 192.0 / kStepsPerStaticSolve);
    case SweepKind::coupled: {
      const double steps = (sweep ? sweep->duration_s : 1.0) * kCoupledStepsPerSecond;
      // The trim in CFD adds up to its iteration count of steady solutions, each warm-started
      // from the one before (the first, from the free stream, is the 1.0 below).
      const double trim = sweep ? sweep->cfd_trim_max_iterations * kWarmStartFraction : 0.0;
      return static_solve * (1.0 + trim + steps / kStepsPerStaticSolve);
    }
  }
  return static_solve;
}

double CostModel::scale(const std::string& kind) const {
  auto it = scale_.find(kind);
  return it == scale_.end() ? overall_scale_ : it->second;
}

double CostModel::core_seconds(const Case& c, bool warm_started) const {
  return modelled_core_seconds(c, warm_started) * scale(sweep_kind_name(c.kind));
}

void CostModel::calibrate(const std::vector<RecordedRun>& runs, const CampaignPlan& plan) {
  // A recorded run is modelled as a case of this campaign would be: its kind, its mesh level and
  // (for unsteady kinds) this campaign's sweep settings of that kind when it has one.
  std::map<std::string, std::vector<double>> ratios;
  std::vector<double> all;
  for (const auto& run : runs) {
    if (!(run.core_seconds > 0)) continue;
    Case c;
    c.shard_case = run.case_info;
    const std::string kind(db::to_string(run.case_info.kind));
    c.kind = kind == "static"               ? SweepKind::static_sweep
             : kind == "forced_oscillation" ? SweepKind::forced_oscillation
             : kind == "coupled"            ? SweepKind::coupled
                                            : SweepKind::prescribed_maneuver;
    c.sweep = spec_.sweeps.size();  // none: default unsteady settings
    for (const auto& pc : plan.cases) {
      if (pc.kind == c.kind) {
        c.sweep = pc.sweep;
        break;
      }
    }
    const double ratio = run.core_seconds / modelled_core_seconds(c, run.warm_started);
    ratios[sweep_kind_name(c.kind)].push_back(ratio);
    all.push_back(ratio);
  }
  runs_used_ = all.size();
  if (all.empty()) return;
  overall_scale_ = median(all);
  for (auto& [kind, r] : ratios) scale_[kind] = median(r);
}

std::vector<RecordedRun> recorded_runs(const std::vector<std::filesystem::path>& dirs) {
  namespace fs = std::filesystem;
  std::vector<RecordedRun> out;
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
      try {
        const db::ResultShard shard = db::read_result_shard(entry.path());
        if (shard.run.status != db::RunStatus::ok) continue;
        RecordedRun run;
        run.case_info = shard.case_info;
        run.core_seconds = shard.run.wall_time_s * shard.run.ranks;
        run.warm_started = shard.run.convergence.value("warm_started", false);
        out.push_back(std::move(run));
      } catch (const InputError&) {
        // not a shard, or a broken one: `vft campaign status` reports those
      }
    }
  }
  return out;
}

CostEstimate estimate_cost(const CostModel& model, const CampaignPlan& plan, int ranks_per_case,
                           bool warm_start) {
  CostEstimate e;
  for (const auto& task : plan.tasks) {
    double task_core_s = 0;
    for (std::size_t k = 0; k < task.cases.size(); ++k) {
      task_core_s += model.core_seconds(plan.cases[task.cases[k]], warm_start && k > 0);
    }
    e.core_hours += task_core_s / 3600.0;
    e.task_wall_hours.push_back(task_core_s / 3600.0 / ranks_per_case);
  }
  return e;
}

}  // namespace vft::campaigns
