#pragma once
// A solver case file (TOML): which mesh, which boundary condition on each marker, the flow
// condition, the numerics, the convergence control and the outputs of one steady CFD run.
// docs/solver.md is the reference of every key; unknown keys are errors naming file and line.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/reference_geometry.hpp"

namespace vft::solver {

// How the mesh's axes relate to the body axes (x forward, y right, z down). CFD meshes are
// usually x aft (downstream); 3-D ones z up, 2-D ones y up.
enum class MeshAxes { body, x_aft_z_up, x_aft_y_up };

enum class BoundaryKindName {
  slip_wall,
  symmetry,
  farfield,
  subsonic_inflow,
  subsonic_outflow,
  supersonic_inflow,
  supersonic_outflow
};

struct BoundarySpec {
  std::string marker;
  BoundaryKindName kind = BoundaryKindName::slip_wall;
  // subsonic_inflow
  double total_pressure_Pa = 0, total_temperature_K = 0;
  std::array<double, 3> flow_direction{1, 0, 0};  // mesh axes; normalized on use
  // subsonic_outflow: static pressure, or a target mass flow (kg/s) that adjusts it
  double static_pressure_Pa = 0;
  std::optional<double> target_mass_flow_kg_s;
};

struct FlowSpec {
  double mach = 0.5;
  double alpha_deg = 0, beta_deg = 0;
  double pressure_Pa = 101325.0, temperature_K = 288.15;
};

struct NumericsSpec {
  std::string flux = "roe";                 // roe | hllc
  int order = 2;                            // 1 or 2
  std::string limiter = "venkatakrishnan";  // venkatakrishnan | none
  double venkatakrishnan_k = 5.0;
  int freeze_limiter_after = -1;  // iterations; -1: never freeze
  double entropy_fix = 0.05;
  double cfl_start = 5.0, cfl_max = 1000.0, cfl_growth_exponent = 1.0;
  // Geometric CFL ramp: each iteration the CFL may grow by this factor whatever the residual
  // does (as long as it stays below 10 R_0), the larger of it and the SER value is taken; 1: SER
  // only. A 3-D impulsive start raises the residual above R_0 for many iterations, where SER
  // alone keeps the CFL at its start.
  double cfl_ramp_factor = 1.0;
  int first_order_iterations = 20;
  // Iterations between assemblies of the implicit operator and its ILU(0) factorization (1:
  // every iteration). A restart is then exact only from an iteration that is a multiple of it.
  int jacobian_update_every = 1;
  // Storage of the block ILU(0) factors: "double" or "single" (solver/linalg/ilu0.hpp).
  std::string preconditioner_precision = "double";
  int linear_restart = 30, linear_max_iterations = 30;
  double linear_tolerance = 0.05;
  // The operator FGMRES inverts in a second-order iteration: "first_order" (the assembled
  // first-order approximate Jacobian: a defect correction) or "newton_krylov" (the Jacobian of
  // the second-order residual itself, as a finite-difference product, with the first-order
  // operator's ILU(0) as the preconditioner; solver/steady/steady_solver.hpp), used in
  // second-order iterations with the limiter frozen or without a limiter.
  std::string linear_operator = "first_order";
};

struct ConvergenceSpec {
  int max_iterations = 500;
  double residual_drop_orders = 8.0;  // density residual drop that ends the run
  int cauchy_window = 0;              // 0: off; otherwise CL, CD, Cm over the last N iterations
  double cauchy_tolerance = 1e-6;
};

struct OutputSpec {
  std::filesystem::path directory = "solve-output";
  bool history_csv = true, surface_vtu = true, volume_vtu = false, hdf5_fields = true;
  int checkpoint_every = 0;                              // iterations; 0: only at the end
  std::optional<std::filesystem::path> restart_from;     // continue that run exactly
  std::optional<std::filesystem::path> warm_start_from;  // start from its state (a neighbour)
};

// Dual time stepping ([unsteady]; docs/solver.md "Unsteady runs"). With a [motion] the time
// step is the motion's period over steps_per_period; without one, time_step_s and steps give it.
struct UnsteadySpec {
  std::string time_scheme = "bdf2";  // bdf2 (BDF1 on the first step) | bdf1
  int steps_per_period = 32;
  std::optional<double> time_step_s;  // no motion: required
  int steps = 0;                      // no motion: physical steps
  int max_inner_iterations = 30;
  double inner_drop_orders = 3.0;
  // Inner iterations of a step after which its limiter is held (-1: recomputed throughout). With
  // numerics.linear_operator = "newton_krylov" the held limiter lets the rest of the step's
  // iterations be Newton-Krylov ones (docs/solver.md, "Unsteady runs").
  int inner_freeze_limiter_after = -1;
};

// A forced harmonic oscillation of the whole mesh ([motion]) about the pivot: angle(t) =
// amplitude sin(omega t) about the body axis of `kind` (pitch: y, nose up; roll: x, right wing
// down; yaw: z, nose right), the mean attitude being the free stream's alpha and beta.
struct MotionSpec {
  std::string kind = "pitch";  // pitch | roll | yaw
  double amplitude_deg = 1.0;
  // k = omega c / (2 V) for pitch, omega b / (2 V) for roll and yaw; or omega directly.
  std::optional<double> reduced_frequency;
  std::optional<double> omega_rad_s;
  std::optional<std::array<double, 3>> pivot_m;  // mesh axes; default the moment reference
  int min_cycles = 2;
  int max_cycles = 5;
  // Periodic when the largest change of the force and moment coefficient loops from one cycle
  // to the next is below this fraction of their amplitude.
  double periodic_tolerance = 0.01;
  // What "change" is: "loops", the largest change of any sample of the two loops (relative to
  // half the loop's range); "harmonics", the largest change of their mean or first harmonic
  // (relative to the first harmonic's amplitude), the parts the derivatives are made of.
  std::string periodic_measure = "loops";
};

// What the result is of, for the database (campaigns fill it in; a hand-written case may omit it).
struct CaseIdentity {
  std::string aircraft = "unnamed";
  std::string configuration = "default";
  std::string loadout;
  int mesh_level = 0;
  std::map<std::string, double> deflections_deg;
  std::optional<double> altitude_m;
};

struct SolverCase {
  std::filesystem::path source;  // the case file
  std::filesystem::path mesh_file;
  MeshAxes mesh_axes = MeshAxes::x_aft_z_up;
  double mesh_scale = 1.0;                     // mesh units to metres
  std::optional<double> extrude_2d_thickness;  // run a 2-D mesh as a one-layer 3-D extrusion
  FlowSpec flow;
  ReferenceGeometry reference;  // moment reference point in MESH coordinates (metres)
  std::vector<BoundarySpec> boundaries;
  std::map<std::string, std::vector<std::string>> components;  // name -> markers
  NumericsSpec numerics;
  ConvergenceSpec convergence;
  OutputSpec output;
  CaseIdentity identity;
  std::optional<UnsteadySpec> unsteady;  // [unsteady]; implied by [motion]
  std::optional<MotionSpec> motion;      // [motion]
};

// Reads and checks a case file; relative paths are relative to the case file's folder.
SolverCase read_case_file(const std::filesystem::path& path);

// Every marker of the mesh has a boundary condition and every boundary condition and component
// names a marker of the mesh; InputError naming the case file and the key otherwise.
void check_case_against_markers(const SolverCase& solver_case,
                                const std::vector<std::string>& mesh_markers);

}  // namespace vft::solver
