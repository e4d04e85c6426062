#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "surrogate/fit.hpp"

namespace vft::surrogate {

std::vector<double> distinct_values(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v) {
    if (out.empty() || x - out.back() > 1e-9 * std::max(1.0, std::fabs(x))) out.push_back(x);
  }
  return out;
}

std::vector<double> default_knots(const std::vector<double>& values, bool mirror) {
  std::vector<double> v = values;
  if (mirror) {
    for (double x : values) v.push_back(-x);
  }
  v = distinct_values(v);
  if (v.size() <= 25) return v;
  std::vector<double> k;
  for (int i = 0; i < 12; ++i) k.push_back(v.front() + (v.back() - v.front()) * i / 11.0);
  return k;
}

ModelSpec automatic_spec(const Dataset& data,
                         const std::map<AeroVariable, std::vector<double>>& knots,
                         bool symmetric_configuration) {
  ModelSpec s;
  s.symmetric_configuration = symmetric_configuration;
  std::map<AeroVariable, std::vector<double>> values;
  for (const StaticPoint& p : data.points) {
    for (AeroVariable v :
         {AeroVariable::alpha, AeroVariable::beta, AeroVariable::mach, AeroVariable::elevator,
          AeroVariable::aileron, AeroVariable::rudder, AeroVariable::leading_edge_flap,
          AeroVariable::trailing_edge_flap, AeroVariable::speedbrake}) {
      values[v].push_back(get(p.input, v));
    }
  }
  std::vector<AeroVariable> varying;
  for (const auto& [v, xs] : values) {
    if (distinct_values(xs).size() > 1) {
      varying.push_back(v);
    }
  }
  std::vector<AeroVariable> deflections;
  for (AeroVariable v : varying) {
    if (v != AeroVariable::alpha && v != AeroVariable::beta && v != AeroVariable::mach) {
      deflections.push_back(v);
    }
  }
  if (deflections.size() > 1) {
    throw std::invalid_argument(fmt::format(
        "surrogate fit: {} and {} both vary in the selection; the automatic structure takes one "
        "deflection (select the others' value with --deflection)",
        file_name(deflections[0]), file_name(deflections[1])));
  }
  std::vector<AeroVariable> main;
  for (AeroVariable v : varying) main.push_back(v);
  if (std::find(main.begin(), main.end(), AeroVariable::alpha) == main.end()) {
    throw std::invalid_argument("surrogate fit: alpha does not vary in the selection");
  }
  auto knots_of = [&](AeroVariable v, const std::vector<double>& xs) {
    const auto it = knots.find(v);
    if (it != knots.end()) return it->second;
    return default_knots(xs, v == AeroVariable::beta && symmetric_configuration);
  };
  for (AeroVariable v : main) s.axes.push_back({v, knots_of(v, values[v])});
  // A symmetric aircraft's CY, Cl and Cn are odd in beta (and in aileron and rudder): with every
  // point at beta 0 and no antisymmetric deflection, they are 0 by symmetry, and what the data
  // hold there is the discretization's asymmetry (the coarse fighter mesh: Cn 0.001). Fitting
  // it would give a model with a yawing moment and no sideslip or rudder to balance it, which no
  // wings-level trim satisfies; the coefficients get no static term (0).
  const bool lateral_zero_by_symmetry =
      symmetric_configuration &&
      std::all_of(data.points.begin(), data.points.end(), [](const StaticPoint& p) {
        return p.input.beta_rad == 0.0 && p.input.controls.aileron_rad == 0.0 &&
               p.input.controls.rudder_rad == 0.0;
      });
  for (int c = 0; c < kCoefficientCount; ++c) {
    if (lateral_zero_by_symmetry && is_lateral(c)) continue;
    s.terms.push_back({c, main, std::nullopt});
  }
  // Rate terms.
  std::set<std::pair<int, AeroVariable>> rates;
  std::vector<double> alpha_values, mach_values;
  for (const DerivativePoint& d : data.derivatives) {
    rates.insert({d.coefficient, d.rate});
    alpha_values.push_back(d.input.alpha_rad);
    mach_values.push_back(d.input.mach);
  }
  if (!rates.empty()) {
    const bool with_mach = distinct_values(mach_values).size() > 1;
    // Derivatives at a single alpha say nothing about how they vary with it: the term is taken
    // constant along alpha (no alpha axis), as a damping derivative measured at one point is,
    // rather than a spline over the static alpha knots fixed by one point and the smoothing
    // penalty alone. With a single Mach as well the term is one constant.
    const bool with_alpha = distinct_values(alpha_values).size() > 1;
    std::vector<AeroVariable> vars;
    vars.reserve(2);  // (GCC 12's false -Warray-bounds on a push_back after a 1-element list)
    if (with_alpha) vars.push_back(AeroVariable::alpha);
    if (with_mach) vars.push_back(AeroVariable::mach);
    // The rate terms share the static axes where they exist.
    if (std::find(main.begin(), main.end(), AeroVariable::mach) == main.end() && with_mach) {
      s.axes.push_back({AeroVariable::mach, knots_of(AeroVariable::mach, mach_values)});
    }
    for (const auto& [c, rate] : rates) s.terms.push_back({c, vars, rate});
  }
  return s;
}

ModelSpec spec_of(const SurrogateModel& model, bool symmetric_configuration) {
  ModelSpec s;
  s.symmetric_configuration = symmetric_configuration;
  for (const Axis& a : model.axes()) s.axes.push_back({a.variable, a.basis.breakpoints()});
  for (const Term& t : model.terms()) {
    TermSpec ts;
    ts.coefficient = t.coefficient;
    ts.multiplier = t.multiplier;
    for (int a : t.axes) ts.variables.push_back(model.axes()[static_cast<std::size_t>(a)].variable);
    s.terms.push_back(ts);
  }
  return s;
}

}  // namespace vft::surrogate
