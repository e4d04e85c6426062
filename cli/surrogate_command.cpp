// `vft surrogate ...`: surrogate aero models (docs/surrogate.md).
//   fit     fit a B-spline model to the current ok results of a database selection
//   eval    the six coefficients (and optionally the Jacobian) of a model at one condition
//   report  errors of a model on a database selection, and k-fold cross-validation (JSON)
//   export  a model as DAVE-ML gridded tables with checkData, or a JSBSim <aerodynamics> section
//   suggest a campaign of the next cases where the model is least sure (CV error, GP variance)
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "campaigns/shell_quote.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "db/export.hpp"
#include "db/query.hpp"
#include "db/sha256.hpp"
#include "surrogate/database_source.hpp"
#include "surrogate/daveml_export.hpp"
#include "surrogate/fit.hpp"
#include "surrogate/gaussian_process.hpp"
#include "surrogate/jsbsim_export.hpp"
#include "surrogate/model_file.hpp"
#include "surrogate/store_increments.hpp"
#include "surrogate/suggest.hpp"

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

FitOptions fit_options(double smoothing, const std::string& loss, double scale,
                       const std::string& kernel = "matern52") {
  FitOptions o;
  o.smoothing = smoothing;
  o.robust_scale = scale;
  o.loss = loss == "none"     ? RobustLoss::none
           : loss == "cauchy" ? RobustLoss::cauchy
                              : RobustLoss::huber;
  o.gp.kernel = gp_kernel_from_string(kernel).value_or(GpKernel::matern52);
  return o;
}

// The structure of a model of either family, to refit it.
ModelSpec spec_of_model(const AeroModel& m, bool symmetric) {
  if (const auto* gp = dynamic_cast<const GaussianProcessAeroModel*>(&m)) {
    return spec_of(gp->model(), symmetric);
  }
  return spec_of(dynamic_cast<const SurrogateAeroModel&>(m).model(), symmetric);
}

void warn_if_asymmetric(const MirrorAsymmetry& a, bool symmetric) {
  if (!symmetric || a.pairs == 0) return;
  for (int c = 0; c < kCoefficientCount; ++c) {
    if (a.percent_of_range(c) > 0.1) {
      std::cout << fmt::format(
          "warning   the data are not mirror-symmetric ({} differs from its mirror image by "
          "{:.3g} % of its range over {} pairs); a symmetric fit keeps only the symmetric part: "
          "consider --asymmetric\n",
          coefficient_name(c), a.percent_of_range(c), a.pairs);
      return;
    }
  }
}

