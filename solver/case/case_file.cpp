#include "solver/case/case_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <set>

#include "core/toml_reader.hpp"

namespace vft::solver {
namespace {

const std::vector<std::string> kBoundaryKinds = {
    "slip_wall",        "symmetry",          "farfield",          "subsonic_inflow",
    "subsonic_outflow", "supersonic_inflow", "supersonic_outflow"};

BoundaryKindName boundary_kind_from(const std::string& name) {
  const auto it = std::find(kBoundaryKinds.begin(), kBoundaryKinds.end(), name);
  return static_cast<BoundaryKindName>(it - kBoundaryKinds.begin());
}

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? p : base / p;
}

void read_mesh_table(const TomlTable& mesh, const std::filesystem::path& base, SolverCase& c) {
  c.mesh_file = resolve(base, mesh.string("file"));
  const auto axes = mesh.choice_or("axes", {"body", "x_aft_z_up", "x_aft_y_up"}, "x_aft_z_up");
  c.mesh_axes = axes == "body"         ? MeshAxes::body
                : axes == "x_aft_z_up" ? MeshAxes::x_aft_z_up
                                       : MeshAxes::x_aft_y_up;
  c.mesh_scale = mesh.number_or("scale", 1.0, NumberBounds::positive());
  c.extrude_2d_thickness = mesh.optional_number("extrude_2d_thickness", NumberBounds::positive());
}

void read_flow_table(const TomlTable& flow, FlowSpec& f) {
  f.mach = flow.number("mach", {0.0, 30.0, true, false});
  f.alpha_deg = flow.number_or("alpha_deg", 0.0, NumberBounds::closed(-180, 180));
  f.beta_deg = flow.number_or("beta_deg", 0.0, NumberBounds::closed(-90, 90));
  f.pressure_Pa = flow.number_or("pressure_pa", 101325.0, NumberBounds::positive());
  f.temperature_K = flow.number_or("temperature_k", 288.15, NumberBounds::positive());
}

void read_reference_table(const TomlTable& ref, ReferenceGeometry& r) {
  r.area_m2 = ref.number_or("area_m2", 1.0, NumberBounds::positive());
  r.span_m = ref.number_or("span_m", 1.0, NumberBounds::positive());
  r.chord_m = ref.number_or("chord_m", 1.0, NumberBounds::positive());
  if (auto p = ref.optional_number_array("moment_reference_m", 3)) {
    r.moment_reference_m = Eigen::Vector3d((*p)[0], (*p)[1], (*p)[2]);
  }
}

BoundarySpec read_boundary(const TomlTable& boundaries, const std::string& marker) {
  BoundarySpec b;
  b.marker = marker;
  if (!boundaries.is_table(marker)) {
    b.kind = boundary_kind_from(boundaries.choice(marker, kBoundaryKinds));
    if (b.kind == BoundaryKindName::subsonic_inflow ||
        b.kind == BoundaryKindName::subsonic_outflow) {
      throw boundaries.error(marker,
                             "this boundary kind needs a table with its values, e.g. "
                             "{ kind = \"subsonic_outflow\", static_pressure_pa = ... }");
    }
    return b;
  }
  const auto t = boundaries.table(marker);
  b.kind = boundary_kind_from(t.choice("kind", kBoundaryKinds));
  if (b.kind == BoundaryKindName::subsonic_inflow) {
    b.total_pressure_Pa = t.number("total_pressure_pa", NumberBounds::positive());
    b.total_temperature_K = t.number("total_temperature_k", NumberBounds::positive());
    const auto d = t.number_array("flow_direction", 3);
    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= 0.0) {
      throw t.error("flow_direction", "expected a non-zero direction vector");
    }
    b.flow_direction = {d[0], d[1], d[2]};
  } else if (b.kind == BoundaryKindName::subsonic_outflow) {
    b.target_mass_flow_kg_s = t.optional_number("target_mass_flow_kg_s", NumberBounds::positive());
    if (b.target_mass_flow_kg_s) {
      b.static_pressure_Pa = t.number("static_pressure_pa", NumberBounds::positive());
    } else {
      b.static_pressure_Pa = t.number("static_pressure_pa", NumberBounds::positive());
    }
  }
  return b;
}

