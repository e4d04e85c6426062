#include "solver/coupling/coupled_time_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "solver/output/gather.hpp"
#include "solver/output/hdf5_file.hpp"
#include "solver/physics/boundary.hpp"
#include "solver/physics/gas.hpp"

namespace vft::solver {
namespace {

int marker_index(const PreparedCase& p, const std::string& marker, BoundaryKind expected,
                 const char* key, const char* expected_name) {
  const SolverCase& c = p.solver_case;
  for (std::size_t m = 0; m < p.markers.size(); ++m) {
    if (p.markers[m] != marker) continue;
    if (p.setups[m].kind != expected) {
      throw InputError(SourceLocation{c.source.string(), std::nullopt, std::nullopt, key},
                       fmt::format("marker {} must be a {} boundary to be driven by the engine",
                                   marker, expected_name));
    }
    return static_cast<int>(m);
  }
  throw InputError(SourceLocation{c.source.string(), std::nullopt, std::nullopt, key},
                   fmt::format("{} is not a marker of the mesh {}", marker, c.mesh_file.string()));
}

// "KIND:MARKER" -> (kind, marker index); InputError for anything else.
std::pair<std::string, std::size_t> parse_summary(const PreparedCase& p, const std::string& s) {
  const auto colon = s.find(':');
  const std::string kind = colon == std::string::npos ? s : s.substr(0, colon);
  const std::string marker = colon == std::string::npos ? "" : s.substr(colon + 1);
  if (kind != "mass_flow" && kind != "mean_pressure") {
    throw InputError(SourceLocation{p.solver_case.source.string(), std::nullopt, std::nullopt,
                                    "controller summaries"},
                     fmt::format("flow summary '{}': expected mass_flow:MARKER or "
                                 "mean_pressure:MARKER",
                                 s));
  }
  for (std::size_t m = 0; m < p.markers.size(); ++m) {
    if (p.markers[m] == marker) return {kind, m};
  }
  throw InputError(SourceLocation{p.solver_case.source.string(), std::nullopt, std::nullopt,
                                  "controller summaries"},
                   fmt::format("flow summary '{}': {} is not a marker of the mesh", s, marker));
}

double mean_pressure(const PreparedCase& p, std::size_t marker, std::span<const double> u) {
  const auto& b = p.dual.boundaries[marker];
  double pa = 0, area = 0;
  for (std::size_t k = 0; k < b.nodes.size(); ++k) {
    State s{};
    std::copy_n(u.begin() + static_cast<std::ptrdiff_t>(5 * b.nodes[k]), 5, s.begin());
    const auto& n = b.normals[k];
    const double a = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    pa += pressure(s, p.gas) * a;
    area += a;
  }
  return p.parallel.sum(pa) / std::max(p.parallel.sum(area), 1e-300);
}

std::vector<double> pose_numbers(const RigidPose& pose) {
  std::vector<double> v;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) v.push_back(pose.rotation(i, j));
  }
  for (const auto* x : {&pose.pivot, &pose.translation, &pose.velocity, &pose.angular_velocity}) {
    for (int i = 0; i < 3; ++i) v.push_back((*x)[i]);
  }
  return v;
}

RigidPose pose_from(const std::vector<double>& v) {
  RigidPose pose;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pose.rotation(i, j) = v[static_cast<std::size_t>(3 * i + j)];
  }
  std::size_t k = 9;
  for (auto* x : {&pose.pivot, &pose.translation, &pose.velocity, &pose.angular_velocity}) {
    for (int i = 0; i < 3; ++i) (*x)[i] = v[k++];
  }
  return pose;
}

void broadcast(std::vector<double>& v, MPI_Comm comm) {
  long long n = static_cast<long long>(v.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm);
  v.resize(static_cast<std::size_t>(n));
  MPI_Bcast(v.data(), static_cast<int>(n), MPI_DOUBLE, 0, comm);
}

}  // namespace

CoupledTimeLoop::CoupledTimeLoop(PreparedCase& prepared, SteadySolver& solver,
                                 ExternalController& controller, const CoupledLoopSpec& spec)
    : p_(prepared), solver_(solver), controller_(controller), spec_(spec) {
  if (!spec.inlet_marker.empty()) {
    inlet_ = marker_index(p_, spec.inlet_marker, BoundaryKind::subsonic_outflow, "inlet_marker",
                          "subsonic_outflow");
  }
  if (!spec.nozzle_marker.empty()) {
    nozzle_ = marker_index(p_, spec.nozzle_marker, BoundaryKind::subsonic_inflow, "nozzle_marker",
                           "subsonic_inflow");
  }
  summaries_ = controller_.requested_summaries();
  for (const auto& s : summaries_) (void)parse_summary(p_, s);
  next_pose_ = controller_.initial_pose();
  // The motion law is the pose the controller chose last: the stepper asks for it at t^(n+1).
  stepper_ =
      std::make_unique<DualTimeStepper>(solver_, p_.dual, spec_.time, p_.solver_case.numerics,
                                        [this](double /*t*/) { return next_pose_; });
  if (spec_.surfaces) stepper_->set_control_surfaces(spec_.surfaces);
  now_ = observe(0, 0.0);
}