struct FitCommand {
  Selection sel;
  std::string out;
  std::string knots_alpha, knots_beta, knots_mach;
  double smoothing = 1e-4, robust_scale = 0.02;
  std::string loss = "huber", out_of_box = "clamp_warn_once", name;
  std::string family = "bspline", kernel = "matern52";
  bool asymmetric = false;
  bool store_increments = false;
  int folds = 0;
};

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// The store increments of every other store configuration of the clean selection's aircraft
// (issue 9: a loadout never computed as a whole is estimated by superposition).
void fit_store_increments(const FitCommand& o, db::Database& database, SurrogateAeroModel& clean,
                          const FitOptions& opt, json& fit) {
  if (o.sel.configuration.empty()) {
    throw std::invalid_argument(
        "--store-increments: --configuration names the clean configuration the increments are "
        "taken over");
  }
  const auto configs = store_configurations(
      database, o.sel.aircraft.empty() ? std::nullopt : std::optional<std::string>(o.sel.aircraft));
  std::optional<std::string> aircraft;
  for (const StoreConfiguration& c : configs) {
    if (c.name != o.sel.configuration) continue;
    if (!c.stores.empty()) {
      throw std::invalid_argument(fmt::format(
          "--store-increments: configuration '{}' carries stores ({}); the increments are taken "
          "over a configuration without stores",
          c.name, joined(c.stores, ", ")));
    }
    if (aircraft && *aircraft != c.aircraft) {
      throw std::invalid_argument(fmt::format(
          "--store-increments: configuration '{}' exists for {} and {}: give --aircraft", c.name,
          *aircraft, c.aircraft));
    }
    aircraft = c.aircraft;
  }
  json incs = json::object();
  const std::string sha = file_sha256(o.sel.db);
  for (const StoreConfiguration& c : configs) {
    if (c.stores.empty() || c.aircraft != aircraft.value_or(c.aircraft)) continue;
    Selection sel = o.sel;
    sel.configuration = c.name;
    sel.aircraft = c.aircraft;
    sel.loadout.clear();
    const DatabaseData d = dataset_from_database(database, filter_of(sel));
    FitSummary summary;
    StoreIncrementModel inc =
        fit_store_increment(clean.model(), c.name, c.stores, d.data, o.asymmetric, opt, &summary);
    inc.source.description = d.description;
    inc.source.sha256 = sha;
    std::vector<std::string> vars;
    for (const Axis& a : inc.model.axes()) vars.push_back(file_name(a.variable));
    std::cout << fmt::format(
        "increment {} ({}): {} static points, {} derivatives, over {}{}, {:.2f} s\n", c.name,
        joined(c.stores, ", "), d.data.points.size(), d.data.derivatives.size(), joined(vars, ", "),
        inc.symmetric_configuration ? "" : " (asymmetric)", summary.seconds);
    json parts = json::object();
    for (const auto& p : summary.parts) {
      parts[p.name] = {
          {"points", p.points}, {"parameters", p.parameters}, {"rms", p.rms}, {"range", p.range}};
      if (!p.note.empty()) parts[p.name]["note"] = p.note;
      std::cout << fmt::format("  {:<10} {:>6} points  RMS {:.4g} (increment: {}){}\n", p.name,
                               p.points, p.rms, relative_error_text(p),
                               p.note.empty() ? "" : "; " + p.note);
    }
    incs[c.name] = {{"stores", c.stores},
                    {"variables", vars},
                    {"symmetric_configuration", inc.symmetric_configuration},
                    {"parts", parts}};
    clean.mutable_store_increments().push_back(std::move(inc));
  }
  if (clean.store_increments().empty()) {
    std::cout << "warning   --store-increments: the database has no configuration with stores\n";
  }
  fit["store_increments"] = incs;
}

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
  ModelSpec spec = automatic_spec(d.data, knots, !o.asymmetric);
  spec.family = *model_family_from_string(o.family);
  const FitOptions opt = fit_options(o.smoothing, o.loss, o.robust_scale, o.kernel);
  FitSummary summary;
  const OutOfBox oob = o.out_of_box == "error" ? OutOfBox::error : OutOfBox::clamp_warn_once;
  ModelSource src{"database", d.description, file_sha256(o.sel.db), stored,
                  d.data.derivatives.size()};
  const std::string name = o.name.empty() ? "surrogate of " + d.description : o.name;
  std::optional<SurrogateAeroModel> bs;
  std::optional<GaussianProcessAeroModel> gp;
  json fit = {{"family", std::string(to_string(spec.family))},
              {"symmetric_configuration", !o.asymmetric},
              {"mirror_images_added", d.data.points.size() - stored}};
  if (spec.family == ModelFamily::gaussian_process) {
    GaussianProcessModel model = fit_gaussian_process(spec, d.data, opt.gp, &summary);
    model.out_of_box = oob;
    gp.emplace(std::move(model), d.reference, name, src);
    fit["kernel"] = std::string(to_string(opt.gp.kernel));
    fit["noise_floor"] = opt.gp.noise_floor;
  } else {
    SurrogateModel model = fit_model(spec, d.data, opt, &summary);
    model.out_of_box = oob;
    bs.emplace(std::move(model), d.reference, name, src);
    fit["smoothing"] = opt.smoothing;
    fit["loss"] = o.loss;
    fit["robust_scale"] = opt.robust_scale;
  }
  fit["seconds"] = summary.seconds;
  warn_if_asymmetric(summary.mirror, !o.asymmetric);
  for (const auto& p : summary.parts) {
    fit["parts"][p.name] = {{"points", p.points},   {"parameters", p.parameters},
                            {"rms", p.rms},         {"range", p.range},
                            {"seconds", p.seconds}, {"iterations", p.iterations}};
    if (!p.note.empty()) fit["parts"][p.name]["note"] = p.note;
  }
  std::cout << fmt::format("fitted    {} static points ({} stored), {} derivatives, {:.2f} s\n",
                           d.data.points.size(), stored, d.data.derivatives.size(),
                           summary.seconds);
  for (const auto& p : summary.parts) {
    std::cout << fmt::format("  {:<10} {:>6} points {:>6} parameters  RMS {:.4g} ({}){}\n", p.name,
                             p.points, p.parameters, p.rms, relative_error_text(p),
                             p.note.empty() ? "" : "; " + p.note);
  }
  for (int c = 0; c < kCoefficientCount; ++c) {
    const bool has_term = std::any_of(spec.terms.begin(), spec.terms.end(),
                                      [c](const TermSpec& t) { return t.coefficient == c; });
    if (has_term) continue;
    const std::string why =
        "0 by symmetry: odd in beta, and every point is at beta 0 without aileron or rudder";
    std::cout << fmt::format("  {:<10} {}\n", coefficient_name(c), why);
    fit["parts"][std::string(coefficient_name(c))] = {
        {"points", 0}, {"parameters", 0}, {"note", why}};
  }
  if (o.folds > 1) {
    const ErrorStats cv = cross_validate(spec, d.data, opt, o.folds);
    fit["cross_validation"] = {{"folds", o.folds}, {"errors", errors_json(cv)}};
    print_errors(fmt::format("{}-fold cross-validation", o.folds), cv);
  }
  if (o.store_increments) {
    if (gp) {
      throw std::invalid_argument(
          "--store-increments: store increments are B-splines over a B-spline clean model "
          "(not built for --family gaussian_process)");
    }
    fit_store_increments(o, database, *bs, opt, fit);
  }
  if (gp) {
    write_model_file(o.out, *gp, fit);
  } else {
    write_model_file(o.out, *bs, fit);
  }
  std::cout << "wrote     " << o.out << '\n';
}

