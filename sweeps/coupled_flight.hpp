#pragma once
// The flight side of a coupled run: flightsim's 6-DoF, FLCS, pilot maneuver and engine flying
// on the CFD loads, as an ExternalController of the solver's coupled time loop
// (solver/coupling/coupled_time_loop.hpp). docs/coupled.md gives the frames and the choices.
//
// Frames. The CFD mesh moves in the frame F that translates with the aircraft's initial
// velocity V0 (an inertial frame: the Euler equations are Galilean invariant, so the free stream
// of the case, -V0 relative to the aircraft at t = 0, is the free stream in F). At t the mesh
// is rotated about the cg by the attitude change C0 C(t)^T (C the NED-to-body DCM, mapped into
// mesh axes), and its grid velocity carries the cg's velocity change V(t) - V0 and the body
// rates; the displacement itself is not applied (the far field is uniform, so shifting the
// whole domain changes nothing but where its outer boundary is, and keeping the body at the
// centre of its far field avoids the drift of a long run). Gravity and thrust act in the 6-DoF
// only.
//
// Loads. The CFD force and moment (mesh axes, about the moving moment reference) are moved to
// the cg, turned into body axes and made coefficients with the case's q, S, b, c; the 6-DoF
// flies them as the aircraft's coefficients about its cg (held over each coupling step: loose;
// averaged over the step on a corrector pass: predictor-corrector). Coefficients are
// scale-free, so a mesh of another scale still gives a consistent set, but the rates' time
// scale (q c / 2V) is the aircraft's only when the mesh is the aircraft at full scale.
//
// Control surfaces. The controller emits flightsim's generalized deflections (elevator,
// aileron, rudder, leading_edge_flap) and, for the transpiration surfaces of the spec
// (CoupledFlightSpec::surfaces, sweeps/coupled_surfaces.hpp), each surface's own deflection and
// rate by its name, which the time loop puts in the flow. For the controls the flow does not see
// (none transpire, e.g. a stand-in mesh without control-surface markers) CoupledAero adds the
// fast aero model's increment C(x, delta) - C(x, delta_flow) when control_increments is on
// (delta_flow: delta for the controls in the flow, the mesh's own, 0, for the others), so there
// is no double counting; without increments those controls are recorded but act on nothing. The
// histories say which (columns "control_increments" and "control_transpiration").
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/aero_model.hpp"
#include "flightsim/flcs/flight_control_system.hpp"
#include "flightsim/pilot/pilot_model.hpp"
#include "flightsim/simulation/time_history.hpp"
#include "flightsim/vehicle/aircraft_model.hpp"
#include "solver/case/case_file.hpp"
#include "solver/coupling/external_controller.hpp"
#include "sweeps/coupled_surfaces.hpp"

namespace vft::sweeps {

// The aerodynamics the coupled 6-DoF flies: the CFD coefficients held at the last coupling
// instant (about the cg), plus the fast model's control increments when enabled.
class CoupledAero final : public AeroModel {
 public:
  // `fast`: the increments' model (may be nullptr when increments are off); `reference`: the
  // aircraft's S, b, c with the moment reference at its cg (aircraft datum frame).
  CoupledAero(std::shared_ptr<const AeroModel> fast, ReferenceGeometry reference,
              bool control_increments, ControlDeflections mesh_deflections);
  void hold(const AeroCoefficients& cfd_about_cg) { held_ = cfd_about_cg; }
  // The controls the CFD flow sees by transpiration: no increment for them.
  void set_controls_in_flow(const ControlsInFlow& in_flow) noexcept { in_flow_ = in_flow; }
  [[nodiscard]] const ControlsInFlow& controls_in_flow() const noexcept { return in_flow_; }
  [[nodiscard]] const AeroCoefficients& held() const noexcept { return held_; }
  [[nodiscard]] bool control_increments() const noexcept { return increments_; }

  [[nodiscard]] std::string name() const override { return "coupled CFD"; }
  [[nodiscard]] ReferenceGeometry reference() const override { return reference_; }
  [[nodiscard]] AeroCoefficients evaluate(const AeroInput& in) const override;

