#include "surrogate/gaussian_process.hpp"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <stdexcept>

namespace vft::surrogate {

namespace {

constexpr double kGpSqrt5 = 2.23606797749978969641;
constexpr double kGpLog2Pi = 1.83787706640934548356;

// The stationary kernel's value at squared scaled distance r2 (signal variance 1) and its
// derivative with respect to r2 (finite at 0 for both kernels).
struct KernelAt {
  double value;
  double d_r2;
};

KernelAt gp_base(GpKernel kernel, double r2) {
  if (kernel == GpKernel::squared_exponential) {
    const double e = std::exp(-0.5 * r2);
    return {e, -0.5 * e};
  }
  const double r = std::sqrt(r2);
  const double e = std::exp(-kGpSqrt5 * r);
  return {(1.0 + kGpSqrt5 * r + 5.0 / 3.0 * r2) * e, -5.0 / 6.0 * (1.0 + kGpSqrt5 * r) * e};
}

// Squared scaled distance between rows x and y over a term's inputs; `mirror` negates y's beta.
double gp_r2(const GpTerm& t, const GpPart& p, const double* x, const double* y, bool mirror) {
  double r2 = 0;
  for (std::size_t j = 0; j < t.inputs.size(); ++j) {
    const auto c = static_cast<std::size_t>(t.inputs[j]);
    const double yj = (mirror && static_cast<int>(j) == t.beta_input) ? -y[c] : y[c];
    const double u = (x[c] - yj) / (p.column_scales[c] * t.length_scales[j]);
    r2 += u * u;
  }
  return r2;
}

double gp_symmetry_sign(const GpTerm& t) {
  if (t.beta_input < 0 || t.beta_symmetry == BetaSymmetry::none) return 0.0;
  return t.beta_symmetry == BetaSymmetry::odd ? -1.0 : 1.0;
}

double gp_multiplier(const GpTerm& t, const double* x) {
  return t.multiplier < 0 ? 1.0 : x[t.multiplier];
}

// The part's full covariance between two rows (signal variances included, no noise).
double gp_covariance(GpKernel kernel, const GpPart& p, const double* x, const double* y) {
  double k = 0;
  for (const GpTerm& t : p.terms) {
    k += gp_multiplier(t, x) * gp_multiplier(t, y) * gp_term_kernel(kernel, t, p, x, y);
  }
  return k;
}

// Row i of the part's point matrix as a contiguous array (Eigen's default is column-major).
std::vector<double> gp_row(const GpPart& p, Eigen::Index i) {
  std::vector<double> r(static_cast<std::size_t>(p.points.cols()));
  for (Eigen::Index c = 0; c < p.points.cols(); ++c)
    r[static_cast<std::size_t>(c)] = p.points(i, c);
  return r;
}

Eigen::MatrixXd gp_rows(const GpPart& p) {
  // Row-major copy: rows contiguous.
  return p.points.transpose();  // columns of the result are the rows
}

Eigen::MatrixXd gp_covariance_matrix(GpKernel kernel, const GpPart& p) {
  const Eigen::MatrixXd rows = gp_rows(p);
  const Eigen::Index n = p.points.rows();
  Eigen::MatrixXd K(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      const double k = gp_covariance(kernel, p, rows.col(i).data(), rows.col(j).data());
      K(i, j) = k;
      K(j, i) = k;
    }
    K(i, i) += p.noise_variance;
  }
  return K;
}

// The likelihood for Ceres, keeping the best point evaluated (a line search that ends in a
// numerical failure leaves Ceres' parameters at the start).
class GpNegativeLogLikelihood final : public ceres::FirstOrderFunction {
 public:
  GpNegativeLogLikelihood(const GpLikelihood& l, std::vector<double>& best, double& best_value)
      : l_(l), best_(best), best_value_(best_value) {}
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    if (!l_.evaluate(parameters, cost, gradient)) return false;
    if (*cost < best_value_) {
      best_value_ = *cost;
      best_.assign(parameters, parameters + l_.parameter_count());
    }
    return true;
  }
  int NumParameters() const override { return l_.parameter_count(); }

 private:
  const GpLikelihood& l_;
  std::vector<double>& best_;
  double& best_value_;
};

}  // namespace

std::string_view to_string(GpKernel k) {
  return k == GpKernel::squared_exponential ? "squared_exponential" : "matern52";
}

std::optional<GpKernel> gp_kernel_from_string(std::string_view s) {
  if (s == "matern52") return GpKernel::matern52;
  if (s == "squared_exponential") return GpKernel::squared_exponential;
  return std::nullopt;
}

double gp_term_kernel(GpKernel kernel, const GpTerm& t, const GpPart& p, const double* x,
                      const double* y) {
  const double s = gp_symmetry_sign(t);
  double k = gp_base(kernel, gp_r2(t, p, x, y, false)).value;
  if (s != 0.0) k = 0.5 * (k + s * gp_base(kernel, gp_r2(t, p, x, y, true)).value);
  return t.signal_variance * k;
}