struct EvalCommand {
  std::string model;
  double alpha_deg = 0, beta_deg = 0, mach = 0, p_hat = 0, q_hat = 0, r_hat = 0;
  double elevator_deg = 0, aileron_deg = 0, rudder_deg = 0;
  bool jacobian = false, as_json = false;
  std::vector<std::string> stores;  // a loadout: "station=store"
};

void run_eval(const EvalCommand& o) {
  std::shared_ptr<const AeroModel> model = read_aero_model_file(o.model);
  std::shared_ptr<const LoadoutAeroModel> loadout;
  if (!o.stores.empty()) {
    auto clean = std::dynamic_pointer_cast<const SurrogateAeroModel>(model);
    if (!clean) {
      throw InputError({o.model, std::nullopt, std::nullopt, "family"},
                       "--store needs a B-spline model with store increments");
    }
    std::vector<std::string> keys;
    for (const std::string& st : o.stores) {
      const auto eq = st.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == st.size()) {
        throw std::invalid_argument(fmt::format("--store '{}': expected STATION=STORE", st));
      }
      // "4=tank@0.5": a fuel fraction is not part of the match.
      keys.push_back(store_key(st.substr(0, eq), st.substr(eq + 1, st.find('@') - eq - 1)));
    }
    loadout = std::make_shared<const LoadoutAeroModel>(clean, keys);
    model = loadout;
  }
  const AeroModel& m = *model;
  const auto* gp = dynamic_cast<const GaussianProcessAeroModel*>(model.get());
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
  if (loadout) {
    const IncrementSelection& sel = loadout->selection();
    j["increment"] = {{"basis", std::string(to_string(sel.basis))},
                      {"estimated", sel.estimated()},
                      {"description", loadout->increment().describe()},
                      {"missing", sel.missing}};
  }
  std::array<double, kCoefficientCount> sd{};
  if (gp != nullptr) {
    const auto var = gp->model().variance(in);
    for (int k = 0; k < 6; ++k) {
      sd[static_cast<std::size_t>(k)] = std::sqrt(var[static_cast<std::size_t>(k)]);
      j["std_dev"][std::string(coefficient_name(k))] = sd[static_cast<std::size_t>(k)];
    }
  }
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
  if (loadout) {
    std::cout << "loadout   " << loadout->increment().describe()
              << (loadout->selection().estimated()
                      ? "  [ESTIMATED: superposition of single-store increments, no interference]"
                      : "")
              << '\n';
  }
  for (int k = 0; k < 6; ++k) {
    std::cout << fmt::format("{:<3} {:.10g}", coefficient_name(k), v[k]);
    if (gp != nullptr) std::cout << fmt::format("  (sd {:.4g})", sd[static_cast<std::size_t>(k)]);
    std::cout << '\n';
  }
  if (o.jacobian) {
    std::cout << "Jacobian (per rad of angles and deflections, per unit of Mach and rates):\n"
              << j["jacobian"].dump(1) << '\n';
  }
}

