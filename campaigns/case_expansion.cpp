#include "campaigns/case_expansion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

#include "campaigns/campaign_file.hpp"
#include "campaigns/file_hash.hpp"
#include "campaigns/mesh_header.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace vft::campaigns {

namespace {

const Configuration& find_configuration(const CampaignSpec& spec, const std::string& name) {
  for (const auto& c : spec.configurations) {
    if (c.name == name) return c;
  }
  throw std::logic_error("sweep names an unknown configuration: " + name);
}

// The deflection points of a sweep: every combination of its grids (one empty point when none).
std::vector<std::map<std::string, double>> deflection_points(const Sweep& sweep) {
  std::vector<std::map<std::string, double>> points{{}};
  for (const auto& [surface, values] : sweep.deflection_grid_deg) {
    std::vector<std::map<std::string, double>> next;
    for (const auto& p : points) {
      for (double v : values) {
        auto q = p;
        q[surface] = v;
        next.push_back(std::move(q));
      }
    }
    points = std::move(next);
  }
  return points;
}

int mesh_level_number(MeshLevel level) {
  switch (level) {
    case MeshLevel::coarse:
      return 0;
    case MeshLevel::medium:
      return 1;
    case MeshLevel::fine:
      return 2;
  }
  return 0;
}

db::CaseKind shard_kind(SweepKind kind) {
  switch (kind) {
    case SweepKind::static_sweep:
      return db::CaseKind::static_case;
    case SweepKind::forced_oscillation:
      return db::CaseKind::forced_oscillation;
    case SweepKind::prescribed_maneuver:
      return db::CaseKind::prescribed_maneuver;
    case SweepKind::coupled:
      return db::CaseKind::coupled;
  }
  return db::CaseKind::static_case;
}

// What every case of the campaign shares and that determines its result beyond the case's own
// condition: numerics, the mesh's axes, scale and boundary conditions, the reference geometry
// the coefficients are normalized with.
nlohmann::json solver_options_json(const CampaignSpec& spec) {
  const auto& o = spec.solver;
  const auto& ref = spec.aircraft.reference;
  nlohmann::json markers = nlohmann::json::object();
  for (const auto& [marker, kind] : spec.mesh.markers) markers[marker] = kind;
  nlohmann::json options = {
      {"flux", o.flux},
      {"order", o.order},
      {"limiter", o.limiter},
      {"cfl_start", o.cfl_start},
      {"cfl_max", o.cfl_max},
      {"max_iterations", o.max_iterations},
      {"residual_drop_orders", o.residual_drop_orders},
      {"mesh_axes", spec.mesh.axes},
      {"mesh_scale", spec.mesh.scale},
      {"extrude_2d_thickness", spec.mesh.extrude_2d_thickness
                                   ? nlohmann::json(*spec.mesh.extrude_2d_thickness)
                                   : nlohmann::json(nullptr)},
      {"boundaries", markers},
      {"reference",
       {{"area_m2", ref.area_m2},
        {"span_m", ref.span_m},
        {"chord_m", ref.chord_m},
        {"moment_reference_m",
         {ref.moment_reference_m[0], ref.moment_reference_m[1], ref.moment_reference_m[2]}}}}};
  // Newer keys enter only when set, so that the case ids of campaigns that leave them alone (and
  // the databases filled with them) stay what they were.
  const SolverOptions defaults;
  if (o.freeze_limiter_after != defaults.freeze_limiter_after) {
    options["freeze_limiter_after"] = o.freeze_limiter_after;
  }
  if (o.linear_operator != defaults.linear_operator) options["linear_operator"] = o.linear_operator;
  if (o.venkatakrishnan_k != defaults.venkatakrishnan_k) {
    options["venkatakrishnan_k"] = o.venkatakrishnan_k;
  }
  if (o.cfl_ramp_factor != defaults.cfl_ramp_factor) options["cfl_ramp_factor"] = o.cfl_ramp_factor;
  if (o.first_order_iterations != defaults.first_order_iterations) {
    options["first_order_iterations"] = o.first_order_iterations;
  }
  if (o.jacobian_update_every != defaults.jacobian_update_every) {
    options["jacobian_update_every"] = o.jacobian_update_every;
  }
  if (o.preconditioner_precision != defaults.preconditioner_precision) {
    options["preconditioner_precision"] = o.preconditioner_precision;
  }
  return options;
}

// The held limiter of an unsteady sweep's steps, in its motion only when set: it changes the
// steps' converged states (slightly: the limiter is an earlier iteration's), and the ids of the
// cases run before the key existed stay.
void add_limiter_hold(const Sweep& sweep, nlohmann::json& motion) {
  if (sweep.inner_freeze_limiter_after >= 0) {
    motion["inner_freeze_limiter_after"] = sweep.inner_freeze_limiter_after;
  }
}

nlohmann::json motion_json(const Case& c, const Sweep& sweep) {
  switch (c.kind) {
    case SweepKind::static_sweep:
      return nullptr;
    case SweepKind::forced_oscillation: {
      nlohmann::json m = {{"axis", oscillation_axis_name(sweep.axis)},
                          {"amplitude_deg", sweep.amplitude_deg},
                          {"reduced_frequency", c.reduced_frequency},
                          {"cycles", sweep.cycles},
                          {"steps_per_cycle", sweep.steps_per_cycle}};
      // Only when set: the ids of the oscillations run before the key existed stay.
      if (sweep.max_inner_iterations != kDefaultInnerIterations) {
        m["max_inner_iterations"] = sweep.max_inner_iterations;
      }
      add_limiter_hold(sweep, m);
      return m;
    }
    case SweepKind::prescribed_maneuver: {
      nlohmann::json m = {{"time_history_sha256", hash_file(*sweep.time_history)},
                          {"time_step_s", sweep.time_step_s},
                          {"max_inner_iterations", sweep.max_inner_iterations}};
      add_limiter_hold(sweep, m);
      return m;
    }
    case SweepKind::coupled: {
      nlohmann::json m = {{"maneuver", sweep.maneuver},
                          {"flcs", sweep.flcs},
                          {"throttle", sweep.throttle},
                          {"duration_s", sweep.duration_s}};
      // Only when given, so that the ids of coupled cases without parameters stay as they were.
      if (!sweep.maneuver_parameters.empty()) m["parameters"] = sweep.maneuver_parameters;
      // The same for the trim in CFD: the start it gives is another trajectory's.
      if (sweep.cfd_trim_max_iterations > 0) {
        m["cfd_trim_max_iterations"] = sweep.cfd_trim_max_iterations;
      }
      add_limiter_hold(sweep, m);
      return m;
    }
  }
  return nullptr;
}

db::ShardCase shard_case_of(const CampaignSpec& spec, const Case& c, const Configuration& config,
                            const Sweep& sweep, const nlohmann::json& solver_options) {
  db::ShardCase s;
  s.kind = shard_kind(c.kind);
  s.configuration.aircraft = spec.aircraft.name;
  s.configuration.name = config.name;
  s.configuration.loadout = config.loadout.stores.empty() ? "" : config.loadout.name;
  for (const auto& load : config.loadout.stores) {
    s.configuration.stores.push_back({load.station, load.store, load.fuel_fraction});
  }
  s.configuration.deflections_deg = c.deflections_deg;
  s.mesh.hash = c.mesh_hash;
  s.mesh.level = mesh_level_number(spec.mesh.level);
  s.mesh.node_count = c.mesh_node_count;
  s.condition.mach = c.mach;
  s.condition.alpha_deg = c.alpha_deg;
  s.condition.beta_deg = c.beta_deg;
  s.condition.altitude_m = c.altitude_m;
  s.motion = motion_json(c, sweep);
  s.solver_options = solver_options;
  s.code_version = std::string(vft::version());
  s.key = db::case_key(s);
  return s;
}

using ChainKey =
    std::tuple<std::size_t, std::string, std::string, std::string, double, double, double>;

}  // namespace

