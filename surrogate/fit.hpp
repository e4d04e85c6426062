// Fitting a SurrogateModel with Ceres: per coefficient, a robust least-squares problem in the
// B-spline coefficients,
//   min  sum_i rho( (C(x_i) - y_i)^2 )  +  lambda_eff sum (second differences of coefficients)^2
// where rho is Huber's or Cauchy's loss (scale: `robust_scale` times the data's range), which
// down-weights outliers such as unconverged CFD points, and the smoothing penalty runs along
// every axis of every term (it also fixes the coefficients that no data point reaches). The
// static terms of a coefficient (multiplier 1 or a deflection) are fitted together from the
// static points; each rate term (multiplier p_hat, q_hat or r_hat) from the derivative points
// of that coefficient and rate (forced-oscillation derivatives as functions of alpha and Mach).
// Symmetry (symmetric_configuration): CY, Cl, Cn are odd in beta, CX, CZ, Cm even, with the
// parity flipped by an antisymmetric multiplier (aileron, rudder, p_hat, r_hat); the beta
// breakpoints must then be symmetric about 0 and the mirrored coefficients are tied.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "surrogate/model.hpp"

namespace vft::surrogate {

struct AxisSpec {
  AeroVariable variable = AeroVariable::alpha;
  std::vector<double> breakpoints;  // SI
};

struct TermSpec {
  int coefficient = 0;
  std::vector<AeroVariable> variables;  // each must have an AxisSpec
  std::optional<AeroVariable> multiplier;
};

// The model family a spec is fitted as: tensor-product B-splines (fit_model) or Gaussian
// processes over the same terms (surrogate/gaussian_process.hpp).
enum class ModelFamily { bspline, gaussian_process };
std::string_view to_string(ModelFamily f);
std::optional<ModelFamily> model_family_from_string(std::string_view s);

struct ModelSpec {
  std::vector<AxisSpec> axes;
  std::vector<TermSpec> terms;
  bool symmetric_configuration = true;
  ModelFamily family = ModelFamily::bspline;
};

// A static point: inputs (SI) and the six coefficients (NaN where not known).
struct StaticPoint {
  AeroInput input;
  std::array<double, kCoefficientCount> value{
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
};

// A rate derivative dC/d(rate) at a condition (alpha, Mach, ...).
struct DerivativePoint {
  AeroInput input;
  int coefficient = 0;
  AeroVariable rate = AeroVariable::q_hat;
  double value = 0;
};

struct Dataset {
  std::vector<StaticPoint> points;
  std::vector<DerivativePoint> derivatives;
};

enum class RobustLoss { none, huber, cauchy };

enum class GpKernel { matern52, squared_exponential };
std::string_view to_string(GpKernel k);
std::optional<GpKernel> gp_kernel_from_string(std::string_view s);

// Options of the Gaussian-process fit (surrogate/gaussian_process.hpp).
struct GpOptions {
  GpKernel kernel = GpKernel::matern52;
  double noise_floor = 1e-10;         // least noise variance of the scaled targets (nugget)
  double initial_length_scale = 0.3;  // in units of each input axis's range
  int max_iterations = 200;           // L-BFGS iterations per process and start
  int starts = 2;                     // initial length scales x1 and x4 (local optima)
  std::size_t max_points = 2500;      // O(n^3): more points in one process is an error
  // Hyperparameters by maximum likelihood on at most this many of a process's points (a
  // fixed-seed sample; 0: all), the weights on all of them.
  std::size_t likelihood_points = 150;
};

struct FitOptions {
  double smoothing = 1e-4;  // lambda, relative: see fit.cpp (scaled by the data count)
  RobustLoss loss = RobustLoss::huber;
  double robust_scale = 0.02;  // the loss's scale, as a fraction of each coefficient's range
  int max_iterations = 50;
  GpOptions gp;  // ModelFamily::gaussian_process only
};

struct CoefficientFitSummary {
  std::string name;  // "Cm" or "Cm_q_hat" for a rate term group
  std::size_t points = 0;
  std::size_t parameters = 0;
  double rms = 0;      // of the fit residuals
  double range = 0;    // max - min of the data
  double lowest = 0;   // min of the data
  double highest = 0;  // max of the data
  double seconds = 0;
  int iterations = 0;  // Ceres iterations, the plain and the robust solve together
  std::string note;    // e.g. that a rate term is a constant measured at one condition
};

// The RMS relative to what the data span: "0.012 % of range"; where the range is 0 (one point,
// or rows all equal) relative to the value instead, "single value -16.38, RMS 1e-15 of |value|"
// (a percentage of a zero range would read as a perfect fit whatever the RMS).
std::string relative_error_text(const CoefficientFitSummary& s);

// The summary note of a term fitted as a constant (no axes) to rows at `inputs`: "constant over
// alpha and Mach: measured at alpha 2 deg, M 0.6 only" when they are one condition.
std::string constant_term_note(const std::vector<AeroInput>& inputs);

// How far static data depart from the mirror symmetry of a symmetric configuration: over the
// pairs of points that are each other's mirror image (beta, p_hat, r_hat, aileron, rudder
// negated, the other inputs equal), the largest |C(x) - s C(M x)| per coefficient, s = -1 for
// CY, Cl, Cn and +1 for CX, CZ, Cm. A symmetric fit represents only the symmetric part of the
// data: where this is not ~0 (the Stevens-Lewis tables' aileron and rudder tables are functions
// of signed beta and not mirror images, for one), fit the data as asymmetric. Points with their
// mirror images added by add_mirror_images are symmetric by construction.
struct MirrorAsymmetry {
  std::size_t pairs = 0;
  std::array<double, kCoefficientCount> max_abs{};
  std::array<double, kCoefficientCount> range{};  // of the coefficient over all points
  double percent_of_range(int c) const {
    const auto k = static_cast<std::size_t>(c);
    return range[k] > 0 ? 100.0 * max_abs[k] / range[k] : 0.0;
  }
};
MirrorAsymmetry mirror_asymmetry(const std::vector<StaticPoint>& points);

struct FitSummary {
  std::vector<CoefficientFitSummary> parts;
  double seconds = 0;
  MirrorAsymmetry mirror;  // of the static points (fit_model, fit_gaussian_process)
};

// std::invalid_argument for an inconsistent spec (a variable without an axis, odd symmetry on
// a beta grid that is not symmetric, a rate term without derivative points, no points at all).
SurrogateModel fit_model(const ModelSpec& spec, const Dataset& data, const FitOptions& options,
                         FitSummary* summary = nullptr);

// Errors of a model on points (held out or not): RMS per coefficient, as a value and as % of
// the coefficient's range in those points; points without a value are skipped.
struct ErrorStats {
  std::array<double, kCoefficientCount> rms{};
  std::array<double, kCoefficientCount> max_abs{};
  std::array<double, kCoefficientCount> range{};
  std::array<std::size_t, kCoefficientCount> count{};
  double rms_percent_of_range(int c) const {
    const auto k = static_cast<std::size_t>(c);
    return range[k] > 0 ? 100.0 * rms[k] / range[k] : 0.0;
  }
};
ErrorStats measure_errors(const AeroModel& model, const std::vector<StaticPoint>& points);

// k-fold cross-validation of the static part: the points are split into k folds (point i in
// fold i mod k after a fixed-seed shuffle), each fold predicted by a model fitted on the others.
// `range` is that of all points.
ErrorStats cross_validate(const ModelSpec& spec, const Dataset& data, const FitOptions& options,
                          int folds, std::vector<double>* per_point_abs_error = nullptr);

// The distinct values of `v` (1e-9 relative), sorted.
std::vector<double> distinct_values(std::vector<double> v);

// automatic_spec's knots of one variable without given knots: its distinct values (mirrored
// about 0 when `mirror`) when at most 25, else 12 evenly spaced over their range.
std::vector<double> default_knots(const std::vector<double>& values, bool mirror);

// The structure `vft surrogate fit` builds from the data: one static term per coefficient over
// the inputs that vary among alpha, beta, Mach and the first varying deflection (at most four),
// and a rate term S(alpha[, Mach]) per coefficient and rate that has derivative points (without
// the alpha axis when those are at one alpha, without Mach when at one Mach: a constant). Knots
// per variable from `knots` (SI), else the distinct data values when at most 25 (beta mirrored
// about 0 for a symmetric configuration), else 12 evenly spaced. std::invalid_argument when a
// second deflection varies (the automatic structure does not combine them).
ModelSpec automatic_spec(const Dataset& data,
                         const std::map<AeroVariable, std::vector<double>>& knots,
                         bool symmetric_configuration);

// The structure of a fitted model (its axes and terms), to refit it to other data.
ModelSpec spec_of(const SurrogateModel& model, bool symmetric_configuration);

}  // namespace vft::surrogate