struct ReportCommand {
  std::string model, out;
  Selection sel;
  int folds = 5;
  bool asymmetric = false, no_plots = false;
  double smoothing = 1e-4, robust_scale = 0.02;
  std::string loss = "huber";
};

// One CSV row per stored data point (not the mirror images) of a configuration: inputs, data and
// model, for scripts/plots/surrogate_report.py.
void append_points_csv(std::string& csv, const std::string& configuration, const AeroModel& m,
                       const std::vector<StaticPoint>& points) {
  for (const StaticPoint& p : points) {
    const AeroCoefficients c = m.evaluate(p.input);
    const double model[6] = {c.CX, c.CY, c.CZ, c.Cl, c.Cm, c.Cn};
    csv += fmt::format("\"{}\",{:.17g},{:.17g},{:.17g}", configuration,
                       p.input.alpha_rad / units::deg, p.input.beta_rad / units::deg, p.input.mach);
    for (std::size_t k = 0; k < 6; ++k) {
      if (std::isnan(p.value[k])) {
        csv += ",,";
      } else {
        csv += fmt::format(",{:.17g},{:.17g}", p.value[k], model[k]);
      }
    }
    csv += '\n';
  }
}

// The PNG plots beside the report (Debian's python3-matplotlib; VFT_PYTHON overrides the
// interpreter): their file names, relative to the report's folder, or empty when they failed.
json write_report_plots(const std::filesystem::path& report, const std::string& csv) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(report).parent_path();
  const std::string stem = report.stem().string();
  const fs::path points = dir / (stem + "_points.csv");
  {
    std::ofstream f(points);
    f << "configuration,alpha_deg,beta_deg,mach";
    for (int k = 0; k < 6; ++k)
      f << ',' << coefficient_name(k) << "_data," << coefficient_name(k) << "_model";
    f << '\n' << csv;
    if (!f) throw std::runtime_error("cannot write " + points.string());
  }
  const char* env_python = std::getenv("VFT_PYTHON");  // NOLINT(concurrency-mt-unsafe)
  const std::string python = env_python && *env_python ? env_python : "/usr/bin/python3";
  const std::string cmd = fmt::format(
      "{} {} {} {} 2>&1", campaigns::shell_quote(python),
      campaigns::shell_quote(std::string(VFT_SOURCE_DIR) + "/scripts/plots/surrogate_report.py"),
      campaigns::shell_quote(points.string()), campaigns::shell_quote((dir / stem).string()));
  json plots = {{"points_csv", points.filename().string()}};
  if (std::system(cmd.c_str()) != 0) {  // NOLINT(concurrency-mt-unsafe)
    std::cerr << "vft surrogate report: warning: the PNG plots failed (" << python
              << " with matplotlib is needed); the JSON report is written\n";
    plots["error"] = "the plotting script failed";
    return plots;
  }
  plots["data_vs_model"] = stem + "_data_vs_model.png";
  plots["residuals"] = stem + "_residuals.png";
  return plots;
}