void read_numerics(const TomlTable& t, NumericsSpec& n) {
  n.flux = t.choice_or("flux", {"roe", "hllc"}, n.flux);
  n.order = static_cast<int>(t.integer_or("order", n.order, NumberBounds::closed(1, 2)));
  n.limiter = t.choice_or("limiter", {"venkatakrishnan", "none"}, n.limiter);
  n.venkatakrishnan_k =
      t.number_or("venkatakrishnan_k", n.venkatakrishnan_k, NumberBounds::positive());
  n.freeze_limiter_after = static_cast<int>(
      t.integer_or("freeze_limiter_after", n.freeze_limiter_after, NumberBounds::closed(-1, 1e9)));
  n.entropy_fix = t.number_or("entropy_fix", n.entropy_fix, NumberBounds::closed(0, 0.5));
  n.cfl_start = t.number_or("cfl_start", n.cfl_start, NumberBounds::positive());
  n.cfl_max = t.number_or("cfl_max", n.cfl_max, NumberBounds::positive());
  if (n.cfl_max < n.cfl_start) throw t.error("cfl_max", "expected cfl_max >= cfl_start");
  n.cfl_growth_exponent =
      t.number_or("cfl_growth_exponent", n.cfl_growth_exponent, NumberBounds::closed(0, 2));
  n.cfl_ramp_factor = t.number_or("cfl_ramp_factor", n.cfl_ramp_factor, NumberBounds::closed(1, 2));
  n.first_order_iterations = static_cast<int>(t.integer_or(
      "first_order_iterations", n.first_order_iterations, NumberBounds::closed(0, 1e9)));
  n.jacobian_update_every = static_cast<int>(t.integer_or(
      "jacobian_update_every", n.jacobian_update_every, NumberBounds::closed(1, 1000)));
  n.preconditioner_precision =
      t.choice_or("preconditioner_precision", {"double", "single"}, n.preconditioner_precision);
  n.linear_restart = static_cast<int>(
      t.integer_or("linear_restart", n.linear_restart, NumberBounds::closed(2, 500)));
  n.linear_max_iterations = static_cast<int>(t.integer_or(
      "linear_max_iterations", n.linear_max_iterations, NumberBounds::closed(1, 5000)));
  n.linear_tolerance = t.number_or("linear_tolerance", n.linear_tolerance, {0.0, 1.0, true, true});
  n.linear_operator =
      t.choice_or("linear_operator", {"first_order", "newton_krylov"}, n.linear_operator);
}

void read_convergence(const TomlTable& t, ConvergenceSpec& c) {
  c.max_iterations = static_cast<int>(
      t.integer_or("max_iterations", c.max_iterations, NumberBounds::closed(1, 1e8)));
  c.residual_drop_orders =
      t.number_or("residual_drop_orders", c.residual_drop_orders, NumberBounds::closed(0, 16));
  c.cauchy_window = static_cast<int>(
      t.integer_or("cauchy_window", c.cauchy_window, NumberBounds::closed(0, 1e6)));
  c.cauchy_tolerance =
      t.number_or("cauchy_tolerance", c.cauchy_tolerance, NumberBounds::positive());
}

void read_output(const TomlTable& t, const std::filesystem::path& base, OutputSpec& o) {
  if (auto d = t.optional_string("directory")) o.directory = resolve(base, *d);
  o.history_csv = t.boolean_or("history_csv", o.history_csv);
  o.surface_vtu = t.boolean_or("surface_vtu", o.surface_vtu);
  o.volume_vtu = t.boolean_or("volume_vtu", o.volume_vtu);
  o.hdf5_fields = t.boolean_or("hdf5_fields", o.hdf5_fields);
  o.checkpoint_every =
      static_cast<int>(t.integer_or("checkpoint_every", 0, NumberBounds::closed(0, 1e9)));
  if (auto r = t.optional_string("restart_from")) o.restart_from = resolve(base, *r);
  if (auto w = t.optional_string("warm_start_from")) o.warm_start_from = resolve(base, *w);
  if (o.restart_from && o.warm_start_from) {
    throw t.error("warm_start_from",
                  "give restart_from (continue a run) or warm_start_from "
                  "(start from a neighbour's state), not both");
  }
}

void read_identity(const TomlTable& t, CaseIdentity& id) {
  id.aircraft = t.string_or("aircraft", id.aircraft);
  id.configuration = t.string_or("configuration", id.configuration);
  id.loadout = t.string_or("loadout", id.loadout);
  id.mesh_level = static_cast<int>(t.integer_or("mesh_level", 0, NumberBounds::closed(0, 10)));
  id.altitude_m = t.optional_number("altitude_m", NumberBounds::closed(-5000, 100000));
  if (auto d = t.optional_table("deflections_deg")) {
    for (const auto& surface : d->keys()) {
      id.deflections_deg[surface] = d->number(surface, NumberBounds::closed(-90, 90));
    }
  }
}

void read_unsteady(const TomlTable& t, UnsteadySpec& u) {
  u.time_scheme = t.choice_or("time_scheme", {"bdf2", "bdf1"}, u.time_scheme);
  u.steps_per_period = static_cast<int>(
      t.integer_or("steps_per_period", u.steps_per_period, NumberBounds::closed(4, 100000)));
  u.time_step_s = t.optional_number("time_step_s", NumberBounds::positive());
  u.steps = static_cast<int>(t.integer_or("steps", u.steps, NumberBounds::closed(0, 1e8)));
  u.max_inner_iterations = static_cast<int>(
      t.integer_or("max_inner_iterations", u.max_inner_iterations, NumberBounds::closed(1, 10000)));
  u.inner_drop_orders =
      t.number_or("inner_drop_orders", u.inner_drop_orders, NumberBounds::closed(0, 16));
  u.inner_freeze_limiter_after = static_cast<int>(t.integer_or(
      "inner_freeze_limiter_after", u.inner_freeze_limiter_after, NumberBounds::closed(-1, 10000)));
}