// ---------------------------------------------------------------------------------------------
// Likelihood

int GpLikelihood::parameter_count() const {
  int n = 1;
  for (const GpTerm& t : part->terms) n += 1 + static_cast<int>(t.inputs.size());
  return n;
}

namespace {

constexpr double kGpLengthLo = -3.912023005428146;  // log 0.02
constexpr double kGpLengthHi = 1.6094379124341003;  // log 5
constexpr double kGpS2Lo = -13.815510557964274;     // log 1e-6
constexpr double kGpS2Hi = 6.907755278982137;       // log 1e3
constexpr double kGpNoiseLo = -4.605170185988091;   // log 1e-2
constexpr double kGpNoiseHi = 23.025850929940457;   // log 1e10

double gp_logistic(double t) { return 1.0 / (1.0 + std::exp(-t)); }

// log v = lo + (hi - lo) s(t): the value, and d(log v)/dt.
std::pair<double, double> gp_bounded(double t, double lo, double hi) {
  const double s = gp_logistic(t);
  return {lo + (hi - lo) * s, (hi - lo) * s * (1.0 - s)};
}

double gp_unbounded(double log_v, double lo, double hi) {
  const double s = std::clamp((log_v - lo) / (hi - lo), 1e-9, 1.0 - 1e-9);
  return std::log(s / (1.0 - s));
}

}  // namespace

std::vector<double> GpLikelihood::pack(const GpPart& p) const {
  std::vector<double> theta;
  for (std::size_t k = 0; k < p.terms.size(); ++k) {
    const GpTerm& t = p.terms[k];
    const double ref =
        std::log(reference_s2.empty() ? part->terms[k].signal_variance : reference_s2[k]);
    theta.push_back(gp_unbounded(std::log(t.signal_variance), ref + kGpS2Lo, ref + kGpS2Hi));
    for (double l : t.length_scales) {
      theta.push_back(gp_unbounded(std::log(l), kGpLengthLo, kGpLengthHi));
    }
  }
  const double lf = std::log(noise_floor);
  theta.push_back(gp_unbounded(std::log(std::max(p.noise_variance - noise_floor, 1e-300)),
                               lf + kGpNoiseLo, lf + kGpNoiseHi));
  return theta;
}

void GpLikelihood::unpack(const double* theta, GpPart& p) const {
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.terms.size(); ++i) {
    GpTerm& t = p.terms[i];
    const double ref =
        std::log(reference_s2.empty() ? part->terms[i].signal_variance : reference_s2[i]);
    t.signal_variance = std::exp(gp_bounded(theta[k++], ref + kGpS2Lo, ref + kGpS2Hi).first);
    for (double& l : t.length_scales) {
      l = std::exp(gp_bounded(theta[k++], kGpLengthLo, kGpLengthHi).first);
    }
  }
  const double lf = std::log(noise_floor);
  p.noise_variance =
      noise_floor + std::exp(gp_bounded(theta[k], lf + kGpNoiseLo, lf + kGpNoiseHi).first);
}

