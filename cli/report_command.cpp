// vft report: the HTML report of the whole pipeline (docs/user-guide.md, "vft report").
//
// This command gathers the numbers: static sweeps, dynamic derivatives and forced-oscillation
// loops (the HDF5 time histories) from the database, the surrogate's predictions at every stored
// static point, and the paths of the screening output. It writes them as one JSON file,
// OUT/data/report_data.json, and runs scripts/plots/vft_report.py (Debian's python3-matplotlib),
// which draws the plots and writes OUT/index.html. Any input may be left out: the report of a
// partial pipeline is still useful, and each section says what it is missing. An input that is
// given but cannot be read is an error naming it.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "campaigns/shell_quote.hpp"
#include "cli/commands.hpp"
#include "core/aero_coefficients.hpp"
#include "core/aero_model.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "db/database.hpp"
#include "db/hdf5_store.hpp"
#include "db/query.hpp"
#include "surrogate/model_file.hpp"

namespace vft::cli {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

struct ReportCommandOptions {
  std::string db, surrogate, surrogate_report, screening, coupled, out = "report";
};

// The quantities of a forced-oscillation history the loops need (sweeps/forced_oscillation.cpp
// writes them under /history, the angle in rad).
const char* const kReportLoopColumns[] = {"time", "angle", "CL", "CD", "Cm", "Cl", "Cn"};

json report_coefficients_json(const db::Coefficients& c) {
  json j = json::object();
  for (const auto& name : db::coefficient_names()) j[name] = db::coefficient(c, name);
  return j;
}

json report_row_json(const db::ResultRow& r) {
  json j = {{"case_key", r.case_key},
            {"aircraft", r.aircraft},
            {"configuration", r.configuration},
            {"loadout", r.loadout},
            {"kind", std::string(db::to_string(r.kind))},
            {"mach", r.mach},
            {"alpha_deg", r.alpha_deg},
            {"beta_deg", r.beta_deg},
            {"run_id", r.run_id},
            {"ok", r.status == db::RunStatus::ok},
            {"failure_reason", r.failure_reason},
            {"deflections_deg", r.deflections_deg}};
  if (r.coefficients) j["coefficients"] = report_coefficients_json(*r.coefficients);
  return j;
}

// The time-history file of a run (relative to the database's folder) and its case's motion.
struct OscillationFiles {
  std::string file;
  std::string motion_json;
};

OscillationFiles oscillation_files(db::Database& database, std::int64_t run_id) {
  OscillationFiles f;
  auto files = database.connection().prepare(
      "SELECT file FROM hdf5_datasets WHERE run_id = ? AND role = 'time_history' LIMIT 1");
  files.bind(1, run_id);
  if (files.step()) f.file = files.column_text(0);
  auto motion = database.connection().prepare(
      "SELECT c.motion_json FROM runs r JOIN cases c ON c.id = r.case_id WHERE r.id = ?");
  motion.bind(1, run_id);
  if (motion.step() && !motion.is_null(0)) f.motion_json = motion.column_text(0);
  return f;
}

json database_section(const std::string& db_path) {
  db::Database database(db_path, false);
  json section = {{"path", db_path}, {"static", json::array()}, {"oscillations", json::array()}};
  db::QueryFilter all;
  all.kind = db::CaseKind::static_case;
  for (const auto& r : db::query_results(database, all))
    section["static"].push_back(report_row_json(r));

  db::QueryFilter osc;
  osc.kind = db::CaseKind::forced_oscillation;
  const auto derivatives = db::query_derivatives(database, osc);
  for (const auto& r : db::query_results(database, osc)) {
    json o = report_row_json(r);
    o["derivatives"] = json::array();
    for (const auto& d : derivatives) {
      if (d.result.run_id != r.run_id) continue;
      json dj = {{"name", d.derivative.name}, {"value", d.derivative.value}};
      if (d.derivative.reduced_frequency) dj["reduced_frequency"] = *d.derivative.reduced_frequency;
      if (d.derivative.amplitude_deg) dj["amplitude_deg"] = *d.derivative.amplitude_deg;
      o["derivatives"].push_back(std::move(dj));
    }
    const OscillationFiles files = oscillation_files(database, r.run_id);
    if (!files.motion_json.empty()) o["motion"] = json::parse(files.motion_json, nullptr, false);
    if (files.file.empty()) {
      o["history_missing"] = "no time-history dataset stored for this run";
    } else {
      const fs::path h5 = database.folder() / files.file;
      o["history_file"] = h5.string();
      try {
        for (const char* column : kReportLoopColumns) {
          o["history"][column] = db::read_hdf5_column(h5, std::string("/history/") + column).values;
        }
      } catch (const std::exception& e) {
        // A loop that cannot be drawn is a note in its section, not the end of the report.
        o.erase("history");
        o["history_missing"] = e.what();
      }
    }
    section["oscillations"].push_back(std::move(o));
  }
  db::QueryFilter coupled;
  coupled.kind = db::CaseKind::coupled;
  section["coupled"] = json::array();
  for (const auto& r : db::query_results(database, coupled)) {
    section["coupled"].push_back(report_row_json(r));
  }
  return section;
}

ControlDeflections report_controls_of(const std::map<std::string, double>& deflections_deg) {
  ControlDeflections c;
  const auto get = [&](const char* name) {
    const auto it = deflections_deg.find(name);
    return it == deflections_deg.end() ? 0.0 : it->second * units::deg;
  };
  c.elevator_rad = get("elevator");
  c.aileron_rad = get("aileron");
  c.rudder_rad = get("rudder");
  c.leading_edge_flap_rad = get("leading_edge_flap");
  c.trailing_edge_flap_rad = get("trailing_edge_flap");
  c.speedbrake_rad = get("speedbrake");
  return c;
}

// The model file's own fit summary (parts, cross-validation) and, with the database, the model
// against every stored static point (body axes, as the model gives them).
json surrogate_section(const std::string& model_path, const json* database) {
  json section = {{"path", model_path}};
  {
    std::ifstream in(model_path);
    const json file = json::parse(in, nullptr, false);
    if (!file.is_discarded() && file.contains("fit")) section["fit"] = file["fit"];
  }
  const std::shared_ptr<const AeroModel> model = surrogate::read_aero_model_file(model_path);
  if (database == nullptr) return section;
  section["points"] = json::array();
  for (const auto& row : (*database)["static"]) {
    if (!row.value("ok", false) || !row.contains("coefficients")) continue;
    AeroInput in;
    in.alpha_rad = row["alpha_deg"].get<double>() * units::deg;
    in.beta_rad = row["beta_deg"].get<double>() * units::deg;
    in.mach = row["mach"].get<double>();
    in.controls = report_controls_of(row["deflections_deg"].get<std::map<std::string, double>>());
    const AeroCoefficients c = model->evaluate(in);
    section["points"].push_back(
        {{"configuration", row["configuration"]},
         {"mach", row["mach"]},
         {"alpha_deg", row["alpha_deg"]},
         {"beta_deg", row["beta_deg"]},
         {"cfd", row["coefficients"]},
         {"model",
          {{"CX", c.CX}, {"CY", c.CY}, {"CZ", c.CZ}, {"Cl", c.Cl}, {"Cm", c.Cm}, {"Cn", c.Cn}}}});
  }
  return section;
}

[[noreturn]] void report_missing_input(const std::string& path, const std::string& option,
                                       const std::string& what) {
  throw InputError({path, {}, {}, option}, fmt::format("{} not found ({})", what, option));
}

void run_report_command(const ReportCommandOptions& o) {
  if (o.db.empty() && o.surrogate.empty() && o.screening.empty()) {
    throw std::invalid_argument(
        "vft report: nothing to report; give at least one of --db, --surrogate, --screening");
  }
  // Everything given must exist: a typo should stop the report, not leave a section empty.
  if (!o.db.empty() && !fs::is_regular_file(o.db)) report_missing_input(o.db, "--db", "database");
  if (!o.surrogate.empty() && !fs::is_regular_file(o.surrogate)) {
    report_missing_input(o.surrogate, "--surrogate", "surrogate model file");
  }
  if (!o.surrogate_report.empty() && !fs::is_regular_file(o.surrogate_report)) {
    report_missing_input(o.surrogate_report, "--surrogate-report", "surrogate report (JSON)");
  }
  if (!o.coupled.empty() && !fs::is_regular_file(fs::path(o.coupled) / "compare.json")) {
    report_missing_input((fs::path(o.coupled) / "compare.json").string(), "--coupled",
                         "compare.json of `vft compare RUN --spec FILE -o DIR`");
  }
  if (!o.screening.empty()) {
    if (!fs::is_directory(o.screening)) report_missing_input(o.screening, "--screening", "folder");
    if (!fs::is_regular_file(fs::path(o.screening) / "screening.json")) {
      report_missing_input((fs::path(o.screening) / "screening.json").string(), "--screening",
                           "screening.json of `vft screen -o DIR`");
    }
  }

  const fs::path out = o.out;
  fs::create_directories(out / "data");
  json data = {{"format", "vft-report-data"}, {"version", 1}};
  if (!o.db.empty()) {
    std::cout << "report: reading the database " << o.db << '\n';
    data["database"] = database_section(o.db);
    std::cout << fmt::format("report: {} static results, {} forced oscillations, {} coupled runs\n",
                             data["database"]["static"].size(),
                             data["database"]["oscillations"].size(),
                             data["database"]["coupled"].size());
  }
  if (!o.surrogate.empty()) {
    std::cout << "report: evaluating the surrogate " << o.surrogate << '\n';
    data["surrogate"] =
        surrogate_section(o.surrogate, data.contains("database") ? &data["database"] : nullptr);
  }
  if (!o.surrogate_report.empty()) {
    std::ifstream in(o.surrogate_report);
    json r = json::parse(in, nullptr, false);
    if (r.is_discarded()) {
      throw InputError({o.surrogate_report, {}, {}, "--surrogate-report"},
                       "expected the JSON of `vft surrogate report`");
    }
    data["surrogate_report"] = {{"path", fs::absolute(o.surrogate_report).string()},
                                {"content", std::move(r)}};
  }
  if (!o.screening.empty()) data["screening"] = {{"path", fs::absolute(o.screening).string()}};
  if (!o.coupled.empty()) data["coupled"] = {{"path", fs::absolute(o.coupled).string()}};

  const fs::path data_file = out / "data" / "report_data.json";
  std::ofstream(data_file) << data.dump(1) << '\n';

  // Debian's python3 has python3-matplotlib (scripts/install-deps); VFT_PYTHON overrides it.
  const char* env_python = std::getenv("VFT_PYTHON");  // NOLINT(concurrency-mt-unsafe)
  const std::string python = env_python && *env_python ? env_python : "/usr/bin/python3";
  const std::string cmd = fmt::format(
      "{} {} {} {}", campaigns::shell_quote(python),
      campaigns::shell_quote(std::string(VFT_SOURCE_DIR) + "/scripts/plots/vft_report.py"),
      campaigns::shell_quote(data_file.string()), campaigns::shell_quote(out.string()));
  std::cout << "report: plotting (" << python << ", matplotlib)\n" << std::flush;
  if (std::system(cmd.c_str()) != 0) {  // NOLINT(concurrency-mt-unsafe)
    throw std::runtime_error("vft report: the plotting script failed (command: " + cmd + ")");
  }
  std::cout << "wrote     " << (out / "index.html").string() << '\n';
}

}  // namespace

void register_report_command(CLI::App& app) {
  auto opt = std::make_shared<ReportCommandOptions>();
  CLI::App* r = app.add_subcommand(
      "report",
      "HTML report of the pipeline: sweeps, dynamic derivatives and loops from the database, "
      "surrogate errors, the screening risk table with strip charts");
  r->add_option("--db", opt->db, "aero database (SQLite file of vft db / vft campaign run)");
  r->add_option("--surrogate", opt->surrogate, "surrogate model file (vft surrogate fit)");
  r->add_option("--surrogate-report", opt->surrogate_report,
                "JSON of vft surrogate report (cross-validation errors)");
  r->add_option("--screening", opt->screening, "output folder of vft screen -o DIR");
  r->add_option("--coupled", opt->coupled,
                "output folder of vft compare (compare.json, compare.png): coupled vs fast");
  r->add_option("-o,--out", opt->out, "output folder (index.html, PNG plots)")
      ->capture_default_str();
  r->callback([opt] { run_report_command(*opt); });
}

}  // namespace vft::cli
