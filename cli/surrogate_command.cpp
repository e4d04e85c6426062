// `vft surrogate ...`: surrogate aero models (docs/surrogate.md).
//   fit     fit a B-spline model to the current ok results of a database selection
//   eval    the six coefficients (and optionally the Jacobian) of a model at one condition
//   report  errors of a model on a database selection, and k-fold cross-validation (JSON)
//   export  a model as DAVE-ML gridded tables with checkData
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/units.hpp"
#include "db/export.hpp"
#include "db/query.hpp"
#include "db/sha256.hpp"
#include "surrogate/database_source.hpp"
#include "surrogate/daveml_export.hpp"
#include "surrogate/fit.hpp"
#include "surrogate/model_file.hpp"

namespace vft::cli {

namespace {

using namespace vft::surrogate;
using nlohmann::json;

struct Selection {
  std::string db, aircraft, configuration, loadout, component = "total";
  std::vector<std::string> deflections;
};

void add_selection(CLI::App* cmd, Selection& s) {
  cmd->add_option("--db", s.db, "aero database file")->required();
  cmd->add_option("--aircraft", s.aircraft, "aircraft name");
  cmd->add_option("--configuration", s.configuration, "configuration name");
  cmd->add_option("--loadout", s.loadout, "loadout name");
  cmd->add_option("--deflection", s.deflections, "SURFACE=DEG or SURFACE=MIN:MAX (repeatable)");
  cmd->add_option("--component", s.component, "result component (default total)");
}

db::QueryFilter filter_of(const Selection& s) {
  db::QueryFilter f;
  if (!s.aircraft.empty()) f.aircraft = s.aircraft;
  if (!s.configuration.empty()) f.configuration = s.configuration;
  if (!s.loadout.empty()) f.loadout = s.loadout;
  f.component = s.component;
  for (const auto& d : s.deflections) {
    const auto eq = d.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument(
          fmt::format("--deflection '{}': expected SURFACE=DEG or SURFACE=MIN:MAX", d));
    }
    f.deflections_deg[d.substr(0, eq)] = db::parse_range(d.substr(eq + 1), "--deflection");
  }
  return f;
}

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return db::sha256_hex(bytes);
}

json errors_json(const ErrorStats& e) {
  json j = json::object();
  for (int c = 0; c < kCoefficientCount; ++c) {
    const auto k = static_cast<std::size_t>(c);
    if (e.count[k] == 0) continue;
    j[std::string(coefficient_name(c))] = {{"points", e.count[k]},
                                           {"rms", e.rms[k]},
                                           {"max_abs", e.max_abs[k]},
                                           {"range", e.range[k]},
                                           {"rms_percent_of_range", e.rms_percent_of_range(c)}};
  }
  return j;
}

void print_errors(const std::string& title, const ErrorStats& e) {
  std::cout << title << "\n  coefficient  points        RMS    % range      max |err|\n";
  for (int c = 0; c < kCoefficientCount; ++c) {
    const auto k = static_cast<std::size_t>(c);
    if (e.count[k] == 0) continue;
    std::cout << fmt::format("  {:<11} {:>7} {:>10.4g} {:>10.3f} {:>14.4g}\n", coefficient_name(c),
                             e.count[k], e.rms[k], e.rms_percent_of_range(c), e.max_abs[k]);
  }
}

FitOptions fit_options(double smoothing, const std::string& loss, double scale) {
  FitOptions o;
  o.smoothing = smoothing;
  o.robust_scale = scale;
  o.loss = loss == "none"     ? RobustLoss::none
           : loss == "cauchy" ? RobustLoss::cauchy
                              : RobustLoss::huber;
  return o;
}

struct FitCommand {
  Selection sel;
  std::string out;
  std::string knots_alpha, knots_beta, knots_mach;
  double smoothing = 1e-4, robust_scale = 0.02;
  std::string loss = "huber", out_of_box = "clamp_warn_once", name;
  bool asymmetric = false;
  int folds = 0;
};