bool GpLikelihood::evaluate(const double* theta, double* value, double* gradient) const {
  GpPart p = *part;
  unpack(theta, p);
  for (std::size_t i = 0, n = static_cast<std::size_t>(parameter_count()); i < n; ++i) {
    if (!std::isfinite(theta[i])) return false;
  }
  const Eigen::Index n = p.points.rows();
  const Eigen::MatrixXd K = gp_covariance_matrix(kernel, p);
  const Eigen::LLT<Eigen::MatrixXd> llt(K);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::VectorXd alpha = llt.solve(y);
  const Eigen::MatrixXd L = llt.matrixL();
  double log_det = 0;
  for (Eigen::Index i = 0; i < n; ++i) log_det += 2.0 * std::log(L(i, i));
  *value = 0.5 * y.dot(alpha) + 0.5 * log_det + 0.5 * static_cast<double>(n) * kGpLog2Pi;
  if (!std::isfinite(*value)) return false;
  if (gradient == nullptr) return true;

  // d(NLL)/d(theta) = 0.5 tr(Q dK/dtheta), Q = K^-1 - alpha alpha^T.
  const Eigen::MatrixXd Q = llt.solve(Eigen::MatrixXd::Identity(n, n)) - alpha * alpha.transpose();
  const int np = parameter_count();
  std::vector<double> g(static_cast<std::size_t>(np), 0.0);
  const Eigen::MatrixXd rows = gp_rows(p);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double* xi = rows.col(i).data();
    for (Eigen::Index j = 0; j <= i; ++j) {
      const double* xj = rows.col(j).data();
      const double q = (i == j ? 0.5 : 1.0) * Q(i, j);  // 0.5 tr(Q dK), dK symmetric
      std::size_t k = 0;
      for (const GpTerm& t : p.terms) {
        const double m = gp_multiplier(t, xi) * gp_multiplier(t, xj);
        const double s = gp_symmetry_sign(t);
        // Direct and (symmetric kernels) mirrored contributions.
        double value_sum = 0;
        const std::size_t first_length = k + 1;
        for (int image = 0; image < (s != 0.0 ? 2 : 1); ++image) {
          const bool mirror = image == 1;
          const double w = s == 0.0 ? 1.0 : (mirror ? 0.5 * s : 0.5);
          const KernelAt b = gp_base(kernel, gp_r2(t, p, xi, xj, mirror));
          value_sum += w * b.value;
          for (std::size_t d = 0; d < t.inputs.size(); ++d) {
            const auto c = static_cast<std::size_t>(t.inputs[d]);
            const double yj = (mirror && static_cast<int>(d) == t.beta_input) ? -xj[c] : xj[c];
            const double u = (xi[c] - yj) / (p.column_scales[c] * t.length_scales[d]);
            // d r2 / d log l = -2 u^2
            g[first_length + d] += q * m * t.signal_variance * w * b.d_r2 * (-2.0 * u * u);
          }
        }
        g[k] += q * m * t.signal_variance * value_sum;  // d/d log s2
        k = first_length + t.inputs.size();
      }
    }
  }
  g.back() = 0.5 * (p.noise_variance - noise_floor) * Q.trace();
  // From d/d(log v) to d/d(theta).
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.terms.size(); ++i) {
    const double ref =
        std::log(reference_s2.empty() ? part->terms[i].signal_variance : reference_s2[i]);
    g[k] *= gp_bounded(theta[k], ref + kGpS2Lo, ref + kGpS2Hi).second;
    ++k;
    for (std::size_t d = 0; d < p.terms[i].length_scales.size(); ++d, ++k) {
      g[k] *= gp_bounded(theta[k], kGpLengthLo, kGpLengthHi).second;
    }
  }
  const double lf = std::log(noise_floor);
  g[k] *= gp_bounded(theta[k], lf + kGpNoiseLo, lf + kGpNoiseHi).second;
  for (int i = 0; i < np; ++i) gradient[i] = g[static_cast<std::size_t>(i)];
  return true;
}

// ---------------------------------------------------------------------------------------------
// Model

GaussianProcessModel::GaussianProcessModel(
    GpKernel kernel, std::vector<GpPart> parts,
    std::vector<std::pair<AeroVariable, std::pair<double, double>>> box)
    : kernel_(kernel), parts_(std::move(parts)), box_(std::move(box)) {
  factorize();
}

GaussianProcessModel::GaussianProcessModel(const GaussianProcessModel& o)
    : out_of_box(o.out_of_box),
      kernel_(o.kernel_),
      parts_(o.parts_),
      box_(o.box_),
      factors_(o.factors_),
      rows_(o.rows_) {}

GaussianProcessModel& GaussianProcessModel::operator=(const GaussianProcessModel& o) {
  if (this != &o) {
    kernel_ = o.kernel_;
    parts_ = o.parts_;
    box_ = o.box_;
    factors_ = o.factors_;
    rows_ = o.rows_;
    out_of_box = o.out_of_box;
    clamp_count_ = 0;
    warned_ = false;
  }
  return *this;
}

void GaussianProcessModel::factorize() {
  factors_.clear();
  rows_.clear();
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const GpPart& p = parts_[k];
    const auto cols = static_cast<std::size_t>(p.points.cols());
    if (p.coefficient < 0 || p.coefficient >= kCoefficientCount || p.columns.size() != cols ||
        p.column_scales.size() != cols || p.weights.size() != p.points.rows() ||
        p.points.rows() == 0) {
      throw std::invalid_argument(fmt::format("Gaussian process part {}: inconsistent sizes", k));
    }
    // A term without inputs is allowed: its kernel is the constant signal variance (a rate
    // derivative measured at one condition, constant over alpha and Mach).
    for (const GpTerm& t : p.terms) {
      if (t.length_scales.size() != t.inputs.size() || t.multiplier >= static_cast<int>(cols) ||
          t.beta_input >= static_cast<int>(t.inputs.size())) {
        throw std::invalid_argument(fmt::format("Gaussian process part {}: bad term", k));
      }
      for (int c : t.inputs) {
        if (c < 0 || c >= static_cast<int>(cols)) {
          throw std::invalid_argument(fmt::format("Gaussian process part {}: bad input", k));
        }
      }
    }
    std::vector<double> rows(static_cast<std::size_t>(p.points.size()));
    for (Eigen::Index i = 0; i < p.points.rows(); ++i) {
      for (Eigen::Index c = 0; c < p.points.cols(); ++c) {
        rows[static_cast<std::size_t>(i * p.points.cols() + c)] = p.points(i, c);
      }
    }
    rows_.push_back(std::move(rows));
    factors_.emplace_back(gp_covariance_matrix(kernel_, p));
    if (factors_.back().info() != Eigen::Success) {
      throw std::invalid_argument(
          fmt::format("Gaussian process part {}: covariance not positive definite", k));
    }
  }
}

