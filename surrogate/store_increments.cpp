#include "surrogate/store_increments.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "surrogate/database_source.hpp"
#include "surrogate/fit.hpp"

namespace vft::surrogate {

namespace {

// The inputs clamped into the model's validity box, so that evaluating the clean model where a
// store configuration has data beyond it neither warns nor throws.
AeroInput increment_clamped(const SurrogateModel& m, AeroInput in) {
  for (const Axis& a : m.axes()) {
    const auto [lo, hi] = m.validity(a.variable);
    set(in, a.variable, std::clamp(get(in, a.variable), lo, hi));
  }
  return in;
}

// The increment models of a selection, summed.
template <bool kWithJacobian>
std::array<double, kCoefficientCount> increment_sum(const SurrogateAeroModel& clean,
                                                    const IncrementSelection& sel,
                                                    const AeroInput& in, AeroJacobian* jac) {
  std::array<double, kCoefficientCount> c{};
  if constexpr (kWithJacobian) jac->setZero();
  for (std::size_t p : sel.parts) {
    const SurrogateModel& m = clean.store_increments()[p].model;
    std::array<double, kCoefficientCount> d{};
    if constexpr (kWithJacobian) {
      AeroJacobian j;
      d = m.evaluate(in, j);
      *jac += j;
    } else {
      d = m.evaluate(in);
    }
    for (std::size_t k = 0; k < c.size(); ++k) c[k] += d[k];
  }
  return c;
}

}  // namespace

std::string store_key(std::string_view station, std::string_view store) {
  return fmt::format("{}={}", station, store);
}

std::string_view to_string(IncrementBasis b) {
  switch (b) {
    case IncrementBasis::measured:
      return "measured";
    case IncrementBasis::estimated:
      return "estimated";
    case IncrementBasis::none:
      return "none";
    default:
      return "clean";
  }
}

IncrementSelection select_increments(const std::vector<StoreIncrementModel>& increments,
                                     std::vector<std::string> stores) {
  std::sort(stores.begin(), stores.end());
  if (std::adjacent_find(stores.begin(), stores.end()) != stores.end()) {
    throw std::invalid_argument("loadout: a store is given twice");
  }
  IncrementSelection s;
  if (stores.empty()) return s;  // clean
  for (std::size_t i = 0; i < increments.size(); ++i) {
    if (increments[i].stores == stores) {
      s.basis = IncrementBasis::measured;
      s.parts = {i};
      return s;
    }
  }
  for (const std::string& key : stores) {
    const auto it = std::find_if(increments.begin(), increments.end(), [&](const auto& inc) {
      return inc.stores.size() == 1 && inc.stores.front() == key;
    });
    if (it == increments.end()) {
      s.missing.push_back(key);
    } else {
      s.parts.push_back(static_cast<std::size_t>(it - increments.begin()));
    }
  }
  // A single store was handled above (its own increment is the exact match).
  s.basis = s.parts.empty() ? IncrementBasis::none : IncrementBasis::estimated;
  return s;
}

LoadoutIncrementModel::LoadoutIncrementModel(std::shared_ptr<const SurrogateAeroModel> clean,
                                             const std::vector<std::string>& stores)
    : clean_(std::move(clean)), selection_(select_increments(clean_->store_increments(), stores)) {}

std::string LoadoutIncrementModel::describe() const {
  const auto& inc = clean_->store_increments();
  std::vector<std::string> parts;
  for (std::size_t p : selection_.parts) {
    parts.push_back(selection_.basis == IncrementBasis::measured
                        ? inc[p].configuration
                        : fmt::format("{} ({})", inc[p].stores.front(), inc[p].configuration));
  }
  std::string s(to_string(selection_.basis));
  if (!parts.empty()) s += ": " + fmt::format("{}", fmt::join(parts, " + "));
  if (!selection_.missing.empty()) {
    s += fmt::format("; no increment for {}", fmt::join(selection_.missing, ", "));
  }
  return s;
}

std::string LoadoutIncrementModel::name() const {
  return clean_->name() + " store increment (" + describe() + ")";
}

AeroCoefficients LoadoutIncrementModel::evaluate(const AeroInput& in) const {
  return to_aero_coefficients(increment_sum<false>(*clean_, selection_, in, nullptr),
                              clean_->reference());
}

AeroJacobian LoadoutIncrementModel::jacobian(const AeroInput& in) const {
  AeroJacobian j;
  increment_sum<true>(*clean_, selection_, in, &j);
  return j;
}

LoadoutAeroModel::LoadoutAeroModel(std::shared_ptr<const SurrogateAeroModel> clean,
                                   const std::vector<std::string>& stores)
    : clean_(clean), increment_(std::move(clean), stores) {}

std::string LoadoutAeroModel::name() const {
  return clean_->name() + " + store increments (" + increment_.describe() + ")";
}

AeroCoefficients LoadoutAeroModel::evaluate(const AeroInput& in) const {
  std::array<double, kCoefficientCount> c = clean_->model().evaluate(in);
  const auto d = increment_sum<false>(*clean_, increment_.selection(), in, nullptr);
  for (std::size_t k = 0; k < c.size(); ++k) c[k] += d[k];
  return to_aero_coefficients(c, clean_->reference());
}

AeroJacobian LoadoutAeroModel::jacobian(const AeroInput& in) const {
  AeroJacobian j, dj;
  clean_->model().evaluate(in, j);
  increment_sum<true>(*clean_, increment_.selection(), in, &dj);
  return j + dj;
}

Dataset increment_data(const SurrogateModel& clean, const Dataset& configuration) {
  Dataset out;
  for (const StaticPoint& p : configuration.points) {
    StaticPoint d = p;
    const auto c = clean.evaluate(increment_clamped(clean, p.input));
    for (std::size_t k = 0; k < d.value.size(); ++k) d.value[k] -= c[k];
    out.points.push_back(d);
  }
  for (const DerivativePoint& p : configuration.derivatives) {
    DerivativePoint d = p;
    AeroInput at = increment_clamped(clean, p.input);
    at.p_hat = at.q_hat = at.r_hat = 0;
    AeroJacobian j;
    clean.evaluate(at, j);
    d.value -= j(p.coefficient, static_cast<int>(p.rate));
    out.derivatives.push_back(d);
  }
  return out;
}

ModelSpec increment_spec(const Dataset& data, bool symmetric_configuration) {
  ModelSpec s;
  s.symmetric_configuration = symmetric_configuration;
  std::map<AeroVariable, std::vector<double>> values;
  for (const StaticPoint& p : data.points) {
    for (AeroVariable v :
         {AeroVariable::alpha, AeroVariable::beta, AeroVariable::mach, AeroVariable::elevator,
          AeroVariable::aileron, AeroVariable::rudder, AeroVariable::leading_edge_flap,
          AeroVariable::trailing_edge_flap, AeroVariable::speedbrake}) {
      values[v].push_back(get(p.input, v));
      if (v == AeroVariable::beta && symmetric_configuration)
        values[v].push_back(-p.input.beta_rad);
    }
  }
  for (auto& [v, xs] : values) xs = distinct_values(xs);
  if (values[AeroVariable::alpha].size() < 2) {
    throw std::invalid_argument(
        "store increment: alpha takes fewer than two values in the configuration's data");
  }
  std::vector<AeroVariable> vars;  // (see rv below on the reserve)
  vars.reserve(values.size());
  vars.push_back(AeroVariable::alpha);
  std::vector<AeroVariable> deflections;
  for (const auto& [v, xs] : values) {
    if (v == AeroVariable::alpha || xs.size() < 3) continue;
    vars.push_back(v);
    if (v != AeroVariable::beta && v != AeroVariable::mach) deflections.push_back(v);
  }
  if (deflections.size() > 1) {
    throw std::invalid_argument(
        fmt::format("store increment: {} and {} both vary in the configuration's data; an "
                    "increment takes one deflection",
                    file_name(deflections[0]), file_name(deflections[1])));
  }
  if (vars.size() > static_cast<std::size_t>(SurrogateModel::kMaxTermAxes)) vars.resize(4);
  for (AeroVariable v : vars) s.axes.push_back({v, default_knots(values[v], false)});
  for (int c = 0; c < kCoefficientCount; ++c) s.terms.push_back({c, vars, std::nullopt});
  std::set<std::pair<int, AeroVariable>> rates;
  std::vector<double> alphas, machs;
  for (const DerivativePoint& d : data.derivatives) {
    rates.insert({d.coefficient, d.rate});
    alphas.push_back(d.input.alpha_rad);
    machs.push_back(d.input.mach);
  }
  if (!rates.empty()) {
    alphas = distinct_values(alphas);
    machs = distinct_values(machs);
    // reserve, then push_back: GCC 12 warns (-Warray-bounds, falsely) on push_back after an
    // initializer list of one element.
    std::vector<AeroVariable> rv;
    rv.reserve(2);
    // Derivatives at a single alpha: the increment is constant along alpha (as automatic_spec
    // takes the clean term), and with a single Mach one constant per coefficient and rate.
    if (alphas.size() >= 2) rv.push_back(AeroVariable::alpha);
    if (machs.size() >= 3) {
      rv.push_back(AeroVariable::mach);
      if (std::find(vars.begin(), vars.end(), AeroVariable::mach) == vars.end()) {
        s.axes.push_back({AeroVariable::mach, default_knots(machs, false)});
      }
    }
    for (const auto& [c, rate] : rates) s.terms.push_back({c, rv, rate});
  }
  return s;
}

StoreIncrementModel fit_store_increment(const SurrogateModel& clean, std::string configuration,
                                        std::vector<std::string> stores,
                                        const Dataset& configuration_data, bool asymmetric,
                                        const FitOptions& options, FitSummary* summary) {
  std::sort(stores.begin(), stores.end());
  const bool negative_beta =
      std::any_of(configuration_data.points.begin(), configuration_data.points.end(),
                  [](const StaticPoint& p) { return p.input.beta_rad < 0; });
  StoreIncrementModel out;
  out.configuration = std::move(configuration);
  out.stores = std::move(stores);
  out.symmetric_configuration = !asymmetric && !negative_beta;
  Dataset d = increment_data(clean, configuration_data);
  if (out.symmetric_configuration) add_mirror_images(d);
  const ModelSpec spec = increment_spec(d, out.symmetric_configuration);
  out.model = fit_model(spec, d, options, summary);
  out.model.out_of_box = clean.out_of_box;
  out.source.kind = "database";
  out.source.static_points = configuration_data.points.size();
  out.source.derivative_points = configuration_data.derivatives.size();
  return out;
}

}  // namespace vft::surrogate
