// Surrogate model benchmarks (issue 9): the fit of a six-coefficient F-16 model to 10,000
// points, and the evaluation of all six coefficients (with and without the analytic Jacobian)
// beside the Stevens-Lewis tables the model was fitted to; the Gaussian-process family's fit
// (1,000 points: its cost is cubic in the points) and evaluation (mean, Jacobian, variance).
#include <benchmark/benchmark.h>

#include <random>

#include "core/units.hpp"
#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "surrogate/fit.hpp"
#include "surrogate/gaussian_process.hpp"

namespace {

using namespace vft;
using namespace vft::surrogate;

std::vector<double> deg_range(double lo, double step, double hi) {
  std::vector<double> v;
  for (double x = lo; x <= hi + 1e-9; x += step) v.push_back(x * units::deg);
  return v;
}

// The structure of tests/surrogate/f16_data.hpp: every coefficient S(alpha, beta, elevator),
// aileron and rudder terms S(alpha, beta) for CY, Cl, Cn, nine rate terms S(alpha); knots on the
// Stevens-Lewis breakpoints.
ModelSpec spec() {
  ModelSpec s;
  s.axes = {{AeroVariable::alpha, deg_range(-10, 5, 45)},
            {AeroVariable::beta, deg_range(-30, 5, 30)},
            {AeroVariable::elevator, deg_range(-24, 12, 24)}};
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
  const std::pair<int, AeroVariable> rates[] = {
      {0, AeroVariable::q_hat}, {2, AeroVariable::q_hat}, {4, AeroVariable::q_hat},
      {1, AeroVariable::p_hat}, {1, AeroVariable::r_hat}, {3, AeroVariable::p_hat},
      {3, AeroVariable::r_hat}, {5, AeroVariable::p_hat}, {5, AeroVariable::r_hat}};
  for (const auto& [c, rate] : rates) s.terms.push_back({c, {AeroVariable::alpha}, rate});
  return s;
}

// `n` static points at random conditions inside the tables, and the rate derivatives.
Dataset data(const AeroModel& sl, int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> a(-10, 45), b(-30, 30), e(-24, 24), u(-1, 1);
  Dataset d;
  for (int i = 0; i < n; ++i) {
    StaticPoint p;
    p.input.alpha_rad = a(rng) * units::deg;
    p.input.beta_rad = b(rng) * units::deg;
    p.input.controls.elevator_rad = e(rng) * units::deg;
    p.input.controls.aileron_rad = 21.5 * u(rng) * units::deg;
    p.input.controls.rudder_rad = 30 * u(rng) * units::deg;
    const AeroCoefficients c = sl.evaluate(p.input);
    p.value = {c.CX, c.CY, c.CZ, c.Cl, c.Cm, c.Cn};
    d.points.push_back(p);
  }
  for (double alpha : deg_range(-10, 2.5, 45)) {
    for (int c = 0; c < 6; ++c) {
      for (AeroVariable rate : {AeroVariable::p_hat, AeroVariable::q_hat, AeroVariable::r_hat}) {
        AeroInput in;
        in.alpha_rad = alpha;
        const AeroCoefficients c0 = sl.evaluate(in);
        set(in, rate, 1.0);
        const AeroCoefficients c1 = sl.evaluate(in);
        const double v0[6] = {c0.CX, c0.CY, c0.CZ, c0.Cl, c0.Cm, c0.Cn};
        const double v1[6] = {c1.CX, c1.CY, c1.CZ, c1.Cl, c1.Cm, c1.Cn};
        DerivativePoint dp;
        dp.input.alpha_rad = alpha;
        dp.coefficient = c;
        dp.rate = rate;
        dp.value = v1[c] - v0[c];
        d.derivatives.push_back(dp);
      }
    }
  }
  return d;
}

const flightsim::StevensLewisAero& tables() {
  static const flightsim::StevensLewisAero sl;
  return sl;
}

const SurrogateAeroModel& fitted() {
  static const SurrogateAeroModel m(fit_model(spec(), data(tables(), 2000), FitOptions{}),
                                    tables().reference(), "bench");
  return m;
}

std::vector<AeroInput> inputs() {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> a(-5, 30), b(-10, 10), e(-20, 20), u(-1, 1);
  std::vector<AeroInput> v(1024);
  for (AeroInput& in : v) {
    in.alpha_rad = a(rng) * units::deg;
    in.beta_rad = b(rng) * units::deg;
    in.controls.elevator_rad = e(rng) * units::deg;
    in.controls.aileron_rad = 20 * u(rng) * units::deg;
    in.controls.rudder_rad = 20 * u(rng) * units::deg;
    in.p_hat = 0.05 * u(rng);
    in.q_hat = 0.02 * u(rng);
    in.r_hat = 0.02 * u(rng);
  }
  return v;
}

void BM_Fit10000Points(benchmark::State& state) {
  const Dataset d = data(tables(), 10000);
  FitOptions opt;
  for (auto _ : state) {
    SurrogateModel m = fit_model(spec(), d, opt);
    benchmark::DoNotOptimize(m);
  }
  state.counters["points"] = static_cast<double>(d.points.size());
}
BENCHMARK(BM_Fit10000Points)->Unit(benchmark::kSecond)->Iterations(1);

void BM_SurrogateEvaluateSix(benchmark::State& state) {
  const auto& m = fitted();
  const auto in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.evaluate(in[i++ & 1023]));
  }
}
BENCHMARK(BM_SurrogateEvaluateSix);

