#include "sweeps/maneuver_replay.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <ostream>

#include "core/error.hpp"
#include "core/rotations.hpp"
#include "db/result_shard.hpp"
#include "solver/motion/rigid_motion.hpp"
#include "solver/output/hdf5_file.hpp"
#include "solver/steady/control_surfaces.hpp"
#include "solver/steady/flow_setup.hpp"
#include "solver/steady/run_case.hpp"
#include "solver/unsteady/dual_time.hpp"
#include "sweeps/maneuver_history.hpp"

namespace vft::sweeps {
namespace {

constexpr double kReplayDeg = 180.0 / std::numbers::pi;

// The history as functions of its time: the attitude change R(t) since the first row (reference
// body axes) at the rows, slerped between them; the rest linear.
class ReplayKinematics {
 public:
  // Speeds relative to the one at t0 (the case's free stream).
  ReplayKinematics(const ManeuverHistory& h, double t0)
      : h_(h), speed0_(interpolate_column(h.time_s, h.speed_ratio, t0)) {
    const std::size_t n = h.time_s.size();
    attitude_.resize(n);
    if (h.has_attitude) {
      // dcm_from_euler is NED -> body; the body's turn since row 0 in row-0 body axes is
      // B0 B^T (a body-fixed vector X now lies at B0 B^T X in row-0 body coordinates).
      const Eigen::Matrix3d b0 = dcm_from_euler({h.phi_rad[0], h.theta_rad[0], h.psi_rad[0]});
      for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Matrix3d b = dcm_from_euler({h.phi_rad[k], h.theta_rad[k], h.psi_rad[k]});
        attitude_[k] = Eigen::Quaterniond(Eigen::Matrix3d(b0 * b.transpose())).normalized();
      }
    } else {
      // R' = R [w]x, w the body rates (current body axes), linear between rows: midpoint
      // exponential steps, 16 per row interval (second order; the rows' spacing sets the error).
      attitude_[0] = Eigen::Quaterniond::Identity();
      constexpr int kSub = 16;
      for (std::size_t k = 1; k < n; ++k) {
        Eigen::Quaterniond q = attitude_[k - 1];
        const double ta = h.time_s[k - 1], dt = (h.time_s[k] - ta) / kSub;
        for (int s = 0; s < kSub; ++s) {
          const Eigen::Vector3d w = body_rates(ta + (s + 0.5) * dt);
          const double angle = w.norm() * dt;
          if (angle > 0) q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized()));
        }
        attitude_[k] = q.normalized();
      }
    }
  }

  [[nodiscard]] Eigen::Vector3d body_rates(double t) const {
    return {interpolate_column(h_.time_s, h_.p_rad_s, t),
            interpolate_column(h_.time_s, h_.q_rad_s, t),
            interpolate_column(h_.time_s, h_.r_rad_s, t)};
  }

  [[nodiscard]] Eigen::Matrix3d attitude(double t) const {
    const auto& ts = h_.time_s;
    if (t <= ts.front()) return attitude_.front().toRotationMatrix();
    if (t >= ts.back()) return attitude_.back().toRotationMatrix();
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
    const double w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
    return attitude_[k - 1].slerp(w, attitude_[k]).toRotationMatrix();
  }

  [[nodiscard]] double speed_ratio(double t) const {
    return interpolate_column(h_.time_s, h_.speed_ratio, t) / speed0_;
  }

  // The aircraft's velocity relative to the air in body axes, per unit speed at t0.
  [[nodiscard]] Eigen::Vector3d body_velocity(double t) const {
    const double a = interpolate_column(h_.time_s, h_.alpha_rad, t);
    const double b = interpolate_column(h_.time_s, h_.beta_rad, t);
    const double v = speed_ratio(t);
    return v * Eigen::Vector3d(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  }

 private:
  const ManeuverHistory& h_;
  double speed0_ = 1;
  std::vector<Eigen::Quaterniond> attitude_;
};

