// `vft db ...`: the aero database from the command line (docs/database.md).
//   init      create a database (schema at the latest version)
//   ingest    merge result shards (files or folders searched for *.shard.json)
//   query     filtered results as a table, CSV or JSON (with --reference: the reference data)
//   export    a gridded set as CSV or DAVE-ML with checkData
//   check     integrity of the database and of its HDF5 files; exit status 3 on problems
//   import    reference data (CSV) as a source with provenance
#include <fmt/format.h>

#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "db/check.hpp"
#include "db/database.hpp"
#include "db/export.hpp"
#include "db/ingest.hpp"
#include "db/query.hpp"
#include "db/reference_data.hpp"

namespace vft::cli {

namespace {

using namespace vft::db;

struct FilterOptions {
  std::string aircraft, configuration, loadout, kind, mach, alpha, beta, status;
  std::vector<std::string> deflections;
  std::string component = "total";
  bool all_runs = false;
};

void add_filter_options(CLI::App* cmd, FilterOptions& f) {
  cmd->add_option("--aircraft", f.aircraft, "aircraft name");
  cmd->add_option("--configuration", f.configuration, "configuration name");
  cmd->add_option("--loadout", f.loadout, "loadout name");
  cmd->add_option("--kind", f.kind, "static, forced_oscillation, prescribed_maneuver, coupled");
  cmd->add_option("--mach", f.mach, "Mach number: a value or MIN:MAX");
  cmd->add_option("--alpha", f.alpha, "angle of attack, deg: a value or MIN:MAX");
  cmd->add_option("--beta", f.beta, "sideslip, deg: a value or MIN:MAX");
  cmd->add_option("--deflection", f.deflections, "SURFACE=DEG or SURFACE=MIN:MAX (repeatable)");
  cmd->add_option("--status", f.status, "ok or failed");
  cmd->add_option("--component", f.component, "result component (default total)");
  cmd->add_flag("--all-runs", f.all_runs, "every run, not only the current run of each case");
}

QueryFilter to_filter(const FilterOptions& o) {
  QueryFilter f;
  if (!o.aircraft.empty()) f.aircraft = o.aircraft;
  if (!o.configuration.empty()) f.configuration = o.configuration;
  if (!o.loadout.empty()) f.loadout = o.loadout;
  if (!o.kind.empty()) {
    f.kind = case_kind_from_string(o.kind);
    if (!f.kind) {
      throw std::invalid_argument(fmt::format(
          "--kind: expected static, forced_oscillation, prescribed_maneuver or coupled, got "
          "\"{}\"",
          o.kind));
    }
  }
  if (!o.mach.empty()) f.mach = parse_range(o.mach, "--mach");
  if (!o.alpha.empty()) f.alpha_deg = parse_range(o.alpha, "--alpha");
  if (!o.beta.empty()) f.beta_deg = parse_range(o.beta, "--beta");
  for (const auto& d : o.deflections) {
    const auto eq = d.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument(
          fmt::format("--deflection: expected SURFACE=DEG or SURFACE=MIN:MAX, got \"{}\"", d));
    }
    f.deflections_deg[d.substr(0, eq)] = parse_range(d.substr(eq + 1), "--deflection " + d);
  }
  if (!o.status.empty()) {
    f.status = run_status_from_string(o.status);
    if (!f.status) {
      throw std::invalid_argument(
          fmt::format("--status: expected ok or failed, got \"{}\"", o.status));
    }
  }
  f.component = o.component;
  f.all_runs = o.all_runs;
  return f;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string g17(double v) { return fmt::format("{:.17g}", v); }

// A header and rows of cells as CSV (quoted where needed) or as an aligned table with a count.
void print_cells(const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& cells, const std::string& format) {
  if (format == "csv") {
    for (std::size_t i = 0; i < header.size(); ++i) std::cout << (i ? "," : "") << header[i];
    std::cout << '\n';
    for (const auto& row : cells) {
      for (std::size_t i = 0; i < row.size(); ++i) std::cout << (i ? "," : "") << csv_cell(row[i]);
      std::cout << '\n';
    }
    return;
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t i = 0; i < header.size(); ++i) width[i] = header[i].size();
  for (const auto& row : cells) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  const auto print_row = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      std::cout << (i ? "  " : "") << fmt::format("{:<{}}", row[i], width[i]);
    }
    std::cout << '\n';
  };
  print_row(header);
  for (const auto& row : cells) print_row(row);
  std::cout << fmt::format("({} rows)\n", cells.size());
}

