// A campaign as read from its TOML file (docs/campaigns.md is the reference of every key): which
// aircraft and configurations, which mesh, which sweeps, which solver options, where results go
// and which resources run it. Plain data: campaign_file.cpp fills and checks it, expansion turns it
// into cases and tasks.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/aircraft.hpp"

namespace vft::campaigns {

// One flight configuration: a named loadout of the aircraft file and static control-surface
// deflections (surface name -> degrees). A configuration may bring its own mesh.
struct Configuration {
  std::string name;  // any characters: it never reaches a shell or a file name
  Loadout loadout;
  std::map<std::string, double> deflections_deg;
  std::optional<std::filesystem::path> mesh_file;  // absolute; overrides [mesh] file
};

// The solver's own limit of dual-time inner iterations per physical step ([unsteady]
// max_inner_iterations): a sweep that leaves it alone runs at it.
inline constexpr int kDefaultInnerIterations = 30;

enum class SweepKind { static_sweep, forced_oscillation, prescribed_maneuver, coupled };
const char* sweep_kind_name(SweepKind kind);  // "static", "forced_oscillation", ...

enum class OscillationAxis { pitch, roll, yaw };
const char* oscillation_axis_name(OscillationAxis axis);

// One [[sweeps]] entry. Grids are the full list of values after ranges are expanded; the cases
// are the Cartesian product of every grid of the sweep and of its configurations.
struct Sweep {
  SweepKind kind = SweepKind::static_sweep;
  std::size_t index = 0;                    // position in the file, for messages
  std::vector<std::string> configurations;  // names; all configurations when the file omits it
  std::vector<double> mach;
  std::vector<double> alpha_deg;  // static: the alpha grid; forced oscillation: mean alpha
  std::vector<double> beta_deg;   // static: the beta grid; forced oscillation: mean beta
  std::vector<double> altitude_m;
  // Extra deflection grids (surface -> values, degrees) on top of the configuration's own.
  std::map<std::string, std::vector<double>> deflection_grid_deg;

  // forced_oscillation
  OscillationAxis axis = OscillationAxis::pitch;
  double amplitude_deg = 0;
  std::vector<double> reduced_frequency;
  int cycles = 0;
  int steps_per_cycle = 0;

  // prescribed_maneuver: a time history (CSV) of the motion, hashed into the case id, replayed
  // by sweeps/maneuver_replay.hpp with physical steps of time_step_s
  std::optional<std::filesystem::path> time_history;
  double time_step_s = 0;

  // forced_oscillation and prescribed_maneuver: the dual-time inner iterations of a step at most
  int max_inner_iterations = kDefaultInnerIterations;
  // forced_oscillation, prescribed_maneuver and coupled: inner iterations of each step after
  // which its limiter is held, so that Newton-Krylov numerics converge the rest of the step
  // (solver/unsteady/dual_time.hpp); -1: recomputed throughout
  int inner_freeze_limiter_after = -1;

  // coupled: maneuver (name or file), FLCS and engine options handed to the task as given
  std::string maneuver;
  std::map<std::string, double> maneuver_parameters;  // a built-in maneuver's parameters
  std::string flcs;
  double throttle = 0;
  double duration_s = 0;
  // coupled: start from a trim in CFD (the coupled-run file's [cfd_trim], docs/coupled.md) with
  // at most this many steady CFD solutions; 0: from the fast model's trim, as before the key
  int cfd_trim_max_iterations = 0;
};

// Solver options every case of the campaign gets (names as in the solver's case file).
struct SolverOptions {
  std::string flux = "roe";  // roe | hllc
  int order = 2;             // 1 | 2
  std::string limiter = "venkatakrishnan";
  double cfl_start = 5.0;
  double cfl_max = 1000.0;
  int max_iterations = 500;
  double residual_drop_orders = 8.0;
  bool warm_start = true;  // static sweeps: restart each point from its neighbour in the task
  // Second-order iterations after which the limiter is frozen (-1: never) and the operator of the
  // implicit step (first_order | newton_krylov): what converges the fighter's meshes (the solver's
  // numerics.freeze_limiter_after and numerics.linear_operator, docs/solver.md). In the case
  // identity only when not the default, so the ids of campaigns that do not set them stay.
  int freeze_limiter_after = -1;
  std::string linear_operator = "first_order";
  // The solver's numerics keys of the same names (docs/solver.md), at the solver's defaults; what
  // takes the fighter 5 orders down in 100 iterations instead of stalling near 1e-2 (the CFL ramp
  // through the impulsive start, a Jacobian kept 3 iterations, single-precision ILU factors).
  // Likewise in the case identity only when not the default.
  double venkatakrishnan_k = 5.0;
  double cfl_ramp_factor = 1.0;
  int first_order_iterations = 20;
  int jacobian_update_every = 1;
  std::string preconditioner_precision = "double";
};

enum class MeshLevel { coarse, medium, fine };
const char* mesh_level_name(MeshLevel level);

struct MeshOptions {
  MeshLevel level = MeshLevel::coarse;
  std::optional<std::filesystem::path> file;   // absolute; per-configuration files may replace it
  std::string axes = "x_aft_z_up";             // body | x_aft_z_up | x_aft_y_up
  double scale = 1.0;                          // mesh units to metres
  std::optional<double> extrude_2d_thickness;  // run a 2-D mesh as a one-layer extrusion
  std::map<std::string, std::string> markers;  // marker -> boundary kind
};

enum class ExecutorKind { local, slurm };

struct Resources {
  ExecutorKind executor = ExecutorKind::local;
  int ranks_per_case = 1;
  int time_limit_min = 60;     // per task (SLURM --time)
  std::string partition;       // empty: the cluster's default
  std::string account;         // empty: none
  int array_throttle = 0;      // SLURM %T: most tasks running at once; 0: no limit
  int max_cases_per_task = 4;  // warm-start chains longer than this are split
  int local_jobs = 1;          // default of `vft campaign run -j`
};

struct CampaignSpec {
  std::filesystem::path source;  // the campaign file, absolute
  std::string name;
  std::filesystem::path aircraft_file;  // absolute
  AircraftDefinition aircraft;
  std::filesystem::path database;  // absolute
  std::filesystem::path work_dir;  // absolute: shards, states, logs, case files
  MeshOptions mesh;
  std::vector<Configuration> configurations;
  std::vector<Sweep> sweeps;
  SolverOptions solver;
  Resources resources;
};

}  // namespace vft::campaigns