CampaignPlan expand_campaign(const CampaignSpec& spec) {
  CampaignPlan plan;
  const nlohmann::json solver_options = solver_options_json(spec);
  std::map<std::filesystem::path, std::pair<std::string, std::int64_t>> mesh_hashes;
  std::map<std::string, std::size_t> by_id;

  for (const Sweep& sweep : spec.sweeps) {
    const auto deflections = deflection_points(sweep);
    const std::vector<double> frequencies = sweep.kind == SweepKind::forced_oscillation
                                                ? sweep.reduced_frequency
                                                : std::vector<double>{0.0};
    const std::size_t per_configuration = sweep.mach.size() * sweep.alpha_deg.size() *
                                          sweep.beta_deg.size() * sweep.altitude_m.size() *
                                          deflections.size() * frequencies.size();
    if (per_configuration * sweep.configurations.size() + plan.cases.size() > kMaxCases) {
      throw InputError({spec.source.string(), std::nullopt, std::nullopt,
                        fmt::format("sweeps[{}]", sweep.index)},
                       fmt::format("the campaign expands to more than {} cases", kMaxCases));
    }
    for (const auto& config_name : sweep.configurations) {
      const Configuration& config = find_configuration(spec, config_name);
      const std::filesystem::path mesh = config.mesh_file ? *config.mesh_file : *spec.mesh.file;
      auto [it, inserted] = mesh_hashes.try_emplace(mesh);
      if (inserted) it->second = {hash_file(mesh), mesh_node_count(mesh)};
      for (const auto& point : deflections) {
        for (double altitude : sweep.altitude_m) {
          for (double mach : sweep.mach) {
            for (double beta : sweep.beta_deg) {
              for (double k : frequencies) {
                for (double alpha : sweep.alpha_deg) {
                  Case c;
                  c.sweep = sweep.index;
                  c.kind = sweep.kind;
                  c.configuration = config.name;
                  c.mesh_file = mesh;
                  c.mesh_hash = it->second.first;
                  c.mesh_node_count = it->second.second;
                  c.deflections_deg = config.deflections_deg;
                  for (const auto& [surface, deg] : point) c.deflections_deg[surface] = deg;
                  c.mach = mach;
                  c.alpha_deg = alpha;
                  c.beta_deg = beta;
                  c.altitude_m = altitude;
                  c.reduced_frequency = k;
                  c.shard_case = shard_case_of(spec, c, config, sweep, solver_options);
                  c.id = c.shard_case.key;
                  if (auto dup = by_id.find(c.id); dup != by_id.end()) {
                    throw InputError(
                        {spec.source.string(), std::nullopt, std::nullopt,
                         fmt::format("sweeps[{}]", sweep.index)},
                        fmt::format("configuration \"{}\" at mach {:g}, alpha {:g} deg, beta "
                                    "{:g} deg is already a case of sweeps[{}]; remove one",
                                    c.configuration, mach, alpha, beta,
                                    plan.cases[dup->second].sweep));
                  }
                  by_id.emplace(c.id, plan.cases.size());
                  plan.cases.push_back(std::move(c));
                }
              }
            }
          }
        }
      }
    }
  }

  // Tasks. Static points that share everything but alpha form a chain run in alpha order, each
  // restarting from its neighbour's converged flow (a few times fewer iterations than from
  // free stream); long chains are split evenly so that no task outgrows max_cases_per_task.
  std::map<ChainKey, std::vector<std::size_t>> chains;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const Case& c = plan.cases[i];
    if (c.kind != SweepKind::static_sweep || !spec.solver.warm_start) {
      groups.push_back({i});
      continue;
    }
    std::string deflections;
    for (const auto& [surface, deg] : c.deflections_deg) {
      deflections += fmt::format("{}={:.17g};", surface, deg);
    }
    chains[ChainKey{c.sweep, c.configuration, c.mesh_hash, deflections, c.mach, c.beta_deg,
                    c.altitude_m}]
        .push_back(i);
  }
  const auto max_per_task = static_cast<std::size_t>(spec.resources.max_cases_per_task);
  for (auto& [key, members] : chains) {
    std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
      return plan.cases[a].alpha_deg < plan.cases[b].alpha_deg;
    });
    const std::size_t n_tasks = (members.size() + max_per_task - 1) / max_per_task;
    std::size_t begin = 0;
    for (std::size_t t = 0; t < n_tasks; ++t) {
      const std::size_t size = (members.size() - begin) / (n_tasks - t);
      groups.emplace_back(members.begin() + static_cast<std::ptrdiff_t>(begin),
                          members.begin() + static_cast<std::ptrdiff_t>(begin + size));
      begin += size;
    }
  }
  // Task order follows the file: by the first case of each task.
  std::sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
    return *std::min_element(a.begin(), a.end()) < *std::min_element(b.begin(), b.end());
  });
  for (auto& g : groups) {
    Task task;
    task.index = plan.tasks.size();
    task.cases = std::move(g);
    plan.tasks.push_back(std::move(task));
  }
  return plan;
}

}  // namespace vft::campaigns
