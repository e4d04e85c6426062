#include "surrogate/model_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include "core/error.hpp"

namespace vft::surrogate {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& what) {
  throw InputError({file, std::nullopt, std::nullopt, key}, what);
}

void only_keys(const json& j, const std::string& file, const std::string& where,
               const std::set<std::string>& allowed) {
  if (!j.is_object()) fail(file, where, "expected an object");
  for (const auto& [k, v] : j.items()) {
    if (allowed.count(k) == 0) {
      fail(file, where.empty() ? k : where + "." + k, "unknown key");
    }
  }
}

const json& need(const json& j, const std::string& key, const std::string& file,
                 const std::string& where) {
  const auto it = j.find(key);
  const std::string full = where.empty() ? key : where + "." + key;
  if (it == j.end()) fail(file, full, "missing");
  return *it;
}

double number(const json& j, const std::string& file, const std::string& key) {
  if (!j.is_number()) fail(file, key, "expected a number");
  return j.get<double>();
}

std::string text(const json& j, const std::string& file, const std::string& key) {
  if (!j.is_string()) fail(file, key, "expected a string");
  return j.get<std::string>();
}

std::vector<double> numbers(const json& j, const std::string& file, const std::string& key) {
  if (!j.is_array()) fail(file, key, "expected an array of numbers");
  std::vector<double> v;
  v.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    v.push_back(number(j[i], file, fmt::format("{}[{}]", key, i)));
  }
  return v;
}

AeroVariable variable(const json& j, const std::string& file, const std::string& key) {
  const std::string name = text(j, file, key);
  const auto v = variable_from_file_name(name);
  if (!v)
    fail(file, key,
         fmt::format("unknown variable '{}' (expected e.g. alpha_deg, mach, q_hat)", name));
  return *v;
}

}  // namespace

json model_to_json(const SurrogateAeroModel& m, const json& extra) {
  const SurrogateModel& model = m.model();
  json j;
  j["format"] = "vft-surrogate-model";
  j["version"] = kModelFileVersion;
  j["name"] = m.name();
  const ModelSource& s = m.source();
  j["source"] = {{"kind", s.kind},
                 {"description", s.description},
                 {"sha256", s.sha256},
                 {"static_points", s.static_points},
                 {"derivative_points", s.derivative_points}};
  const ReferenceGeometry r = m.reference();
  j["reference"] = {
      {"area_m2", r.area_m2},
      {"span_m", r.span_m},
      {"chord_m", r.chord_m},
      {"moment_reference_m",
       {r.moment_reference_m.x(), r.moment_reference_m.y(), r.moment_reference_m.z()}}};
  j["out_of_box"] = model.out_of_box == OutOfBox::error ? "error" : "clamp_warn_once";
  json axes = json::array();
  json validity = json::object();
  for (const Axis& a : model.axes()) {
    const double sc = file_scale(a.variable);
    std::vector<double> bp;
    for (double x : a.basis.breakpoints()) bp.push_back(x * sc);
    axes.push_back({{"variable", file_name(a.variable)}, {"breakpoints", bp}});
    const auto [lo, hi] = model.validity(a.variable);
    validity[file_name(a.variable)] = {lo * sc, hi * sc};
  }
  j["axes"] = axes;
  j["validity"] = validity;
  json terms = json::array();
  for (const Term& t : model.terms()) {
    json jt;
    jt["coefficient"] = std::string(coefficient_name(t.coefficient));
    jt["axes"] = t.axes;
    jt["multiplier"] = t.multiplier ? json(file_name(*t.multiplier)) : json(nullptr);
    jt["beta_symmetry"] = std::string(to_string(t.beta_symmetry));
    // Coefficients per SI unit of the multiplier (per radian for a deflection).
    jt["coefficients"] = t.coefficients;
    terms.push_back(jt);
  }
  j["terms"] = terms;
  j["fit"] = extra.is_null() ? json::object() : extra;
  return j;
}

