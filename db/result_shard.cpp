// Result shard: JSON form, validation and atomic writing (format in docs/database.md).
#include "db/result_shard.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

#include "core/axes.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "db/json_fields.hpp"
#include "db/sha256.hpp"

namespace vft::db {

using nlohmann::json;

std::string_view to_string(CaseKind kind) {
  switch (kind) {
    case CaseKind::static_case:
      return "static";
    case CaseKind::forced_oscillation:
      return "forced_oscillation";
    case CaseKind::prescribed_maneuver:
      return "prescribed_maneuver";
    case CaseKind::coupled:
      return "coupled";
  }
  return "static";
}

std::optional<CaseKind> case_kind_from_string(std::string_view s) {
  for (const CaseKind k : {CaseKind::static_case, CaseKind::forced_oscillation,
                           CaseKind::prescribed_maneuver, CaseKind::coupled}) {
    if (to_string(k) == s) return k;
  }
  return std::nullopt;
}

std::string_view to_string(RunStatus status) { return status == RunStatus::ok ? "ok" : "failed"; }

std::optional<RunStatus> run_status_from_string(std::string_view s) {
  if (s == "ok") return RunStatus::ok;
  if (s == "failed") return RunStatus::failed;
  return std::nullopt;
}

Coefficients with_wind_axes(const AeroCoefficients& body, double alpha_deg, double beta_deg) {
  const WindForceCoefficients w = wind_from_body_forces(
      body.CX, body.CY, body.CZ, alpha_deg * units::deg, beta_deg * units::deg);
  return {body.CX, body.CY, body.CZ, body.Cl, body.Cm, body.Cn, w.CL, w.CD, w.CY};
}

namespace {

json coefficients_json(const Coefficients& c) {
  json j = json::object();
  j["CX"] = c.CX;
  j["CY"] = c.CY;
  j["CZ"] = c.CZ;
  j["Cl"] = c.Cl;
  j["Cm"] = c.Cm;
  j["Cn"] = c.Cn;
  j["CL"] = c.CL;
  j["CD"] = c.CD;
  j["CY_wind"] = c.CY_wind;
  return j;
}

// Built field by field with moves: the initializer-list form of nlohmann::json copies every
// nested value, and this function runs for every shard ingested (the case key and the run key).
json case_json_without_key(const ShardCase& c) {
  json stores = json::array();
  for (const auto& s : c.configuration.stores) {
    json e = json::object();
    e["station"] = s.station;
    e["store"] = s.store;
    e["fuel_fraction"] = s.fuel_fraction;
    stores.push_back(std::move(e));
  }
  json condition = json::object();
  condition["mach"] = c.condition.mach;
  condition["alpha_deg"] = c.condition.alpha_deg;
  condition["beta_deg"] = c.condition.beta_deg;
  if (c.condition.altitude_m) condition["altitude_m"] = *c.condition.altitude_m;
  if (c.condition.reynolds) condition["reynolds"] = *c.condition.reynolds;
  json configuration = json::object();
  configuration["aircraft"] = c.configuration.aircraft;
  configuration["name"] = c.configuration.name;
  configuration["loadout"] = c.configuration.loadout;
  configuration["stores"] = std::move(stores);
  configuration["deflections_deg"] = c.configuration.deflections_deg;
  json mesh = json::object();
  mesh["hash"] = c.mesh.hash;
  mesh["level"] = c.mesh.level;
  mesh["node_count"] = c.mesh.node_count;
  json j = json::object();
  j["kind"] = std::string(to_string(c.kind));
  j["configuration"] = std::move(configuration);
  j["mesh"] = std::move(mesh);
  j["condition"] = std::move(condition);
  j["motion"] = c.motion;
  j["solver_options"] = c.solver_options;
  j["code_version"] = c.code_version;
  return j;
}

// Timestamps sort as text in the database, so they must all have this one shape.
bool is_utc_timestamp(const std::string& s) {
  const std::string shape = "dddd-dd-ddTdd:dd:dd";
  if (s.size() < shape.size() + 1 || s.back() != 'Z') return false;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const bool digit = std::isdigit(static_cast<unsigned char>(s[i])) != 0;
    if (shape[i] == 'd' ? !digit : s[i] != shape[i]) return false;
  }
  const std::string rest = s.substr(shape.size(), s.size() - shape.size() - 1);
  if (rest.empty()) return true;
  if (rest.size() < 2 || rest[0] != '.') return false;
  for (std::size_t i = 1; i < rest.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(rest[i])) == 0) return false;
  }
  return true;
}

