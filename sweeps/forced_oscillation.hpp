#pragma once
// Forced harmonic oscillations of a whole configuration and their dynamic derivatives.
//
// The case's [motion] (solver/case/case_file.hpp) rotates the mesh rigidly about the pivot by
// angle(t) = A sin(omega t) about the body axis of the motion (pitch y, roll x, yaw z), the mean
// attitude being the free stream's alpha and beta; the unsteady Euler equations are integrated by
// dual time stepping (solver/unsteady/dual_time.hpp) from the steady solution at the mean
// attitude, cycle after cycle, until the coefficient loops repeat (the largest change of any
// sample of the loops of the two analysed coefficients, from one cycle to the next, below
// periodic_tolerance times the loop's amplitude; or, with periodic_measure = "harmonics", the
// change of their mean and first harmonic, the derivatives' own parts) or max_cycles. The last
// cycle's first harmonics (sweeps/fourier.hpp) give, with the reduced rate k A cos(omega t), k =
// omega l / (2 V):
//   pitch (l = c):  CL_alpha, Cm_alpha (in phase / A), CL_q + CL_alphadot, Cm_q + Cm_alphadot
//                   (out of phase / (k A));
//   roll (l = b):   Cl_beta sin(alpha), Cn_beta sin(alpha); Cl_p + Cl_betadot sin(alpha),
//                   Cn_p + Cn_betadot sin(alpha);
//   yaw (l = b):    -Cn_beta cos(alpha), -Cl_beta cos(alpha); Cn_r - Cn_betadot cos(alpha),
//                   Cl_r - Cl_betadot cos(alpha);
// all per radian. Lift and drag are taken in the wind axes of the free stream (fixed); the body
// coefficients (Cl, Cm, Cn, CX, CY, CZ) in the moving body axes about the moving moment
// reference point.
#include <mpi.h>

#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "solver/case/case_file.hpp"
#include "sweeps/fourier.hpp"

namespace vft::sweeps {

struct OscillationSample {
  double time_s = 0;
  double angle_rad = 0;  // of the motion about its axis
  double rate_rad_s = 0;
  double CL = 0, CD = 0;          // wind axes of the free stream
  double CX = 0, CY = 0, CZ = 0;  // moving body axes
  double Cl = 0, Cm = 0, Cn = 0;  // moving body axes, about the moving reference
  int inner_iterations = 0;
  double inner_drop_orders = 0;
  bool inner_converged = false;
};

struct ForcedOscillationResult {
  std::string kind;  // pitch | roll | yaw
  double amplitude_rad = 0;
  double omega_rad_s = 0;
  double reduced_frequency = 0;
  double time_step_s = 0;
  int steps_per_cycle = 0;
  double speed_m_s = 0;
  double mean_alpha_rad = 0;
  int steady_iterations = 0;  // of the initial steady solution
  std::vector<OscillationSample> history;
  int cycles = 0;
  bool periodic = false;
  std::vector<double> cycle_change;  // per cycle from the second: the largest relative change
  // per cycle from the second: the change of the analysed coefficients' mean and first harmonic
  // (MotionSpec::periodic_measure)
  std::vector<double> cycle_harmonic_change;
  // The first harmonics of the last cycle, by coefficient name ("CL", "Cm", "Cl", "Cn", ...).
  std::map<std::string, HarmonicFit> harmonics;
  // The dynamic derivatives of the motion (names as in the header comment, per radian).
  std::map<std::string, double> derivatives;
  long long inner_iterations = 0;  // total over all steps
  double wall_s = 0;
  int ranks = 1;
  std::vector<std::filesystem::path> outputs;
};

// Runs the case's forced oscillation on every rank of comm; rank 0 prints a line per step to
// `progress` (nullptr: silent) and writes `oscillation.h5` (histories with units, harmonics and
// derivatives) and `oscillation.csv` in the case's output directory. InputError when the case has
// no [motion] or its motion cannot apply (a roll or yaw of a 2-D mesh).
ForcedOscillationResult run_forced_oscillation(const solver::SolverCase& solver_case, MPI_Comm comm,
                                               std::ostream* progress);

// The derivatives of a motion from its coefficient harmonics (exposed for tests).
[[nodiscard]] std::map<std::string, double> dynamic_derivatives(
    const std::string& kind, const std::map<std::string, HarmonicFit>& harmonics,
    double amplitude_rad, double reduced_frequency);

}  // namespace vft::sweeps
