#include "surrogate/model_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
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

double json_number(const json& j, const std::string& file, const std::string& key) {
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
    v.push_back(json_number(j[i], file, fmt::format("{}[{}]", key, i)));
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

namespace {

// The format, version and family of a model file's JSON.
ModelFamily header_family(const json& j, const std::string& file) {
  if (!j.is_object()) fail(file, "", "expected an object");
  if (text(need(j, "format", file, ""), file, "format") != "vft-surrogate-model") {
    fail(file, "format", "expected \"vft-surrogate-model\"");
  }
  const double version = json_number(need(j, "version", file, ""), file, "version");
  if (version != kModelFileVersion && version != kModelFileVersionGp &&
      version != kModelFileVersionIncrements) {
    fail(file, "version",
         fmt::format("version {} is not supported (this program reads {} to {})", version,
                     kModelFileVersion, kModelFileVersionIncrements));
  }
  if (version == kModelFileVersion) {
    if (j.contains("family")) fail(file, "family", "unknown key in a version 1 file");
    return ModelFamily::bspline;
  }
  const std::string f = text(need(j, "family", file, ""), file, "family");
  const auto family = model_family_from_string(f);
  if (!family || f == "gp") fail(file, "family", "expected bspline or gaussian_process");
  return *family;
}

struct Header {
  std::string name;
  ModelSource source;
  ReferenceGeometry reference;
  OutOfBox out_of_box = OutOfBox::clamp_warn_once;
};

Header read_header(const json& j, const std::string& file) {
  Header h;
  h.name = text(need(j, "name", file, ""), file, "name");
  ModelSource& src = h.source;
  const json& js = need(j, "source", file, "");
  only_keys(js, file, "source",
            {"kind", "description", "sha256", "static_points", "derivative_points"});
  src.kind = text(need(js, "kind", file, "source"), file, "source.kind");
  src.description = text(need(js, "description", file, "source"), file, "source.description");
  src.sha256 = text(need(js, "sha256", file, "source"), file, "source.sha256");
  src.static_points = static_cast<std::size_t>(
      json_number(need(js, "static_points", file, "source"), file, "source.static_points"));
  src.derivative_points = static_cast<std::size_t>(
      json_number(need(js, "derivative_points", file, "source"), file, "source.derivative_points"));
  const json& jr = need(j, "reference", file, "");
  only_keys(jr, file, "reference", {"area_m2", "span_m", "chord_m", "moment_reference_m"});
  ReferenceGeometry& ref = h.reference;
  ref.area_m2 = json_number(need(jr, "area_m2", file, "reference"), file, "reference.area_m2");
  ref.span_m = json_number(need(jr, "span_m", file, "reference"), file, "reference.span_m");
  ref.chord_m = json_number(need(jr, "chord_m", file, "reference"), file, "reference.chord_m");
  const auto mrp = numbers(need(jr, "moment_reference_m", file, "reference"), file,
                           "reference.moment_reference_m");
  if (mrp.size() != 3) fail(file, "reference.moment_reference_m", "expected 3 numbers");
  ref.moment_reference_m = {mrp[0], mrp[1], mrp[2]};
  const std::string oob = text(need(j, "out_of_box", file, ""), file, "out_of_box");
  if (oob == "error") {
    h.out_of_box = OutOfBox::error;
  } else if (oob != "clamp_warn_once") {
    fail(file, "out_of_box", "expected clamp_warn_once or error");
  }
  return h;
}

void write_header(json& j, const std::string& name, const ModelSource& s,
                  const ReferenceGeometry& r, OutOfBox out_of_box) {
  j["format"] = "vft-surrogate-model";
  j["name"] = name;
  j["source"] = {{"kind", s.kind},
                 {"description", s.description},
                 {"sha256", s.sha256},
                 {"static_points", s.static_points},
                 {"derivative_points", s.derivative_points}};  // as source_to_json
  j["reference"] = {
      {"area_m2", r.area_m2},
      {"span_m", r.span_m},
      {"chord_m", r.chord_m},
      {"moment_reference_m",
       {r.moment_reference_m.x(), r.moment_reference_m.y(), r.moment_reference_m.z()}}};
  j["out_of_box"] = out_of_box == OutOfBox::error ? "error" : "clamp_warn_once";
}

void write_json_file(const std::filesystem::path& path, const json& j) {
  const std::filesystem::path tmp =
      path.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << j.dump(1) << '\n';
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

json parse_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) fail(path.string(), "", "cannot open the model file");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError({path.string(), std::nullopt, std::nullopt, ""},
                     fmt::format("not JSON: {}", e.what()));
  }
}

}  // namespace

