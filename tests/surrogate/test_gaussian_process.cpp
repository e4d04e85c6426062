// The Gaussian-process family: interpolation of noise-free data with variance ~0 at the data and
// growing away from it, the log-likelihood's analytic gradient against central differences, exact
// beta parity, the mean's analytic Jacobian, the model file round trip and cross-validation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/units.hpp"
#include "surrogate/gaussian_process.hpp"
#include "surrogate/model_file.hpp"

namespace vft::surrogate {
namespace {

// Smooth aerodynamics with the parities of a symmetric aircraft, angles in degrees: CY odd in
// beta, CZ even; CY has an aileron-linear part.
double gp_truth_cz(double a, double b) {
  return -0.08 * a + 0.3 * std::sin(a / 10.0) - 1e-4 * b * b;
}
double gp_truth_cy(double a, double b, double ail) {
  return -0.015 * b * (1 + 0.02 * a) + ail * (0.002 + 1e-4 * a);
}

ModelSpec gp_spec() {
  ModelSpec s;
  s.family = ModelFamily::gaussian_process;
  s.axes = {{AeroVariable::alpha, {-4 * units::deg, 16 * units::deg}},
            {AeroVariable::beta, {-8 * units::deg, 8 * units::deg}}};
  s.terms = {{1, {AeroVariable::alpha, AeroVariable::beta}, std::nullopt},
             {1, {AeroVariable::alpha}, AeroVariable::aileron},
             {2, {AeroVariable::alpha, AeroVariable::beta}, std::nullopt},
             {4, {AeroVariable::alpha}, AeroVariable::q_hat}};
  return s;
}

// alpha -4..16 step 4, beta 0, 4, 8 (mirrored by symmetry in the kernel), aileron 0 and 10 deg;
// Cm_q at the alphas.
Dataset gp_data() {
  Dataset d;
  for (double a = -4; a <= 16; a += 4) {
    for (double b : {0.0, 4.0, 8.0}) {
      for (double ail : {0.0, 10.0}) {
        StaticPoint p;
        p.input.alpha_rad = a * units::deg;
        p.input.beta_rad = b * units::deg;
        p.input.controls.aileron_rad = ail * units::deg;
        p.value[1] = gp_truth_cy(a, b, ail);
        p.value[2] = gp_truth_cz(a, b);
        d.points.push_back(p);
      }
    }
    DerivativePoint q;
    q.input.alpha_rad = a * units::deg;
    q.coefficient = 4;
    q.rate = AeroVariable::q_hat;
    q.value = -5.0 - 0.1 * a;
    d.derivatives.push_back(q);
  }
  return d;
}

const GaussianProcessModel& fitted_gp() {
  static const GaussianProcessModel m = fit_gaussian_process(gp_spec(), gp_data(), GpOptions{});
  return m;
}

AeroInput gp_at(double a_deg, double b_deg, double ail_deg = 0) {
  AeroInput in;
  in.alpha_rad = a_deg * units::deg;
  in.beta_rad = b_deg * units::deg;
  in.controls.aileron_rad = ail_deg * units::deg;
  return in;
}

TEST(GaussianProcess, InterpolatesNoiseFreeDataWithVarianceGrowingAwayFromIt) {
  const GaussianProcessModel& m = fitted_gp();
  const Dataset d = gp_data();
  double worst = 0, worst_sd = 0;
  for (const StaticPoint& p : d.points) {
    const auto v = m.evaluate(p.input);
    const auto var = m.variance(p.input);
    for (std::size_t c : {1u, 2u}) {
      worst = std::max(worst, std::fabs(v[c] - p.value[c]));
      worst_sd = std::max(worst_sd, std::sqrt(var[c]));
    }
  }
  // Noise-free data: the likelihood drives the noise variance to its floor (1e-10 of the
  // targets' variance), so the mean interpolates to ~1e-5 of the data's scale (CZ ~ 1).
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(worst_sd, 1e-4);
  // Between data (alpha 2, beta 2) the standard deviation is larger than at the data, and
  // larger still outside the data's alpha range near the box edge... (alpha 16 is data; use a
  // point half-way in both).
  const double sd_mid = std::sqrt(m.variance(gp_at(2, 2))[2]);
  EXPECT_GT(sd_mid, 10 * worst_sd);
  // The prediction between data is still close to the truth (smooth function).
  EXPECT_NEAR(m.evaluate(gp_at(2, 2))[2], gp_truth_cz(2, 2), 5e-3);
  // CY odd: exactly 0 with zero variance at beta 0 for every alpha (aileron 0).
  EXPECT_EQ(m.evaluate(gp_at(7.3, 0))[1], 0.0);
  EXPECT_LT(m.variance(gp_at(7.3, 0))[1], 1e-20);
  // The rate part: Cm = q_hat * Cm_q(alpha), variance q_hat^2 var(Cm_q).
  AeroInput q = gp_at(6, 0);
  q.q_hat = 0.01;
  EXPECT_NEAR(m.evaluate(q)[4], 0.01 * (-5.0 - 0.6), 1e-6);
  AeroInput q2 = gp_at(6, 0);
  q2.q_hat = 0.02;
  EXPECT_NEAR(m.variance(q2)[4], 4 * m.variance(q)[4], 1e-18);
}

TEST(GaussianProcess, ParityInBetaIsExact) {
  const GaussianProcessModel& m = fitted_gp();
  for (double a : {-3.0, 5.5, 13.0}) {
    for (double b : {1.0, 3.3, 7.0}) {
      const auto p = m.evaluate(gp_at(a, b, 5)), n = m.evaluate(gp_at(a, -b, -5));
      EXPECT_NEAR(p[1], -n[1], 1e-14) << a << " " << b;  // CY odd (aileron antisymmetric)
      EXPECT_NEAR(p[2], n[2], 1e-14) << a << " " << b;   // CZ even
    }
  }
}

TEST(GaussianProcess, LogLikelihoodGradientMatchesCentralDifferences) {
  const Dataset d = gp_data();
  for (GpKernel kernel : {GpKernel::matern52, GpKernel::squared_exponential}) {
    // The CY part (an odd symmetrized term and an aileron-multiplied one) at hyperparameters
    // away from the optimum.
    GpOptions o;
    o.kernel = kernel;
    o.max_iterations = 0;
    const GaussianProcessModel m = fit_gaussian_process(gp_spec(), d, o);
    const GpPart& part = m.parts()[0];
    ASSERT_EQ(part.coefficient, 1);
    ASSERT_EQ(part.terms.size(), 2u);
    GpLikelihood like{kernel, o.noise_floor, &part, {}, {}};
    like.y.resize(static_cast<Eigen::Index>(d.points.size()));
    for (std::size_t i = 0; i < d.points.size(); ++i) {
      like.y(static_cast<Eigen::Index>(i)) = (d.points[i].value[1] - part.mean) / part.scale;
    }
    // Noise variance 1e-2 of the scaled targets: a well-conditioned K, so that the differences'
    // round-off (~1e-16 cond(K) |f| / h) stays below the tolerance.
    GpPart conditioned = part;
    conditioned.noise_variance = 1e-2;
    std::vector<double> theta = like.pack(conditioned);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (double& t : theta) t += u(rng);
    std::vector<double> g(theta.size());
    double f = 0;
    ASSERT_TRUE(like.evaluate(theta.data(), &f, g.data()));
    for (std::size_t k = 0; k < theta.size(); ++k) {
      // Step 1e-4 in the bounded parameters: truncation ~2e-9 |f'''|, round-off ~1e-10.
      const double h = 1e-4;
      std::vector<double> lo = theta, hi = theta;
      lo[k] -= h;
      hi[k] += h;
      double flo = 0, fhi = 0;
      ASSERT_TRUE(like.evaluate(lo.data(), &flo, nullptr));
      ASSERT_TRUE(like.evaluate(hi.data(), &fhi, nullptr));
      const double fd = (fhi - flo) / (2 * h);
      EXPECT_NEAR(g[k], fd, 1e-6 * std::max(1.0, std::fabs(fd)))
          << to_string(kernel) << " parameter " << k;
    }
  }
}

TEST(GaussianProcess, AnalyticJacobianOfTheMeanMatchesCentralDifferences) {
  const GaussianProcessModel& m = fitted_gp();
  AeroInput in = gp_at(5.3, 2.7, 4.0);
  in.q_hat = 0.01;
  AeroJacobian jac;
  const auto v = m.evaluate(in, jac);
  EXPECT_EQ(v, m.evaluate(in));
  for (AeroVariable var :
       {AeroVariable::alpha, AeroVariable::beta, AeroVariable::aileron, AeroVariable::q_hat}) {
    const double h = 1e-6;
    AeroInput lo = in, hi = in;
    set(lo, var, get(in, var) - h);
    set(hi, var, get(in, var) + h);
    const auto a = m.evaluate(lo), b = m.evaluate(hi);
    for (int c : {1, 2, 4}) {
      const double fd = (b[static_cast<std::size_t>(c)] - a[static_cast<std::size_t>(c)]) / (2 * h);
      EXPECT_NEAR(jac(c, static_cast<int>(var)), fd, 1e-6 * std::max(1.0, std::fabs(fd)))
          << coefficient_name(c) << " d/d" << vft::to_string(var);
    }
  }
}

TEST(GaussianProcess, ModelFileRoundTripAndCrossValidation) {
  const GaussianProcessAeroModel m(fitted_gp(), {}, "gp test", {"test", "gp data", "", 36, 6});
  const auto path = std::filesystem::temp_directory_path() /
                    ("vft-gp-" + std::to_string(static_cast<long>(::getpid())) + ".json");
  write_model_file(path, m);
  EXPECT_EQ(model_file_family(path), ModelFamily::gaussian_process);
  const auto back = read_aero_model_file(path);
  EXPECT_THROW(read_model_file(path), InputError);  // a B-spline reader refuses it, naming why
  const auto* gp = dynamic_cast<const GaussianProcessAeroModel*>(back.get());
  ASSERT_NE(gp, nullptr);
  for (const AeroInput& in : {gp_at(2, 2, 3), gp_at(11, -5, -7), gp_at(-4, 8)}) {
    const AeroCoefficients a = m.evaluate(in), b = back->evaluate(in);
    EXPECT_EQ(a.CY, b.CY);
    EXPECT_EQ(a.CZ, b.CZ);
    EXPECT_EQ(m.model().variance(in), gp->model().variance(in));
  }
  std::filesystem::remove(path);

  // k-fold cross-validation runs the family of the spec: the held-out points' RMS of the smooth
  // CZ is small but not zero.
  FitOptions fo;
  const ErrorStats cv = cross_validate(gp_spec(), gp_data(), fo, 3);
  EXPECT_GT(cv.rms[2], 0.0);
  EXPECT_LT(cv.rms_percent_of_range(2), 5.0);
}

}  // namespace
}  // namespace vft::surrogate