void write_model_file(const std::filesystem::path& path, const SurrogateAeroModel& model,
                      const json& extra) {
  const std::filesystem::path tmp =
      path.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << model_to_json(model, extra).dump(1) << '\n';
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

SurrogateAeroModel model_from_json(const json& j, const std::string& file) {
  only_keys(j, file, "",
            {"format", "version", "name", "source", "reference", "out_of_box", "axes", "validity",
             "terms", "fit"});
  if (text(need(j, "format", file, ""), file, "format") != "vft-surrogate-model") {
    fail(file, "format", "expected \"vft-surrogate-model\"");
  }
  const double version = number(need(j, "version", file, ""), file, "version");
  if (version != kModelFileVersion) {
    fail(file, "version",
         fmt::format("version {} is not supported (this program reads {})", version,
                     kModelFileVersion));
  }
  const std::string name = text(need(j, "name", file, ""), file, "name");
  ModelSource src;
  const json& js = need(j, "source", file, "");
  only_keys(js, file, "source",
            {"kind", "description", "sha256", "static_points", "derivative_points"});
  src.kind = text(need(js, "kind", file, "source"), file, "source.kind");
  src.description = text(need(js, "description", file, "source"), file, "source.description");
  src.sha256 = text(need(js, "sha256", file, "source"), file, "source.sha256");
  src.static_points = static_cast<std::size_t>(
      number(need(js, "static_points", file, "source"), file, "source.static_points"));
  src.derivative_points = static_cast<std::size_t>(
      number(need(js, "derivative_points", file, "source"), file, "source.derivative_points"));
  const json& jr = need(j, "reference", file, "");
  only_keys(jr, file, "reference", {"area_m2", "span_m", "chord_m", "moment_reference_m"});
  ReferenceGeometry ref;
  ref.area_m2 = number(need(jr, "area_m2", file, "reference"), file, "reference.area_m2");
  ref.span_m = number(need(jr, "span_m", file, "reference"), file, "reference.span_m");
  ref.chord_m = number(need(jr, "chord_m", file, "reference"), file, "reference.chord_m");
  const auto mrp = numbers(need(jr, "moment_reference_m", file, "reference"), file,
                           "reference.moment_reference_m");
  if (mrp.size() != 3) fail(file, "reference.moment_reference_m", "expected 3 numbers");
  ref.moment_reference_m = {mrp[0], mrp[1], mrp[2]};

  std::vector<Axis> axes;
  const json& ja = need(j, "axes", file, "");
  if (!ja.is_array()) fail(file, "axes", "expected an array");
  for (std::size_t i = 0; i < ja.size(); ++i) {
    const std::string key = fmt::format("axes[{}]", i);
    only_keys(ja[i], file, key, {"variable", "breakpoints"});
    Axis a;
    a.variable = variable(need(ja[i], "variable", file, key), file, key + ".variable");
    std::vector<double> bp =
        numbers(need(ja[i], "breakpoints", file, key), file, key + ".breakpoints");
    for (double& x : bp) x /= file_scale(a.variable);
    try {
      a.basis = CubicBsplineBasis(bp);
    } catch (const std::invalid_argument& e) {
      fail(file, key + ".breakpoints", e.what());
    }
    axes.push_back(std::move(a));
  }
  std::vector<Term> terms;
  const json& jt = need(j, "terms", file, "");
  if (!jt.is_array()) fail(file, "terms", "expected an array");
  for (std::size_t i = 0; i < jt.size(); ++i) {
    const std::string key = fmt::format("terms[{}]", i);
    only_keys(jt[i], file, key,
              {"coefficient", "axes", "multiplier", "beta_symmetry", "coefficients"});
    Term t;
    const std::string c = text(need(jt[i], "coefficient", file, key), file, key + ".coefficient");
    t.coefficient = coefficient_index(c);
    if (t.coefficient < 0) fail(file, key + ".coefficient", "expected one of CX CY CZ Cl Cm Cn");
    for (double a : numbers(need(jt[i], "axes", file, key), file, key + ".axes")) {
      t.axes.push_back(static_cast<int>(a));
    }
    const json& jm = need(jt[i], "multiplier", file, key);
    if (!jm.is_null()) t.multiplier = variable(jm, file, key + ".multiplier");
    const std::string sym =
        text(need(jt[i], "beta_symmetry", file, key), file, key + ".beta_symmetry");
    if (sym == "odd") {
      t.beta_symmetry = BetaSymmetry::odd;
    } else if (sym == "even") {
      t.beta_symmetry = BetaSymmetry::even;
    } else if (sym != "none") {
      fail(file, key + ".beta_symmetry", "expected none, even or odd");
    }
    t.coefficients = numbers(need(jt[i], "coefficients", file, key), file, key + ".coefficients");
    terms.push_back(std::move(t));
  }
  SurrogateModel model;
  try {
    model = SurrogateModel(std::move(axes), std::move(terms));
  } catch (const std::invalid_argument& e) {
    fail(file, "terms", e.what());
  }
  const std::string oob = text(need(j, "out_of_box", file, ""), file, "out_of_box");
  if (oob == "error") {
    model.out_of_box = OutOfBox::error;
  } else if (oob != "clamp_warn_once") {
    fail(file, "out_of_box", "expected clamp_warn_once or error");
  }
  return SurrogateAeroModel(std::move(model), ref, name, src);
}

SurrogateAeroModel read_model_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) fail(path.string(), "", "cannot open the model file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError({path.string(), std::nullopt, std::nullopt, ""},
                     fmt::format("not JSON: {}", e.what()));
  }
  return model_from_json(j, path.string());
}

}  // namespace vft::surrogate
