#pragma once
// Trim in CFD for a coupled run (issue 12, Deliver 3): the fast model's (or surrogate's) trim
// corrected by steady CFD solutions until the CFD loads balance, with sweeps/cfd_trim.hpp's
// model-corrected Newton iteration. Unknowns: the trim's alpha, elevator and throttle (its full
// wings-level trim: NLopt on the model plus an offset); balance coefficients: CX, CZ and Cm
// about the cg in body axes, those the coupled 6-DoF flies (CoupledAero: the CFD's, plus the
// model's control increment, when control_increments is on, for the controls the flow does not
// see). The trim's deflections of the transpiration surfaces (`surfaces`, the run's) are in each
// CFD solution, so where the elevator transpires its CFD effectiveness is in the trim (the
// Jacobian stays the model's). Converged when the unbalanced force is below
// force_tolerance of the weight along body x and z (so lift = weight and thrust = drag to that
// fraction) and the unbalanced Cm below cm_tolerance. The FLCS is initialized at the last trim
// (flightsim::trimmed_start on the corrected model) and the CFD solution there is the coupled
// run's start.
#include <Eigen/Core>
#include <iosfwd>

#include "flightsim/flcs/flight_control_system.hpp"
#include "flightsim/simulation/trimmed_start.hpp"
#include "flightsim/vehicle/aircraft_model.hpp"
#include "sweeps/cfd_trim.hpp"
#include "sweeps/cfd_trim_point.hpp"
#include "sweeps/coupled_flight.hpp"

namespace vft::sweeps {

struct CoupledCfdTrimSpec {
  int max_iterations = 6;          // CFD solutions
  double force_tolerance = 2e-3;   // of the weight, along body x and z
  double cm_tolerance = 2e-4;      // Cm about the cg
  bool control_increments = true;  // as the coupled run flies
  // The run's transpiration surfaces and the controls they put in the flow (empty: none).
  std::vector<solver::ControlSurface> surfaces;
  ControlsInFlow in_flow;
};

struct CoupledCfdTrim {
  flightsim::TrimmedStart start;  // the state, pilot and FLCS initialization to start from
  CfdTrimResult iteration;        // x = (alpha, elevator, throttle); coefficients (CX, CZ, Cm)
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // the model's correction (CX, CZ, Cm)
  double unbalanced_x_weights = 0, unbalanced_z_weights = 0, unbalanced_cm = 0;  // at the end
};

// The fast model with constant coefficients added about the cg (`reference`: the model's S, b,
// c with the moment reference at the cg).
class OffsetAero final : public AeroModel {
 public:
  OffsetAero(std::shared_ptr<const AeroModel> model, ReferenceGeometry reference,
             const Eigen::Vector3d& offset_cx_cz_cm);
  [[nodiscard]] std::string name() const override { return model_->name() + " + CFD offset"; }
  [[nodiscard]] ReferenceGeometry reference() const override { return reference_; }
  [[nodiscard]] AeroCoefficients evaluate(const AeroInput& in) const override;

 private:
  std::shared_ptr<const AeroModel> model_;
  ReferenceGeometry reference_;
  Eigen::Vector3d offset_;
};

// The fast model's trim at `target` with `offset` (CX, CZ, Cm about the cg) on its coefficients;
// initializes `flcs` there. std::runtime_error when no trim exists.
flightsim::TrimmedStart offset_trimmed_start(const flightsim::AircraftModel& fast,
                                             flightsim::FlightControlSystem& flcs,
                                             const trim::TrimTarget& target,
                                             const Eigen::Vector3d& offset);

// Collective over the point's communicator. `flight` gives the mesh axes, cg, moment reference
// and case reference (its dynamic pressure is taken from the prepared case). `out`: one line per
// CFD solution (rank 0 passes a stream, the others nullptr).
CoupledCfdTrim coupled_cfd_trim(const flightsim::AircraftModel& fast,
                                flightsim::FlightControlSystem& flcs,
                                const trim::TrimTarget& target, CfdTrimPoint& point,
                                CoupledFlightSpec flight, const CoupledCfdTrimSpec& spec,
                                std::ostream* out);

}  // namespace vft::sweeps
