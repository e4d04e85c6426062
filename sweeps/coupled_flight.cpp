#include "sweeps/coupled_flight.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/rotations.hpp"
#include "flightsim/simulation/simulator.hpp"
#include "solver/steady/flow_setup.hpp"

namespace vft::sweeps {
namespace {

constexpr double kCoupledStateVersion = 1.0;

AeroCoefficients fast_about(const AeroModel& m, const AeroInput& in, const Eigen::Vector3d& point) {
  return transfer_moment_reference(m.evaluate(in), point);
}

void push_vector3(std::vector<double>& v, const Eigen::Vector3d& x) {
  v.insert(v.end(), {x.x(), x.y(), x.z()});
}

// Reads the saved numbers in order; std::invalid_argument when they run out.
class SavedNumbers {
 public:
  explicit SavedNumbers(std::span<const double> v) : v_(v) {}
  double next() {
    if (k_ >= v_.size()) throw std::invalid_argument("coupled controller state: too short");
    return v_[k_++];
  }
  Eigen::Vector3d vector3() {
    const double x = next(), y = next(), z = next();
    return {x, y, z};
  }
  std::size_t count() { return static_cast<std::size_t>(next()); }

 private:
  std::span<const double> v_;
  std::size_t k_ = 0;
};

}  // namespace

ControlDeflections control_deflections_of(const flightsim::SurfacePositions& s) {
  ControlDeflections d;
  d.elevator_rad = s.elevator_rad;
  d.aileron_rad = s.aileron_rad;
  d.rudder_rad = s.rudder_rad;
  d.leading_edge_flap_rad = s.leading_edge_flap_rad;
  return d;
}

CoupledAircraft coupled_aircraft(const flightsim::AircraftModel& fast, bool control_increments,
                                 const ControlsInFlow& in_flow) {
  ReferenceGeometry at_cg = fast.parts().aero->reference();
  at_cg.moment_reference_m = fast.cg_m();
  auto aero = std::make_shared<CoupledAero>(fast.parts().aero, at_cg, control_increments,
                                            ControlDeflections{});
  aero->set_controls_in_flow(in_flow);
  flightsim::AircraftParts parts = fast.parts();
  parts.aero = aero;
  return {aero, flightsim::AircraftModel(parts, fast.rigid_body(), fast.cg_m())};
}

CoupledAero::CoupledAero(std::shared_ptr<const AeroModel> fast, ReferenceGeometry reference,
                         bool control_increments, ControlDeflections mesh_deflections)
    : fast_(std::move(fast)),
      reference_(reference),
      increments_(control_increments),
      mesh_(mesh_deflections) {
  if (increments_ && !fast_) {
    throw std::invalid_argument("coupled aero: control increments need a fast aero model");
  }
  held_.reference = reference_;
}

AeroCoefficients CoupledAero::evaluate(const AeroInput& in) const {
  AeroCoefficients c = held_;
  c.reference = reference_;
  if (!increments_) return c;
  // The flow already holds the transpired controls' deflections: the increment is of the rest.
  AeroInput at_mesh = in;
  at_mesh.controls = flow_deflections(in.controls, in_flow_, mesh_);
  const auto point = reference_.moment_reference_m;
  const AeroCoefficients a = fast_about(*fast_, in, point);
  const AeroCoefficients z = fast_about(*fast_, at_mesh, point);
  c.CX += a.CX - z.CX;
  c.CY += a.CY - z.CY;
  c.CZ += a.CZ - z.CZ;
  c.Cl += a.Cl - z.Cl;
  c.Cm += a.Cm - z.Cm;
  c.Cn += a.Cn - z.Cn;
  return c;
}

CoupledFlightController::CoupledFlightController(
    const flightsim::AircraftModel& aircraft, std::shared_ptr<CoupledAero> aero,
    flightsim::FlightControlSystem& flcs,
    std::function<std::unique_ptr<flightsim::PilotModel>()> make_pilot,
    const flightsim::AircraftState& initial, const CoupledFlightSpec& spec)
    : aircraft_(aircraft),
      aero_(std::move(aero)),
      flcs_(flcs),
      make_pilot_(std::move(make_pilot)),
      pilot_model_(make_pilot_()),
      spec_(spec),
      body_from_mesh_(solver::body_from_mesh(spec.mesh_axes)),
      x_(initial),
      history_(history_columns()) {
  if (!(spec_.integration_step_s > 0) || !(spec_.freestream_dynamic_pressure_Pa > 0)) {
    throw std::invalid_argument(
        "coupled flight: the integration step and the free stream's dynamic pressure must be > 0");
  }
  c0_ = dcm_from_euler(aircraft_.euler(x_));
  v0_ned_ = c0_.transpose() * x_.body.velocity_body_m_s;
  at_n_ = snapshot();
}

std::vector<std::string> CoupledFlightController::history_columns() {
  auto columns = flightsim::Simulator::recorded_columns();
  for (const char* c : {"CFD_CX", "CFD_CY", "CFD_CZ", "CFD_Cl", "CFD_Cm", "CFD_Cn"}) {
    columns.emplace_back(c);
  }
  columns.emplace_back("control_increments");
  columns.emplace_back("control_transpiration");
  return columns;
}

solver::RigidPose CoupledFlightController::pose_of(const flightsim::AircraftState& x) const {
  const Eigen::Matrix3d c = dcm_from_euler(aircraft_.euler(x));
  const Eigen::Matrix3d& m = body_from_mesh_;
  const Eigen::Matrix3d f_from_body = c0_ * c.transpose();  // body(t) -> body(0) axes
  solver::RigidPose pose;
  pose.rotation = m.transpose() * f_from_body * m;
  pose.pivot = spec_.cg_mesh_m;
  const Eigen::Vector3d v_ned = c.transpose() * x.body.velocity_body_m_s;
  pose.velocity = m.transpose() * (c0_ * (v_ned - v0_ned_));
  pose.angular_velocity = m.transpose() * (f_from_body * x.body.omega_body_rad_s);
  return pose;
}

solver::RigidPose CoupledFlightController::initial_pose() { return pose_of(x_); }

AeroCoefficients cfd_coefficients_about_cg(const solver::MeshLoads& total,
                                           const solver::RigidPose& pose,
                                           const CoupledFlightSpec& spec,
                                           const ReferenceGeometry& reference) {
  const Eigen::Vector3d r_ref = pose.apply(spec.moment_reference_mesh_m);
  const Eigen::Vector3d r_cg = pose.apply(spec.cg_mesh_m);
  const Eigen::Vector3d f = total.force;
  const Eigen::Vector3d m_cg = total.moment + (r_ref - r_cg).cross(f);
  const Eigen::Matrix3d to_body =
      solver::body_from_mesh(spec.mesh_axes) * pose.rotation.transpose();
  const Eigen::Vector3d fb = to_body * f, mb = to_body * m_cg;
  const double qs = spec.freestream_dynamic_pressure_Pa * spec.case_reference.area_m2;
  AeroCoefficients c;
  c.CX = fb.x() / qs;
  c.CY = fb.y() / qs;
  c.CZ = fb.z() / qs;
  c.Cl = mb.x() / (qs * spec.case_reference.span_m);
  c.Cm = mb.y() / (qs * spec.case_reference.chord_m);
  c.Cn = mb.z() / (qs * spec.case_reference.span_m);
  c.reference = reference;
  return c;
}

AeroCoefficients CoupledFlightController::cfd_coefficients(
    const solver::ControllerInput& in) const {
  return cfd_coefficients_about_cg(in.total, in.pose, spec_, aero_->reference());
}

flightsim::PilotView CoupledFlightController::view(double t,
                                                   const flightsim::AircraftOutputs& y) const {
  const EulerAngles e = aircraft_.euler(x_);
  const Eigen::Vector3d& w = x_.body.omega_body_rad_s;
  return {t,           e.phi,      e.theta, e.psi,          w.x(),        w.y(),       w.z(),
          y.alpha_rad, y.beta_rad, y.nz_g,  y.airspeed_m_s, y.altitude_m, roll_turned_};
}

void CoupledFlightController::record(double t) {
  const flightsim::AircraftOutputs y = aircraft_.outputs(x_, u_);
  EulerAngles e = aircraft_.euler(x_);
  e.phi = std::remainder(e.phi, 2.0 * std::numbers::pi);
  e.psi = std::remainder(e.psi, 2.0 * std::numbers::pi);
  const Eigen::Vector3d& p = x_.body.position_ned_m;
  const Eigen::Vector3d& w = x_.body.omega_body_rad_s;
  const AeroCoefficients& c = y.coefficients_cg;
  const AeroCoefficients& cfd = aero_->held();
  history_.append({t,
                   p.x(),
                   p.y(),
                   y.altitude_m,
                   y.airspeed_m_s,
                   y.mach,
                   y.alpha_rad,
                   y.beta_rad,
                   e.phi,
                   e.theta,
                   e.psi,
                   w.x(),
                   w.y(),
                   w.z(),
                   y.nz_g,
                   y.ny_g,
                   y.dynamic_pressure_Pa,
                   y.surfaces.elevator_rad,
                   y.surfaces.aileron_rad,
                   y.surfaces.rudder_rad,
                   y.surfaces.leading_edge_flap_rad,
                   u_.throttle,
                   x_.engine_power_percent,
                   y.thrust_N,
                   pilot_.stick_pitch,
                   pilot_.stick_roll,
                   pilot_.pedal,
                   c.CX,
                   c.CY,
                   c.CZ,
                   c.Cl,
                   c.Cm,
                   c.Cn,
                   cfd.CX,
                   cfd.CY,
                   cfd.CZ,
                   cfd.Cl,
                   cfd.Cm,
                   cfd.Cn,
                   aero_->control_increments() ? 1.0 : 0.0,
                   spec_.surfaces.empty() ? 0.0 : 1.0});
}

CoupledFlightController::Dynamic CoupledFlightController::snapshot() const {
  return {x_, flcs_.internal_state(), u_, pilot_, t_, roll_turned_, samples_, views_.size(), 0};
}

void CoupledFlightController::roll_back(const Dynamic& d) {
  x_ = d.x;
  flcs_.set_internal_state(d.flcs);
  u_ = d.u;
  pilot_ = d.pilot;
  t_ = d.t;
  roll_turned_ = d.roll_turned;
  samples_ = d.samples;
  // The pilot saw views after the snapshot: a fresh pilot is replayed up to it (a stateful
  // maneuver, e.g. a full roll, keeps what it decided from those views).
  if (views_.size() != d.views) {
    views_.resize(d.views);
    pilot_model_ = make_pilot_();
    for (const auto& v : views_) (void)pilot_model_->command(v);
  }
}

// The simulator's executive (flightsim/simulation/simulator.cpp) from t_ to t_end: FLCS samples
// at exact multiples of its period, the pilot read at each, RK4 steps of at most the
// integration step in between, the aerodynamics held at what hold() gave.
solver::ControllerOutput CoupledFlightController::fly_to(double t_end) {
  const double h_max = spec_.integration_step_s;
  const double period = 1.0 / flcs_.sample_rate_hz();
  const double eps = 1e-9 * h_max;
  const flightsim::SurfacePositions before = x_.surfaces;
  // The positions the aerodynamics uses (ideal actuators: the limited commands), at t^n.
  const flightsim::SurfacePositions effective_before = aircraft_.outputs(x_, u_).surfaces;
  const double t_start = t_;
  while (true) {
    const double next_sample = static_cast<double>(samples_) * period;
    if (t_ >= next_sample - eps && t_ < t_end - eps) {
      const flightsim::AircraftOutputs y = aircraft_.outputs(x_, u_);
      views_.push_back(view(t_, y));
      pilot_ = pilot_model_->command(views_.back());
      u_ = flcs_.update(aircraft_.sensors(t_, x_, y), pilot_);
      ++samples_;
      continue;
    }
    if (t_ >= t_end - eps) break;
    const double boundary = std::min(t_end, (std::floor(t_ / h_max + 1e-6) + 1.0) * h_max);
    const double target = std::min(boundary, std::max(next_sample, t_ + eps));
    const double h = target - t_;
    const double p_before = x_.body.omega_body_rad_s.x();
    x_ = aircraft_.rk4_step(x_, u_, h);
    if (aircraft_.rigid_body().attitude == flightsim::AttitudeRepresentation::quaternion) {
      x_.body.quaternion = normalized(x_.body.quaternion);
    }
    roll_turned_ += 0.5 * (p_before + x_.body.omega_body_rad_s.x()) * h;
    t_ = target;
  }
  t_ = t_end;
  solver::ControllerOutput out;
  out.pose = pose_of(x_);
  const double dt = t_end - t_start;
  const auto surface = [&](const char* name, double now, double was) {
    out.deflections_rad[name] = now;
    out.deflection_rates_rad_s[name] = dt > 0 ? (now - was) / dt : 0.0;
  };
  surface("elevator", x_.surfaces.elevator_rad, before.elevator_rad);
  surface("aileron", x_.surfaces.aileron_rad, before.aileron_rad);
  surface("rudder", x_.surfaces.rudder_rad, before.rudder_rad);
  surface("leading_edge_flap", x_.surfaces.leading_edge_flap_rad, before.leading_edge_flap_rad);
  // Each transpiration surface by its own name: its deflection at t^(n+1) and the mean rate over
  // the step (the loop sets both before the CFD step to t^(n+1)).
  if (!spec_.surfaces.empty()) {
    const auto now = surface_deflections(control_deflections_of(aircraft_.outputs(x_, u_).surfaces),
                                         spec_.surfaces);
    const auto was = surface_deflections(control_deflections_of(effective_before), spec_.surfaces);
    for (const auto& [name, d] : now) surface(name.c_str(), d, was.at(name));
  }
  return out;
}

void CoupledFlightController::observe(const solver::ControllerInput& at) {
  aero_->hold(cfd_coefficients(at));
  record(at.time_s);
}

solver::ControllerOutput CoupledFlightController::advance(const solver::ControllerInput& at_n) {
  observe(at_n);
  at_n_ = snapshot();
  return fly_to(at_n.time_s + at_n.time_step_s);
}

solver::ControllerOutput CoupledFlightController::correct(
    const solver::ControllerInput& at_n, const solver::ControllerInput& predicted,
    const solver::ControllerOutput& /*prediction*/) {
  roll_back(at_n_);
  // Trapezoidal loads over the step: second order in the coupling where holding is first.
  const AeroCoefficients a = cfd_coefficients(at_n), b = cfd_coefficients(predicted);
  AeroCoefficients mean = a;
  mean.CX = 0.5 * (a.CX + b.CX);
  mean.CY = 0.5 * (a.CY + b.CY);
  mean.CZ = 0.5 * (a.CZ + b.CZ);
  mean.Cl = 0.5 * (a.Cl + b.Cl);
  mean.Cm = 0.5 * (a.Cm + b.Cm);
  mean.Cn = 0.5 * (a.Cn + b.Cn);
  aero_->hold(mean);
  return fly_to(at_n.time_s + at_n.time_step_s);
}

std::vector<double> CoupledFlightController::save_state() const {
  std::vector<double> v{kCoupledStateVersion, t_, roll_turned_, static_cast<double>(samples_)};
  const auto& b = x_.body;
  push_vector3(v, b.position_ned_m);
  push_vector3(v, b.velocity_body_m_s);
  v.insert(v.end(), {b.euler.phi, b.euler.theta, b.euler.psi});
  v.insert(v.end(), {b.quaternion.q0, b.quaternion.q1, b.quaternion.q2, b.quaternion.q3});
  push_vector3(v, b.omega_body_rad_s);
  const auto& s = x_.surfaces;
  v.insert(v.end(), {x_.engine_power_percent, s.elevator_rad, s.aileron_rad, s.rudder_rad,
                     s.leading_edge_flap_rad});
  v.insert(v.end(),
           {u_.elevator_rad, u_.aileron_rad, u_.rudder_rad, u_.leading_edge_flap_rad, u_.throttle});
  v.insert(v.end(), {pilot_.stick_pitch, pilot_.stick_roll, pilot_.pedal, pilot_.throttle});
  const auto& held = aero_->held();
  v.insert(v.end(), {held.CX, held.CY, held.CZ, held.Cl, held.Cm, held.Cn});
  const Eigen::VectorXd f = flcs_.internal_state();
  v.push_back(static_cast<double>(f.size()));
  for (Eigen::Index k = 0; k < f.size(); ++k) v.push_back(f[k]);
  v.push_back(static_cast<double>(views_.size()));
  for (const auto& w : views_) {
    v.insert(v.end(), {w.time_s, w.phi_rad, w.theta_rad, w.psi_rad, w.p_rad_s, w.q_rad_s, w.r_rad_s,
                       w.alpha_rad, w.beta_rad, w.nz_g, w.airspeed_m_s, w.altitude_m,
                       w.roll_angle_turned_rad});
  }
  const std::size_t rows = history_.rows(), cols = history_.columns().size();
  v.push_back(static_cast<double>(rows));
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) v.push_back(history_.at(r, c));
  }
  return v;
}