std::string timestamp(JsonFields& f, std::string_view key) {
  std::string s = f.string(key);
  if (!is_utc_timestamp(s)) {
    f.fail(key, fmt::format("expected a UTC time \"YYYY-MM-DDTHH:MM:SSZ\", got \"{}\"", s));
  }
  return s;
}

Coefficients read_coefficients(JsonFields f) {
  Coefficients c;
  c.CX = f.number("CX");
  c.CY = f.number("CY");
  c.CZ = f.number("CZ");
  c.Cl = f.number("Cl");
  c.Cm = f.number("Cm");
  c.Cn = f.number("Cn");
  c.CL = f.number("CL");
  c.CD = f.number("CD");
  c.CY_wind = f.number("CY_wind");
  f.finish();
  return c;
}

ShardCase read_case(JsonFields f) {
  ShardCase c;
  c.key = f.string("key");
  const std::string kind = f.string("kind");
  const auto k = case_kind_from_string(kind);
  if (!k) {
    f.fail("kind", fmt::format("expected static, forced_oscillation, prescribed_maneuver or "
                               "coupled, got \"{}\"",
                               kind));
  }
  c.kind = *k;

  JsonFields cf = f.object("configuration");
  c.configuration.aircraft = cf.string("aircraft");
  c.configuration.name = cf.string("name");
  c.configuration.loadout = cf.string_or_empty("loadout");
  if (const json* stores = cf.optional("stores")) {
    if (!stores->is_array()) cf.fail("stores", "expected an array of store loads");
    for (std::size_t i = 0; i < stores->size(); ++i) {
      JsonFields s((*stores)[i], cf.key_path(fmt::format("stores[{}]", i)), f.file());
      StoreLoad l;
      l.station = s.string("station");
      l.store = s.string("store");
      l.fuel_fraction = s.optional_number("fuel_fraction").value_or(1.0);
      if (l.fuel_fraction < 0 || l.fuel_fraction > 1) {
        s.fail("fuel_fraction", fmt::format("expected 0..1, got {}", l.fuel_fraction));
      }
      s.finish();
      c.configuration.stores.push_back(l);
    }
  }
  if (const json* d = cf.optional("deflections_deg")) {
    JsonFields df(*d, cf.key_path("deflections_deg"), f.file());
    for (const auto& [surface, value] : d->items()) {
      df.optional(surface);
      c.configuration.deflections_deg[surface] = finite_number(value, df, surface);
    }
  }
  cf.finish();

  JsonFields m = f.object("mesh");
  c.mesh.hash = m.string("hash");
  const std::int64_t level = m.integer("level");
  if (level < 0 || level > 100) m.fail("level", fmt::format("expected 0..100, got {}", level));
  c.mesh.level = static_cast<int>(level);
  c.mesh.node_count = m.integer("node_count");
  if (c.mesh.node_count <= 0) {
    m.fail("node_count", fmt::format("expected a positive count, got {}", c.mesh.node_count));
  }
  m.finish();

  JsonFields cond = f.object("condition");
  c.condition.mach = cond.number("mach");
  if (c.condition.mach <= 0)
    cond.fail("mach", fmt::format("expected > 0, got {}", c.condition.mach));
  c.condition.alpha_deg = cond.number("alpha_deg");
  if (std::fabs(c.condition.alpha_deg) > 180) cond.fail("alpha_deg", "expected -180..180 degrees");
  c.condition.beta_deg = cond.number("beta_deg");
  if (std::fabs(c.condition.beta_deg) > 90) cond.fail("beta_deg", "expected -90..90 degrees");
  c.condition.altitude_m = cond.optional_number("altitude_m");
  c.condition.reynolds = cond.optional_number("reynolds");
  if (!c.condition.altitude_m && !c.condition.reynolds) {
    cond.fail("altitude_m", "missing: give altitude_m or reynolds (or both)");
  }
  if (c.condition.reynolds && *c.condition.reynolds <= 0) cond.fail("reynolds", "expected > 0");
  cond.finish();

  if (const json* motion = f.optional("motion")) c.motion = *motion;
  if (c.kind != CaseKind::static_case && c.motion.is_null()) {
    f.fail("motion", fmt::format("missing: a {} case states its motion", kind));
  }
  if (const json* opts = f.optional("solver_options")) {
    if (!opts->is_object()) f.fail("solver_options", "expected a JSON object");
    c.solver_options = *opts;
  }
  c.code_version = f.string("code_version");
  f.finish();
  return c;
}