void run_fit(const FitCommand& o) {
  db::Database database(o.sel.db, false);
  DatabaseData d = dataset_from_database(database, filter_of(o.sel));
  const std::size_t stored = d.data.points.size();
  if (!o.asymmetric) add_mirror_images(d.data);
  std::map<AeroVariable, std::vector<double>> knots;
  auto knot_option = [&](const std::string& text, AeroVariable v, const std::string& what) {
    if (text.empty()) return;
    auto values = db::parse_grid_axis(text, what);
    for (double& x : values) x /= file_scale(v);
    knots[v] = values;
  };
  knot_option(o.knots_alpha, AeroVariable::alpha, "--knots-alpha");
  knot_option(o.knots_beta, AeroVariable::beta, "--knots-beta");
  knot_option(o.knots_mach, AeroVariable::mach, "--knots-mach");
  const ModelSpec spec = automatic_spec(d.data, knots, !o.asymmetric);
  const FitOptions opt = fit_options(o.smoothing, o.loss, o.robust_scale);
  FitSummary summary;
  SurrogateModel model = fit_model(spec, d.data, opt, &summary);
  model.out_of_box = o.out_of_box == "error" ? OutOfBox::error : OutOfBox::clamp_warn_once;
  ModelSource src{"database", d.description, file_sha256(o.sel.db), stored,
                  d.data.derivatives.size()};
  SurrogateAeroModel m(std::move(model), d.reference,
                       o.name.empty() ? "surrogate of " + d.description : o.name, src);
  json fit = {{"smoothing", opt.smoothing},
              {"loss", o.loss},
              {"robust_scale", opt.robust_scale},
              {"symmetric_configuration", !o.asymmetric},
              {"mirror_images_added", d.data.points.size() - stored},
              {"seconds", summary.seconds}};
  for (const auto& p : summary.parts) {
    fit["parts"][p.name] = {{"points", p.points},   {"parameters", p.parameters},
                            {"rms", p.rms},         {"range", p.range},
                            {"seconds", p.seconds}, {"iterations", p.iterations}};
  }
  std::cout << fmt::format("fitted    {} static points ({} stored), {} derivatives, {:.2f} s\n",
                           d.data.points.size(), stored, d.data.derivatives.size(),
                           summary.seconds);
  for (const auto& p : summary.parts) {
    std::cout << fmt::format(
        "  {:<10} {:>6} points {:>6} parameters  RMS {:.4g} ({:.3f} % of "
        "range)\n",
        p.name, p.points, p.parameters, p.rms, p.range > 0 ? 100 * p.rms / p.range : 0.0);
  }
  if (o.folds > 1) {
    const ErrorStats cv = cross_validate(spec, d.data, opt, o.folds);
    fit["cross_validation"] = {{"folds", o.folds}, {"errors", errors_json(cv)}};
    print_errors(fmt::format("{}-fold cross-validation", o.folds), cv);
  }
  write_model_file(o.out, m, fit);
  std::cout << "wrote     " << o.out << '\n';
}

struct EvalCommand {
  std::string model;
  double alpha_deg = 0, beta_deg = 0, mach = 0, p_hat = 0, q_hat = 0, r_hat = 0;
  double elevator_deg = 0, aileron_deg = 0, rudder_deg = 0;
  bool jacobian = false, as_json = false;
};

void run_eval(const EvalCommand& o) {
  const SurrogateAeroModel m = read_model_file(o.model);
  AeroInput in;
  in.alpha_rad = o.alpha_deg * units::deg;
  in.beta_rad = o.beta_deg * units::deg;
  in.mach = o.mach;
  in.p_hat = o.p_hat;
  in.q_hat = o.q_hat;
  in.r_hat = o.r_hat;
  in.controls.elevator_rad = o.elevator_deg * units::deg;
  in.controls.aileron_rad = o.aileron_deg * units::deg;
  in.controls.rudder_rad = o.rudder_deg * units::deg;
  const AeroCoefficients c = m.evaluate(in);
  const double v[6] = {c.CX, c.CY, c.CZ, c.Cl, c.Cm, c.Cn};
  json j;
  for (int k = 0; k < 6; ++k) j[std::string(coefficient_name(k))] = v[k];
  if (o.jacobian) {
    const AeroJacobian jac = m.jacobian(in);
    for (int k = 0; k < 6; ++k) {
      for (int var = 0; var < kAeroVariableCount; ++var) {
        if (jac(k, var) == 0.0) continue;
        j["jacobian"][std::string(coefficient_name(k))]
         [std::string(vft::to_string(static_cast<AeroVariable>(var)))] = jac(k, var);
      }
    }
  }
  if (o.as_json) {
    std::cout << j.dump(1) << '\n';
    return;
  }
  for (int k = 0; k < 6; ++k)
    std::cout << fmt::format("{:<3} {:.10g}\n", coefficient_name(k), v[k]);
  if (o.jacobian) {
    std::cout << "Jacobian (per rad of angles and deflections, per unit of Mach and rates):\n"
              << j["jacobian"].dump(1) << '\n';
  }
}

struct ReportCommand {
  std::string model, out;
  Selection sel;
  int folds = 5;
  bool asymmetric = false;
  double smoothing = 1e-4, robust_scale = 0.02;
  std::string loss = "huber";
};