// The motion law of the mesh (mesh axes, CFD time tau = t - t0): rotation B^T R B about the
// pivot (R the turn since t0), translation d(tau) = integral of d' = U + B^T R v_b |U| (Simpson, 8
// panels per step of the CFD; d only places the mesh, the flow sees d').
solver::RigidMotionLaw replay_motion(const ReplayKinematics& kin,
                                     const Eigen::Matrix3d& body_from_mesh,
                                     const Eigen::Vector3d& freestream,
                                     const Eigen::Vector3d& pivot, double t0) {
  const double speed = freestream.norm();
  const Eigen::Matrix3d b = body_from_mesh;
  const Eigen::Matrix3d r0t = kin.attitude(t0).transpose();  // the turn since t0, not row 0
  const auto velocity = [=, &kin](double t) -> Eigen::Vector3d {
    return freestream + b.transpose() * r0t * kin.attitude(t) * kin.body_velocity(t) * speed;
  };
  // The translation is integrated from the last pose asked for (the stepper asks in order; a
  // restart asks again from the start, which integrates from t0).
  auto last_t = std::make_shared<double>(t0);
  auto last_d = std::make_shared<Eigen::Vector3d>(Eigen::Vector3d::Zero());
  return [=, &kin](double tau) {
    const double t = t0 + tau;
    if (t < *last_t) {
      *last_t = t0;
      last_d->setZero();
    }
    constexpr int kPanels = 8;
    const double h = (t - *last_t) / kPanels;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int k = 0; k <= kPanels; ++k) {
      const double weight = (k == 0 || k == kPanels) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
      sum += weight * velocity(*last_t + k * h);
    }
    *last_d += sum * h / 3.0;
    *last_t = t;
    solver::RigidPose pose;
    const Eigen::Matrix3d r = r0t * kin.attitude(t);
    pose.rotation = b.transpose() * r * b;
    pose.pivot = pivot;
    pose.translation = *last_d;
    pose.velocity = velocity(t);
    pose.angular_velocity = b.transpose() * r * kin.body_rates(t);
    return pose;
  };
}

void write_replay_outputs(ManeuverReplayResult& r, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const auto h5 = dir / "maneuver.h5";
  const auto tmp = dir / "maneuver.h5.tmp";
  const std::size_t n = r.history.size();
  {
    solver::Hdf5Writer w(tmp);
    w.create_group("/history");
    const auto column = [&](const std::string& name, auto get, const std::string& units) {
      std::vector<double> v(n);
      for (std::size_t k = 0; k < n; ++k) v[k] = get(r.history[k]);
      w.write("/history/" + name, v, n, 1, units);
    };
    using S = ManeuverSample;
    column(
        "time", [](const S& s) { return s.time_s; }, "s");
    column(
        "alpha", [](const S& s) { return s.alpha_rad; }, "rad");
    column(
        "beta", [](const S& s) { return s.beta_rad; }, "rad");
    column(
        "p", [](const S& s) { return s.p_rad_s; }, "rad/s");
    column(
        "q", [](const S& s) { return s.q_rad_s; }, "rad/s");
    column(
        "r", [](const S& s) { return s.r_rad_s; }, "rad/s");
    for (std::size_t j = 0; j < r.surfaces.size(); ++j) {
      column(
          "deflection_" + r.surfaces[j], [j](const S& s) { return s.deflections_rad[j]; }, "rad");
    }
    column(
        "CL", [](const S& s) { return s.CL; }, "1");
    column(
        "CD", [](const S& s) { return s.CD; }, "1");
    column(
        "CX", [](const S& s) { return s.CX; }, "1");
    column(
        "CY", [](const S& s) { return s.CY; }, "1");
    column(
        "CZ", [](const S& s) { return s.CZ; }, "1");
    column(
        "Cl", [](const S& s) { return s.Cl; }, "1");
    column(
        "Cm", [](const S& s) { return s.Cm; }, "1");
    column(
        "Cn", [](const S& s) { return s.Cn; }, "1");
    column(
        "inner_iterations", [](const S& s) { return double(s.inner_iterations); }, "1");
    column(
        "inner_drop_orders", [](const S& s) { return s.inner_drop_orders; }, "1");
    w.attribute("/", "kind", std::string("prescribed_maneuver"));
    w.attribute("/", "start_time_s", r.start_time_s);
    w.attribute("/", "time_step_s", r.time_step_s);
    w.attribute("/", "steps", static_cast<std::int64_t>(r.steps));
    w.close();
  }
  std::filesystem::rename(tmp, h5);
  r.outputs.push_back(h5);
  const auto csv = dir / "maneuver.csv";
  std::ofstream out(csv);
  out << "time_s,alpha_deg,beta_deg,p_deg_s,q_deg_s,r_deg_s";
  for (const auto& s : r.surfaces) out << ",deflection_" << s << "_deg";
  out << ",CL,CD,CX,CY,CZ,Cl,Cm,Cn,inner_iterations,inner_drop_orders\n";
  for (const auto& s : r.history) {
    out << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", s.time_s,
                       s.alpha_rad * kReplayDeg, s.beta_rad * kReplayDeg, s.p_rad_s * kReplayDeg,
                       s.q_rad_s * kReplayDeg, s.r_rad_s * kReplayDeg);
    for (double d : s.deflections_rad) out << fmt::format(",{:.9g}", d * kReplayDeg);
    out << fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.3f}\n", s.CL,
                       s.CD, s.CX, s.CY, s.CZ, s.Cl, s.Cm, s.Cn, s.inner_iterations,
                       s.inner_drop_orders);
  }
  r.outputs.push_back(csv);
}

}  // namespace