void print_results(const std::vector<ResultRow>& rows, const std::string& format) {
  const std::vector<std::string> coefs = coefficient_names();
  if (format == "json") {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : rows) {
      nlohmann::json j = {{"case_key", r.case_key},
                          {"aircraft", r.aircraft},
                          {"configuration", r.configuration},
                          {"loadout", r.loadout},
                          {"deflections_deg", r.deflections_deg},
                          {"kind", std::string(to_string(r.kind))},
                          {"mach", r.mach},
                          {"alpha_deg", r.alpha_deg},
                          {"beta_deg", r.beta_deg},
                          {"run_id", r.run_id},
                          {"is_current", r.is_current},
                          {"status", std::string(to_string(r.status))}};
      if (!r.failure_reason.empty()) j["failure_reason"] = r.failure_reason;
      if (r.coefficients) {
        for (const auto& c : coefs) j[c] = coefficient(*r.coefficients, c);
      }
      out.push_back(j);
    }
    std::cout << out.dump(1) << '\n';
    return;
  }
  std::vector<std::string> header = {"case_key",        "aircraft", "configuration", "loadout",
                                     "deflections_deg", "kind",     "mach",          "alpha_deg",
                                     "beta_deg",        "run_id",   "current",       "status"};
  header.insert(header.end(), coefs.begin(), coefs.end());
  std::vector<std::vector<std::string>> cells;
  for (const auto& r : rows) {
    std::vector<std::string> row = {
        format == "table" ? r.case_key.substr(0, 12) : r.case_key,
        r.aircraft,
        r.configuration,
        r.loadout,
        nlohmann::json(r.deflections_deg).dump(),
        std::string(to_string(r.kind)),
        format == "table" ? fmt::format("{:.4g}", r.mach) : g17(r.mach),
        format == "table" ? fmt::format("{:.4g}", r.alpha_deg) : g17(r.alpha_deg),
        format == "table" ? fmt::format("{:.4g}", r.beta_deg) : g17(r.beta_deg),
        std::to_string(r.run_id),
        r.is_current ? "yes" : "no",
        std::string(to_string(r.status))};
    for (const auto& c : coefs) {
      if (!r.coefficients) {
        row.emplace_back();
      } else {
        const double v = coefficient(*r.coefficients, c);
        row.push_back(format == "table" ? fmt::format("{:.5f}", v) : g17(v));
      }
    }
    cells.push_back(std::move(row));
  }
  print_cells(header, cells, format);
}

