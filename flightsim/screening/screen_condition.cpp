#include "flightsim/screening/screen_condition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/flight_condition.hpp"
#include "core/units.hpp"
#include "flightsim/flcs/flcs_factory.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/screening/store_increments.hpp"
#include "flightsim/simulation/simulator.hpp"
#include "flightsim/simulation/trimmed_start.hpp"
#include "flightsim/vehicle/trim_adapter.hpp"
#include "trim/linearize.hpp"

namespace vft::flightsim::screening {

namespace {

// The aircraft of one loadout, trimmed at one condition, with its FLCS initialized there.
struct Flight {
  std::unique_ptr<AircraftModel> aircraft;
  std::unique_ptr<FlightControlSystem> flcs;
  MassProperties mass;
  TrimmedStart start;
  Eigen::VectorXd flcs0;
};

std::unique_ptr<AircraftModel> sc_build_aircraft(const ScreeningSpec& spec,
                                                 const ScreeningModels& models, const Loadout& l,
                                                 const MassProperties& mass) {
  AircraftParts parts;
  if (models.increments) {
    parts.aero =
        std::make_shared<SummedAero>(models.clean_aero, models.increments->loadout_increment(l));
  } else {
    parts.aero =
        std::make_shared<IncrementedAero>(models.clean_aero, loadout_increment(spec.increments, l));
  }
  parts.engine = models.engine;
  parts.atmosphere = make_atmosphere("ussa1976");
  parts.actuators = ActuatorSet::f16();
  parts.configuration = {l.name, l};
  return std::make_unique<AircraftModel>(parts, mass);
}

trim::TrimTarget sc_target_of(const FlightConditionPoint& c) {
  trim::TrimTarget t;
  t.airspeed_m_s = FlightCondition::from_mach(c.mach, c.altitude_m).true_airspeed_m_s();
  t.altitude_m = c.altitude_m;
  return t;
}

// Trims; std::runtime_error (the trim's message) when no trim exists.
Flight sc_prepare(const ScreeningSpec& spec, const ScreeningModels& models, std::size_t loadout,
                  std::size_t condition) {
  Flight f;
  const Loadout& l = spec.loadouts.at(loadout).loadout;
  f.mass = loadout_mass_properties(spec.aircraft, l);
  f.aircraft = sc_build_aircraft(spec, models, l, f.mass);
  f.flcs = make_flcs(spec.flcs);
  f.start = trimmed_start(*f.aircraft, *f.flcs, sc_target_of(spec.conditions.at(condition)));
  f.flcs0 = f.flcs->internal_state();
  return f;
}

SimulationResult sc_fly(Flight& f, const ScreeningSpec& spec, const ManeuverSpec& m) {
  f.flcs->set_internal_state(f.flcs0);
  auto pilot = make_maneuver(m.name, m.params, f.start.pilot);
  SimulationOptions opt;
  opt.step_s = spec.step_s;
  opt.duration_s = m.duration_s;
  opt.record_every = spec.record_every;
  Simulator sim(*f.aircraft, *f.flcs, *pilot, opt);
  return sim.run(f.start.state);
}

// The departure criteria over [lo, hi]: the lowest Cn_beta_dyn and LCDP at the sweep's alphas
// inside the range and at its two ends.
void sc_departure_criteria(const ScreeningSpec& spec, const AeroModel& aero,
                           const MassProperties& mass, const DepartureOptions& opt, double lo,
                           double hi, std::vector<CriterionResult>& out) {
  std::vector<double> alphas{lo};
  const DepartureSweep& d = spec.departure;
  // The sweep's alphas as departure_table computes them (start + i step, no accumulation).
  const auto n =
      static_cast<int>(std::floor((d.alpha_max_rad - d.alpha_min_rad) / d.alpha_step_rad + 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double a = d.alpha_min_rad + i * d.alpha_step_rad;
    if (a > lo && a < hi) alphas.push_back(a);
  }
  alphas.push_back(hi);
  double cn_min = std::numeric_limits<double>::infinity(), lcdp_min = cn_min;
  double cn_at = lo, lcdp_at = lo;
  for (double a : alphas) {
    const DepartureParameters p = departure_parameters(aero, mass, a, opt);
    if (p.Cn_beta_dyn < cn_min) {
      cn_min = p.Cn_beta_dyn;
      cn_at = a;
    }
    if (std::isfinite(p.LCDP) && p.LCDP < lcdp_min) {
      lcdp_min = p.LCDP;
      lcdp_at = a;
    }
  }
  const double per_deg = units::deg;  // per rad -> per deg
  const std::string range = fmt::format("alpha {:.1f} to {:.1f} deg (the maneuvers' range)",
                                        lo / units::deg, hi / units::deg);
  const CriteriaLimits& L = spec.limits;
  out.push_back(
      make_criterion("cn_beta_dyn", "", cn_min * per_deg, L.cn_beta_dyn_min_per_rad * per_deg,
                     (cn_min - L.cn_beta_dyn_min_per_rad) * per_deg, 0.002, "1/deg",
                     fmt::format("lowest at alpha {:.1f} deg; {}", cn_at / units::deg, range)));
  out.back().at_alpha_rad = cn_at;
  if (std::isfinite(lcdp_min)) {
    out.push_back(
        make_criterion("lcdp", "", lcdp_min * per_deg, L.lcdp_min_per_rad * per_deg,
                       (lcdp_min - L.lcdp_min_per_rad) * per_deg, 0.002, "1/deg",
                       fmt::format("lowest at alpha {:.1f} deg; {}", lcdp_at / units::deg, range)));
    out.back().at_alpha_rad = lcdp_at;
  }
}

// The worst criterion is the most severe: risk is severity clamped to [0, 2], so it has the
// largest risk too, and among criteria at risk 2 the one furthest beyond its limit.
void sc_score(ConditionResult& r) {
  r.risk = 0;
  r.severity = -std::numeric_limits<double>::infinity();
  r.worst = 0;
  for (std::size_t i = 0; i < r.criteria.size(); ++i) {
    if (r.criteria[i].severity > r.severity) {
      r.severity = r.criteria[i].severity;
      r.risk = r.criteria[i].risk;
      r.worst = i;
    }
  }
  if (r.criteria.empty()) r.severity = 0;
  for (auto& m : r.maneuvers) {
    m.risk = 0;
    m.severity = -std::numeric_limits<double>::infinity();
    for (const auto& c : r.criteria) {
      if (c.maneuver != m.label) continue;
      m.risk = std::max(m.risk, c.risk);
      m.severity = std::max(m.severity, c.severity);
    }
    if (m.severity == -std::numeric_limits<double>::infinity()) m.severity = 0;
  }
}

}  // namespace

LoadoutSummary summarize_loadout(const ScreeningSpec& spec, const Loadout& loadout,
                                 const ScreeningModels& models) {
  LoadoutSummary s;
  s.loadout = loadout;
  s.mass = loadout_mass_properties(spec.aircraft, loadout);
  const MassProperties clean = loadout_mass_properties(spec.aircraft, Loadout{});
  s.cg_shift_m = s.mass.cg_m - clean.cg_m;
  const InertiaComponents a = s.mass.components(), b = clean.components();
  s.inertia_change = {a.xx - b.xx, a.yy - b.yy, a.zz - b.zz, a.xy - b.xy, a.xz - b.xz, a.yz - b.yz};
  s.lateral_cg_m = s.mass.cg_m.y();
  if (models.increments) {
    const SourcedIncrement inc = models.increments->loadout_increment(loadout);
    s.increment_basis = inc.basis;
    s.increment_missing = inc.missing;
  } else {
    const LoadoutIncrement inc = loadout_increment(spec.increments, loadout);
    s.increment_basis = inc.basis;
    s.increment_missing = inc.missing;
  }
  return s;
}

ConditionResult screen_condition(const ScreeningSpec& spec, const ScreeningModels& models,
                                 std::size_t loadout, std::size_t condition) {
  ConditionResult r;
  r.loadout = loadout;
  r.condition = condition;
  const FlightConditionPoint& fc = spec.conditions.at(condition);
  r.mach = fc.mach;
  r.altitude_m = fc.altitude_m;
  r.airspeed_m_s = sc_target_of(fc).airspeed_m_s;

  Flight f;
  try {
    f = sc_prepare(spec, models, loadout, condition);
  } catch (const std::exception& e) {
    r.trimmed = false;
    r.trim_message = e.what();
    r.criteria.push_back(make_criterion("trim", "", std::nan(""), 0,
                                        -std::numeric_limits<double>::infinity(), 1.0, "1",
                                        fmt::format("no trim: {}", e.what())));
    sc_score(r);
    return r;
  }
  r.trimmed = true;
  const trim::TrimResult& t = f.start.trim;
  r.trim_message = t.message;
  r.trim_alpha_rad = t.state.alpha_rad;
  r.trim_elevator_rad = t.controls.elevator_rad;
  r.trim_aileron_rad = t.controls.aileron_rad;
  r.trim_rudder_rad = t.controls.rudder_rad;
  r.trim_throttle = t.controls.throttle;

  // Bare-airframe linear model: modes and flying-qualities levels (informational: the FLCS
  // augments the F-16 in flight; these say what it has to work with).
  const TrimmableAircraftModel plant(*f.aircraft);
  try {
    const trim::LinearModel lin = trim::linearize(plant, t.state, t.controls);
    for (const auto& set :
         {trim::longitudinal_modes(lin.longitudinal()), trim::lateral_modes(lin.lateral())}) {
      for (const auto& m : set.modes) r.modes.push_back(m);
    }
    r.flying_qualities = trim::assess_flying_qualities(lin, plant.gravity_m_s2());
  } catch (const std::exception& e) {
    // Informational only (not part of the risk): say why it is missing.
    trim::CriterionResult none;
    none.name = "linear_model";
    none.note = fmt::format("not evaluated: {}", e.what());
    r.flying_qualities.criteria.push_back(none);
  }

  const AeroModel& aero = *f.aircraft->parts().aero;
  DepartureOptions dopt;
  dopt.mach = fc.mach;
  dopt.altitude_m = fc.altitude_m;
  dopt.elevator_rad = t.controls.elevator_rad;
  dopt.beta_secant_rad = spec.departure.beta_secant_rad;
  dopt.configuration = &f.aircraft->parts().configuration;
  r.departure = departure_table(aero, f.mass, spec.departure.alpha_min_rad,
                                spec.departure.alpha_max_rad, spec.departure.alpha_step_rad, dopt);

  double lo = t.state.alpha_rad, hi = t.state.alpha_rad;
  for (const auto& m : spec.maneuvers) {
    ManeuverOutcome o;
    o.label = m.label;
    o.name = m.name;
    o.duration_s = m.duration_s;
    try {
      o.summary = summarize(sc_fly(f, spec, m).history, spec.limits);
    } catch (const std::exception& e) {
      // A run the models refuse (e.g. a surrogate asked outside its validity box with
      // out_of_box = error) is a loss of control of the screening's knowledge: a finding.
      o.summary.finite = false;
      r.criteria.push_back(make_criterion("loss_of_control", m.label, std::nan(""), 0,
                                          -std::numeric_limits<double>::infinity(), 10.0, "deg",
                                          fmt::format("the run failed: {}", e.what())));
      r.maneuvers.push_back(std::move(o));
      continue;
    }
    if (o.summary.finite || o.summary.alpha_max_rad >= o.summary.alpha_min_rad) {
      lo = std::min(lo, o.summary.alpha_min_rad);
      hi = std::max(hi, o.summary.alpha_max_rad);
    }
    for (auto& c : maneuver_criteria(o.summary, spec.limits, m)) r.criteria.push_back(std::move(c));
    r.maneuvers.push_back(std::move(o));
  }
  lo = std::clamp(lo, spec.departure.alpha_min_rad, spec.departure.alpha_max_rad);
  hi = std::clamp(hi, spec.departure.alpha_min_rad, spec.departure.alpha_max_rad);
  r.maneuver_alpha_min_rad = lo;
  r.maneuver_alpha_max_rad = hi;
  std::vector<CriterionResult> dep;
  sc_departure_criteria(spec, aero, f.mass, dopt, lo, hi, dep);
  r.criteria.insert(r.criteria.begin(), dep.begin(), dep.end());
  sc_score(r);
  return r;
}

TimeHistory fly_maneuver(const ScreeningSpec& spec, const ScreeningModels& models,
                         std::size_t loadout, std::size_t condition, std::size_t maneuver) {
  Flight f = sc_prepare(spec, models, loadout, condition);
  return sc_fly(f, spec, spec.maneuvers.at(maneuver)).history;
}

}  // namespace vft::flightsim::screening
