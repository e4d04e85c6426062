// Gaussian-process (kriging) regression: the surrogate's second model family, for comparison
// with the B-splines and for its prediction variance.
//
// The structure is the B-spline model's (ModelSpec): each coefficient is a sum of terms
// m_k(x) f_k(x_k1..x_kd), but each f_k is now a zero-mean Gaussian process with an ARD kernel
// (Matern 5/2 or squared exponential, one length scale per input, a signal variance). The sum is
// one Gaussian process with the kernel
//   K(x, x') = sum_k m_k(x) m_k(x') k_k(x_k, x'_k)  (+ noise variance on the diagonal),
// so a deflection or rate multiplier stays a multiplier (the model is linear in it, as the
// B-spline model is). A term with beta and a symmetric configuration has the symmetrized
// kernel k_s(x, x') = (k(x, x') + s k(x, M x')) / 2, M the mirror image (beta -> -beta), s = -1
// for an odd term, +1 for an even one: every function of that process is exactly odd or even.
//
// Each coefficient's static terms form one process fitted to the static points; each rate term
// one process fitted to its derivative points (as the B-spline fit does). Hyperparameters (log
// length scales, log signal variances, log noise variance above a floor) maximize the marginal
// likelihood of the targets (centred and scaled by their standard deviation), with Ceres'
// line-search L-BFGS on the analytic gradient. Prediction: the posterior mean, and the variance
// of the latent function (noise excluded); for a coefficient the sum of its static part's and
// rate parts' variances (rate parts times the rate squared).
//
// Inputs are in file units (degrees for angles) inside the process, scaled by the spec axes'
// ranges; the validity box is the axes' ranges, with the B-spline model's out-of-box policy.
// Cost: O(n^3) per likelihood evaluation and O(n) per prediction, n the points of a part; the
// fit refuses more than `max_points` points.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "surrogate/fit.hpp"
#include "surrogate/model.hpp"

namespace vft::surrogate {

// One term's process: inputs are columns of its part's point matrix.
struct GpTerm {
  std::vector<int> inputs;  // columns of GpPart::points (kernel inputs)
  int multiplier = -1;      // column of the multiplier, -1 for none
  int beta_input = -1;      // position in `inputs` of beta, -1 for none
  BetaSymmetry beta_symmetry = BetaSymmetry::none;
  double signal_variance = 1;         // of the scaled targets
  std::vector<double> length_scales;  // per input, in units of the input's scale
};

// One process: a coefficient's static part (rate empty) or one rate derivative.
struct GpPart {
  int coefficient = 0;
  std::optional<AeroVariable> rate;
  std::vector<AeroVariable> columns;  // the variables of `points` (file units)
  std::vector<double> column_scales;  // input scale per column (file units; 1 for multipliers)
  std::vector<GpTerm> terms;
  Eigen::MatrixXd points;   // n x columns, file units
  Eigen::VectorXd weights;  // K^-1 (y - mean) / scale
  double mean = 0;          // target = mean + scale * f
  double scale = 1;
  double noise_variance = 1e-10;  // of the scaled targets
  double log_likelihood = 0;      // at the fitted hyperparameters (scaled targets)
  int iterations = 0;
};

// The kernel of one term between two rows of inputs (file units), and its gradient: for testing
// and for the likelihood.
double gp_term_kernel(GpKernel kernel, const GpTerm& term, const GpPart& part, const double* x,
                      const double* y);

// The negative log marginal likelihood of a part's scaled targets `y` as a function of packed
// hyperparameters theta, with its analytic gradient when `gradient` is not null. Each
// hyperparameter is kept inside bounds by a logistic map, log v = lo + (hi - lo) / (1 + e^-t):
// length scales in [0.02, 5] axis ranges, signal variances in [1e-6, 1e3] times their reference
// (the fit's starting value), the noise variance above the floor in [1e-2, 1e10] floors. (Without
// bounds the likelihood of smooth noise-free data grows without end towards very long length
// scales and very large variances, where the covariance is numerically singular.) Per term:
// signal variance, then its length scales; last the noise. Returns false when K is not positive
// definite.
struct GpLikelihood {
  GpKernel kernel = GpKernel::matern52;
  double noise_floor = 1e-10;
  const GpPart* part = nullptr;      // structure and points; hyperparameters come from theta
  Eigen::VectorXd y;                 // scaled targets
  std::vector<double> reference_s2;  // per term; empty: the part's own signal variances

