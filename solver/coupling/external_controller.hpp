#pragma once
// The external-control interface of the time loop (solver/coupling/coupled_time_loop.hpp): an
// ExternalController is called once every physical time step with the loads on the body (total,
// per component group and per wall marker), the time and the flow summaries it asked for, and
// returns the rigid-body pose of the whole mesh for the next step, control-surface deflections
// and their rates, and engine boundary values. A controller can be C++ (sweeps/coupled_run.hpp
// flies flightsim's 6-DoF, FLCS, pilot and engine through it) or a user's shared library with
// the C ABI of solver/coupling/vft_controller.h (solver/coupling/shared_library_controller.hpp).
//
// Frames: everything is in the mesh's axes and coordinates, the frame in which the mesh moves
// (an inertial frame in which the free stream is the case's). Loads are about the moving moment
// reference point, i.e. the case's moment reference point carried by the pose.
//
// Control-surface deflections reach the flow by transpiration for the surfaces the loop is given
// (CoupledLoopSpec::surfaces); others are recorded only (docs/coupled.md "Control surfaces").
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "solver/motion/rigid_motion.hpp"
#include "solver/steady/surface_loads.hpp"

namespace vft::solver {

struct NamedLoads {
  std::string name;  // a component group of the case, or a wall marker
  MeshLoads loads;
};

// What the controller sees at t^n (after the CFD step to t^n; at n = 0 the initial state).
struct ControllerInput {
  int step = 0;                        // physical steps done so far
  double time_s = 0;                   // t^n
  double time_step_s = 0;              // dt of the loop
  RigidPose pose;                      // of the mesh at t^n
  MeshLoads total;                     // every wall marker: N and N m, mesh axes
  std::vector<NamedLoads> components;  // the case's component groups, then each wall marker
  // The summaries the controller requested (requested_summaries), by request string.
  std::map<std::string, double> summaries;
  double freestream_pressure_Pa = 0;  // p_inf of the case: loads are of p - p_inf
};

// Engine boundary values; an empty value leaves the boundary as the case set it.
struct EngineBoundaryValues {
  std::optional<double> inlet_mass_flow_kg_s;      // target of the inlet (a subsonic_outflow)
  std::optional<double> nozzle_total_pressure_Pa;  // of the nozzle exit (a subsonic_inflow)
  std::optional<double> nozzle_total_temperature_K;
};

// What the controller returns for the step t^n -> t^(n+1).
struct ControllerOutput {
  RigidPose pose;                                 // of the mesh at t^(n+1)
  std::map<std::string, double> deflections_rad;  // surface name -> deflection at t^(n+1)
  std::map<std::string, double> deflection_rates_rad_s;
  EngineBoundaryValues engine;
};

class ExternalController {
 public:
  virtual ~ExternalController() = default;
  [[nodiscard]] virtual std::string name() const = 0;

  // Flow summaries to compute every step, as "KIND:MARKER": mass_flow (kg/s out of the domain
  // through the marker) or mean_pressure (Pa, the area-weighted mean of the nodal pressure).
  [[nodiscard]] virtual std::vector<std::string> requested_summaries() const { return {}; }

  // The pose at t = 0 (the mesh is moved there before the first step).
  [[nodiscard]] virtual RigidPose initial_pose() = 0;

  // The step t^n -> t^(n+1) from what holds at t^n: the controller advances its own state to
  // t^(n+1) and returns the motion to get there (loose coupling).
  virtual ControllerOutput advance(const ControllerInput& at_n) = 0;

  // Predictor-corrector: the same step again, from the controller's state at t^n, now knowing
  // the loads the predicted motion gave at t^(n+1) (the loop then repeats the CFD step from
  // t^n). The default keeps the prediction, so a controller without a corrector is loose.
  virtual ControllerOutput correct(const ControllerInput& at_n, const ControllerInput& predicted,
                                   const ControllerOutput& prediction) {
    (void)at_n;
    (void)predicted;
    return prediction;
  }

  // Checkpoint and restart: the controller's whole state as numbers, and back. A controller
  // that keeps no state leaves them empty.
  [[nodiscard]] virtual std::vector<double> save_state() const { return {}; }
  virtual void restore_state(std::span<const double> state) { (void)state; }
};

// A controller that holds the body at a fixed pose (the identity by default): a coupled run with
// it is a time-accurate run of the static case (the acceptance check "the interface adds
// nothing").
class FixedPoseController : public ExternalController {
 public:
  explicit FixedPoseController(RigidPose pose = {}) : pose_(pose) {}
  [[nodiscard]] std::string name() const override { return "fixed pose"; }
  [[nodiscard]] RigidPose initial_pose() override { return pose_; }
  ControllerOutput advance(const ControllerInput& /*at_n*/) override {
    ControllerOutput out;
    out.pose = pose_;
    return out;
  }

 private:
  RigidPose pose_;
};

}  // namespace vft::solver
