// A loadout screening as read from its loadout matrix file (docs/screening.md is the reference
// of every key): the aircraft and its loadouts, flight conditions, maneuvers, aero source and
// store increments, criteria limits, flags and the rerun campaign's settings. Plain data:
// loadout_matrix_file.cpp fills and checks it.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/aircraft.hpp"

namespace vft::flightsim::screening {

// One aerodynamic increment: what a store (or an exact combination of stores, when computed
// together) adds to the clean aircraft's coefficients, as functions of alpha (linear
// interpolation, held constant beyond the ends). Derivative increments are per radian in code
// (the file gives them per degree); constant increments are coefficients.
struct StoreIncrement {
  std::vector<StoreLoad> stores;  // station=store; fuel fraction not part of the match
  std::string source;             // free text: "wind tunnel 2019", "CFD db run 42", ...
  std::vector<double> alpha_rad;  // breakpoints, increasing
  // Each vector has alpha_rad.size() values or is empty (no increment of that kind).
  std::vector<double> dCX, dCZ, dCm;                 // constant increments
  std::vector<double> dCY0, dCl0, dCn0;              // constant lateral increments (asymmetry)
  std::vector<double> dCY_beta, dCl_beta, dCn_beta;  // per rad of sideslip
};

struct FlightConditionPoint {
  double mach = 0;
  double altitude_m = 0;
};

struct ManeuverSpec {
  std::string name;                      // a built-in maneuver (flightsim/pilot)
  std::string label;                     // unique in the screening; default: the name
  std::map<std::string, double> params;  // overrides of its defaults
  double duration_s = 0;                 // simulated time (> the maneuver's own duration)
};

struct LoadoutEntry {
  Loadout loadout;  // name: given, or the canonical key ("clean" when empty)
};

// Limits of the maneuver and departure criteria (SI in code; the file gives degrees).
struct CriteriaLimits {
  double alpha_max_rad = 0;              // alpha limit: margin = limit - max alpha
  double beta_max_rad = 0;               // |beta| limit
  double nz_max_g = 0, nz_min_g = 0;     // load-factor limits
  double uncommanded_rate_rad_s = 0;     // |p| and |r| in maneuvers that command neither
  double yaw_divergence_rate_rad_s = 0;  // |r| over the last tail_s of a run (inputs ended)
  double tail_s = 0;
  double departure_alpha_rad = 0;  // loss of control beyond this alpha
  double min_airspeed_m_s = 0;     // loss of control below this airspeed
  double spin_yaw_rate_rad_s = 0;  // |r| at alpha above spin_alpha: spin
  double spin_alpha_rad = 0;
  double cn_beta_dyn_min_per_rad = 0;  // Cn_beta_dyn must stay above this
  double lcdp_min_per_rad = 0;         // LCDP must stay above this
};

struct DepartureSweep {
  double alpha_min_rad = 0, alpha_max_rad = 0, alpha_step_rad = 0;
  double beta_secant_rad = 0;  // 0: central differences
};

struct FlagOptions {
  double risk_threshold = 1.0;  // flag a loadout/condition with risk at or above this
  int top_n = 0;                // also flag the N highest risks (0: none)
};

struct RerunOptions {
  std::filesystem::path database;   // absolute; empty: <name>.db in the output folder
  std::filesystem::path mesh_file;  // absolute; one mesh for every configuration (a stand-in)
  // Or: each configuration meshed from the aircraft file with its own stores at this level
  // ("coarse" | "medium" | "fine"; `vft mesh --stores`); empty: mesh_file. Neither: no campaign.
  std::string mesh_level;
  int max_cases = 0;          // the highest-risk coupled cases only; 0: every one
  double max_duration_s = 0;  // each maneuver cut to at most this long; 0: as screened
  int ranks_per_case = 0;     // the campaign's [resources] ranks_per_case; 0: its default
  std::string mesh_axes = "x_aft_z_up";
  std::map<std::string, std::string> markers;
  std::string flcs = "f16";
  // `[rerun.solver]`: the campaign's [solver] keys (docs/campaigns.md), each as TOML text, in the
  // file's order: what converges the real mesh (e.g. the fighter's limiter freeze, Newton-Krylov).
  std::vector<std::pair<std::string, std::string>> solver;
};

struct ScreeningSpec {
  std::filesystem::path source;  // the loadout matrix file, absolute
  std::string name;
  std::filesystem::path aircraft_file;  // absolute
  AircraftDefinition aircraft;
  std::vector<LoadoutEntry> loadouts;  // expanded, in a stable order
  std::vector<FlightConditionPoint> conditions;
  std::vector<ManeuverSpec> maneuvers;
  // Aero: an F-16 table model by name, or a surrogate model file (loaded by the caller: flightsim
  // never reads surrogate files).
  std::string aero_model = "stevens_lewis";
  std::optional<std::filesystem::path> surrogate_file;
  // Store increments from a surrogate model file's store increments (loaded by the caller, handed
  // in as ScreeningModels::increments) instead of the [[increments]] tables.
  std::optional<std::filesystem::path> increments_file;
  std::string engine = "stevens_lewis";
  std::string flcs = "f16";
  std::vector<StoreIncrement> increments;
  CriteriaLimits limits;
  DepartureSweep departure;
  FlagOptions flags;
  RerunOptions rerun;
  double step_s = 1.0 / 200.0;
  int record_every = 4;  // maneuver histories at 50 Hz for the checks
};

}  // namespace vft::flightsim::screening
