// Known-data acceptance (issue 9): the surrogate fitted to the Stevens-Lewis tables and to the
// NASA TP-1538 tables (alpha <= 45 deg) on every other alpha and beta breakpoint, tested on the
// held-out breakpoints, beside Morelli's global polynomial model (fitted by Morelli to the whole
// of the same subsonic data) on the same points. Target: lower RMS error for every coefficient.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "flightsim/aero/hifi_tp1538_aero.hpp"
#include "flightsim/aero/morelli_aero.hpp"
#include "flightsim/aero/stevens_lewis_aero.hpp"
#include "surrogate/gaussian_process.hpp"
#include "tests/surrogate/f16_data.hpp"

namespace vft::surrogate {
namespace {

using namespace vft::surrogate::testing;

bool contains(const std::vector<double>& v, double x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

struct Outcome {
  ErrorStats surrogate, morelli, gp;
  std::vector<double> rate_sur, rate_mor, rate_gp;  // % of range, per rate_terms()
};

Outcome run(const AeroModel& reference, const Grid& full, const std::string& label) {
  Grid train = full;
  train.alpha = every_other(full.alpha);
  train.beta = every_other(full.beta);
  Dataset data;
  data.points = static_points(reference, full, [&](double a, double b) {
    return contains(train.alpha, a) && contains(train.beta, b);
  });
  data.derivatives = derivative_points(reference, train.alpha);
  FitOptions opt;
  FitSummary summary;
  const SurrogateModel model = fit_model(f16_spec(train), data, opt, &summary);
  const SurrogateAeroModel sur(model, reference.reference(), "surrogate");
  // Held out: every breakpoint node with a held-out alpha or beta, inside Morelli's fit range
  // (alpha -10..45 deg), so that both models are judged where both claim validity.
  const auto test = static_points(reference, full, [&](double a, double b) {
    return (!contains(train.alpha, a) || !contains(train.beta, b)) && a >= -10.0 * units::deg;
  });
  // The Gaussian-process family on the same structure and data (docs/surrogate.md compares).
  ModelSpec gp_spec = f16_spec(train);
  gp_spec.family = ModelFamily::gaussian_process;
  FitSummary gp_summary;
  const GaussianProcessAeroModel gp(fit_gaussian_process(gp_spec, data, opt.gp, &gp_summary),
                                    reference.reference(), "gp");
  const flightsim::MorelliAero morelli;
  Outcome o{measure_errors(sur, test),
            measure_errors(morelli, test),
            measure_errors(gp, test),
            {},
            {},
            {}};
  for (const auto& part : summary.parts) {
    std::cout << fmt::format("  {:<10} {:5} points {:5} parameters {:3} iterations {:.3f} s\n",
                             part.name, part.points, part.parameters, part.iterations,
                             part.seconds);
  }
  std::cout << fmt::format("{}: fit {} static + {} derivative points in {:.2f} s; {} held-out\n",
                           label, data.points.size(), data.derivatives.size(), summary.seconds,
                           test.size());
  std::cout << fmt::format("Gaussian process ({}): fitted in {:.2f} s\n", to_string(opt.gp.kernel),
                           gp_summary.seconds);
  std::cout << "coefficient  B-spline RMS (% range)  Morelli RMS (% range)   GP RMS (% range)\n";
  for (int c = 0; c < kCoefficientCount; ++c) {
    const auto k = static_cast<std::size_t>(c);
    std::cout << fmt::format(
        "{:<12} {:>10.3g} ({:8.3g} %)    {:>10.3g} ({:8.3g} %)  {:>10.3g} ({:8.3g} %)\n",
        coefficient_name(c), o.surrogate.rms[k], o.surrogate.rms_percent_of_range(c),
        o.morelli.rms[k], o.morelli.rms_percent_of_range(c), o.gp.rms[k],
        o.gp.rms_percent_of_range(c));
  }
  // Rate derivatives at the held-out alphas (beta 0).
  for (const auto& [c, rate] : rate_terms()) {
    double s2 = 0, m2 = 0, g2 = 0, lo = INFINITY, hi = -INFINITY;
    int n = 0;
    for (double a : held_out(full.alpha)) {
      if (a < -10.0 * units::deg) continue;
      AeroInput in;
      in.alpha_rad = a;
      in.mach = 0.4;
      const double ref = rate_derivative(reference, in, c, rate);
      s2 += std::pow(rate_derivative(sur, in, c, rate) - ref, 2);
      m2 += std::pow(rate_derivative(morelli, in, c, rate) - ref, 2);
      g2 += std::pow(rate_derivative(gp, in, c, rate) - ref, 2);
      lo = std::min(lo, ref);
      hi = std::max(hi, ref);
      ++n;
    }
    const double range = std::max(hi - lo, 1e-12);
    o.rate_sur.push_back(100 * std::sqrt(s2 / n) / range);
    o.rate_mor.push_back(100 * std::sqrt(m2 / n) / range);
    o.rate_gp.push_back(100 * std::sqrt(g2 / n) / range);
    std::cout << fmt::format("{:<12} {:>25.2f} %  {:>20.2f} %  {:>15.2f} %\n",
                             fmt::format("{}_{}", coefficient_name(c), vft::to_string(rate)),
                             o.rate_sur.back(), o.rate_mor.back(), o.rate_gp.back());
  }
  return o;
}

void expect_better(const Outcome& o, const std::string& label) {
  for (int c = 0; c < kCoefficientCount; ++c) {
    EXPECT_LT(o.surrogate.rms_percent_of_range(c), o.morelli.rms_percent_of_range(c))
        << label << " " << coefficient_name(c);
    // The Gaussian process too, but for the Stevens-Lewis CY: linear in beta and the controls,
    // which the B-splines and Morelli's polynomial represent exactly (0.76 % measured, a process
    // with bounded length scales bends a straight line a little).
    if (label == "Stevens-Lewis" && c == 1) {
      EXPECT_LT(o.gp.rms_percent_of_range(c), 1.0) << label << " GP CY";
    } else {
      EXPECT_LT(o.gp.rms_percent_of_range(c), o.morelli.rms_percent_of_range(c))
          << label << " GP " << coefficient_name(c);
    }
  }
}

TEST(SurrogateKnownData, StevensLewisHeldOutBreakpointsBeatMorelli) {
  const flightsim::StevensLewisAero sl;
  Grid g;
  std::vector<double> alpha, beta;
  for (int i = -2; i <= 9; ++i) alpha.push_back(5.0 * i);
  for (int i = -6; i <= 6; ++i) beta.push_back(5.0 * i);
  g.alpha = deg(alpha);
  g.beta = deg(beta);
  g.elevator = deg({-24, -12, 0, 12, 24});
  expect_better(run(sl, g, "Stevens-Lewis"), "Stevens-Lewis");
}

TEST(SurrogateKnownData, Tp1538HeldOutBreakpointsBeatMorelli) {
  const flightsim::HifiTp1538Aero hifi;
  Grid g;
  g.alpha = deg({-20, -15, -10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45});
  g.beta = deg({-30, -25, -20, -15, -10, -8, -6, -4, -2, 0, 2, 4, 6, 8, 10, 15, 20, 25, 30});
  g.elevator = deg({-25, -10, 0, 10, 25});
  expect_better(run(hifi, g, "NASA TP-1538"), "NASA TP-1538");
}

}  // namespace
}  // namespace vft::surrogate