void run_report(const ReportCommand& o) {
  const SurrogateAeroModel m = read_model_file(o.model);
  db::Database database(o.sel.db, false);
  DatabaseData d = dataset_from_database(database, filter_of(o.sel));
  if (!o.asymmetric) add_mirror_images(d.data);
  json report = {{"format", "vft-surrogate-report"},
                 {"version", 1},
                 {"model", o.model},
                 {"database", o.sel.db},
                 {"database_sha256", file_sha256(o.sel.db)},
                 {"selection", d.description}};
  const ErrorStats on_data = measure_errors(m, d.data.points);
  report["errors_on_selection"] = errors_json(on_data);
  print_errors("model on the selection", on_data);
  if (o.folds > 1) {
    const ErrorStats cv = cross_validate(spec_of(m.model(), !o.asymmetric), d.data,
                                         fit_options(o.smoothing, o.loss, o.robust_scale), o.folds);
    report["cross_validation"] = {{"folds", o.folds}, {"errors", errors_json(cv)}};
    print_errors(fmt::format("{}-fold cross-validation (the model's structure refitted)", o.folds),
                 cv);
  }
  std::ofstream(o.out) << report.dump(1) << '\n';
  std::cout << "wrote     " << o.out << '\n';
}

struct ExportCommand {
  std::string model, out, format = "daveml";
  int refine = 4;
  std::size_t check_points = 20;
};

void run_export(const ExportCommand& o) {
  const SurrogateAeroModel m = read_model_file(o.model);
  write_daveml(o.out, m, {o.refine, o.check_points, 1e-9});
  std::cout << "wrote     " << o.out << '\n';
}

}  // namespace

void register_surrogate_commands(CLI::App& app) {
  CLI::App* sur =
      app.add_subcommand("surrogate", "Surrogate aero models (B-splines fitted with Ceres)");
  sur->require_subcommand(1);

  auto fit = std::make_shared<FitCommand>();
  CLI::App* f = sur->add_subcommand("fit", "Fit a model to the current ok results of a selection");
  add_selection(f, fit->sel);
  f->add_option("-o,--out", fit->out, "model file (JSON)")->required();
  f->add_option("--knots-alpha", fit->knots_alpha, "alpha knots, deg: list or start:step:stop");
  f->add_option("--knots-beta", fit->knots_beta, "beta knots, deg");
  f->add_option("--knots-mach", fit->knots_mach, "Mach knots");
  f->add_option("--smoothing", fit->smoothing, "second-difference penalty (relative)")
      ->capture_default_str();
  f->add_option("--loss", fit->loss, "huber, cauchy or none")
      ->check(CLI::IsMember({"huber", "cauchy", "none"}))
      ->capture_default_str();
  f->add_option("--robust-scale", fit->robust_scale, "loss scale as a fraction of the range")
      ->capture_default_str();
  f->add_option("--out-of-box", fit->out_of_box, "clamp_warn_once or error")
      ->check(CLI::IsMember({"clamp_warn_once", "error"}))
      ->capture_default_str();
  f->add_option("--name", fit->name, "model name");
  f->add_flag("--asymmetric", fit->asymmetric,
              "no symmetry in beta (an asymmetric configuration); default: CY, Cl, Cn odd");
  f->add_option("--folds", fit->folds, "k-fold cross-validation into the model file (0: none)");
  f->callback([fit] { run_fit(*fit); });

  auto ev = std::make_shared<EvalCommand>();
  CLI::App* e = sur->add_subcommand("eval", "Evaluate a model at one condition");
  e->add_option("model", ev->model, "model file")->required();
  e->add_option("--alpha-deg", ev->alpha_deg);
  e->add_option("--beta-deg", ev->beta_deg);
  e->add_option("--mach", ev->mach);
  e->add_option("--p-hat", ev->p_hat);
  e->add_option("--q-hat", ev->q_hat);
  e->add_option("--r-hat", ev->r_hat);
  e->add_option("--elevator-deg", ev->elevator_deg);
  e->add_option("--aileron-deg", ev->aileron_deg);
  e->add_option("--rudder-deg", ev->rudder_deg);
  e->add_flag("--jacobian", ev->jacobian, "also the analytic derivatives");
  e->add_flag("--json", ev->as_json, "JSON output");
  e->callback([ev] { run_eval(*ev); });

  auto rep = std::make_shared<ReportCommand>();
  CLI::App* r = sur->add_subcommand("report", "Errors on a selection and k-fold cross-validation");
  r->add_option("model", rep->model, "model file")->required();
  add_selection(r, rep->sel);
  r->add_option("-o,--out", rep->out, "report file (JSON)")->required();
  r->add_option("--folds", rep->folds, "cross-validation folds (0: none)")->capture_default_str();
  r->add_flag("--asymmetric", rep->asymmetric, "no symmetry in beta");
  r->callback([rep] { run_report(*rep); });

  auto ex = std::make_shared<ExportCommand>();
  CLI::App* x = sur->add_subcommand("export", "Export a model (DAVE-ML gridded tables)");
  x->add_option("model", ex->model, "model file")->required();
  x->add_option("--format", ex->format, "daveml")->check(CLI::IsMember({"daveml"}));
  x->add_option("-o,--out", ex->out, "output file")->required();
  x->add_option("--refine", ex->refine, "table nodes per knot interval")->capture_default_str();
  x->add_option("--check-points", ex->check_points, "checkData staticShots")->capture_default_str();
  x->callback([ex] { run_export(*ex); });
}

}  // namespace vft::cli
