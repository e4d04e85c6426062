// The B-spline basis, the tensor-product model's evaluation and analytic derivatives, the fit
// (exactness on the spline space, robustness to outliers, symmetry) and the validity box.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/units.hpp"
#include "surrogate/fit.hpp"

namespace vft::surrogate {
namespace {

TEST(CubicBspline, PartitionOfUnityAndDerivativesOnAnUnevenGrid) {
  const CubicBsplineBasis b({-1.0, -0.3, 0.0, 0.7, 2.0, 2.1});
  EXPECT_EQ(b.size(), 8);
  for (double x = -1.0; x <= 2.1; x += 0.01237) {
    const BasisAt at = b.evaluate(x);
    double sum = 0, dsum = 0;
    for (int a = 0; a < 4; ++a) {
      EXPECT_GE(at.value[static_cast<std::size_t>(a)], -1e-15);
      sum += at.value[static_cast<std::size_t>(a)];
      dsum += at.derivative[static_cast<std::size_t>(a)];
    }
    EXPECT_NEAR(sum, 1.0, 1e-14) << x;  // partition of unity
    EXPECT_NEAR(dsum, 0.0, 1e-12) << x;
    // Each derivative against central differences of the basis values (step 1e-6: the basis is
    // a cubic polynomial in the interval, truncation ~1e-12 x |B'''|, round-off ~1e-10).
    const double h = 1e-6;
    const BasisAt lo = b.evaluate(x - h), hi = b.evaluate(x + h);
    if (lo.first != at.first || hi.first != at.first) continue;  // straddles a breakpoint
    for (std::size_t a = 0; a < 4; ++a) {
      EXPECT_NEAR(at.derivative[a], (hi.value[a] - lo.value[a]) / (2 * h), 1e-7) << x;
    }
  }
  EXPECT_FALSE(b.symmetric_about_zero());
  EXPECT_TRUE(CubicBsplineBasis({-2, -1, 0, 1, 2}).symmetric_about_zero());
  EXPECT_THROW(CubicBsplineBasis({0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(CubicBsplineBasis({1.0}), std::invalid_argument);
}

// A cubic in alpha times a quadratic in Mach plus a term linear in the aileron: inside the
// spline space, so a fit without smoothing and without robust loss must reproduce it.
double smooth_cx(double a, double m, double ail) {
  return 0.1 - 0.4 * a + 2.0 * a * a - 1.5 * a * a * a + 0.3 * m * m * a + ail * (0.2 - 0.5 * a);
}

ModelSpec am_spec() {
  ModelSpec s;
  s.axes = {{AeroVariable::alpha, {-0.2, 0.0, 0.15, 0.4, 0.8}},
            {AeroVariable::mach, {0.2, 0.5, 0.9}}};
  s.terms = {{0, {AeroVariable::alpha, AeroVariable::mach}, std::nullopt},
             {0, {AeroVariable::alpha}, AeroVariable::aileron},
             {0, {AeroVariable::alpha}, AeroVariable::q_hat}};
  return s;
}

Dataset am_data(int n_alpha, int n_mach) {
  Dataset d;
  for (int i = 0; i < n_alpha; ++i) {
    for (int j = 0; j < n_mach; ++j) {
      for (double ail : {0.0, 0.3}) {
        StaticPoint p;
        p.input.alpha_rad = -0.2 + 1.0 * i / (n_alpha - 1);
        p.input.mach = 0.2 + 0.7 * j / (n_mach - 1);
        p.input.controls.aileron_rad = ail;
        p.value[0] = smooth_cx(p.input.alpha_rad, p.input.mach, ail);
        d.points.push_back(p);
      }
    }
  }
  for (int i = 0; i < n_alpha; ++i) {
    DerivativePoint q;
    q.input.alpha_rad = -0.2 + 1.0 * i / (n_alpha - 1);
    q.input.mach = 0.5;
    q.coefficient = 0;
    q.rate = AeroVariable::q_hat;
    q.value = 3.0 - 4.0 * q.input.alpha_rad * q.input.alpha_rad;
    d.derivatives.push_back(q);
  }
  return d;
}

TEST(SurrogateFit, ReproducesAFunctionOfTheSplineSpaceExactly) {
  FitOptions opt;
  opt.smoothing = 0;
  opt.loss = RobustLoss::none;
  FitSummary summary;
  const SurrogateModel m = fit_model(am_spec(), am_data(21, 7), opt, &summary);
  ASSERT_EQ(summary.parts.size(), 2u);  // CX static, CX_q_hat
  double worst = 0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ua(-0.2, 0.8), um(0.2, 0.9), ud(-0.4, 0.4);
  for (int k = 0; k < 200; ++k) {
    AeroInput in;
    in.alpha_rad = ua(rng);
    in.mach = um(rng);
    in.controls.aileron_rad = ud(rng);
    in.q_hat = ud(rng);
    const double ref = smooth_cx(in.alpha_rad, in.mach, in.controls.aileron_rad) +
                       in.q_hat * (3.0 - 4.0 * in.alpha_rad * in.alpha_rad);
    worst = std::max(worst, std::fabs(m.evaluate(in)[0] - ref));
  }
  // Linear least squares on a well-posed system: round-off of the normal equations only.
  EXPECT_LT(worst, 1e-9);
}

TEST(SurrogateFit, SmoothingKeepsAnUnderdeterminedFitCloseAndDefined) {
  // Fewer data alphas than basis functions: the penalty fixes the free coefficients.
  FitOptions opt;
  opt.loss = RobustLoss::none;
  const SurrogateModel m = fit_model(am_spec(), am_data(5, 3), opt);
  AeroInput in;
  in.alpha_rad = 0.33;
  in.mach = 0.6;
  // 5 alphas 0.25 apart for a cubic: a smoothed interpolant within a few % of the curve's range.
  EXPECT_NEAR(m.evaluate(in)[0], smooth_cx(0.33, 0.6, 0), 0.02);
}

TEST(SurrogateFit, RobustLossDownWeightsOutliers) {
  Dataset d = am_data(41, 7);
  // Every 13th point is an "unconverged run": off by 30 % of the coefficient's range.
  int bad = 0;
  for (std::size_t i = 0; i < d.points.size(); i += 13, ++bad) d.points[i].value[0] += 0.5;
  ASSERT_GT(bad, 20);
  std::vector<StaticPoint> clean = am_data(41, 7).points;
  auto rms_on_clean = [&](RobustLoss loss) {
    FitOptions opt;
    opt.loss = loss;
    const SurrogateAeroModel m(fit_model(am_spec(), d, opt), {}, "t");
    return measure_errors(m, clean).rms[0];
  };
  const double plain = rms_on_clean(RobustLoss::none);
  const double huber = rms_on_clean(RobustLoss::huber);
  const double cauchy = rms_on_clean(RobustLoss::cauchy);
  // The outliers shift a plain least-squares fit by about their mean (0.5 / 13 ~ 0.04); Huber
  // bounds their influence (linear beyond 2 % of range), Cauchy nearly removes it.
  EXPECT_GT(plain, 0.02);
  EXPECT_LT(huber, plain / 3);
  EXPECT_LT(cauchy, plain / 10);
}

ModelSpec lateral_spec() {
  ModelSpec s;
  s.axes = {{AeroVariable::alpha, {-0.2, 0.1, 0.4, 0.8}},
            {AeroVariable::beta, {-0.5, -0.2, 0.0, 0.2, 0.5}}};
  s.terms = {{3, {AeroVariable::alpha, AeroVariable::beta}, std::nullopt},
             {3, {AeroVariable::alpha, AeroVariable::beta}, AeroVariable::aileron},
             {4, {AeroVariable::alpha, AeroVariable::beta}, std::nullopt}};
  return s;
}

Dataset lateral_data() {
  Dataset d;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (double a = -0.2; a <= 0.8001; a += 0.1) {
    for (double b = -0.5; b <= 0.5001; b += 0.1) {
      for (double ail : {0.0, 0.2}) {
        StaticPoint p;
        p.input.alpha_rad = a;
        p.input.beta_rad = b;
        p.input.controls.aileron_rad = ail;
        // Slightly asymmetric noisy data: the symmetric fit must still be exactly odd / even.
        p.value[3] = -0.1 * b * (1 + a) + 0.05 * b * b + ail * (0.3 - 0.1 * b * b) + noise(rng);
        p.value[4] = 0.2 - a + 0.4 * b * b + 0.02 * b + noise(rng);
        d.points.push_back(p);
      }
    }
  }
  return d;
}

TEST(SurrogateFit, SymmetryMakesLateralCoefficientsOddAndLongitudinalEvenInBeta) {
  const SurrogateModel m = fit_model(lateral_spec(), lateral_data(), FitOptions{});
  for (double a : {-0.1, 0.23, 0.61}) {
    for (double b : {0.0, 0.07, 0.31, 0.5}) {
      for (double ail : {0.0, 0.15}) {
        AeroInput in, mirror;
        in.alpha_rad = mirror.alpha_rad = a;
        in.beta_rad = b;
        mirror.beta_rad = -b;
        in.controls.aileron_rad = ail;
        mirror.controls.aileron_rad = -ail;
        const auto c = m.evaluate(in), cm = m.evaluate(mirror);
        EXPECT_NEAR(c[3], -cm[3], 1e-14) << a << " " << b;  // Cl odd in (beta, aileron)
        EXPECT_NEAR(c[4], cm[4], 1e-14) << a << " " << b;   // Cm even
      }
    }
  }
  ModelSpec s = lateral_spec();
  s.axes[1].breakpoints = {-0.5, -0.1, 0.0, 0.2, 0.5};
  EXPECT_THROW(fit_model(s, lateral_data(), FitOptions{}), std::invalid_argument);
  s.symmetric_configuration = false;
  EXPECT_NO_THROW(fit_model(s, lateral_data(), FitOptions{}));
}

// Analytic derivatives of every input against central differences, 1e-6 relative (issue 9).
TEST(SurrogateModel, AnalyticJacobianMatchesCentralDifferences) {
  ModelSpec s = lateral_spec();
  s.axes.push_back({AeroVariable::mach, {0.2, 0.9}});
  s.axes.push_back({AeroVariable::elevator, {-0.4, 0.4}});
  s.terms.push_back(
      {2,
       {AeroVariable::alpha, AeroVariable::beta, AeroVariable::mach, AeroVariable::elevator},
       std::nullopt});
  s.terms.push_back({5, {AeroVariable::alpha, AeroVariable::mach}, AeroVariable::r_hat});
  Dataset d = lateral_data();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& p : d.points) {
    p.input.mach = 0.55 + 0.35 * u(rng);
    p.input.controls.elevator_rad = 0.4 * u(rng);
    p.value[2] = -p.input.alpha_rad * 4 + std::sin(3 * p.input.beta_rad) * p.input.mach +
                 0.3 * p.input.controls.elevator_rad * (1 + p.input.alpha_rad);
  }
  for (double a = -0.2; a <= 0.8; a += 0.1) {
    for (double m : {0.2, 0.6, 0.9}) {
      DerivativePoint q;
      q.input.alpha_rad = a;
      q.input.mach = m;
      q.coefficient = 5;
      q.rate = AeroVariable::r_hat;
      q.value = -0.3 - a * m;
      d.derivatives.push_back(q);
    }
  }
  const SurrogateAeroModel model(fit_model(s, d, FitOptions{}), {}, "t");
  std::uniform_real_distribution<double> ua(-0.19, 0.79), ub(-0.49, 0.49), um(0.21, 0.89),
      ue(-0.39, 0.39);
  int checked = 0;
  for (int k = 0; k < 100; ++k) {
    AeroInput in;
    in.alpha_rad = ua(rng);
    in.beta_rad = ub(rng);
    in.mach = um(rng);
    in.controls.elevator_rad = ue(rng);
    in.controls.aileron_rad = 0.3 * u(rng);
    in.r_hat = 0.1 * u(rng);
    const AeroJacobian j = model.jacobian(in);
    for (int v = 0; v < kAeroVariableCount; ++v) {
      const auto var = static_cast<AeroVariable>(v);
      // Step 1e-6: the splines are cubic between breakpoints (truncation ~1e-13 |f'''|),
      // round-off ~1e-16 / 1e-6 = 1e-10 relative; points within a step of a breakpoint are
      // skipped (the third derivative jumps there).
      const double h = 1e-6;
      AeroInput lo = in, hi = in;
      set(lo, var, get(in, var) - h);
      set(hi, var, get(in, var) + h);
      bool near_breakpoint = false;
      for (const Axis& ax : model.model().axes()) {
        if (ax.variable != var) continue;
        for (double bp : ax.basis.breakpoints())
          near_breakpoint |= std::fabs(get(in, var) - bp) < 2 * h;
      }
      if (near_breakpoint) continue;
      const AeroCoefficients cl = model.evaluate(lo), ch = model.evaluate(hi);
      const double dl[6] = {cl.CX, cl.CY, cl.CZ, cl.Cl, cl.Cm, cl.Cn};
      const double dh[6] = {ch.CX, ch.CY, ch.CZ, ch.Cl, ch.Cm, ch.Cn};
      for (int c = 0; c < 6; ++c) {
        const double fd = (dh[c] - dl[c]) / (2 * h);
        const double an = j(c, v);
        // Relative to the derivative, with a floor of 1e-6 of the coefficient's typical
        // derivative scale (1) for derivatives that are zero.
        EXPECT_LE(std::fabs(an - fd), 1e-6 * std::max(std::fabs(fd), 1.0))
            << "d" << coefficient_name(c) << "/d" << vft::to_string(var) << " " << an << " " << fd;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(SurrogateModel, OutsideTheValidityBoxClampsAndWarnsOnceOrErrors) {
  SurrogateModel m = fit_model(lateral_spec(), lateral_data(), FitOptions{});
  AeroInput in;
  in.alpha_rad = 1.2;  // beyond 0.8
  in.beta_rad = 0.1;
  AeroInput edge = in;
  edge.alpha_rad = 0.8;
  ::testing::internal::CaptureStderr();
  const auto c1 = m.evaluate(in);
  const auto c2 = m.evaluate(in);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(c1, m.evaluate(edge));
  EXPECT_EQ(c1, c2);
  EXPECT_EQ(m.clamp_count(), 2u);
  EXPECT_NE(err.find("alpha_deg = 68.7549 is outside the validity box [-11.4592, 45.8366]"),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find("warning", err.find("warning") + 1), std::string::npos);  // once
  AeroJacobian j;
  m.evaluate(in, j);
  EXPECT_EQ(j(3, static_cast<int>(AeroVariable::alpha)), 0.0);  // clamped: flat
  m.out_of_box = OutOfBox::error;
  EXPECT_THROW(m.evaluate(in), std::domain_error);
  EXPECT_NO_THROW(m.evaluate(edge));
}

TEST(SurrogateFit, CrossValidationMeasuresPredictionError) {
  const Dataset d = lateral_data();
  std::vector<double> per_point;
  const ErrorStats cv = cross_validate(lateral_spec(), d, FitOptions{}, 5, &per_point);
  EXPECT_EQ(cv.count[3], d.points.size());
  EXPECT_EQ(per_point.size(), d.points.size());
  // The data carry N(0, 0.01) noise: a prediction of held-out points cannot beat it, and a
  // smooth model of smooth data does not miss by much more.
  EXPECT_GT(cv.rms[3], 0.008);
  EXPECT_LT(cv.rms[3], 0.02);
  EXPECT_GT(cv.rms[4], 0.008);
  EXPECT_LT(cv.rms[4], 0.02);
}

}  // namespace
}  // namespace vft::surrogate