ShardRun read_run(JsonFields f) {
  ShardRun r;
  const std::string status = f.string("status");
  const auto st = run_status_from_string(status);
  if (!st) f.fail("status", fmt::format("expected ok or failed, got \"{}\"", status));
  r.status = *st;
  r.failure_reason = f.string_or_empty("failure_reason");
  if (r.status == RunStatus::failed && r.failure_reason.empty()) {
    f.fail("failure_reason", "missing: a failed run says why it failed");
  }
  if (r.status == RunStatus::ok && !r.failure_reason.empty()) {
    f.fail("failure_reason", "a run with status ok has no failure reason");
  }
  r.started_at = timestamp(f, "started_at");
  r.finished_at = timestamp(f, "finished_at");
  if (r.finished_at < r.started_at) f.fail("finished_at", "is earlier than started_at");
  r.wall_time_s = f.number("wall_time_s");
  if (r.wall_time_s < 0) f.fail("wall_time_s", "expected >= 0");
  const std::int64_t ranks = f.integer("ranks");
  if (ranks < 1 || ranks > 10'000'000) f.fail("ranks", fmt::format("expected >= 1, got {}", ranks));
  r.ranks = static_cast<int>(ranks);
  r.host = f.string("host");
  r.vft_version = f.string("vft_version");
  r.git_sha = f.string_or_empty("git_sha");
  if (const json* conv = f.optional("convergence")) {
    if (!conv->is_object()) f.fail("convergence", "expected a JSON object");
    r.convergence = *conv;
  }
  f.finish();
  return r;
}

ShardResults read_results(JsonFields f) {
  ShardResults r;
  JsonFields ref = f.object("reference");
  r.reference.area_m2 = ref.number("area_m2");
  r.reference.span_m = ref.number("span_m");
  r.reference.chord_m = ref.number("chord_m");
  for (const char* k : {"area_m2", "span_m", "chord_m"}) {
    if (ref.number(k) <= 0) ref.fail(k, "expected > 0");
  }
  const json& mrp = ref.required("moment_reference_m");
  if (!mrp.is_array() || mrp.size() != 3) {
    ref.fail("moment_reference_m", "expected [x, y, z] in metres (body axes)");
  }
  for (int i = 0; i < 3; ++i) {
    r.reference.moment_reference_m(i) =
        finite_number(mrp[static_cast<std::size_t>(i)], ref, "moment_reference_m");
  }
  ref.finish();
  r.total = read_coefficients(f.object("total"));
  if (const json* comps = f.optional("components")) {
    JsonFields cf(*comps, f.key_path("components"), f.file());
    for (const auto& [name, value] : comps->items()) {
      if (name == "total") cf.fail(name, "\"total\" is not a component name");
      r.components[name] = read_coefficients(cf.object(name));
    }
    cf.finish();
  }
  f.finish();
  return r;
}

}  // namespace

// Field by field with moves, as case_json_without_key: run_key hashes this for every shard.
json to_json(const ResultShard& s) {
  json c = case_json_without_key(s.case_info);
  c["key"] = s.case_info.key;
  const ShardRun& r = s.run;
  json run = json::object();
  run["status"] = std::string(to_string(r.status));
  run["started_at"] = r.started_at;
  run["finished_at"] = r.finished_at;
  run["wall_time_s"] = r.wall_time_s;
  run["ranks"] = r.ranks;
  run["host"] = r.host;
  run["vft_version"] = r.vft_version;
  run["git_sha"] = r.git_sha;
  run["convergence"] = r.convergence;
  if (!r.failure_reason.empty()) run["failure_reason"] = r.failure_reason;
  json j = json::object();
  j["format"] = std::string(kShardFormat);
  j["version"] = kShardFormatVersion;
  j["case"] = std::move(c);
  j["run"] = std::move(run);
  if (s.results) {
    const ReferenceGeometry& g = s.results->reference;
    json comps = json::object();
    for (const auto& [name, co] : s.results->components) comps[name] = coefficients_json(co);
    json reference = json::object();
    reference["area_m2"] = g.area_m2;
    reference["span_m"] = g.span_m;
    reference["chord_m"] = g.chord_m;
    json mrp = json::array();
    for (int i = 0; i < 3; ++i) mrp.push_back(g.moment_reference_m(i));
    reference["moment_reference_m"] = std::move(mrp);
    json results = json::object();
    results["reference"] = std::move(reference);
    results["total"] = coefficients_json(s.results->total);
    results["components"] = std::move(comps);
    j["results"] = std::move(results);
  }
  if (!s.derivatives.empty()) {
    json d = json::array();
    for (const auto& dd : s.derivatives) {
      json e = json::object();
      e["name"] = dd.name;
      e["value"] = dd.value;
      if (dd.reduced_frequency) e["reduced_frequency"] = *dd.reduced_frequency;
      if (dd.amplitude_deg) e["amplitude_deg"] = *dd.amplitude_deg;
      d.push_back(std::move(e));
    }
    j["dynamic_derivatives"] = std::move(d);
  }
  if (!s.hdf5.empty()) {
    json h = json::array();
    for (const auto& p : s.hdf5) {
      json e = json::object();
      e["role"] = p.role;
      e["file"] = p.file.generic_string();
      e["dataset"] = p.dataset;
      h.push_back(std::move(e));
    }
    j["hdf5"] = std::move(h);
  }
  return j;
}