namespace {

// The axes, validity box and terms of a B-spline model (the clean model's keys, and those of each
// store increment).
void bspline_to_json(const SurrogateModel& model, json& j) {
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
}

json source_to_json(const ModelSource& s) {
  return {{"kind", s.kind},
          {"description", s.description},
          {"sha256", s.sha256},
          {"static_points", s.static_points},
          {"derivative_points", s.derivative_points}};
}

}  // namespace

json model_to_json(const SurrogateAeroModel& m, const json& extra) {
  const SurrogateModel& model = m.model();
  json j;
  write_header(j, m.name(), m.source(), m.reference(), model.out_of_box);
  // Version 1 while there are no store increments, so that earlier readers read the file.
  j["version"] = m.store_increments().empty() ? kModelFileVersion : kModelFileVersionIncrements;
  if (!m.store_increments().empty()) j["family"] = "bspline";
  bspline_to_json(model, j);
  if (!m.store_increments().empty()) {
    json incs = json::array();
    for (const StoreIncrementModel& inc : m.store_increments()) {
      json ji = {{"configuration", inc.configuration},
                 {"stores", inc.stores},
                 {"symmetric_configuration", inc.symmetric_configuration},
                 {"source", source_to_json(inc.source)}};
      bspline_to_json(inc.model, ji);
      incs.push_back(ji);
    }
    j["store_increments"] = incs;
  }
  j["fit"] = extra.is_null() ? json::object() : extra;
  return j;
}

void write_model_file(const std::filesystem::path& path, const SurrogateAeroModel& model,
                      const json& extra) {
  write_json_file(path, model_to_json(model, extra));
}