 private:
  std::shared_ptr<const AeroModel> fast_;
  ReferenceGeometry reference_;
  bool increments_;
  ControlDeflections mesh_;
  ControlsInFlow in_flow_;
  AeroCoefficients held_;
};

// The fast aircraft flying on coupled aerodynamics: its aero replaced by a CoupledAero about its
// cg (the fast model's control increments when `control_increments`, none for `in_flow`). The
// model holds the aero; keep the struct alive while a controller flies `model`.
struct CoupledAircraft {
  std::shared_ptr<CoupledAero> aero;
  flightsim::AircraftModel model;
};
CoupledAircraft coupled_aircraft(const flightsim::AircraftModel& fast, bool control_increments,
                                 const ControlsInFlow& in_flow = {});

struct CoupledFlightSpec {
  solver::MeshAxes mesh_axes = solver::MeshAxes::x_aft_z_up;
  Eigen::Vector3d cg_mesh_m = Eigen::Vector3d::Zero();                // the cg in the mesh
  Eigen::Vector3d moment_reference_mesh_m = Eigen::Vector3d::Zero();  // the case's
  ReferenceGeometry case_reference;  // S, b, c of the case's coefficients
  double freestream_dynamic_pressure_Pa = 0;
  double integration_step_s = 1.0 / 200.0;  // the 6-DoF's RK4 step within a coupling step
  // The transpiration surfaces whose own deflections (surface_deflections) and rates the
  // controller emits by name; empty: only the generalized ones (recorded by the loop).
  std::vector<solver::ControlSurface> surfaces;
};

// flightsim's surface positions as the aero model's deflections (no trailing-edge flap).
[[nodiscard]] ControlDeflections control_deflections_of(const flightsim::SurfacePositions& s);

// The CFD coefficients (body axes of the posed mesh, about the cg, the case's reference) of the
// total loads of a mesh at `pose` (mesh axes, about the posed moment reference); `reference` is
// what the coefficients are labelled with (the model's, at its cg).
[[nodiscard]] AeroCoefficients cfd_coefficients_about_cg(const solver::MeshLoads& total,
                                                         const solver::RigidPose& pose,
                                                         const CoupledFlightSpec& spec,
                                                         const ReferenceGeometry& reference);

class CoupledFlightController final : public solver::ExternalController {
 public:
  // `aircraft` flies `aero` (the same CoupledAero its parts hold); `flcs` is initialized for
  // the trim by the caller; `make_pilot` builds the maneuver (again on a restart, when the
  // recorded pilot views are replayed into it). All borrowed for the controller's lifetime.
  CoupledFlightController(const flightsim::AircraftModel& aircraft,
                          std::shared_ptr<CoupledAero> aero, flightsim::FlightControlSystem& flcs,
                          std::function<std::unique_ptr<flightsim::PilotModel>()> make_pilot,
                          const flightsim::AircraftState& initial, const CoupledFlightSpec& spec);

  [[nodiscard]] std::string name() const override { return "flightsim 6-DoF + FLCS + pilot"; }
  [[nodiscard]] solver::RigidPose initial_pose() override;
  solver::ControllerOutput advance(const solver::ControllerInput& at_n) override;
  solver::ControllerOutput correct(const solver::ControllerInput& at_n,
                                   const solver::ControllerInput& predicted,
                                   const solver::ControllerOutput& prediction) override;
  [[nodiscard]] std::vector<double> save_state() const override;
  void restore_state(std::span<const double> state) override;

  // Holds the CFD loads of `at` and records its row (advance does this at t^n; the run calls it
  // once more after the last step).
  void observe(const solver::ControllerInput& at);
  // The CFD coefficients (body axes, about the cg, case reference) of a controller input.
  [[nodiscard]] AeroCoefficients cfd_coefficients(const solver::ControllerInput& in) const;
  // One row per coupling instant: flightsim's recorded columns (flightsim::Simulator), then
  // CFD_CX..CFD_Cn (the CFD part alone), control_increments (1: the fast model's increments on
  // for the controls not in the flow) and control_transpiration (1: some surface transpires).
  [[nodiscard]] const flightsim::TimeHistory& history() const noexcept { return history_; }
  [[nodiscard]] static std::vector<std::string> history_columns();
  [[nodiscard]] const flightsim::AircraftState& state() const noexcept { return x_; }

 private:
  struct Dynamic {  // what a step changes (saved at t^n for a corrector pass)
    flightsim::AircraftState x;
    Eigen::VectorXd flcs;
    flightsim::SurfaceCommands u;
    flightsim::PilotInputs pilot;
    double t = 0, roll_turned = 0;
    long long samples = 0;
    std::size_t views = 0, rows = 0;
  };
  Dynamic snapshot() const;
  void roll_back(const Dynamic& d);
  solver::ControllerOutput fly_to(double t_end);
  solver::RigidPose pose_of(const flightsim::AircraftState& x) const;
  void record(double t);
  flightsim::PilotView view(double t, const flightsim::AircraftOutputs& y) const;

  const flightsim::AircraftModel& aircraft_;
  std::shared_ptr<CoupledAero> aero_;
  flightsim::FlightControlSystem& flcs_;
  std::function<std::unique_ptr<flightsim::PilotModel>()> make_pilot_;
  std::unique_ptr<flightsim::PilotModel> pilot_model_;
  CoupledFlightSpec spec_;
  Eigen::Matrix3d body_from_mesh_;
  Eigen::Matrix3d c0_;      // NED -> body at t = 0
  Eigen::Vector3d v0_ned_;  // cg velocity at t = 0
  flightsim::AircraftState x_;
  flightsim::SurfaceCommands u_;
  flightsim::PilotInputs pilot_;
  double t_ = 0, roll_turned_ = 0;
  long long samples_ = 0;
  std::vector<flightsim::PilotView> views_;  // every view the pilot saw (replayed on restart)
  Dynamic at_n_;
  flightsim::TimeHistory history_;
};

}  // namespace vft::sweeps