ControllerInput CoupledTimeLoop::observe(int step, double t) {
  auto u = solver_.state();
  p_.parallel.exchange_halo(u, 5);
  ControllerInput in;
  in.step = step;
  in.time_s = t;
  in.time_step_s = spec_.time.time_step_s;
  in.pose = stepper_->pose();
  in.freestream_pressure_Pa = p_.freestream.pressure;
  const Eigen::Vector3d point = in.pose.apply(p_.solver_case.reference.moment_reference_m);
  const auto loads = p_.loads(u, point);
  for (std::size_t m = 0; m < loads.size(); ++m) {
    if (!p_.is_wall[m]) continue;
    in.total.force += loads[m].force;
    in.total.moment += loads[m].moment;
  }
  for (const auto& [group, markers] : p_.solver_case.components) {
    NamedLoads g{group, {}};
    for (const auto& marker : markers) {
      for (std::size_t m = 0; m < loads.size(); ++m) {
        if (p_.markers[m] != marker) continue;
        g.loads.force += loads[m].force;
        g.loads.moment += loads[m].moment;
      }
    }
    in.components.push_back(g);
  }
  for (std::size_t m = 0; m < loads.size(); ++m) {
    if (p_.is_wall[m]) in.components.push_back({p_.markers[m], loads[m]});
  }
  for (const auto& s : summaries_) {
    const auto [kind, marker] = parse_summary(p_, s);
    in.summaries[s] = kind == "mass_flow" ? solver_.discretization().mass_flow(marker, u)
                                          : mean_pressure(p_, marker, u);
  }
  return in;
}

void CoupledTimeLoop::apply_engine(const EngineBoundaryValues& engine) {
  auto& setups = solver_.discretization().boundaries();
  if (inlet_ >= 0 && engine.inlet_mass_flow_kg_s) {
    auto& data = setups[static_cast<std::size_t>(inlet_)].data;
    data.target_mass_flow = *engine.inlet_mass_flow_kg_s;
    // Mass flow out of the domain through the inlet face (the engine swallows it).
    const double measured =
        solver_.discretization().mass_flow(static_cast<std::size_t>(inlet_), solver_.state());
    data.static_pressure = update_outflow_pressure(
        data.static_pressure, measured, data.target_mass_flow, spec_.inlet_pressure_relaxation);
  }
  if (nozzle_ >= 0) {
    auto& data = setups[static_cast<std::size_t>(nozzle_)].data;
    if (engine.nozzle_total_pressure_Pa) data.total_pressure = *engine.nozzle_total_pressure_Pa;
    if (engine.nozzle_total_temperature_K)
      data.total_temperature = *engine.nozzle_total_temperature_K;
  }
}

void CoupledTimeLoop::run_cfd_step(const ControllerOutput& out, StepRecord& rec) {
  next_pose_ = out.pose;
  if (spec_.surfaces) {
    for (const auto& surface : spec_.surfaces->surfaces()) {
      const auto d = out.deflections_rad.find(surface.name);
      if (d == out.deflections_rad.end()) continue;
      const auto rate = out.deflection_rates_rad_s.find(surface.name);
      spec_.surfaces->set_deflection(surface.name, d->second,
                                     rate == out.deflection_rates_rad_s.end() ? 0.0 : rate->second);
    }
  }
  rec = stepper_->step();
}

CoupledStepRecord CoupledTimeLoop::step() {
  CoupledStepRecord r;
  r.output = controller_.advance(now_);
  apply_engine(r.output.engine);
  std::vector<double> u_n, u_nm1;
  const int steps_before = stepper_->steps();
  if (spec_.corrector_passes > 0) {
    u_n.assign(stepper_->level_n().begin(), stepper_->level_n().end());
    u_nm1.assign(stepper_->level_nm1().begin(), stepper_->level_nm1().end());
  }
  run_cfd_step(r.output, r.cfd);
  r.inner_iterations = r.cfd.inner_iterations;
  r.after = observe(stepper_->steps(), stepper_->time());
  for (int pass = 0; pass < spec_.corrector_passes; ++pass) {
    r.output = controller_.correct(now_, r.after, r.output);
    stepper_->restore_levels(u_n, u_nm1, steps_before);
    run_cfd_step(r.output, r.cfd);
    r.inner_iterations += r.cfd.inner_iterations;
    r.after = observe(stepper_->steps(), stepper_->time());
    ++r.cfd_passes;
  }
  now_ = r.after;
  return r;
}