std::string case_key(const ShardCase& c) { return sha256_hex(case_json_without_key(c).dump()); }

std::string run_key(const ResultShard& s) { return sha256_hex(to_json(s).dump()); }

ResultShard shard_from_json(const json& j, const std::string& file) {
  JsonFields top(j, "", file);
  const json& format = top.required("format");
  if (!format.is_string() || format.get<std::string>() != kShardFormat) {
    top.fail("format", fmt::format("expected \"{}\", got {}", kShardFormat, format.dump()));
  }
  const std::int64_t version = top.integer("version");
  if (version != kShardFormatVersion) {
    top.fail("version", fmt::format("this vft reads shard format version {}, the file has {}",
                                    kShardFormatVersion, version));
  }
  ResultShard s;
  s.case_info = read_case(top.object("case"));
  s.run = read_run(top.object("run"));
  if (const json* res = top.optional("results")) {
    s.results = read_results(JsonFields(*res, "results", file));
  } else if (s.run.status == RunStatus::ok) {
    top.fail("results", "missing: a run with status ok carries its results");
  }
  if (const json* d = top.optional("dynamic_derivatives")) {
    if (!d->is_array()) top.fail("dynamic_derivatives", "expected an array");
    for (std::size_t i = 0; i < d->size(); ++i) {
      JsonFields f((*d)[i], fmt::format("dynamic_derivatives[{}]", i), file);
      DynamicDerivative dd;
      dd.name = f.string("name");
      dd.value = f.number("value");
      dd.reduced_frequency = f.optional_number("reduced_frequency");
      dd.amplitude_deg = f.optional_number("amplitude_deg");
      f.finish();
      for (const auto& other : s.derivatives) {
        if (other.name == dd.name) f.fail("name", fmt::format("\"{}\" given twice", dd.name));
      }
      s.derivatives.push_back(dd);
    }
  }
  if (const json* h = top.optional("hdf5")) {
    if (!h->is_array()) top.fail("hdf5", "expected an array");
    for (std::size_t i = 0; i < h->size(); ++i) {
      JsonFields f((*h)[i], fmt::format("hdf5[{}]", i), file);
      Hdf5Pointer p;
      p.role = f.string("role");
      if (p.role != "residual_history" && p.role != "coefficient_history" &&
          p.role != "time_history" && p.role != "surface_field") {
        f.fail("role", fmt::format("expected residual_history, coefficient_history, "
                                   "time_history or surface_field, got \"{}\"",
                                   p.role));
      }
      p.file = f.string("file");
      if (p.file.is_absolute()) f.fail("file", "expected a path relative to the shard's folder");
      p.dataset = f.string("dataset");
      if (p.dataset.front() != '/') f.fail("dataset", "expected an absolute HDF5 path (\"/...\")");
      f.finish();
      s.hdf5.push_back(p);
    }
  }
  top.finish();
  const std::string expected = case_key(s.case_info);
  if (s.case_info.key != expected) {
    throw InputError({file, {}, {}, "case.key"},
                     fmt::format("does not match the case (the case hashes to {}): the case was "
                                 "changed after its key was computed",
                                 expected));
  }
  return s;
}

void write_result_shard(const std::filesystem::path& path, const ResultShard& s) {
  if (s.case_info.key != case_key(s.case_info)) {
    throw std::invalid_argument(fmt::format(
        "write_result_shard({}): case_info.key is not case_key(case_info)", path.string()));
  }
  const std::string text = to_json(s).dump(1);
  auto tmp = path;
  tmp += fmt::format(".tmp-{}", ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text << '\n';
    out.close();
    if (!out) {
      std::filesystem::remove(tmp);
      throw std::runtime_error("error writing result shard " + tmp.string());
    }
  }
  std::filesystem::rename(tmp, path);
}

ResultShard read_result_shard(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string(), {}, {}, {}}, "cannot open the result shard");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // The byte offset of the error as a line and column.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    int line = 1;
    int column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    if (const auto p = what.find("; "); p != std::string::npos) what = what.substr(p + 2);
    throw InputError({path.string(), line, column, {}}, "not valid JSON: " + what);
  }
  return shard_from_json(j, path.string());
}

std::string utc_timestamp_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace vft::db