// One dynamic derivative a line: the case, the derivative's name and value (per radian), and the
// reduced frequency and amplitude it was measured at.
void print_derivatives(const std::vector<DerivativeRow>& rows, const std::string& format) {
  if (format == "json") {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& d : rows) {
      const ResultRow& r = d.result;
      nlohmann::json j = {{"case_key", r.case_key},
                          {"aircraft", r.aircraft},
                          {"configuration", r.configuration},
                          {"loadout", r.loadout},
                          {"kind", std::string(to_string(r.kind))},
                          {"mach", r.mach},
                          {"alpha_deg", r.alpha_deg},
                          {"beta_deg", r.beta_deg},
                          {"run_id", r.run_id},
                          {"name", d.derivative.name},
                          {"value_per_rad", d.derivative.value}};
      if (d.derivative.reduced_frequency) {
        j["reduced_frequency"] = *d.derivative.reduced_frequency;
      }
      if (d.derivative.amplitude_deg) j["amplitude_deg"] = *d.derivative.amplitude_deg;
      out.push_back(j);
    }
    std::cout << out.dump(1) << '\n';
    return;
  }
  const bool table = format == "table";
  const auto number = [&](double v, const char* table_format) {
    return table ? fmt::format(fmt::runtime(table_format), v) : g17(v);
  };
  const auto optional = [&](const std::optional<double>& v) {
    return v ? number(*v, "{:.4g}") : std::string();
  };
  const std::vector<std::string> header = {
      "case_key", "configuration", "kind",          "mach",  "alpha_deg",    "beta_deg",
      "run_id",   "derivative",    "value_per_rad", "k_red", "amplitude_deg"};
  std::vector<std::vector<std::string>> cells;
  for (const auto& d : rows) {
    const ResultRow& r = d.result;
    cells.push_back({table ? r.case_key.substr(0, 12) : r.case_key, r.configuration,
                     std::string(to_string(r.kind)), number(r.mach, "{:.4g}"),
                     number(r.alpha_deg, "{:.4g}"), number(r.beta_deg, "{:.4g}"),
                     std::to_string(r.run_id), d.derivative.name,
                     number(d.derivative.value, "{:.6g}"), optional(d.derivative.reduced_frequency),
                     optional(d.derivative.amplitude_deg)});
  }
  print_cells(header, cells, format);
}

void print_reference(const std::vector<ReferenceRow>& rows, const std::string& format) {
  if (format == "json") {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : rows) {
      out.push_back({{"source", r.source},
                     {"kind", r.kind},
                     {"citation", r.citation},
                     {"configuration", r.configuration},
                     {"mach", r.mach},
                     {"alpha_deg", r.alpha_deg},
                     {"beta_deg", r.beta_deg},
                     {"deflections_deg", r.deflections_deg},
                     {"values", r.values}});
    }
    std::cout << out.dump(1) << '\n';
    return;
  }
  const char* sep = format == "csv" ? "," : "  ";
  std::cout << fmt::format(
      "source{0}kind{0}configuration{0}mach{0}alpha_deg{0}beta_deg{0}"
      "deflections_deg{0}coefficient{0}value\n",
      sep);
  for (const auto& r : rows) {
    for (const auto& [name, v] : r.values) {
      std::cout << fmt::format("{1}{0}{2}{0}{3}{0}{4}{0}{5}{0}{6}{0}{7}{0}{8}{0}{9}\n", sep,
                               csv_cell(r.source), r.kind, csv_cell(r.configuration), g17(r.mach),
                               g17(r.alpha_deg), g17(r.beta_deg),
                               csv_cell(nlohmann::json(r.deflections_deg).dump()), name, g17(v));
    }
  }
}

void check_format(const std::string& format) {
  if (format != "table" && format != "csv" && format != "json") {
    throw std::invalid_argument(
        fmt::format("--format: expected table, csv or json, got \"{}\"", format));
  }
}

}  // namespace