void run_report(const ReportCommand& o) {
  const std::shared_ptr<const AeroModel> model = read_aero_model_file(o.model);
  const AeroModel& m = *model;
  db::Database database(o.sel.db, false);
  DatabaseData d = dataset_from_database(database, filter_of(o.sel));
  const std::vector<StaticPoint> stored = d.data.points;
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
  std::string csv;
  append_points_csv(csv, o.sel.configuration.empty() ? "selection" : o.sel.configuration, m,
                    stored);
  if (o.folds > 1) {
    const ErrorStats cv = cross_validate(spec_of_model(m, !o.asymmetric), d.data,
                                         fit_options(o.smoothing, o.loss, o.robust_scale), o.folds);
    report["cross_validation"] = {{"folds", o.folds}, {"errors", errors_json(cv)}};
    print_errors(fmt::format("{}-fold cross-validation (the model's structure refitted)", o.folds),
                 cv);
  }
  // Each store increment against its own configuration's data (the clean model plus it).
  if (auto clean = std::dynamic_pointer_cast<const SurrogateAeroModel>(model);
      clean && !clean->store_increments().empty()) {
    json incs = json::array();
    for (const StoreIncrementModel& inc : clean->store_increments()) {
      json ji = {{"configuration", inc.configuration}, {"stores", inc.stores}};
      Selection sel = o.sel;
      sel.configuration = inc.configuration;
      sel.loadout.clear();
      try {
        const DatabaseData cd = dataset_from_database(database, filter_of(sel));
        const LoadoutAeroModel lm(clean, inc.stores);
        const ErrorStats e = measure_errors(lm, cd.data.points);
        ji["basis"] = std::string(to_string(lm.selection().basis));
        ji["errors_on_configuration"] = errors_json(e);
        print_errors(fmt::format("clean model + increment of {} ({}) on its data",
                                 inc.configuration, joined(inc.stores, ", ")),
                     e);
        append_points_csv(csv, inc.configuration, lm, cd.data.points);
      } catch (const InputError&) {
        ji["note"] = "no current ok static results of this configuration in the selection";
      }
      incs.push_back(ji);
    }
    report["store_increments"] = incs;
  }
  if (!o.no_plots) report["plots"] = write_report_plots(o.out, csv);
  std::ofstream(o.out) << report.dump(1) << '\n';
  std::cout << "wrote     " << o.out << '\n';
  if (report.contains("plots") && report["plots"].contains("data_vs_model")) {
    std::cout << "plots     " << report["plots"]["data_vs_model"].get<std::string>() << ", "
              << report["plots"]["residuals"].get<std::string>() << '\n';
  }
}

struct ExportCommand {
  std::string model, out, format = "daveml";
  int refine = 4;
  std::size_t check_points = 20;
};

void run_export(const ExportCommand& o) {
  if (model_file_family(o.model) != ModelFamily::bspline) {
    throw InputError({o.model, std::nullopt, std::nullopt, "family"},
                     "export writes the tables of B-spline models; this is a gaussian_process "
                     "model (fit a B-spline model to export)");
  }
  const SurrogateAeroModel m = read_model_file(o.model);
  if (o.format == "jsbsim") {
    write_jsbsim(o.out, m, {o.refine});
  } else {
    write_daveml(o.out, m, {o.refine, o.check_points, 1e-9});
  }
  std::cout << "wrote     " << o.out << '\n';
}

struct SuggestCommand {
  std::string model, out, method = "auto";
  Selection sel;
  std::string alpha = "", beta = "0", mach = "";
  std::size_t count = 8;
  int grid = 9, folds = 5;
  bool asymmetric = false;
  // The campaign file's other tables.
  std::string campaign_name, aircraft, campaign_db, mesh_file, mesh_level = "coarse",
                                                               mesh_axes = "x_aft_z_up", work_dir;
  double mesh_scale = 1, altitude_m = 0, extrude = 0;
  std::vector<std::string> markers;
};

std::pair<double, double> range_option(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  try {
    std::size_t used = 0;
    if (colon == std::string::npos) {
      const double v = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument(what);
      return {v, v};
    }
    const double lo = std::stod(text.substr(0, colon), &used);
    if (used != colon) throw std::invalid_argument(what);
    const std::string hi_text = text.substr(colon + 1);
    const double hi = std::stod(hi_text, &used);
    if (used != hi_text.size()) throw std::invalid_argument(what);
    return {lo, hi};
  } catch (const std::logic_error&) {
    throw std::invalid_argument(fmt::format("{} '{}': expected MIN:MAX or one number", what, text));
  }
}