void BM_SurrogateEvaluateSixWithJacobian(benchmark::State& state) {
  const auto& m = fitted();
  const auto in = inputs();
  std::size_t i = 0;
  AeroJacobian j;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.model().evaluate(in[i++ & 1023], j));
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_SurrogateEvaluateSixWithJacobian);

ModelSpec gp_spec() {
  ModelSpec s = spec();
  s.family = ModelFamily::gaussian_process;
  return s;
}

const GaussianProcessAeroModel& fitted_gp() {
  static const GaussianProcessAeroModel m(
      fit_gaussian_process(gp_spec(), data(tables(), 1000), GpOptions{}), tables().reference(),
      "bench gp");
  return m;
}

void BM_GpFit1000Points(benchmark::State& state) {
  const Dataset d = data(tables(), 1000);
  for (auto _ : state) {
    GaussianProcessModel m = fit_gaussian_process(gp_spec(), d, GpOptions{});
    benchmark::DoNotOptimize(m);
  }
  state.counters["points"] = static_cast<double>(d.points.size());
}
BENCHMARK(BM_GpFit1000Points)->Unit(benchmark::kSecond)->Iterations(1);

void BM_GpEvaluateSix(benchmark::State& state) {
  const auto& m = fitted_gp();
  const auto in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.evaluate(in[i++ & 1023]));
  }
}
BENCHMARK(BM_GpEvaluateSix)->Unit(benchmark::kMicrosecond);

void BM_GpEvaluateSixWithJacobian(benchmark::State& state) {
  const auto& m = fitted_gp();
  const auto in = inputs();
  std::size_t i = 0;
  AeroJacobian j;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.model().evaluate(in[i++ & 1023], j));
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_GpEvaluateSixWithJacobian)->Unit(benchmark::kMicrosecond);

void BM_GpVarianceSix(benchmark::State& state) {
  const auto& m = fitted_gp();
  const auto in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.model().variance(in[i++ & 1023]));
  }
}
BENCHMARK(BM_GpVarianceSix)->Unit(benchmark::kMicrosecond);

void BM_StevensLewisTablesEvaluateSix(benchmark::State& state) {
  const auto& sl = tables();
  const auto in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sl.evaluate(in[i++ & 1023]));
  }
}
BENCHMARK(BM_StevensLewisTablesEvaluateSix);

}  // namespace