void CoupledTimeLoop::write_checkpoint(const std::filesystem::path& path) const {
  const auto n = p_.node_count;
  const auto u_n = gather_owned(p_.dual, stepper_->level_n(), 5, n, p_.comm);
  const auto u_nm1 = gather_owned(p_.dual, stepper_->level_nm1(), 5, n, p_.comm);
  if (p_.rank != 0) return;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  auto tmp = path;
  tmp += ".tmp";
  {
    Hdf5Writer h5(tmp);
    h5.create_group("/coupled");
    const auto rows = static_cast<std::size_t>(n);
    h5.write("/coupled/state_n", u_n, rows, 5, "SI conservative");
    h5.write("/coupled/state_nm1", u_nm1, rows, 5, "SI conservative");
    const auto pose = pose_numbers(now_.pose);
    h5.write("/coupled/pose", pose, 1, pose.size(),
             "rotation (9, row-major), pivot m, translation m, velocity m/s, angular velocity "
             "rad/s");
    const auto controller = controller_.save_state();
    const std::vector<double> placeholder{0.0};
    h5.write("/coupled/controller_state", controller.empty() ? placeholder : controller, 1,
             controller.empty() ? 1 : controller.size(), "controller's own");
    h5.attribute("/coupled", "controller_state_size", static_cast<std::int64_t>(controller.size()));
    h5.attribute("/coupled", "steps", static_cast<std::int64_t>(stepper_->steps()));
    h5.attribute("/coupled", "time_step_s", spec_.time.time_step_s);
    h5.attribute("/coupled", "node_count", n);
    const double inlet_pressure = inlet_ >= 0 ? solver_.discretization()
                                                    .boundaries()[static_cast<std::size_t>(inlet_)]
                                                    .data.static_pressure
                                              : 0.0;
    h5.attribute("/coupled", "inlet_static_pressure_Pa", inlet_pressure);
    h5.close();
  }
  std::filesystem::rename(tmp, path);
}

void CoupledTimeLoop::restore_checkpoint(const std::filesystem::path& path) {
  std::vector<double> u_n, u_nm1, pose, controller;
  std::vector<double> scalars(3, 0.0);  // steps, inlet pressure, ok
  std::string message;
  if (p_.rank == 0) {
    try {
      Hdf5Reader h5(path);
      if (h5.attribute_integer("/coupled", "node_count") != p_.node_count) {
        throw std::runtime_error(fmt::format("{}: a coupled checkpoint of another mesh ({} nodes)",
                                             path.string(),
                                             h5.attribute_integer("/coupled", "node_count")));
      }
      if (h5.attribute_double("/coupled", "time_step_s") != spec_.time.time_step_s) {
        throw std::runtime_error(
            fmt::format("{}: written with time step {} s, the run has {} s", path.string(),
                        h5.attribute_double("/coupled", "time_step_s"), spec_.time.time_step_s));
      }
      std::size_t rows = 0, cols = 0;
      u_n = h5.read("/coupled/state_n", rows, cols);
      u_nm1 = h5.read("/coupled/state_nm1", rows, cols);
      pose = h5.read("/coupled/pose", rows, cols);
      controller = h5.read("/coupled/controller_state", rows, cols);
      controller.resize(
          static_cast<std::size_t>(h5.attribute_integer("/coupled", "controller_state_size")));
      scalars = {static_cast<double>(h5.attribute_integer("/coupled", "steps")),
                 h5.attribute_double("/coupled", "inlet_static_pressure_Pa"), 1.0};
    } catch (const std::exception& e) {
      message = e.what();
    }
  }
  int length = static_cast<int>(message.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, p_.comm);
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, 0, p_.comm);
  if (length > 0) throw std::runtime_error(message);
  broadcast(pose, p_.comm);
  broadcast(controller, p_.comm);
  broadcast(scalars, p_.comm);

  const auto local = static_cast<std::size_t>(p_.dual.node_count()) * 5;
  const auto owned = static_cast<std::size_t>(p_.dual.owned_count) * 5;
  std::vector<double> level_n(local), level_nm1(local);
  scatter_owned(p_.dual, u_n, 5, level_n, p_.comm);
  scatter_owned(p_.dual, u_nm1, 5, level_nm1, p_.comm);
  level_n.resize(owned);
  level_nm1.resize(owned);
  controller_.restore_state(controller);
  if (inlet_ >= 0) {
    solver_.discretization().boundaries()[static_cast<std::size_t>(inlet_)].data.static_pressure =
        scalars[1];
  }
  next_pose_ = pose_from(pose);
  stepper_->restore_levels(level_n, level_nm1, static_cast<int>(scalars[0]));
  now_ = observe(stepper_->steps(), stepper_->time());
}

}  // namespace vft::solver
