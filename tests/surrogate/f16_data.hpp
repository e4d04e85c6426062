// Data sets sampled from flightsim's F-16 aero models (Stevens-Lewis, NASA TP-1538) at their
// table breakpoints, and the surrogate structure used for them: the surrogate tests' reference
// data.
#pragma once

#include <cmath>
#include <vector>

#include "core/aero_model.hpp"
#include "core/units.hpp"
#include "surrogate/fit.hpp"

namespace vft::surrogate::testing {

inline std::vector<double> deg(std::vector<double> v) {
  for (double& x : v) x *= units::deg;
  return v;
}

// Every other value (indices 0, 2, 4, ...) plus the last, so that the training grid spans the
// same range as the table (a held-out end point would be extrapolation, not interpolation).
inline std::vector<double> every_other(const std::vector<double>& v) {
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); i += 2) out.push_back(v[i]);
  if (out.back() != v.back()) out.push_back(v.back());
  return out;
}
inline std::vector<double> held_out(const std::vector<double>& v) {
  const auto train = every_other(v);
  std::vector<double> out;
  for (double x : v) {
    if (std::find(train.begin(), train.end(), x) == train.end()) out.push_back(x);
  }
  return out;
}

inline StaticPoint sample(const AeroModel& m, const AeroInput& in) {
  StaticPoint p;
  p.input = in;
  const AeroCoefficients c = m.evaluate(in);
  p.value = {c.CX, c.CY, c.CZ, c.Cl, c.Cm, c.Cn};
  return p;
}

struct Grid {
  std::vector<double> alpha, beta, elevator;  // rad
  double aileron = 20.0 * units::deg;         // the control-derivative points
  double rudder = 30.0 * units::deg;
};

// Static points: alpha x beta x elevator with the other controls 0, and alpha x beta at the
// aileron and the rudder deflection (elevator 0). `keep` selects grid nodes (alpha, beta).
template <class Keep>
std::vector<StaticPoint> static_points(const AeroModel& m, const Grid& g, Keep keep,
                                       double mach = 0.4) {
  std::vector<StaticPoint> pts;
  for (double a : g.alpha) {
    for (double b : g.beta) {
      if (!keep(a, b)) continue;
      AeroInput in;
      in.alpha_rad = a;
      in.beta_rad = b;
      in.mach = mach;
      for (double e : g.elevator) {
        in.controls.elevator_rad = e;
        pts.push_back(sample(m, in));
      }
      in.controls.elevator_rad = 0;
      in.controls.aileron_rad = g.aileron;
      pts.push_back(sample(m, in));
      in.controls.aileron_rad = 0;
      in.controls.rudder_rad = g.rudder;
      pts.push_back(sample(m, in));
    }
  }
  return pts;
}

// The nine rate derivatives (the models are linear in the rates) at beta 0, elevator 0.
inline const std::vector<std::pair<int, AeroVariable>>& rate_terms() {
  static const std::vector<std::pair<int, AeroVariable>> t = {
      {0, AeroVariable::q_hat}, {2, AeroVariable::q_hat}, {4, AeroVariable::q_hat},
      {1, AeroVariable::p_hat}, {1, AeroVariable::r_hat}, {3, AeroVariable::p_hat},
      {3, AeroVariable::r_hat}, {5, AeroVariable::p_hat}, {5, AeroVariable::r_hat}};
  return t;
}

inline double rate_derivative(const AeroModel& m, AeroInput in, int c, AeroVariable rate) {
  const AeroCoefficients c0 = m.evaluate(in);
  set(in, rate, 1.0);
  const AeroCoefficients c1 = m.evaluate(in);
  const double v0[6] = {c0.CX, c0.CY, c0.CZ, c0.Cl, c0.Cm, c0.Cn};
  const double v1[6] = {c1.CX, c1.CY, c1.CZ, c1.Cl, c1.Cm, c1.Cn};
  return v1[c] - v0[c];
}

inline std::vector<DerivativePoint> derivative_points(const AeroModel& m,
                                                      const std::vector<double>& alpha,
                                                      double mach = 0.4) {
  std::vector<DerivativePoint> d;
  for (double a : alpha) {
    for (const auto& [c, rate] : rate_terms()) {
      DerivativePoint p;
      p.input.alpha_rad = a;
      p.input.mach = mach;
      p.coefficient = c;
      p.rate = rate;
      p.value = rate_derivative(m, p.input, c, rate);
      d.push_back(p);
    }
  }
  return d;
}

// The F-16 surrogate structure: every coefficient S(alpha, beta, elevator) + aileron S(alpha,
// beta) + rudder S(alpha, beta) (the aileron and rudder terms only for CY, Cl, Cn) + the rate
// terms as functions of alpha.
inline ModelSpec f16_spec(const Grid& knots) {
  ModelSpec s;
  s.axes = {{AeroVariable::alpha, knots.alpha},
            {AeroVariable::beta, knots.beta},
            {AeroVariable::elevator, knots.elevator}};
  const std::vector<AeroVariable> abe = {AeroVariable::alpha, AeroVariable::beta,
                                         AeroVariable::elevator};
  const std::vector<AeroVariable> ab = {AeroVariable::alpha, AeroVariable::beta};
  for (int c = 0; c < kCoefficientCount; ++c) {
    s.terms.push_back({c, abe, std::nullopt});
    if (is_lateral(c)) {
      s.terms.push_back({c, ab, AeroVariable::aileron});
      s.terms.push_back({c, ab, AeroVariable::rudder});
    }
  }
  for (const auto& [c, rate] : rate_terms()) s.terms.push_back({c, {AeroVariable::alpha}, rate});
  return s;
}

}  // namespace vft::surrogate::testing
