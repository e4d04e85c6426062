#pragma once
// Prescribed-maneuver replay: the aircraft's attitude, rates and control-surface deflections
// from a time history (sweeps/maneuver_history.hpp, e.g. a `vft sim` history.csv), the mesh moved
// rigidly along it (ALE, solver/motion/rigid_motion.hpp, as the forced oscillations move it),
// deflections by transpiration (solver/steady/control_surfaces.hpp), forces and moments recorded
// at every physical step to HDF5 and CSV.
//
// Frames. The air is at rest and the CFD frame moves with the aircraft's first velocity, so the
// free stream U is fixed: the case's Mach with the history's first alpha and beta (the case's own
// alpha and beta are replaced). At time t the mesh is turned by the attitude change since the
// first row, R(t) (from the Euler angles, or the body rates integrated when the file has none),
// about the moment reference point, and translated with d'(t) = U + R(t) v_b(t): v_b the
// aircraft's velocity in body axes from alpha(t), beta(t) and the speed ratio, so that the
// relative wind in body axes is the history's, while the grid's angular velocity is the body
// rates. A harmonic pitch history (alpha = theta = A sin wt, q = A w cos wt) gives d' = 0, the
// forced oscillation's motion. Between rows everything is interpolated: the attitude by slerp,
// the rest linearly. The start is the steady solution at the first row's attitude and deflections.
// Coefficients are on the dynamic pressure of the instantaneous speed; CL, CD in the wind axes of
// alpha(t), beta(t); body coefficients in the moving body axes about the moving reference point.
// Altitude changes are not replayed (the air's density and sound speed stay the case's).
#include <mpi.h>

#include <array>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "solver/case/case_file.hpp"

namespace vft::sweeps {

// A control surface the replay deflects: its markers and hinge line (mesh axes, reference pose;
// a positive deflection turns it right-handed about the axis) and the history column it follows
// (ending in _rad or _deg).
struct ReplaySurface {
  std::string name;
  std::vector<std::string> markers;
  std::array<double, 3> hinge_point_m{};
  std::array<double, 3> hinge_axis{0.0, 1.0, 0.0};
  std::string column;
};

struct ManeuverSpec {
  std::filesystem::path source;   // the maneuver file (for messages); empty when built in code
  std::filesystem::path history;  // the CSV
  double time_step_s = 0;
  std::optional<double> start_time_s, end_time_s;  // default: the history's first and last time
  int max_inner_iterations = 30;
  double inner_drop_orders = 3.0;
  int inner_freeze_limiter_after = -1;  // solver/unsteady/dual_time.hpp; -1: never held
  bool bdf2 = true;
  std::vector<ReplaySurface> surfaces;
};

// The maneuver file (TOML): [maneuver] history = "file.csv" (relative to the maneuver file),
// time_step_s, optional start_time_s, end_time_s, max_inner_iterations, inner_drop_orders,
// inner_freeze_limiter_after, time_scheme ("bdf2" | "bdf1"); [[surfaces]] name, markers,
// hinge_point_m, hinge_axis, column. InputError naming the file and key on a bad entry (unknown
// keys too).
[[nodiscard]] ManeuverSpec read_maneuver_file(const std::filesystem::path& path);

struct ManeuverSample {
  double time_s = 0;  // of the history
  double alpha_rad = 0, beta_rad = 0;
  double p_rad_s = 0, q_rad_s = 0, r_rad_s = 0;
  std::vector<double> deflections_rad;  // per surface, in ManeuverSpec order
  double CL = 0, CD = 0;                // wind axes of alpha(t), beta(t)
  double CX = 0, CY = 0, CZ = 0;        // moving body axes
  double Cl = 0, Cm = 0, Cn = 0;
  int inner_iterations = 0;
  double inner_drop_orders = 0;
};

struct ManeuverReplayResult {
  double start_time_s = 0, time_step_s = 0;
  int steps = 0;
  int steady_iterations = 0;
  long long inner_iterations = 0;
  std::vector<std::string> surfaces;
  std::vector<ManeuverSample> history;  // one per physical step (t^(n+1))
  double wall_s = 0;
  int ranks = 1;
  std::vector<std::filesystem::path> outputs;  // maneuver.h5, maneuver.csv
};

// Collective over comm. Rank 0 prints a line per step to `progress` (nullptr: silent) and writes
// maneuver.h5 (/history/<column> with units) and maneuver.csv in the case's output directory.
// InputError: a history that leaves the 2-D plane on a 2-D mesh, a surface column missing from
// the history, a surface marker not in the mesh, or a time window without a step.
ManeuverReplayResult run_maneuver_replay(const solver::SolverCase& solver_case,
                                         const ManeuverSpec& spec, MPI_Comm comm,
                                         std::ostream* progress);

}  // namespace vft::sweeps