void CoupledFlightController::restore_state(std::span<const double> state) {
  SavedNumbers in(state);
  if (in.next() != kCoupledStateVersion) {
    throw std::invalid_argument("coupled controller state: written by another version");
  }
  t_ = in.next();
  roll_turned_ = in.next();
  samples_ = static_cast<long long>(in.next());
  auto& b = x_.body;
  b.position_ned_m = in.vector3();
  b.velocity_body_m_s = in.vector3();
  b.euler = {in.next(), in.next(), in.next()};
  b.quaternion = {in.next(), in.next(), in.next(), in.next()};
  b.omega_body_rad_s = in.vector3();
  x_.engine_power_percent = in.next();
  x_.surfaces = {in.next(), in.next(), in.next(), in.next()};
  u_ = {in.next(), in.next(), in.next(), in.next(), in.next()};
  pilot_ = {in.next(), in.next(), in.next(), in.next()};
  AeroCoefficients held;
  held.CX = in.next();
  held.CY = in.next();
  held.CZ = in.next();
  held.Cl = in.next();
  held.Cm = in.next();
  held.Cn = in.next();
  held.reference = aero_->reference();
  aero_->hold(held);
  Eigen::VectorXd f(static_cast<Eigen::Index>(in.count()));
  for (Eigen::Index k = 0; k < f.size(); ++k) f[k] = in.next();
  flcs_.set_internal_state(f);
  views_.resize(in.count());
  for (auto& w : views_) {
    w.time_s = in.next();
    w.phi_rad = in.next();
    w.theta_rad = in.next();
    w.psi_rad = in.next();
    w.p_rad_s = in.next();
    w.q_rad_s = in.next();
    w.r_rad_s = in.next();
    w.alpha_rad = in.next();
    w.beta_rad = in.next();
    w.nz_g = in.next();
    w.airspeed_m_s = in.next();
    w.altitude_m = in.next();
    w.roll_angle_turned_rad = in.next();
  }
  pilot_model_ = make_pilot_();
  for (const auto& w : views_) (void)pilot_model_->command(w);
  const std::size_t rows = in.count(), cols = history_columns().size();
  history_ = flightsim::TimeHistory(history_columns());
  std::vector<double> row(cols);
  for (std::size_t r = 0; r < rows; ++r) {
    for (auto& x : row) x = in.next();
    history_.append(row);
  }
  at_n_ = snapshot();
}

}  // namespace vft::sweeps