std::pair<double, double> GaussianProcessModel::validity(AeroVariable v) const {
  for (const auto& [var, range] : box_) {
    if (var == v) return range;
  }
  return {-INFINITY, INFINITY};
}

AeroInput GaussianProcessModel::clamp(const AeroInput& in,
                                      std::array<bool, kAeroVariableCount>& clamped) const {
  clamped.fill(false);
  AeroInput c = in;
  for (const auto& [v, range] : box_) {
    const double x = get(in, v);
    const auto [lo, hi] = range;
    if (x >= lo && x <= hi) continue;
    const double s = file_scale(v);
    if (out_of_box == OutOfBox::error || std::isnan(x)) {
      throw std::domain_error(
          fmt::format("surrogate model: {} = {:g} is outside the validity box [{:g}, {:g}]",
                      file_name(v), x * s, lo * s, hi * s));
    }
    set(c, v, std::clamp(x, lo, hi));
    clamped[static_cast<std::size_t>(v)] = true;
    clamp_count_.fetch_add(1, std::memory_order_relaxed);
    if (!warned_.exchange(true)) {
      std::cerr << fmt::format(
          "vft surrogate: warning: {} = {:g} is outside the validity box [{:g}, {:g}]; "
          "clamped (warned once per model)\n",
          file_name(v), x * s, lo * s, hi * s);
    }
  }
  return c;
}

namespace {

// A query's values on a part's columns, in file units.
std::vector<double> gp_query(const GpPart& p, const AeroInput& in) {
  std::vector<double> x(p.columns.size());
  for (std::size_t c = 0; c < x.size(); ++c)
    x[c] = get(in, p.columns[c]) * file_scale(p.columns[c]);
  return x;
}

// Value of a part's process at x (mean + scale f) and, when `grad` is given, d/d(column) in
// file units. `rows`: the part's points, row-major (n x columns).
double gp_part_value(GpKernel kernel, const GpPart& p, const double* rows,
                     const std::vector<double>& x, std::vector<double>* grad) {
  const Eigen::Index n = p.points.rows();
  const auto cols = p.columns.size();
  if (grad != nullptr) grad->assign(cols, 0.0);
  // Per term: 1 / (scale x length) of each input, and the multiplier at x.
  constexpr std::size_t kMaxInputs = 8;
  struct Prepared {
    std::array<double, kMaxInputs> inv_h{};
    std::array<std::size_t, kMaxInputs> col{};
    std::size_t dims = 0;
    double mx = 1, s = 0, s2 = 1;
    int beta = -1, multiplier = -1;
  };
  std::array<Prepared, 8> prep;
  const std::size_t terms = std::min<std::size_t>(p.terms.size(), prep.size());
  if (p.terms.size() > prep.size()) throw std::invalid_argument("Gaussian process: > 8 terms");
  for (std::size_t k = 0; k < terms; ++k) {
    const GpTerm& t = p.terms[k];
    Prepared& q = prep[k];
    if (t.inputs.size() > kMaxInputs) throw std::invalid_argument("Gaussian process: > 8 inputs");
    q.dims = t.inputs.size();
    for (std::size_t d = 0; d < q.dims; ++d) {
      q.col[d] = static_cast<std::size_t>(t.inputs[d]);
      q.inv_h[d] = 1.0 / (p.column_scales[q.col[d]] * t.length_scales[d]);
    }
    q.mx = gp_multiplier(t, x.data());
    q.s = gp_symmetry_sign(t);
    q.s2 = t.signal_variance;
    q.beta = t.beta_input;
    q.multiplier = t.multiplier;
  }
  double f = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double* xi = rows + static_cast<std::size_t>(i) * cols;
    const double w = p.weights(i);
    for (std::size_t k = 0; k < terms; ++k) {
      const Prepared& q = prep[k];
      // A term whose multiplier is 0 here adds nothing (but its multiplier's derivative).
      if (q.mx == 0.0 && grad == nullptr) continue;
      const double mi = q.multiplier < 0 ? 1.0 : xi[q.multiplier];
      double kv = 0;
      for (int image = 0; image < (q.s != 0.0 ? 2 : 1); ++image) {
        const bool mirror = image == 1;
        const double iw = q.s == 0.0 ? 1.0 : (mirror ? 0.5 * q.s : 0.5);
        std::array<double, kMaxInputs> u{};
        double r2 = 0;
        for (std::size_t d = 0; d < q.dims; ++d) {
          const double yj =
              (mirror && static_cast<int>(d) == q.beta) ? -xi[q.col[d]] : xi[q.col[d]];
          u[d] = (x[q.col[d]] - yj) * q.inv_h[d];
          r2 += u[d] * u[d];
        }
        const KernelAt b = gp_base(kernel, r2);
        kv += iw * b.value;
        if (grad != nullptr) {
          const double g = w * q.mx * mi * q.s2 * iw * b.d_r2 * 2.0;
          for (std::size_t d = 0; d < q.dims; ++d) (*grad)[q.col[d]] += g * u[d] * q.inv_h[d];
        }
      }
      kv *= q.s2;
      f += w * q.mx * mi * kv;
      if (grad != nullptr && q.multiplier >= 0) {
        (*grad)[static_cast<std::size_t>(q.multiplier)] += w * mi * kv;
      }
    }
  }
  if (grad != nullptr) {
    for (double& g : *grad) g *= p.scale;
  }
  return p.mean + p.scale * f;
}

}  // namespace

