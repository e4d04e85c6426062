#include "sweeps/forced_oscillation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <ostream>

#include "core/error.hpp"
#include "solver/motion/rigid_motion.hpp"
#include "solver/output/hdf5_file.hpp"
#include "solver/steady/flow_setup.hpp"
#include "solver/steady/run_case.hpp"
#include "solver/unsteady/dual_time.hpp"

namespace vft::sweeps {
namespace {

using solver::MeshLoads;

// The two coefficients whose loops decide periodicity and give the derivatives.
std::array<const char*, 2> analysed(const std::string& kind) {
  if (kind == "pitch") return {"CL", "Cm"};
  if (kind == "roll") return {"Cl", "Cn"};
  return {"Cn", "Cl"};
}

double coefficient(const OscillationSample& s, const std::string& name) {
  if (name == "CL") return s.CL;
  if (name == "CD") return s.CD;
  if (name == "CX") return s.CX;
  if (name == "CY") return s.CY;
  if (name == "CZ") return s.CZ;
  if (name == "Cl") return s.Cl;
  if (name == "Cm") return s.Cm;
  return s.Cn;
}

// The largest change of the analysed loops between the last two cycles, relative to the loops'
// amplitude (half their range in the last cycle).
double cycle_change(const std::vector<OscillationSample>& h, int per_cycle,
                    const std::string& kind) {
  const std::size_t n = h.size(), m = static_cast<std::size_t>(per_cycle);
  double worst = 0;
  for (const char* name : analysed(kind)) {
    double lo = 1e300, hi = -1e300, change = 0;
    for (std::size_t k = n - m; k < n; ++k) {
      const double v = coefficient(h[k], name);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      change = std::max(change, std::abs(v - coefficient(h[k - m], name)));
    }
    worst = std::max(worst, change / std::max(0.5 * (hi - lo), 1e-12));
  }
  return worst;
}

// The first harmonic of one coefficient over the cycle of `per_cycle` samples from `first`.
HarmonicFit fit_cycle(const std::vector<OscillationSample>& h, std::size_t first,
                      std::size_t per_cycle, double omega, const char* name) {
  std::vector<double> values, phases;
  for (std::size_t k = first; k < first + per_cycle; ++k) {
    values.push_back(coefficient(h[k], name));
    phases.push_back(omega * h[k].time_s);
  }
  return fit_first_harmonic(values, phases);
}

// The largest change of the analysed coefficients' mean and first harmonic between the last two
// cycles, relative to the last cycle's first-harmonic amplitude: max(|d mean|, |d (in + i out)|)
// / |in + i out|. The derivatives are those harmonics, so this measures whether they repeat; the
// loop measure above also sees the higher harmonics (a shock crossing a node) and each sample's
// own step-to-step noise.
double harmonic_change(const std::vector<OscillationSample>& h, int per_cycle,
                       const std::string& kind, double omega) {
  const std::size_t n = h.size(), m = static_cast<std::size_t>(per_cycle);
  double worst = 0;
  for (const char* name : analysed(kind)) {
    const HarmonicFit last = fit_cycle(h, n - m, m, omega, name);
    const HarmonicFit before = fit_cycle(h, n - 2 * m, m, omega, name);
    const double change = std::max(
        std::abs(last.mean - before.mean),
        std::hypot(last.in_phase - before.in_phase, last.out_of_phase - before.out_of_phase));
    worst = std::max(worst, change / std::max(std::hypot(last.in_phase, last.out_of_phase), 1e-12));
  }
  return worst;
}

void write_outputs(const ForcedOscillationResult& r, const std::filesystem::path& dir,
                   std::vector<std::filesystem::path>& outputs) {
  std::filesystem::create_directories(dir);
  const auto h5 = dir / "oscillation.h5";
  const auto tmp = dir / "oscillation.h5.tmp";
  {
    solver::Hdf5Writer w(tmp);
    w.create_group("/history");
    const std::size_t n = r.history.size();
    const auto column = [&](const std::string& name, auto get, const std::string& units) {
      std::vector<double> v(n);
      for (std::size_t k = 0; k < n; ++k) v[k] = get(r.history[k]);
      w.write("/history/" + name, v, n, 1, units);
    };
    column(
        "time", [](const OscillationSample& s) { return s.time_s; }, "s");
    column(
        "angle", [](const OscillationSample& s) { return s.angle_rad; }, "rad");
    column(
        "rate", [](const OscillationSample& s) { return s.rate_rad_s; }, "rad/s");
    for (const char* c : {"CL", "CD", "CX", "CY", "CZ", "Cl", "Cm", "Cn"}) {
      column(
          c, [c](const OscillationSample& s) { return coefficient(s, c); }, "1");
    }
    column(
        "inner_iterations",
        [](const OscillationSample& s) { return static_cast<double>(s.inner_iterations); }, "1");
    column(
        "inner_drop_orders", [](const OscillationSample& s) { return s.inner_drop_orders; }, "1");
    w.create_group("/harmonics");
    for (const auto& [name, fit] : r.harmonics) {
      const std::vector<double> v{fit.mean, fit.in_phase, fit.out_of_phase};
      w.write("/harmonics/" + name, v, 1, 3, "1");
      w.attribute("/harmonics/" + name, "columns", std::string("mean, in_phase, out_of_phase"));
    }
    w.create_group("/derivatives");
    for (const auto& [name, value] : r.derivatives) {
      const std::vector<double> v{value};
      w.write("/derivatives/" + name, v, 1, 1, "1/rad");
    }
    w.attribute("/", "kind", r.kind);
    w.attribute("/", "amplitude_rad", r.amplitude_rad);
    w.attribute("/", "omega_rad_s", r.omega_rad_s);
    w.attribute("/", "reduced_frequency", r.reduced_frequency);
    w.attribute("/", "time_step_s", r.time_step_s);
    w.attribute("/", "steps_per_cycle", static_cast<std::int64_t>(r.steps_per_cycle));
    w.attribute("/", "cycles", static_cast<std::int64_t>(r.cycles));
    w.attribute("/", "periodic", static_cast<std::int64_t>(r.periodic ? 1 : 0));
    w.close();
  }
  std::filesystem::rename(tmp, h5);
  outputs.push_back(h5);

  const auto csv = dir / "oscillation.csv";
  std::ofstream out(csv);
  out << "step,time_s,angle_deg,CL,CD,CX,CY,CZ,Cl,Cm,Cn,inner_iterations,inner_drop_orders\n";
  for (std::size_t k = 0; k < r.history.size(); ++k) {
    const auto& s = r.history[k];
    out << fmt::format(
        "{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.3f}\n",
        k + 1, s.time_s, s.angle_rad * 180.0 / std::numbers::pi, s.CL, s.CD, s.CX, s.CY, s.CZ, s.Cl,
        s.Cm, s.Cn, s.inner_iterations, s.inner_drop_orders);
  }
  outputs.push_back(csv);
}

}  // namespace

std::map<std::string, double> dynamic_derivatives(const std::string& kind,
                                                  const std::map<std::string, HarmonicFit>& h,
                                                  double amplitude, double k) {
  std::map<std::string, double> d;
  const auto in = [&](const char* c) { return h.at(c).in_phase / amplitude; };
  const auto out = [&](const char* c) { return h.at(c).out_of_phase / (k * amplitude); };
  if (kind == "pitch") {
    d["CL_alpha"] = in("CL");
    d["Cm_alpha"] = in("Cm");
    d["CL_q+CL_alphadot"] = out("CL");
    d["Cm_q+Cm_alphadot"] = out("Cm");
  } else if (kind == "roll") {
    d["Cl_beta*sin(alpha)"] = in("Cl");
    d["Cn_beta*sin(alpha)"] = in("Cn");
    d["Cl_p+Cl_betadot*sin(alpha)"] = out("Cl");
    d["Cn_p+Cn_betadot*sin(alpha)"] = out("Cn");
  } else {
    d["-Cn_beta*cos(alpha)"] = in("Cn");
    d["-Cl_beta*cos(alpha)"] = in("Cl");
    d["Cn_r-Cn_betadot*cos(alpha)"] = out("Cn");
    d["Cl_r-Cl_betadot*cos(alpha)"] = out("Cl");
  }
  return d;
}

ForcedOscillationResult run_forced_oscillation(const solver::SolverCase& case_in, MPI_Comm comm,
                                               std::ostream* progress) {
  using namespace vft::solver;
  const auto start = std::chrono::steady_clock::now();
  if (!case_in.motion || !case_in.unsteady) {
    throw InputError(SourceLocation{case_in.source.string(), std::nullopt, std::nullopt, "motion"},
                     "a forced oscillation needs a [motion] table");
  }
  const MotionSpec& m = *case_in.motion;
  const UnsteadySpec& u = *case_in.unsteady;
  const auto prepared = prepare_case(case_in, comm, progress);
  PreparedCase& p = *prepared;
  const SolverCase& c = p.solver_case;
  std::ostream* out = p.rank == 0 ? progress : nullptr;
  if (p.dual.dimension == 2 && m.kind != "pitch") {
    throw InputError(SourceLocation{c.source.string(), std::nullopt, std::nullopt, "motion.kind"},
                     fmt::format("a {} oscillation needs a 3-D mesh (the mesh {} is 2-D)", m.kind,
                                 c.mesh_file.string()));
  }

  ForcedOscillationResult r;
  r.kind = m.kind;
  r.ranks = p.ranks;
  r.amplitude_rad = m.amplitude_deg * std::numbers::pi / 180.0;
  const auto& v = p.freestream.velocity;
  r.speed_m_s = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  r.mean_alpha_rad = c.flow.alpha_deg * std::numbers::pi / 180.0;
  const double length = m.kind == "pitch" ? c.reference.chord_m : c.reference.span_m;
  r.omega_rad_s =
      m.omega_rad_s ? *m.omega_rad_s : 2.0 * *m.reduced_frequency * r.speed_m_s / length;
  r.reduced_frequency = r.omega_rad_s * length / (2.0 * r.speed_m_s);
  r.steps_per_cycle = u.steps_per_period;
  r.time_step_s = 2.0 * std::numbers::pi / r.omega_rad_s / u.steps_per_period;

  // The motion's axis in mesh axes: the body axis of the kind.
  const Eigen::Matrix3d body_from_mesh_axes = body_from_mesh(c.mesh_axes);
  const int body_axis = m.kind == "roll" ? 0 : m.kind == "pitch" ? 1 : 2;
  const Eigen::Vector3d axis = body_from_mesh_axes.row(body_axis).transpose();
  const Eigen::Vector3d reference = c.reference.moment_reference_m;
  const Eigen::Vector3d pivot =
      m.pivot_m ? Eigen::Vector3d((*m.pivot_m)[0], (*m.pivot_m)[1], (*m.pivot_m)[2]) : reference;

  // The steady solution at the mean attitude.
  SteadySolver solver(p.dual, p.gas, p.setups, c.numerics, c.convergence, p.parallel);
  solver.initialize_uniform(p.freestream);
  const auto steady = solver.run();
  r.steady_iterations = steady.iterations;
  if (out)
    *out << fmt::format("steady start: {} iterations, {:.2f} orders ({})\n", steady.iterations,
                        steady.residual_drop_orders, name(steady.reason));

  DualTimeSpec spec;
  spec.time_step_s = r.time_step_s;
  spec.bdf2 = u.time_scheme == "bdf2";
  spec.max_inner_iterations = u.max_inner_iterations;
  spec.inner_drop_orders = u.inner_drop_orders;
  spec.inner_freeze_limiter_after = u.inner_freeze_limiter_after;
  DualTimeStepper stepper(solver, p.dual, spec, c.numerics,
                          harmonic_rotation(axis, pivot, r.amplitude_rad, r.omega_rad_s));

  const auto sample_now = [&](const StepRecord& rec) {
    p.parallel.exchange_halo(solver.state(), 5);
    const RigidPose& pose = stepper.pose();
    const Eigen::Vector3d point = pose.apply(reference);
    const auto inertial = p.loads(solver.state(), point);
    auto body = inertial;  // force and moment in the moving axes
    for (auto& l : body) {
      l.force = pose.rotation.transpose() * l.force;
      l.moment = pose.rotation.transpose() * l.moment;
    }
    const auto wind = summarize_loads(c, p.markers, p.is_wall, inertial, p.freestream);
    const auto moving = summarize_loads(c, p.markers, p.is_wall, body, p.freestream);
    OscillationSample s;
    s.time_s = rec.time_s;
    s.angle_rad = r.amplitude_rad * std::sin(r.omega_rad_s * rec.time_s);
    s.rate_rad_s = r.amplitude_rad * r.omega_rad_s * std::cos(r.omega_rad_s * rec.time_s);
    s.CL = wind.total.wind.CL;
    s.CD = wind.total.wind.CD;
    s.CX = moving.total.body.CX;
    s.CY = moving.total.body.CY;
    s.CZ = moving.total.body.CZ;
    s.Cl = moving.total.body.Cl;
    s.Cm = moving.total.body.Cm;
    s.Cn = moving.total.body.Cn;
    s.inner_iterations = rec.inner_iterations;
    s.inner_drop_orders = rec.inner_drop_orders;
    s.inner_converged = rec.inner_converged;
    return s;
  };

  for (int cycle = 1; cycle <= m.max_cycles; ++cycle) {
    for (int k = 0; k < u.steps_per_period; ++k) {
      const StepRecord rec = stepper.step();
      r.history.push_back(sample_now(rec));
      r.inner_iterations += rec.inner_iterations;
      if (out) {
        const auto& s = r.history.back();
        *out << fmt::format(
            "step {:5d}  t {:.5e}  angle {:+.4f} deg  CL {:+.6f}  Cm {:+.6f}  Cl {:+.6f}  "
            "Cn {:+.6f}  inner {:3d} ({:.2f} orders)\n",
            rec.step, rec.time_s, s.angle_rad * 180.0 / std::numbers::pi, s.CL, s.Cm, s.Cl, s.Cn,
            rec.inner_iterations, rec.inner_drop_orders);
        out->flush();
      }
    }
    r.cycles = cycle;
    if (cycle >= 2) {
      r.cycle_change.push_back(cycle_change(r.history, u.steps_per_period, m.kind));
      r.cycle_harmonic_change.push_back(
          harmonic_change(r.history, u.steps_per_period, m.kind, r.omega_rad_s));
      if (out)
        *out << fmt::format("cycle {}: loop change {:.3e}, harmonic change {:.3e}\n", cycle,
                            r.cycle_change.back(), r.cycle_harmonic_change.back());
      const double measured = m.periodic_measure == "harmonics" ? r.cycle_harmonic_change.back()
                                                                : r.cycle_change.back();
      if (cycle >= m.min_cycles && measured < m.periodic_tolerance) {
        r.periodic = true;
        break;
      }
    }
  }

  // First harmonics of the last cycle.
  const std::size_t n = r.history.size(), per = static_cast<std::size_t>(u.steps_per_period);
  for (const char* name : {"CL", "CD", "CX", "CY", "CZ", "Cl", "Cm", "Cn"}) {
    r.harmonics[name] = fit_cycle(r.history, n - per, per, r.omega_rad_s, name);
  }
  r.derivatives = dynamic_derivatives(m.kind, r.harmonics, r.amplitude_rad, r.reduced_frequency);
  if (out) {
    for (const auto& [name, value] : r.derivatives)
      *out << fmt::format("{} = {:+.5f} /rad\n", name, value);
  }
  if (p.rank == 0) write_outputs(r, c.output.directory, r.outputs);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace vft::sweeps