void register_db_commands(CLI::App& app) {
  CLI::App* db = app.add_subcommand("db", "the aero database: ingest, query, export, check");
  db->require_subcommand(1);

  {
    auto path = std::make_shared<std::string>();
    CLI::App* cmd = db->add_subcommand("init", "create a database with the latest schema");
    cmd->add_option("--db", *path, "database file")->required();
    cmd->callback([path] {
      Database d(*path, true);
      std::cout << fmt::format("{}: schema version {}\n", *path, d.schema_version());
    });
  }
  {
    struct Opt {
      std::string db;
      std::vector<std::string> paths;
      std::size_t batch = 1000;
      bool quiet = false;
    };
    auto o = std::make_shared<Opt>();
    CLI::App* cmd = db->add_subcommand(
        "ingest", "merge result shards (folders are searched recursively for *.shard.json)");
    cmd->add_option("--db", o->db, "database file (created when missing)")->required();
    cmd->add_option("--batch-size", o->batch, "shards per transaction (default 1000)")
        ->check(CLI::Range(std::size_t{1}, std::size_t{1'000'000}));
    cmd->add_flag("--quiet", o->quiet, "no summary line");
    cmd->add_option("shards", o->paths, "shard files or folders")->required();
    cmd->callback([o] {
      std::vector<std::filesystem::path> paths(o->paths.begin(), o->paths.end());
      const auto files = find_shard_files(paths);
      Database d(o->db, true);
      const IngestReport r = ingest_files(d, files, o->batch);
      if (!o->quiet) {
        std::cout << fmt::format(
            "ingested {} shards in {} batches: {} new runs ({} results), {} already present\n",
            r.shards, r.batches, r.runs_added, r.results_added, r.runs_present);
      }
    });
  }
  {
    struct Opt {
      std::string db;
      FilterOptions filter;
      std::string format = "table";
      bool reference = false;
      bool derivatives = false;
    };
    auto o = std::make_shared<Opt>();
    CLI::App* cmd = db->add_subcommand("query", "results (or reference data) matching filters");
    cmd->add_option("--db", o->db, "database file")->required();
    add_filter_options(cmd, o->filter);
    cmd->add_option("--format", o->format, "table (default), csv or json");
    cmd->add_flag("--reference", o->reference,
                  "the imported reference data instead of the CFD results");
    cmd->add_flag("--derivatives", o->derivatives,
                  "the dynamic derivatives (forced oscillations) of the matching runs")
        ->excludes("--reference");
    cmd->callback([o] {
      check_format(o->format);
      const QueryFilter f = to_filter(o->filter);
      Database d(o->db, false);
      if (o->reference) {
        print_reference(query_reference(d, f), o->format);
      } else if (o->derivatives) {
        print_derivatives(query_derivatives(d, f), o->format);
      } else {
        print_results(query_results(d, f), o->format);
      }
    });
  }
  {
    struct Opt {
      std::string db, output, format, mach, alpha, beta, coefficients = "CL,CD,CY_wind,Cl,Cm,Cn";
      FilterOptions filter;
      std::size_t check_points = 20;
    };
    auto o = std::make_shared<Opt>();
    CLI::App* cmd = db->add_subcommand(
        "export", "a gridded set (Mach x alpha x beta) of one configuration as CSV or DAVE-ML");
    cmd->add_option("--db", o->db, "database file")->required();
    cmd->add_option("--format", o->format, "csv or daveml")->required();
    cmd->add_option("-o,--output", o->output, "output file")->required();
    cmd->add_option("--grid-mach", o->mach, "Mach breakpoints: a value, a,b,c or start:step:stop")
        ->required();
    cmd->add_option("--grid-alpha", o->alpha, "alpha breakpoints, deg")->required();
    cmd->add_option("--grid-beta", o->beta, "beta breakpoints, deg")->required();
    cmd->add_option("--coefficients", o->coefficients,
                    "comma-separated (default CL,CD,CY_wind,Cl,Cm,Cn)");
    cmd->add_option("--check-points", o->check_points, "DAVE-ML staticShots (default 20)");
    add_filter_options(cmd, o->filter);
    cmd->callback([o] {
      if (o->format != "csv" && o->format != "daveml") {
        throw std::invalid_argument(
            fmt::format("--format: expected csv or daveml, got \"{}\"", o->format));
      }
      if (!o->filter.mach.empty() || !o->filter.alpha.empty() || !o->filter.beta.empty() ||
          o->filter.all_runs || !o->filter.status.empty()) {
        throw std::invalid_argument(
            "export: the grid options (--grid-mach/--grid-alpha/--grid-beta) choose the points; "
            "--mach, --alpha, --beta, --status and --all-runs do not apply");
      }
      const ExportGrid grid{parse_grid_axis(o->mach, "--grid-mach"),
                            parse_grid_axis(o->alpha, "--grid-alpha"),
                            parse_grid_axis(o->beta, "--grid-beta")};
      std::vector<std::string> coefs;
      for (std::size_t s = 0;;) {
        const auto c = o->coefficients.find(',', s);
        coefs.push_back(o->coefficients.substr(s, c - s));
        if (c == std::string::npos) break;
        s = c + 1;
      }
      for (const auto& c : coefs) {
        try {
          coefficient(Coefficients{}, c);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(std::string("--coefficients: ") + e.what());
        }
      }
      Database d(o->db, false);
      const GriddedData data = gridded_data(d, to_filter(o->filter), grid, coefs);
      if (o->format == "csv") {
        write_gridded_csv(o->output, data);
      } else {
        write_gridded_daveml(o->output, data, o->check_points);
      }
      std::cout << fmt::format("wrote {} ({} x {} x {} points, {} coefficients)\n", o->output,
                               grid.mach.size(), grid.alpha_deg.size(), grid.beta_deg.size(),
                               coefs.size());
    });
  }
  {
    struct Opt {
      std::string db, data_dir;
      bool no_orphans = false;
    };
    auto o = std::make_shared<Opt>();
    CLI::App* cmd = db->add_subcommand(
        "check", "integrity: foreign keys, current runs, HDF5 datasets, orphan HDF5 files");
    cmd->add_option("--db", o->db, "database file")->required();
    cmd->add_option("--data-dir", o->data_dir,
                    "folder searched for orphan *.h5 files (default: the database's folder)");
    cmd->add_flag("--no-orphans", o->no_orphans, "skip the orphan-file search");
    cmd->callback([o] {
      bool ok = false;
      {
        Database d(o->db, false);
        std::optional<std::filesystem::path> data;
        if (!o->no_orphans)
          data = o->data_dir.empty() ? d.folder() : std::filesystem::path(o->data_dir);
        const CheckReport r = check_database(d, data);
        for (const auto& p : r.problems) std::cout << "problem: " << p << '\n';
        std::cout << fmt::format(
            "{}: {} cases, {} runs, {} results, {} HDF5 pointers, {} HDF5 files scanned: {}\n",
            o->db, r.cases, r.runs, r.results, r.hdf5_pointers, r.hdf5_files_scanned,
            r.ok() ? "ok" : fmt::format("{} problems", r.problems.size()));
        ok = r.ok();
      }
      if (!ok) {
        std::cout.flush();
        std::exit(3);
      }
    });
  }
  {
    struct Opt {
      std::string db, file;
      ReferenceSource source;
    };
    auto o = std::make_shared<Opt>();
    CLI::App* cmd =
        db->add_subcommand("import", "import reference data (CSV) as a source with provenance");
    cmd->add_option("--db", o->db, "database file (created when missing)")->required();
    cmd->add_option("--source", o->source.name, "unique source name")->required();
    cmd->add_option("--kind", o->source.kind, "wind_tunnel, flight_test, other_tool or cfd")
        ->required();
    cmd->add_option("--citation", o->source.citation, "report, test or tool it comes from")
        ->required();
    cmd->add_option("--configuration", o->source.configuration,
                    "configuration of rows without a configuration column");
    cmd->add_option("--notes", o->source.notes, "free text");
    cmd->add_option("file", o->file, "CSV file")->required();
    cmd->callback([o] {
      Database d(o->db, true);
      const ImportReport r = import_reference_csv(d, o->file, o->source);
      std::cout << (r.already_present
                        ? fmt::format(
                              "source {} already imported from this file: nothing changed\n",
                              o->source.name)
                        : fmt::format("imported source {}: {} points, {} values\n", o->source.name,
                                      r.points, r.values));
    });
  }
}

}  // namespace vft::cli