namespace {

// The axes and terms under `j` (keys named from `where`, "" at the top level).
SurrogateModel bspline_from_json(const json& j, const std::string& file, const std::string& where) {
  const auto at = [&](const std::string& k) { return where.empty() ? k : where + "." + k; };
  std::vector<Axis> axes;
  const json& ja = need(j, "axes", file, where);
  if (!ja.is_array()) fail(file, at("axes"), "expected an array");
  for (std::size_t i = 0; i < ja.size(); ++i) {
    const std::string key = at(fmt::format("axes[{}]", i));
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
  const json& jt = need(j, "terms", file, where);
  if (!jt.is_array()) fail(file, at("terms"), "expected an array");
  for (std::size_t i = 0; i < jt.size(); ++i) {
    const std::string key = at(fmt::format("terms[{}]", i));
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
    fail(file, at("terms"), e.what());
  }
  return model;
}

ModelSource source_from_json(const json& js, const std::string& file, const std::string& where) {
  only_keys(js, file, where,
            {"kind", "description", "sha256", "static_points", "derivative_points"});
  ModelSource src;
  src.kind = text(need(js, "kind", file, where), file, where + ".kind");
  src.description = text(need(js, "description", file, where), file, where + ".description");
  src.sha256 = text(need(js, "sha256", file, where), file, where + ".sha256");
  src.static_points = static_cast<std::size_t>(
      json_number(need(js, "static_points", file, where), file, where + ".static_points"));
  src.derivative_points = static_cast<std::size_t>(
      json_number(need(js, "derivative_points", file, where), file, where + ".derivative_points"));
  return src;
}

}  // namespace

SurrogateAeroModel model_from_json(const json& j, const std::string& file) {
  if (header_family(j, file) != ModelFamily::bspline) {
    fail(file, "family", "a gaussian_process model where a B-spline model is expected");
  }
  only_keys(j, file, "",
            {"format", "version", "family", "name", "source", "reference", "out_of_box", "axes",
             "validity", "terms", "store_increments", "fit"});
  const Header h = read_header(j, file);
  SurrogateModel model = bspline_from_json(j, file, "");
  model.out_of_box = h.out_of_box;
  SurrogateAeroModel out(std::move(model), h.reference, h.name, h.source);
  if (const auto it = j.find("store_increments"); it != j.end()) {
    if (json_number(j.at("version"), file, "version") < kModelFileVersionIncrements) {
      fail(file, "store_increments",
           fmt::format("unknown key before version {}", kModelFileVersionIncrements));
    }
    if (!it->is_array()) fail(file, "store_increments", "expected an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string key = fmt::format("store_increments[{}]", i);
      const json& ji = (*it)[i];
      only_keys(ji, file, key,
                {"configuration", "stores", "symmetric_configuration", "source", "axes", "validity",
                 "terms"});
      StoreIncrementModel inc;
      inc.configuration = text(need(ji, "configuration", file, key), file, key + ".configuration");
      const json& js = need(ji, "stores", file, key);
      if (!js.is_array() || js.empty()) fail(file, key + ".stores", "expected station=store keys");
      for (std::size_t k = 0; k < js.size(); ++k) {
        inc.stores.push_back(text(js[k], file, fmt::format("{}.stores[{}]", key, k)));
      }
      std::sort(inc.stores.begin(), inc.stores.end());
      const json& jsym = need(ji, "symmetric_configuration", file, key);
      if (!jsym.is_boolean())
        fail(file, key + ".symmetric_configuration", "expected true or false");
      inc.symmetric_configuration = jsym.get<bool>();
      inc.source = source_from_json(need(ji, "source", file, key), file, key + ".source");
      inc.model = bspline_from_json(ji, file, key);
      inc.model.out_of_box = h.out_of_box;
      for (const StoreIncrementModel& other : out.store_increments()) {
        if (other.stores == inc.stores) fail(file, key + ".stores", "these stores appear twice");
      }
      out.mutable_store_increments().push_back(std::move(inc));
    }
  }
  return out;
}

SurrogateAeroModel read_model_file(const std::filesystem::path& path) {
  return model_from_json(parse_file(path), path.string());
}

json model_to_json(const GaussianProcessAeroModel& m, const json& extra) {
  const GaussianProcessModel& model = m.model();
  json j;
  write_header(j, m.name(), m.source(), m.reference(), model.out_of_box);
  j["version"] = kModelFileVersionGp;
  j["family"] = "gaussian_process";
  json validity = json::object();
  for (const auto& [v, range] : model.box()) {
    validity[file_name(v)] = {range.first * file_scale(v), range.second * file_scale(v)};
  }
  j["validity"] = validity;
  json parts = json::array();
  for (const GpPart& p : model.parts()) {
    json jp;
    jp["coefficient"] = std::string(coefficient_name(p.coefficient));
    jp["rate"] = p.rate ? json(file_name(*p.rate)) : json(nullptr);
    json cols = json::array();
    for (AeroVariable v : p.columns) cols.push_back(file_name(v));
    jp["columns"] = cols;
    jp["column_scales"] = p.column_scales;
    json terms = json::array();
    for (const GpTerm& t : p.terms) {
      terms.push_back({{"inputs", t.inputs},
                       {"multiplier", t.multiplier},
                       {"beta_input", t.beta_input},
                       {"beta_symmetry", std::string(to_string(t.beta_symmetry))},
                       {"signal_variance", t.signal_variance},
                       {"length_scales", t.length_scales}});
    }
    jp["terms"] = terms;
    jp["mean"] = p.mean;
    jp["scale"] = p.scale;
    jp["noise_variance"] = p.noise_variance;
    jp["log_likelihood"] = p.log_likelihood;
    json pts = json::array();
    for (Eigen::Index i = 0; i < p.points.rows(); ++i) {
      std::vector<double> row(static_cast<std::size_t>(p.points.cols()));
      for (Eigen::Index c = 0; c < p.points.cols(); ++c) {
        row[static_cast<std::size_t>(c)] = p.points(i, c);
      }
      pts.push_back(row);
    }
    jp["points"] = pts;
    jp["weights"] = std::vector<double>(p.weights.data(), p.weights.data() + p.weights.size());
    parts.push_back(jp);
  }
  j["gaussian_process"] = {{"kernel", std::string(to_string(model.kernel()))}, {"parts", parts}};
  j["fit"] = extra.is_null() ? json::object() : extra;
  return j;
}

void write_model_file(const std::filesystem::path& path, const GaussianProcessAeroModel& model,
                      const json& extra) {
  write_json_file(path, model_to_json(model, extra));
}

GaussianProcessAeroModel gp_model_from_json(const json& j, const std::string& file) {
  if (header_family(j, file) != ModelFamily::gaussian_process) {
    fail(file, "family", "a bspline model where a gaussian_process model is expected");
  }
  only_keys(j, file, "",
            {"format", "version", "family", "name", "source", "reference", "out_of_box", "validity",
             "gaussian_process", "fit"});
  const Header h = read_header(j, file);
  const json& jv = need(j, "validity", file, "");
  if (!jv.is_object()) fail(file, "validity", "expected an object");
  std::vector<std::pair<AeroVariable, std::pair<double, double>>> box;
  for (const auto& [k, v] : jv.items()) {
    const auto var = variable_from_file_name(k);
    if (!var) fail(file, "validity." + k, "unknown variable");
    const auto r = numbers(v, file, "validity." + k);
    if (r.size() != 2 || !(r[0] <= r[1])) fail(file, "validity." + k, "expected [lower, upper]");
    box.push_back({*var, {r[0] / file_scale(*var), r[1] / file_scale(*var)}});
  }
  const json& jg = need(j, "gaussian_process", file, "");
  only_keys(jg, file, "gaussian_process", {"kernel", "parts"});
  const std::string ks =
      text(need(jg, "kernel", file, "gaussian_process"), file, "gaussian_process.kernel");
  const auto kernel = gp_kernel_from_string(ks);
  if (!kernel) fail(file, "gaussian_process.kernel", "expected matern52 or squared_exponential");
  const json& jps = need(jg, "parts", file, "gaussian_process");
  if (!jps.is_array()) fail(file, "gaussian_process.parts", "expected an array");
  std::vector<GpPart> parts;
  for (std::size_t i = 0; i < jps.size(); ++i) {
    const std::string key = fmt::format("gaussian_process.parts[{}]", i);
    const json& jp = jps[i];
    only_keys(jp, file, key,
              {"coefficient", "rate", "columns", "column_scales", "terms", "mean", "scale",
               "noise_variance", "log_likelihood", "points", "weights"});
    GpPart p;
    const std::string c = text(need(jp, "coefficient", file, key), file, key + ".coefficient");
    p.coefficient = coefficient_index(c);
    if (p.coefficient < 0) fail(file, key + ".coefficient", "expected one of CX CY CZ Cl Cm Cn");
    const json& jr = need(jp, "rate", file, key);
    if (!jr.is_null()) p.rate = variable(jr, file, key + ".rate");
    const json& jc = need(jp, "columns", file, key);
    if (!jc.is_array()) fail(file, key + ".columns", "expected an array");
    for (std::size_t k = 0; k < jc.size(); ++k) {
      p.columns.push_back(variable(jc[k], file, fmt::format("{}.columns[{}]", key, k)));
    }
    p.column_scales = numbers(need(jp, "column_scales", file, key), file, key + ".column_scales");
    const json& jt = need(jp, "terms", file, key);
    if (!jt.is_array()) fail(file, key + ".terms", "expected an array");
    for (std::size_t k = 0; k < jt.size(); ++k) {
      const std::string tk = fmt::format("{}.terms[{}]", key, k);
      only_keys(jt[k], file, tk,
                {"inputs", "multiplier", "beta_input", "beta_symmetry", "signal_variance",
                 "length_scales"});
      GpTerm t;
      for (double x : numbers(need(jt[k], "inputs", file, tk), file, tk + ".inputs")) {
        t.inputs.push_back(static_cast<int>(x));
      }
      t.multiplier = static_cast<int>(
          json_number(need(jt[k], "multiplier", file, tk), file, tk + ".multiplier"));
      t.beta_input = static_cast<int>(
          json_number(need(jt[k], "beta_input", file, tk), file, tk + ".beta_input"));
      const std::string sym =
          text(need(jt[k], "beta_symmetry", file, tk), file, tk + ".beta_symmetry");
      if (sym == "odd") {
        t.beta_symmetry = BetaSymmetry::odd;
      } else if (sym == "even") {
        t.beta_symmetry = BetaSymmetry::even;
      } else if (sym != "none") {
        fail(file, tk + ".beta_symmetry", "expected none, even or odd");
      }
      t.signal_variance =
          json_number(need(jt[k], "signal_variance", file, tk), file, tk + ".signal_variance");
      t.length_scales =
          numbers(need(jt[k], "length_scales", file, tk), file, tk + ".length_scales");
      p.terms.push_back(std::move(t));
    }
    p.mean = json_number(need(jp, "mean", file, key), file, key + ".mean");
    p.scale = json_number(need(jp, "scale", file, key), file, key + ".scale");
    p.noise_variance =
        json_number(need(jp, "noise_variance", file, key), file, key + ".noise_variance");
    p.log_likelihood =
        json_number(need(jp, "log_likelihood", file, key), file, key + ".log_likelihood");
    const json& jpts = need(jp, "points", file, key);
    if (!jpts.is_array()) fail(file, key + ".points", "expected an array of rows");
    p.points.resize(static_cast<Eigen::Index>(jpts.size()),
                    static_cast<Eigen::Index>(p.columns.size()));
    for (std::size_t r = 0; r < jpts.size(); ++r) {
      const auto row = numbers(jpts[r], file, fmt::format("{}.points[{}]", key, r));
      if (row.size() != p.columns.size()) {
        fail(file, fmt::format("{}.points[{}]", key, r), "expected one value per column");
      }
      for (std::size_t q = 0; q < row.size(); ++q) {
        p.points(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(q)) = row[q];
      }
    }
    const auto w = numbers(need(jp, "weights", file, key), file, key + ".weights");
    p.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
    parts.push_back(std::move(p));
  }
  GaussianProcessModel model;
  try {
    model = GaussianProcessModel(*kernel, std::move(parts), std::move(box));
  } catch (const std::invalid_argument& e) {
    fail(file, "gaussian_process.parts", e.what());
  }
  model.out_of_box = h.out_of_box;
  return GaussianProcessAeroModel(std::move(model), h.reference, h.name, h.source);
}

std::shared_ptr<const AeroModel> read_aero_model_file(const std::filesystem::path& path) {
  const json j = parse_file(path);
  if (header_family(j, path.string()) == ModelFamily::gaussian_process) {
    return std::make_shared<const GaussianProcessAeroModel>(gp_model_from_json(j, path.string()));
  }
  return std::make_shared<const SurrogateAeroModel>(model_from_json(j, path.string()));
}

ModelFamily model_file_family(const std::filesystem::path& path) {
  return header_family(parse_file(path), path.string());
}

}  // namespace vft::surrogate