std::array<double, kCoefficientCount> GaussianProcessModel::evaluate(const AeroInput& in) const {
  std::array<bool, kAeroVariableCount> clamped;
  const AeroInput c = clamp(in, clamped);
  std::array<double, kCoefficientCount> out{};
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const GpPart& p = parts_[k];
    if (p.rate && get(c, *p.rate) == 0.0) continue;  // a rate part times a zero rate
    const double v = gp_part_value(kernel_, p, rows_[k].data(), gp_query(p, c), nullptr);
    out[static_cast<std::size_t>(p.coefficient)] += p.rate ? get(c, *p.rate) * v : v;
  }
  return out;
}

std::array<double, kCoefficientCount> GaussianProcessModel::evaluate(const AeroInput& in,
                                                                     AeroJacobian& jac) const {
  std::array<bool, kAeroVariableCount> clamped;
  const AeroInput c = clamp(in, clamped);
  std::array<double, kCoefficientCount> out{};
  jac.setZero();
  std::vector<double> grad;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const GpPart& p = parts_[k];
    const double v = gp_part_value(kernel_, p, rows_[k].data(), gp_query(p, c), &grad);
    const double m = p.rate ? get(c, *p.rate) : 1.0;
    out[static_cast<std::size_t>(p.coefficient)] += m * v;
    for (std::size_t q = 0; q < p.columns.size(); ++q) {
      const AeroVariable var = p.columns[q];
      if (clamped[static_cast<std::size_t>(var)]) continue;
      jac(p.coefficient, static_cast<int>(var)) += m * grad[q] * file_scale(var);
    }
    if (p.rate) jac(p.coefficient, static_cast<int>(*p.rate)) += v;
  }
  return out;
}

std::array<double, kCoefficientCount> GaussianProcessModel::variance(const AeroInput& in) const {
  std::array<bool, kAeroVariableCount> clamped;
  const AeroInput c = clamp(in, clamped);
  std::array<double, kCoefficientCount> out{};
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const GpPart& p = parts_[k];
    const std::vector<double> x = gp_query(p, c);
    const Eigen::Index n = p.points.rows();
    Eigen::VectorXd ks(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::vector<double> xi = gp_row(p, i);
      ks(i) = gp_covariance(kernel_, p, x.data(), xi.data());
    }
    const Eigen::VectorXd v = factors_[k].matrixL().solve(ks);
    const double var =
        std::max(0.0, gp_covariance(kernel_, p, x.data(), x.data()) - v.squaredNorm());
    const double m = p.rate ? get(c, *p.rate) : 1.0;
    out[static_cast<std::size_t>(p.coefficient)] += m * m * p.scale * p.scale * var;
  }
  return out;
}

