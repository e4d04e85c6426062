#include "sweeps/coupled_cfd_trim.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <ostream>

namespace vft::sweeps {

OffsetAero::OffsetAero(std::shared_ptr<const AeroModel> model, ReferenceGeometry reference,
                       const Eigen::Vector3d& offset_cx_cz_cm)
    : model_(std::move(model)), reference_(reference), offset_(offset_cx_cz_cm) {}

AeroCoefficients OffsetAero::evaluate(const AeroInput& in) const {
  AeroCoefficients c =
      transfer_moment_reference(model_->evaluate(in), reference_.moment_reference_m);
  c.reference = reference_;
  c.CX += offset_[0];
  c.CZ += offset_[1];
  c.Cm += offset_[2];
  return c;
}

flightsim::TrimmedStart offset_trimmed_start(const flightsim::AircraftModel& fast,
                                             flightsim::FlightControlSystem& flcs,
                                             const trim::TrimTarget& target,
                                             const Eigen::Vector3d& offset) {
  ReferenceGeometry at_cg = fast.parts().aero->reference();
  at_cg.moment_reference_m = fast.cg_m();
  flightsim::AircraftParts parts = fast.parts();
  parts.aero = std::make_shared<OffsetAero>(fast.parts().aero, at_cg, offset);
  const flightsim::AircraftModel corrected(parts, fast.rigid_body(), fast.cg_m());
  return flightsim::trimmed_start(corrected, flcs, target);
}

CoupledCfdTrim coupled_cfd_trim(const flightsim::AircraftModel& fast,
                                flightsim::FlightControlSystem& flcs,
                                const trim::TrimTarget& target, CfdTrimPoint& point,
                                CoupledFlightSpec flight, const CoupledCfdTrimSpec& spec,
                                std::ostream* out) {
  ReferenceGeometry at_cg = fast.parts().aero->reference();
  at_cg.moment_reference_m = fast.cg_m();
  const double weight_N = fast.rigid_body().mass_kg * fast.rigid_body().gravity_m_s2;
  CoupledCfdTrim r;
  // The last trim (the state the CFD point is solved at, and the FLCS initialized for it).
  flightsim::TrimmedStart last;
  double qs = 0;  // of the aircraft's reference and the trim's q (the 6-DoF's dimensionalization)
  CfdTrimProblem problem;
  problem.solve_model = [&](const Eigen::VectorXd& offset) -> Eigen::VectorXd {
    last = offset_trimmed_start(fast, flcs, target, offset);
    const auto y = fast.outputs(last.state, flightsim::SurfaceCommands{});
    return Eigen::Vector3d(y.alpha_rad, last.trim.controls.elevator_rad,
                           last.trim.controls.throttle);
  };
  // The model's coefficients at the trim (the fast model about the cg, without the offset).
  problem.model = [&](const Eigen::VectorXd&) -> Eigen::VectorXd {
    const auto y = fast.outputs(last.state, flightsim::SurfaceCommands{});
    qs = y.dynamic_pressure_Pa * at_cg.area_m2;
    const AeroCoefficients& c = y.coefficients_cg;
    return Eigen::Vector3d(c.CX, c.CZ, c.Cm);
  };
  // What the coupled 6-DoF would fly there: the CFD's coefficients about the cg (and the
  // model's control increment).
  problem.cfd = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    const auto y0 = fast.outputs(last.state, flightsim::SurfaceCommands{});
    const auto deflections =
        surface_deflections(control_deflections_of(last.state.surfaces), spec.surfaces);
    const auto solution = point.solve(x[0] * 180.0 / std::numbers::pi,
                                      y0.beta_rad * 180.0 / std::numbers::pi, deflections);
    const auto& v = point.prepared().freestream.velocity;
    flight.freestream_dynamic_pressure_Pa =
        0.5 * point.prepared().freestream.rho * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const CoupledAircraft flown = coupled_aircraft(fast, spec.control_increments, spec.in_flow);
    flown.aero->hold(cfd_coefficients_about_cg(solution.total, solver::RigidPose{}, flight, at_cg));
    const AeroCoefficients c =
        flown.model.outputs(last.state, flightsim::SurfaceCommands{}).coefficients_cg;
    if (out) {
      *out << fmt::format(
          "CFD trim: alpha {:.4f} deg, elevator {:+.4f} deg, throttle {:.4f}: CFD+increment "
          "CX {:+.5f} CZ {:+.5f} Cm {:+.6f}; steady {} iterations, {:.2f} orders\n",
          x[0] * 180.0 / std::numbers::pi, x[1] * 180.0 / std::numbers::pi, x[2], c.CX, c.CZ, c.Cm,
          solution.steady.iterations, solution.steady.residual_drop_orders);
      out->flush();
    }
    return Eigen::Vector3d(c.CX, c.CZ, c.Cm);
  };
  // The force tolerance in coefficients needs q S: from the fast model at the first trim (the
  // trim's airspeed and altitude fix q, so it does not change between iterations).
  {
    const auto first = offset_trimmed_start(fast, flcs, target, Eigen::Vector3d::Zero());
    const auto y = fast.outputs(first.state, flightsim::SurfaceCommands{});
    const double q_s = y.dynamic_pressure_Pa * at_cg.area_m2;
    const double force = spec.force_tolerance * weight_N / q_s;
    problem.tolerance = Eigen::Vector3d(force, force, spec.cm_tolerance);
  }
  problem.max_iterations = spec.max_iterations;
  r.iteration = cfd_trim(problem);
  r.start = last;
  r.offset = r.iteration.steps.back().offset;  // the one `last` was trimmed with
  const Eigen::VectorXd& mismatch = r.iteration.steps.back().mismatch;
  r.unbalanced_x_weights = mismatch[0] * qs / weight_N;
  r.unbalanced_z_weights = mismatch[1] * qs / weight_N;
  r.unbalanced_cm = mismatch[2];
  return r;
}

}  // namespace vft::sweeps