void read_motion(const TomlTable& t, MotionSpec& m) {
  m.kind = t.choice_or("kind", {"pitch", "roll", "yaw"}, m.kind);
  m.amplitude_deg = t.number_or("amplitude_deg", m.amplitude_deg, {0.0, 45.0, false, true});
  m.reduced_frequency = t.optional_number("reduced_frequency", NumberBounds::positive());
  m.omega_rad_s = t.optional_number("omega_rad_s", NumberBounds::positive());
  if (m.reduced_frequency.has_value() == m.omega_rad_s.has_value()) {
    throw t.error(m.omega_rad_s ? "omega_rad_s" : "reduced_frequency",
                  "expected exactly one of reduced_frequency and omega_rad_s");
  }
  if (auto p = t.optional_number_array("pivot_m", 3))
    m.pivot_m = std::array{(*p)[0], (*p)[1], (*p)[2]};
  m.min_cycles =
      static_cast<int>(t.integer_or("min_cycles", m.min_cycles, NumberBounds::closed(1, 1000)));
  m.max_cycles =
      static_cast<int>(t.integer_or("max_cycles", m.max_cycles, NumberBounds::closed(1, 1000)));
  if (m.max_cycles < m.min_cycles) throw t.error("max_cycles", "expected max_cycles >= min_cycles");
  m.periodic_tolerance =
      t.number_or("periodic_tolerance", m.periodic_tolerance, NumberBounds::positive());
  m.periodic_measure = t.choice_or("periodic_measure", {"loops", "harmonics"}, m.periodic_measure);
}

}  // namespace

SolverCase read_case_file(const std::filesystem::path& path) {
  const auto doc = TomlDocument::parse_file(path);
  const auto root = doc.root();
  const auto base = path.parent_path();
  SolverCase c;
  c.source = path;
  read_mesh_table(root.table("mesh"), base, c);
  read_flow_table(root.table("flow"), c.flow);
  if (auto ref = root.optional_table("reference")) read_reference_table(*ref, c.reference);
  const auto boundaries = root.table("boundaries");
  for (const auto& marker : boundaries.keys())
    c.boundaries.push_back(read_boundary(boundaries, marker));
  if (c.boundaries.empty()) throw boundaries.error("expected at least one marker = boundary kind");
  if (auto comps = root.optional_table("components")) {
    for (const auto& name : comps->keys()) c.components[name] = comps->string_array(name);
  }
  if (auto t = root.optional_table("numerics")) read_numerics(*t, c.numerics);
  if (auto t = root.optional_table("convergence")) read_convergence(*t, c.convergence);
  c.output.directory = base / "solve-output";
  if (auto t = root.optional_table("output")) read_output(*t, base, c.output);
  if (auto t = root.optional_table("identity")) read_identity(*t, c.identity);
  if (auto t = root.optional_table("unsteady")) read_unsteady(*t, c.unsteady.emplace());
  if (auto t = root.optional_table("motion")) {
    read_motion(*t, c.motion.emplace());
    if (!c.unsteady) c.unsteady.emplace();
  } else if (c.unsteady && !(c.unsteady->time_step_s && c.unsteady->steps > 0)) {
    throw root.table("unsteady")
        .error("time_step_s", "an unsteady run without [motion] needs time_step_s and steps (> 0)");
  }
  doc.reject_unknown_keys();
  return c;
}

void check_case_against_markers(const SolverCase& c, const std::vector<std::string>& mesh_markers) {
  const std::set<std::string> in_mesh(mesh_markers.begin(), mesh_markers.end());
  std::set<std::string> with_bc;
  const auto where = [&](const std::string& key) {
    return SourceLocation{c.source.string(), std::nullopt, std::nullopt, key};
  };
  for (const auto& b : c.boundaries) {
    if (!in_mesh.contains(b.marker)) {
      throw InputError(where("boundaries." + b.marker),
                       fmt::format("the mesh {} has no marker '{}' (its markers: {})",
                                   c.mesh_file.string(), b.marker, fmt::join(mesh_markers, ", ")));
    }
    with_bc.insert(b.marker);
  }
  for (const auto& m : mesh_markers) {
    if (!with_bc.contains(m)) {
      throw InputError(where("boundaries"),
                       fmt::format("the mesh marker '{}' has no boundary condition: add "
                                   "'{} = \"slip_wall\"' (or another kind) to [boundaries]",
                                   m, m));
    }
  }
  for (const auto& [name, markers] : c.components) {
    for (const auto& m : markers) {
      if (!in_mesh.contains(m)) {
        throw InputError(where("components." + name),
                         fmt::format("component '{}' names the marker '{}', which the mesh {} "
                                     "does not have",
                                     name, m, c.mesh_file.string()));
      }
    }
  }
}

}  // namespace vft::solver