Eigen::MatrixXd GaussianProcessModel::posterior_covariance(int coefficient,
                                                           const std::vector<AeroInput>& in) const {
  const auto m = static_cast<Eigen::Index>(in.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(m, m);
  std::vector<AeroInput> clamped_in;
  std::array<bool, kAeroVariableCount> clamped;
  for (const AeroInput& x : in) clamped_in.push_back(clamp(x, clamped));
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const GpPart& p = parts_[k];
    if (p.coefficient != coefficient) continue;
    Eigen::VectorXd mult(m);
    std::vector<std::vector<double>> xs;
    for (Eigen::Index a = 0; a < m; ++a) {
      const AeroInput& x = clamped_in[static_cast<std::size_t>(a)];
      mult(a) = p.rate ? get(x, *p.rate) : 1.0;
      xs.push_back(gp_query(p, x));
    }
    if (mult.cwiseAbs().maxCoeff() == 0.0) continue;
    const Eigen::Index n = p.points.rows();
    Eigen::MatrixXd ks(n, m);
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::vector<double> xi = gp_row(p, i);
      for (Eigen::Index a = 0; a < m; ++a) {
        ks(i, a) = gp_covariance(kernel_, p, xi.data(), xs[static_cast<std::size_t>(a)].data());
      }
    }
    const Eigen::MatrixXd v = factors_[k].matrixL().solve(ks);
    Eigen::MatrixXd c = -v.transpose() * v;
    for (Eigen::Index a = 0; a < m; ++a) {
      for (Eigen::Index b = 0; b <= a; ++b) {
        const double kab = gp_covariance(kernel_, p, xs[static_cast<std::size_t>(a)].data(),
                                         xs[static_cast<std::size_t>(b)].data());
        c(a, b) += kab;
        if (b != a) c(b, a) = c(a, b);
      }
    }
    out += p.scale * p.scale * (mult * mult.transpose()).cwiseProduct(c);
  }
  return out;
}

ModelSpec spec_of(const GaussianProcessModel& model, bool symmetric_configuration) {
  ModelSpec s;
  s.family = ModelFamily::gaussian_process;
  s.symmetric_configuration = symmetric_configuration;
  for (const auto& [v, range] : model.box()) s.axes.push_back({v, {range.first, range.second}});
  for (const GpPart& p : model.parts()) {
    for (const GpTerm& t : p.terms) {
      TermSpec ts;
      ts.coefficient = p.coefficient;
      for (int c : t.inputs) ts.variables.push_back(p.columns[static_cast<std::size_t>(c)]);
      if (p.rate) {
        ts.multiplier = p.rate;
      } else if (t.multiplier >= 0) {
        ts.multiplier = p.columns[static_cast<std::size_t>(t.multiplier)];
      }
      s.terms.push_back(ts);
    }
  }
  return s;
}

GaussianProcessAeroModel::GaussianProcessAeroModel(GaussianProcessModel model,
                                                   ReferenceGeometry reference, std::string name,
                                                   ModelSource source)
    : model_(std::move(model)),
      reference_(std::move(reference)),
      name_(std::move(name)),
      source_(std::move(source)) {}

AeroCoefficients GaussianProcessAeroModel::evaluate(const AeroInput& in) const {
  return to_aero_coefficients(model_.evaluate(in), reference_);
}

AeroJacobian GaussianProcessAeroModel::jacobian(const AeroInput& in) const {
  AeroJacobian j;
  model_.evaluate(in, j);
  return j;
}

// ---------------------------------------------------------------------------------------------
// Fit