void run_suggest(const SuggestCommand& o) {
  const std::shared_ptr<const AeroModel> model = read_aero_model_file(o.model);
  const auto* gp = dynamic_cast<const GaussianProcessAeroModel*>(model.get());
  db::Database database(o.sel.db, false);
  DatabaseData d = dataset_from_database(database, filter_of(o.sel));
  if (!o.asymmetric) add_mirror_images(d.data);
  Envelope env;
  const auto a = range_option(o.alpha, "--alpha-deg");
  const auto b = range_option(o.beta, "--beta-deg");
  env.alpha = {a.first * units::deg, a.second * units::deg};
  env.beta = {b.first * units::deg, b.second * units::deg};
  env.mach = range_option(o.mach, "--mach");
  SuggestOptions so;
  so.count = o.count;
  so.grid = o.grid;
  so.folds = o.folds;
  const std::string method = o.method == "auto" ? (gp != nullptr ? "variance" : "cv") : o.method;
  so.method = method == "variance" ? SuggestMethod::gp_variance : SuggestMethod::cross_validation;
  const ModelSpec spec = spec_of_model(*model, !o.asymmetric);
  const auto cases =
      suggest_cases(spec, d.data, FitOptions{}, env, so, gp != nullptr ? &gp->model() : nullptr);

  CampaignTemplate t;
  t.name = o.campaign_name.empty() ? "surrogate suggestions" : o.campaign_name;
  t.aircraft = std::filesystem::absolute(o.aircraft);
  t.database = std::filesystem::absolute(o.campaign_db.empty() ? o.sel.db : o.campaign_db);
  t.mesh_file = std::filesystem::absolute(o.mesh_file);
  if (!o.work_dir.empty()) t.work_dir = std::filesystem::absolute(o.work_dir);
  t.mesh_level = o.mesh_level;
  t.mesh_axes = o.mesh_axes;
  t.mesh_scale = o.mesh_scale;
  if (o.extrude > 0) t.extrude_2d_thickness = o.extrude;
  for (const std::string& mk : o.markers) {
    const auto eq = mk.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == mk.size()) {
      throw std::invalid_argument(fmt::format("--marker '{}': expected NAME=KIND", mk));
    }
    t.markers.push_back({mk.substr(0, eq), mk.substr(eq + 1)});
  }
  if (o.sel.configuration.empty()) {
    throw std::invalid_argument("suggest: --configuration names the campaign's configuration");
  }
  t.configuration = o.sel.configuration;
  t.loadout = o.sel.loadout.empty() ? "clean" : o.sel.loadout;
  t.altitude_m = o.altitude_m;
  const std::string header = fmt::format(
      "Written by vft surrogate suggest: the {} next cases of {}\n(method {}, envelope alpha "
      "{:g}..{:g} deg, beta {:g}..{:g} deg, Mach {:g}..{:g}, grid {} per axis; data: {} static "
      "points of {}).",
      cases.size(), o.model, method == "variance" ? "GP variance" : "cross-validation error",
      a.first, a.second, b.first, b.second, env.mach.first, env.mach.second, o.grid,
      d.data.points.size(), d.description);
  const std::filesystem::path out = std::filesystem::absolute(o.out);
  const std::string text = suggestion_campaign_text(t, cases, header, out.parent_path());
  std::ofstream f(out);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + out.string());
  std::cout << fmt::format("suggested {} cases ({}):\n", cases.size(),
                           method == "variance" ? "GP variance" : "cross-validation error");
  for (const SuggestedCase& c : cases) {
    std::cout << fmt::format("  alpha {:8.3f} deg  beta {:7.3f} deg  Mach {:.3f}  score {:.4g}\n",
                             c.alpha_rad / units::deg, c.beta_rad / units::deg, c.mach, c.score);
  }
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
  f->add_flag("--store-increments", fit->store_increments,
              "also fit every store configuration of the aircraft as an increment over this "
              "(clean) configuration");
  f->add_option("--family", fit->family, "bspline or gaussian_process (gp)")
      ->check(CLI::IsMember({"bspline", "gaussian_process", "gp"}))
      ->capture_default_str();
  f->add_option("--kernel", fit->kernel, "Gaussian-process kernel: matern52 or squared_exponential")
      ->check(CLI::IsMember({"matern52", "squared_exponential"}))
      ->capture_default_str();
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
  e->add_option("--store", ev->stores,
                "a loadout's store STATION=STORE (repeatable or comma-separated): the clean model "
                "plus its store increments (superposition when never fitted as a whole)")
      ->delimiter(',');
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
  r->add_flag("--no-plots", rep->no_plots, "skip the PNG plots (data vs model, residuals)");
  r->callback([rep] { run_report(*rep); });

  auto ex = std::make_shared<ExportCommand>();
  CLI::App* x = sur->add_subcommand(
      "export", "Export a model (DAVE-ML gridded tables, JSBSim <aerodynamics> section)");
  x->add_option("model", ex->model, "model file")->required();
  x->add_option("--format", ex->format, "daveml or jsbsim")
      ->check(CLI::IsMember({"daveml", "jsbsim"}))
      ->capture_default_str();
  x->add_option("-o,--out", ex->out, "output file")->required();
  x->add_option("--refine", ex->refine, "table nodes per knot interval")->capture_default_str();
  x->add_option("--check-points", ex->check_points, "checkData staticShots")->capture_default_str();
  x->callback([ex] { run_export(*ex); });

  auto sg = std::make_shared<SuggestCommand>();
  CLI::App* g = sur->add_subcommand(
      "suggest", "Campaign of the next cases where the CV error or the GP variance is largest");
  g->add_option("model", sg->model, "model file (its structure is refitted; a GP's variance)")
      ->required();
  add_selection(g, sg->sel);
  g->add_option("-o,--out", sg->out, "campaign file to write (TOML)")->required();
  g->add_option("-n,--count", sg->count, "cases to suggest")->capture_default_str();
  g->add_option("--alpha-deg", sg->alpha, "envelope: MIN:MAX deg")->required();
  g->add_option("--beta-deg", sg->beta, "envelope: MIN:MAX deg")->capture_default_str();
  g->add_option("--mach", sg->mach, "envelope: MIN:MAX")->required();
  g->add_option("--method", sg->method,
                "variance (GP), cv (cross-validation error) or auto (variance for a GP model)")
      ->check(CLI::IsMember({"auto", "variance", "cv"}))
      ->capture_default_str();
  g->add_option("--grid", sg->grid, "candidate values per envelope axis")->capture_default_str();
  g->add_option("--folds", sg->folds, "cross-validation folds (cv)")->capture_default_str();
  g->add_flag("--asymmetric", sg->asymmetric, "no symmetry in beta");
  g->add_option("--campaign-name", sg->campaign_name, "the campaign's name");
  g->add_option("--aircraft-file", sg->aircraft, "the campaign's aircraft file")->required();
  g->add_option("--campaign-db", sg->campaign_db, "the campaign's database (default: --db)");
  g->add_option("--work-dir", sg->work_dir, "the campaign's work directory");
  g->add_option("--mesh-file", sg->mesh_file, "the campaign's mesh")->required();
  g->add_option("--mesh-level", sg->mesh_level, "coarse, medium or fine")->capture_default_str();
  g->add_option("--mesh-axes", sg->mesh_axes, "body, x_aft_z_up, x_aft_y_up")
      ->capture_default_str();
  g->add_option("--mesh-scale", sg->mesh_scale, "mesh units to metres")->capture_default_str();
  g->add_option("--extrude-2d-thickness", sg->extrude, "run a 2-D mesh as an extrusion");
  g->add_option("--marker", sg->markers, "NAME=KIND boundary marker (repeatable)");
  g->add_option("--altitude-m", sg->altitude_m, "altitude of the cases")->capture_default_str();
  g->callback([sg] { run_suggest(*sg); });
}

}  // namespace vft::cli