ManeuverReplayResult run_maneuver_replay(const solver::SolverCase& case_in,
                                         const ManeuverSpec& spec, MPI_Comm comm,
                                         std::ostream* progress) {
  using namespace vft::solver;
  const auto start = std::chrono::steady_clock::now();
  const ManeuverHistory h = read_maneuver_history(spec.history);
  const SourceLocation where{spec.source.empty() ? spec.history.string() : spec.source.string(),
                             std::nullopt, std::nullopt, ""};
  const auto error = [&](const std::string& key, std::string problem) {
    SourceLocation w = where;
    w.key = key;
    return InputError(w, std::move(problem));
  };
  const double t0 = spec.start_time_s.value_or(h.time_s.front());
  const double t_end = spec.end_time_s.value_or(h.time_s.back());
  if (!(spec.time_step_s > 0)) throw error("maneuver.time_step_s", "expected a time step > 0");
  const int steps = static_cast<int>(std::floor((t_end - t0) / spec.time_step_s + 1e-9));
  if (t0 < h.time_s.front() || t_end > h.time_s.back() || steps < 1) {
    throw error("maneuver.end_time_s",
                fmt::format("expected a window of at least one step ({} s) inside the history's "
                            "{} to {} s, got {} to {} s",
                            spec.time_step_s, h.time_s.front(), h.time_s.back(), t0, t_end));
  }
  // Each surface's deflection column, in radians.
  std::vector<DeflectionHistory> deflections;
  for (const auto& s : spec.surfaces) {
    const auto it = h.columns.find(s.column);
    const bool rad = s.column.ends_with("_rad"), deg = s.column.ends_with("_deg");
    if (it == h.columns.end() || !(rad || deg)) {
      throw error("surfaces." + s.name + ".column",
                  fmt::format("expected a column of {} ending in _rad or _deg, got '{}'",
                              h.source.string(), s.column));
    }
    std::vector<double> v = it->second;
    if (deg) {
      for (double& x : v) x /= kReplayDeg;
    }
    deflections.emplace_back(h.time_s, v);
  }

  // The free stream of the first row's relative wind; the case's Mach.
  SolverCase first = case_in;
  first.flow.alpha_deg = interpolate_column(h.time_s, h.alpha_rad, t0) * kReplayDeg;
  first.flow.beta_deg = interpolate_column(h.time_s, h.beta_rad, t0) * kReplayDeg;
  const auto prepared = prepare_case(first, comm, progress);
  PreparedCase& p = *prepared;
  const SolverCase& c = p.solver_case;
  std::ostream* out = p.rank == 0 ? progress : nullptr;
  if (p.dual.dimension == 2) {
    // A 2-D mesh pitches only: no roll, yaw or sideslip may appear.
    double off_plane = 0;
    for (std::size_t k = 0; k < h.time_s.size(); ++k) {
      off_plane = std::max(
          {off_plane, std::abs(h.beta_rad[k]), std::abs(h.p_rad_s[k]), std::abs(h.r_rad_s[k])});
      if (h.has_attitude) {
        off_plane = std::max({off_plane, std::abs(h.phi_rad[k] - h.phi_rad[0]),
                              std::abs(h.psi_rad[k] - h.psi_rad[0])});
      }
    }
    if (off_plane > 1e-12) {
      throw InputError(SourceLocation{h.source.string(), std::nullopt, std::nullopt, "beta, p, r"},
                       fmt::format("a replay on the 2-D mesh {} must stay in its plane: beta, p, "
                                   "r (and phi, psi changes) expected 0, got up to {:.3g}",
                                   c.mesh_file.string(), off_plane));
    }
  }

  const ReplayKinematics kin(h, t0);
  const Eigen::Matrix3d b = body_from_mesh(c.mesh_axes);
  const Eigen::Vector3d u_inf(p.freestream.velocity[0], p.freestream.velocity[1],
                              p.freestream.velocity[2]);
  const Eigen::Vector3d reference = c.reference.moment_reference_m;
  // The conventions must agree: at t0 the aircraft's velocity relative to the air is -U.
  if ((u_inf + b.transpose() * kin.body_velocity(t0) * u_inf.norm()).norm() > 1e-9 * u_inf.norm()) {
    throw std::logic_error("maneuver replay: the free stream disagrees with the first row's wind");
  }

  std::vector<ControlSurface> surfaces;
  for (const auto& s : spec.surfaces) {
    ControlSurface cs;
    cs.name = s.name;
    cs.markers = s.markers;
    cs.hinge.point = {s.hinge_point_m[0], s.hinge_point_m[1], s.hinge_point_m[2]};
    cs.hinge.axis = {s.hinge_axis[0], s.hinge_axis[1], s.hinge_axis[2]};
    surfaces.push_back(cs);
  }
  std::optional<ControlSurfaceTranspiration> transpiration;
  if (!surfaces.empty()) {
    try {
      transpiration.emplace(p.dual, surfaces);
    } catch (const std::invalid_argument& e) {
      throw error("surfaces", e.what());
    }
  }
  const auto set_deflections = [&](double t) {
    for (std::size_t j = 0; j < spec.surfaces.size(); ++j) {
      transpiration->set_deflection(spec.surfaces[j].name, deflections[j].deflection_rad(t),
                                    deflections[j].rate_rad_s(t));
    }
  };

  ManeuverReplayResult r;
  r.ranks = p.ranks;
  r.start_time_s = t0;
  r.time_step_s = spec.time_step_s;
  r.steps = steps;
  for (const auto& s : spec.surfaces) r.surfaces.push_back(s.name);

  SteadySolver solver(p.dual, p.gas, p.setups, c.numerics, c.convergence, p.parallel);
  solver.initialize_uniform(p.freestream);
  if (transpiration) {
    set_deflections(t0);
    transpiration->update(p.dual);
    solver.discretization().set_transpiration(&transpiration->field());
  }
  const auto steady = solver.run();
  r.steady_iterations = steady.iterations;
  if (out)
    *out << fmt::format(
        "steady start at t = {} s (alpha {:.3f} deg): {} iterations, {:.2f} "
        "orders ({})\n",
        t0, c.flow.alpha_deg, steady.iterations, steady.residual_drop_orders, name(steady.reason));

  DualTimeSpec dual;
  dual.time_step_s = spec.time_step_s;
  dual.bdf2 = spec.bdf2;
  dual.max_inner_iterations = spec.max_inner_iterations;
  dual.inner_drop_orders = spec.inner_drop_orders;
  dual.inner_freeze_limiter_after = spec.inner_freeze_limiter_after;
  DualTimeStepper stepper(solver, p.dual, dual, c.numerics,
                          replay_motion(kin, b, u_inf, reference, t0));
  if (transpiration) stepper.set_control_surfaces(&*transpiration);

  for (int n = 0; n < steps; ++n) {
    const double t = t0 + (n + 1) * spec.time_step_s;
    if (transpiration) set_deflections(t);
    const StepRecord rec = stepper.step();
    p.parallel.exchange_halo(solver.state(), 5);
    const RigidPose& pose = stepper.pose();
    auto loads = p.loads(solver.state(), pose.apply(reference));
    for (auto& l : loads) {  // into the moving axes
      l.force = pose.rotation.transpose() * l.force;
      l.moment = pose.rotation.transpose() * l.moment;
    }
    const auto moving = summarize_loads(c, p.markers, p.is_wall, loads, p.freestream);
    ManeuverSample s;
    s.time_s = t;
    s.alpha_rad = interpolate_column(h.time_s, h.alpha_rad, t);
    s.beta_rad = interpolate_column(h.time_s, h.beta_rad, t);
    const Eigen::Vector3d w = kin.body_rates(t);
    s.p_rad_s = w[0];
    s.q_rad_s = w[1];
    s.r_rad_s = w[2];
    for (const auto& d : deflections) s.deflections_rad.push_back(d.deflection_rad(t));
    // On the dynamic pressure of the instantaneous speed.
    const double v = kin.speed_ratio(t);
    AeroCoefficients body = moving.total.body;
    for (double* x : {&body.CX, &body.CY, &body.CZ, &body.Cl, &body.Cm, &body.Cn}) *x /= v * v;
    const auto wind = db::with_wind_axes(body, s.alpha_rad * kReplayDeg, s.beta_rad * kReplayDeg);
    s.CL = wind.CL;
    s.CD = wind.CD;
    s.CX = body.CX;
    s.CY = body.CY;
    s.CZ = body.CZ;
    s.Cl = body.Cl;
    s.Cm = body.Cm;
    s.Cn = body.Cn;
    s.inner_iterations = rec.inner_iterations;
    s.inner_drop_orders = rec.inner_drop_orders;
    r.inner_iterations += rec.inner_iterations;
    r.history.push_back(s);
    if (out) {
      *out << fmt::format(
          "step {:5d}  t {:.5f}  alpha {:+.4f} deg  q {:+.4f} deg/s  CL {:+.6f}  Cm {:+.6f}  "
          "inner {:3d} ({:.2f} orders)\n",
          rec.step, t, s.alpha_rad * kReplayDeg, s.q_rad_s * kReplayDeg, s.CL, s.Cm,
          rec.inner_iterations, rec.inner_drop_orders);
      out->flush();
    }
  }
  if (p.rank == 0) write_replay_outputs(r, c.output.directory);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace vft::sweeps