namespace {

struct GpRow {
  AeroInput input;
  double y;
};

// Builds one part's structure from the spec's terms `group` and fits its hyperparameters.
GpPart gp_fit_part(const ModelSpec& spec, const std::vector<const TermSpec*>& group,
                   int coefficient, std::optional<AeroVariable> rate,
                   const std::vector<GpRow>& rows, const std::map<AeroVariable, double>& axis_range,
                   const GpOptions& options, CoefficientFitSummary& summary) {
  const auto t0 = std::chrono::steady_clock::now();
  GpPart p;
  p.coefficient = coefficient;
  p.rate = rate;
  auto column = [&](AeroVariable v, double scale) {
    for (std::size_t c = 0; c < p.columns.size(); ++c) {
      if (p.columns[c] == v) return static_cast<int>(c);
    }
    p.columns.push_back(v);
    p.column_scales.push_back(scale);
    return static_cast<int>(p.columns.size() - 1);
  };
  bool has_constant_term = false;
  for (const TermSpec* ts : group) {
    GpTerm t;
    for (AeroVariable v : ts->variables) {
      const auto it = axis_range.find(v);
      if (it == axis_range.end()) {
        throw std::invalid_argument(
            fmt::format("surrogate spec: term of {} uses {}, which has no axis",
                        coefficient_name(ts->coefficient), file_name(v)));
      }
      if (v == AeroVariable::beta) t.beta_input = static_cast<int>(t.inputs.size());
      t.inputs.push_back(column(v, it->second * file_scale(v)));
      t.length_scales.push_back(options.initial_length_scale);
    }
    // A rate part's targets are the derivative itself: its multiplier is applied at prediction.
    const bool multiplied = ts->multiplier && !rate;
    if (multiplied) t.multiplier = column(*ts->multiplier, 1.0);
    if (spec.symmetric_configuration && t.beta_input >= 0) {
      const bool odd =
          is_lateral(ts->coefficient) != (ts->multiplier && is_antisymmetric(*ts->multiplier));
      t.beta_symmetry = odd ? BetaSymmetry::odd : BetaSymmetry::even;
    }
    // The targets' mean is taken out only where a term can carry a constant: not multiplied,
    // and not odd in beta (an odd process is 0 at beta 0).
    has_constant_term = has_constant_term || (!multiplied && t.beta_symmetry != BetaSymmetry::odd);
    p.terms.push_back(std::move(t));
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  if (rows.size() > options.max_points) {
    throw std::invalid_argument(fmt::format(
        "Gaussian-process fit of {}: {} points, at most {} (the fit costs n^3; use the B-spline "
        "family or fewer points)",
        summary.name, rows.size(), options.max_points));
  }
  p.points.resize(n, static_cast<Eigen::Index>(p.columns.size()));
  Eigen::VectorXd y(n);
  double lo = INFINITY, hi = -INFINITY, sum = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const GpRow& r = rows[static_cast<std::size_t>(i)];
    for (std::size_t c = 0; c < p.columns.size(); ++c) {
      const AeroVariable v = p.columns[c];
      p.points(i, static_cast<Eigen::Index>(c)) = get(r.input, v) * file_scale(v);
    }
    y(i) = r.y;
    lo = std::min(lo, r.y);
    hi = std::max(hi, r.y);
    sum += r.y;
  }
  p.mean = has_constant_term ? sum / static_cast<double>(n) : 0.0;
  double var = 0;
  for (Eigen::Index i = 0; i < n; ++i) var += (y(i) - p.mean) * (y(i) - p.mean);
  var /= static_cast<double>(n);
  p.scale = var > 0 ? std::sqrt(var) : std::max(std::fabs(p.mean), 1.0);
  const Eigen::VectorXd ys = (y.array() - p.mean) / p.scale;
  // Initial signal variances: the targets' variance shared by the terms, per unit multiplier.
  for (GpTerm& t : p.terms) {
    double m2 = 1;
    if (t.multiplier >= 0) {
      m2 = p.points.col(t.multiplier).squaredNorm() / static_cast<double>(n);
      if (!(m2 > 0)) m2 = 1;
    }
    t.signal_variance = 1.0 / (static_cast<double>(p.terms.size()) * m2);
  }
  p.noise_variance = options.noise_floor + 1e-6;

  // The hyperparameters from at most `likelihood_points` of the points (a fixed-seed sample:
  // each likelihood evaluation costs n^3), the weights from all of them.
  GpPart sample = p;
  Eigen::VectorXd ys_sample = ys;
  if (options.likelihood_points > 0 && rows.size() > options.likelihood_points) {
    std::vector<Eigen::Index> order(rows.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<Eigen::Index>(i);
    std::mt19937 rng(12345);
    std::shuffle(order.begin(), order.end(), rng);
    order.resize(options.likelihood_points);
    std::sort(order.begin(), order.end());
    const auto m = static_cast<Eigen::Index>(order.size());
    sample.points.resize(m, p.points.cols());
    ys_sample.resize(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      sample.points.row(i) = p.points.row(order[static_cast<std::size_t>(i)]);
      ys_sample(i) = ys(order[static_cast<std::size_t>(i)]);
    }
  }
  GpLikelihood like{options.kernel, options.noise_floor, &sample, ys_sample, {}};
  for (const GpTerm& t : p.terms) like.reference_s2.push_back(t.signal_variance);
  std::vector<double> theta = like.pack(p);
  ceres::GradientProblemSolver::Options so;
  so.line_search_direction_type = ceres::LBFGS;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-9;
  so.gradient_tolerance = 1e-8;
  so.parameter_tolerance = 1e-10;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  double best_value = 0;
  if (!like.evaluate(theta.data(), &best_value, nullptr)) {
    throw std::runtime_error(
        fmt::format("Gaussian-process fit of {}: the initial covariance is not positive definite",
                    summary.name));
  }
  std::vector<double> best = theta;
  ceres::GradientProblem problem(new GpNegativeLogLikelihood(like, best, best_value));
  ceres::GradientProblemSolver::Summary s;
  int iterations = 0;
  // Two starts (the likelihood has local optima): the initial length scales, and 4 times them;
  // the best point of either.
  for (int start = 0; start < options.starts && options.max_iterations > 0; ++start) {
    GpPart st = p;
    for (GpTerm& t : st.terms) {
      for (double& l : t.length_scales) l = options.initial_length_scale * (start == 0 ? 1 : 4);
    }
    theta = like.pack(st);
    ceres::Solve(so, problem, theta.data(), &s);
    iterations += static_cast<int>(s.iterations.size());
    if (std::getenv("VFT_GP_DEBUG") != nullptr) std::cerr << s.FullReport() << "\n";
  }
  theta = best;
  like.unpack(theta.data(), p);
  like.unpack(theta.data(), sample);
  const Eigen::LLT<Eigen::MatrixXd> llt(gp_covariance_matrix(options.kernel, p));
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error(
        fmt::format("Gaussian-process fit of {}: covariance not positive definite", summary.name));
  }
  p.weights = llt.solve(ys);
  double nll = 0;
  like.evaluate(theta.data(), &nll, nullptr);
  p.log_likelihood = -nll;
  p.iterations = iterations;

  summary.points = rows.size();
  summary.parameters = static_cast<std::size_t>(like.parameter_count());
  summary.range = hi - lo;
  summary.lowest = lo;
  summary.highest = hi;
  summary.iterations = p.iterations;
  if (std::all_of(p.terms.begin(), p.terms.end(),
                  [](const GpTerm& t) { return t.inputs.empty(); })) {
    std::vector<AeroInput> inputs;
    for (const GpRow& r : rows) inputs.push_back(r.input);
    summary.note = constant_term_note(inputs);
  }
  double sum2 = 0;
  const GaussianProcessModel single(options.kernel, {p}, {});
  for (const GpRow& r : rows) {
    AeroInput in = r.input;
    if (rate) set(in, *rate, 1.0);
    const double v = single.evaluate(in)[static_cast<std::size_t>(coefficient)];
    sum2 += (v - r.y) * (v - r.y);
  }
  summary.rms = std::sqrt(sum2 / static_cast<double>(n));
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

}  // namespace

GaussianProcessModel fit_gaussian_process(const ModelSpec& spec, const Dataset& data,
                                          const GpOptions& options, FitSummary* summary) {
  const auto t0 = std::chrono::steady_clock::now();
  std::map<AeroVariable, double> axis_range;
  std::vector<std::pair<AeroVariable, std::pair<double, double>>> box;
  for (const AxisSpec& a : spec.axes) {
    if (a.breakpoints.size() < 2 || !(a.breakpoints.back() > a.breakpoints.front())) {
      throw std::invalid_argument(
          fmt::format("surrogate spec: the axis of {} needs a range", file_name(a.variable)));
    }
    if (axis_range.count(a.variable) != 0) {
      throw std::invalid_argument(
          fmt::format("surrogate spec: two axes for {}", file_name(a.variable)));
    }
    axis_range[a.variable] = a.breakpoints.back() - a.breakpoints.front();
    box.push_back({a.variable, {a.breakpoints.front(), a.breakpoints.back()}});
    if (spec.symmetric_configuration && a.variable == AeroVariable::beta &&
        std::fabs(a.breakpoints.front() + a.breakpoints.back()) >
            1e-12 * std::fabs(a.breakpoints.back())) {
      throw std::invalid_argument(
          "surrogate spec: a symmetric configuration needs a beta range symmetric about 0");
    }
  }
  FitSummary local;
  FitSummary& out = summary != nullptr ? *summary : local;
  out.parts.clear();
  std::vector<GpPart> parts;
  for (int c = 0; c < kCoefficientCount; ++c) {
    std::vector<const TermSpec*> group;
    std::map<AeroVariable, std::vector<const TermSpec*>> rate_groups;
    for (const TermSpec& ts : spec.terms) {
      if (ts.coefficient != c) continue;
      if (ts.multiplier && is_rate(*ts.multiplier)) {
        rate_groups[*ts.multiplier].push_back(&ts);
      } else {
        group.push_back(&ts);
      }
    }
    if (!group.empty()) {
      std::vector<GpRow> rows;
      for (const StaticPoint& p : data.points) {
        const double y = p.value[static_cast<std::size_t>(c)];
        if (std::isfinite(y)) rows.push_back({p.input, y});
      }
      if (rows.empty()) {
        throw std::invalid_argument(
            fmt::format("surrogate fit: no static points carry {}", coefficient_name(c)));
      }
      CoefficientFitSummary s;
      s.name = std::string(coefficient_name(c));
      parts.push_back(gp_fit_part(spec, group, c, std::nullopt, rows, axis_range, options, s));
      out.parts.push_back(s);
    }
    for (const auto& [rate, rgroup] : rate_groups) {
      std::vector<GpRow> rows;
      for (const DerivativePoint& d : data.derivatives) {
        if (d.coefficient == c && d.rate == rate && std::isfinite(d.value)) {
          rows.push_back({d.input, d.value});
        }
      }
      CoefficientFitSummary s;
      s.name = fmt::format("{}_{}", coefficient_name(c), vft::to_string(rate));
      if (rows.empty()) {
        throw std::invalid_argument(
            fmt::format("surrogate fit: the rate term {} has no derivative points", s.name));
      }
      parts.push_back(gp_fit_part(spec, rgroup, c, rate, rows, axis_range, options, s));
      out.parts.push_back(s);
    }
  }
  out.mirror = mirror_asymmetry(data.points);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return GaussianProcessModel(options.kernel, std::move(parts), std::move(box));
}

}  // namespace vft::surrogate