  int parameter_count() const;
  std::vector<double> pack(const GpPart& p) const;
  void unpack(const double* theta, GpPart& p) const;
  bool evaluate(const double* theta, double* value, double* gradient) const;
};

class GaussianProcessModel {
 public:
  GaussianProcessModel() = default;
  // Factorizes each part's covariance (the weights are taken as given, so that a model read
  // back predicts its mean exactly as written). std::invalid_argument if a part is not positive
  // definite or its sizes disagree.
  GaussianProcessModel(GpKernel kernel, std::vector<GpPart> parts,
                       std::vector<std::pair<AeroVariable, std::pair<double, double>>> box);
  GaussianProcessModel(const GaussianProcessModel& o);
  GaussianProcessModel& operator=(const GaussianProcessModel& o);

  GpKernel kernel() const { return kernel_; }
  const std::vector<GpPart>& parts() const { return parts_; }
  // The validity box (SI), per variable.
  const std::vector<std::pair<AeroVariable, std::pair<double, double>>>& box() const {
    return box_;
  }
  std::pair<double, double> validity(AeroVariable v) const;

  std::array<double, kCoefficientCount> evaluate(const AeroInput& in) const;
  std::array<double, kCoefficientCount> evaluate(const AeroInput& in, AeroJacobian& jac) const;
  // The posterior variance of each coefficient (latent, noise excluded).
  std::array<double, kCoefficientCount> variance(const AeroInput& in) const;
  // The posterior covariance of one coefficient between inputs (clamped as by evaluate).
  Eigen::MatrixXd posterior_covariance(int coefficient, const std::vector<AeroInput>& in) const;

  OutOfBox out_of_box = OutOfBox::clamp_warn_once;
  std::size_t clamp_count() const { return clamp_count_.load(std::memory_order_relaxed); }

 private:
  // Clamped SI input and which variables were clamped.
  AeroInput clamp(const AeroInput& in, std::array<bool, kAeroVariableCount>& clamped) const;
  void factorize();

  GpKernel kernel_ = GpKernel::matern52;
  std::vector<GpPart> parts_;
  std::vector<std::pair<AeroVariable, std::pair<double, double>>> box_;
  std::vector<Eigen::LLT<Eigen::MatrixXd>> factors_;
  std::vector<std::vector<double>> rows_;  // each part's points, row-major
  mutable std::atomic<std::size_t> clamp_count_{0};
  mutable std::atomic<bool> warned_{false};
};

// The process model as a core AeroModel.
class GaussianProcessAeroModel final : public AeroModel {
 public:
  GaussianProcessAeroModel(GaussianProcessModel model, ReferenceGeometry reference,
                           std::string name, ModelSource source = {});
  std::string name() const override { return name_; }
  ReferenceGeometry reference() const override { return reference_; }
  AeroCoefficients evaluate(const AeroInput& in) const override;
  AeroJacobian jacobian(const AeroInput& in) const override;  // of the mean, analytic

  const GaussianProcessModel& model() const { return model_; }
  GaussianProcessModel& mutable_model() { return model_; }
  const ModelSource& source() const { return source_; }

 private:
  GaussianProcessModel model_;
  ReferenceGeometry reference_;
  std::string name_;
  ModelSource source_;
};

// The structure of a fitted process model (axes: its validity box), to refit it.
ModelSpec spec_of(const GaussianProcessModel& model, bool symmetric_configuration);

// Fits the processes of `spec` (its axes give the inputs' scales and the validity box; their
// breakpoints are not used otherwise) to `data`. std::invalid_argument as fit_model, and for
// more than options.max_points points in a part.
GaussianProcessModel fit_gaussian_process(const ModelSpec& spec, const Dataset& data,
                                          const GpOptions& options, FitSummary* summary = nullptr);

}  // namespace vft::surrogate
