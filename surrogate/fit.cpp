#include "surrogate/fit.hpp"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>

#include "core/units.hpp"
#include "surrogate/gaussian_process.hpp"

namespace vft::surrogate {

std::string_view to_string(ModelFamily f) {
  return f == ModelFamily::gaussian_process ? "gaussian_process" : "bspline";
}

std::optional<ModelFamily> model_family_from_string(std::string_view s) {
  if (s == "bspline") return ModelFamily::bspline;
  if (s == "gaussian_process" || s == "gp") return ModelFamily::gaussian_process;
  return std::nullopt;
}

namespace {

// A linear residual sum_k w_k p_k - y over scalar parameter blocks (one per free coefficient).
class LinearResidual final : public ceres::CostFunction {
 public:
  LinearResidual(std::vector<double> weights, double target)
      : weights_(std::move(weights)), target_(target) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(weights_.size(), 1);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double r = -target_;
    for (std::size_t k = 0; k < weights_.size(); ++k) r += weights_[k] * parameters[k][0];
    residuals[0] = r;
    if (jacobians != nullptr) {
      for (std::size_t k = 0; k < weights_.size(); ++k) {
        if (jacobians[k] != nullptr) jacobians[k][0] = weights_[k];
      }
    }
    return true;
  }

 private:
  std::vector<double> weights_;
  double target_;
};

// How a term's full coefficient array maps onto free parameters: full index -> (free index,
// sign), free index -1 for a coefficient pinned at zero (odd symmetry's middle row).
struct ParameterMap {
  std::vector<int> free;
  std::vector<double> sign;
  int free_count = 0;
};

ParameterMap parameter_map(const SurrogateModel& model, const Term& term) {
  const auto& axes = model.axes();
  const std::size_t d = term.axes.size();
  std::vector<int> n(d);
  std::size_t total = 1;
  int beta_pos = -1;
  for (std::size_t k = 0; k < d; ++k) {
    const Axis& a = axes[static_cast<std::size_t>(term.axes[k])];
    n[k] = a.basis.size();
    total *= static_cast<std::size_t>(n[k]);
    if (a.variable == AeroVariable::beta) beta_pos = static_cast<int>(k);
  }
  ParameterMap m;
  m.free.assign(total, -1);
  m.sign.assign(total, 1.0);
  if (term.beta_symmetry == BetaSymmetry::none || beta_pos < 0) {
    std::iota(m.free.begin(), m.free.end(), 0);
    m.free_count = static_cast<int>(total);
    return m;
  }
  // Stride of the beta axis in the row-major layout.
  std::size_t stride = 1;
  for (std::size_t k = d; k-- > static_cast<std::size_t>(beta_pos) + 1;) {
    stride *= static_cast<std::size_t>(n[k]);
  }
  const int nb = n[static_cast<std::size_t>(beta_pos)];
  for (std::size_t idx = 0; idx < total; ++idx) {
    const int j = static_cast<int>((idx / stride) % static_cast<std::size_t>(nb));
    const int mirror = nb - 1 - j;
    if (j == mirror && term.beta_symmetry == BetaSymmetry::odd) continue;  // pinned at 0
    if (j <= mirror) {
      m.free[idx] = m.free_count++;
    } else {
      const std::size_t twin =
          idx - static_cast<std::size_t>(j) * stride + static_cast<std::size_t>(mirror) * stride;
      m.free[idx] = m.free[twin];
      m.sign[idx] = term.beta_symmetry == BetaSymmetry::odd ? -1.0 : 1.0;
    }
  }
  return m;
}

struct Row {
  AeroInput input;
  double y = 0;
};

// Weights of one row on the free parameters of the group's terms (merged, zeros dropped).
void row_weights(const SurrogateModel& model, const std::vector<std::size_t>& group,
                 const std::vector<ParameterMap>& maps, const std::vector<int>& offsets,
                 bool ignore_multiplier, const AeroInput& in,
                 std::vector<std::pair<int, double>>& out) {
  out.clear();
  const auto& axes = model.axes();
  for (std::size_t g = 0; g < group.size(); ++g) {
    const Term& term = model.terms()[group[g]];
    const double m = (term.multiplier && !ignore_multiplier) ? get(in, *term.multiplier) : 1.0;
    if (m == 0.0) continue;
    const std::size_t d = term.axes.size();
    std::array<BasisAt, SurrogateModel::kMaxTermAxes> at;
    std::array<std::size_t, SurrogateModel::kMaxTermAxes> n{};
    for (std::size_t k = 0; k < d; ++k) {
      const Axis& a = axes[static_cast<std::size_t>(term.axes[k])];
      const double x = std::clamp(get(in, a.variable), a.basis.lower(), a.basis.upper());
      at[k] = a.basis.evaluate(x);
      n[k] = static_cast<std::size_t>(a.basis.size());
    }
    std::size_t combos = 1;
    for (std::size_t k = 0; k < d; ++k) combos *= 4;
    for (std::size_t c = 0; c < combos; ++c) {
      std::size_t rem = c, idx = 0;
      double w = m;
      std::array<std::size_t, SurrogateModel::kMaxTermAxes> digit{};
      for (std::size_t k = d; k-- > 0;) {
        digit[k] = rem % 4;
        rem /= 4;
      }
      for (std::size_t k = 0; k < d; ++k) {
        idx = idx * n[k] + static_cast<std::size_t>(at[k].first) + digit[k];
        w *= at[k].value[digit[k]];
      }
      const ParameterMap& pm = maps[g];
      if (pm.free[idx] < 0 || w == 0.0) continue;
      out.emplace_back(offsets[g] + pm.free[idx], w * pm.sign[idx]);
    }
  }
  std::sort(out.begin(), out.end());
  std::size_t w = 0;
  for (std::size_t r = 0; r < out.size(); ++r) {
    if (w > 0 && out[w - 1].first == out[r].first) {
      out[w - 1].second += out[r].second;
    } else {
      out[w++] = out[r];
    }
  }
  out.resize(w);
  out.erase(std::remove_if(out.begin(), out.end(),
                           [](const auto& p) { return std::fabs(p.second) < 1e-300; }),
            out.end());
}

ceres::LinearSolverType pick_linear_solver(ceres::Solver::Options& o, int parameters,
                                           std::size_t residuals, double product_terms) {
  // Small problems (QR work below 1e8 flops): dense QR; then sparse Cholesky while forming J^T J
  // is cheap (below 3e7 block products); larger ones: conjugate gradients on the
  // normal equations (CGNR) with a Jacobi preconditioner, which needs only products with the
  // Jacobian. Sparse Cholesky would form J^T J symbolically from 1x1 blocks: (4^d)^2 products per
  // data row, 26 million for 6,000 rows of a 3-D term, seconds of sorting before any arithmetic.
  const double p = parameters;
  if (static_cast<double>(residuals) * p * p < 1e8) return ceres::DENSE_QR;
  if (product_terms < 3e7) {
    if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
      o.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
      return ceres::SPARSE_NORMAL_CHOLESKY;
    }
    if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
      o.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
      return ceres::SPARSE_NORMAL_CHOLESKY;
    }
  }
  o.preconditioner_type = ceres::JACOBI;
  o.max_linear_solver_iterations = 500;
  o.min_linear_solver_iterations = 1;
  // CG forcing tolerance: an inexact step; the outer (LM) iterations converge the robust
  // problem to the solver tolerances anyway.
  o.eta = 1e-6;
  return ceres::CGNR;
}

// Fits the terms `group` of `model` to `rows` in place.
CoefficientFitSummary fit_group(SurrogateModel& model, const std::vector<std::size_t>& group,
                                const std::vector<Row>& rows, bool ignore_multiplier,
                                const FitOptions& options, std::string name) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ParameterMap> maps;
  std::vector<int> offsets;
  int total = 0;
  for (std::size_t t : group) {
    maps.push_back(parameter_map(model, model.terms()[t]));
    offsets.push_back(total);
    total += maps.back().free_count;
  }
  std::vector<double> p(static_cast<std::size_t>(total), 0.0);
  double ymin = INFINITY, ymax = -INFINITY, ymax_abs = 0;
  for (const Row& r : rows) {
    ymin = std::min(ymin, r.y);
    ymax = std::max(ymax, r.y);
    ymax_abs = std::max(ymax_abs, std::fabs(r.y));
  }
  const double range = ymax - ymin;

  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  for (double& v : p) problem.AddParameterBlock(&v, 1);
  std::unique_ptr<ceres::LossFunction> loss;
  // The loss's scale is a fraction of the data's size: their range, but not less than a
  // millionth of their magnitude. With one row, or rows all equal, the range is 0, and a scale
  // of (nearly) 0 made the loss flat (Cauchy) or its gradient vanish (Huber) at any residual, so
  // the data row was ignored and the term stayed 0. Rows that differ by less than 1e-6 of their
  // magnitude differ by round-off or solver convergence, not by outliers, so the loss need not
  // act below that. All rows 0: any positive scale (the solution is 0).
  const double size = std::max(range, 1e-6 * ymax_abs);
  const double scale = options.robust_scale * (size > 0 ? size : 1.0);
  if (options.loss == RobustLoss::huber) loss = std::make_unique<ceres::HuberLoss>(scale);
  if (options.loss == RobustLoss::cauchy) loss = std::make_unique<ceres::CauchyLoss>(scale);
  // The data rows' loss goes through a wrapper that starts empty (plain least squares) and gets
  // the robust loss for a second solve from that solution: the plain problem is linear and has
  // one minimum, which the robust fit then only reweights away from outliers. Started from 0,
  // Cauchy's (non-convex) loss could settle with every row "an outlier".
  ceres::LossFunctionWrapper data_loss(nullptr, ceres::DO_NOT_TAKE_OWNERSHIP);

  std::vector<std::pair<int, double>> w;
  double product_terms = 0;
  std::vector<double*> blocks;
  std::vector<double> weights;
  auto add = [&](const std::vector<std::pair<int, double>>& ws, double target,
                 ceres::LossFunction* l) {
    if (ws.empty()) return;
    product_terms += static_cast<double>(ws.size()) * static_cast<double>(ws.size());
    blocks.clear();
    weights.clear();
    for (const auto& [k, wk] : ws) {
      blocks.push_back(&p[static_cast<std::size_t>(k)]);
      weights.push_back(wk);
    }
    problem.AddResidualBlock(new LinearResidual(weights, target), l, blocks);
  };
  for (const Row& r : rows) {
    row_weights(model, group, maps, offsets, ignore_multiplier, r.input, w);
    add(w, r.y, &data_loss);
  }
  // Second divided differences along every axis of every term, over the Greville abscissae of
  // the coefficients (where a spline's coefficients sit: a linear function has coefficients
  // linear in them, so the penalty is zero for it on any grid), scaled by the local spacing so
  // that on a uniform grid it is the plain second difference c[i-1] - 2 c[i] + c[i+1]. The
  // weight makes `smoothing` relative: at smoothing 1 the penalty rows weigh as much in total
  // as the data rows.
  std::vector<std::vector<std::pair<int, double>>> penalties;
  for (std::size_t g = 0; g < group.size(); ++g) {
    const Term& term = model.terms()[group[g]];
    const std::size_t d = term.axes.size();
    std::vector<std::size_t> n(d);
    std::vector<std::vector<double>> greville(d);
    std::size_t count = 1;
    for (std::size_t k = 0; k < d; ++k) {
      const CubicBsplineBasis& basis = model.axes()[static_cast<std::size_t>(term.axes[k])].basis;
      n[k] = static_cast<std::size_t>(basis.size());
      greville[k] = basis.greville_abscissae();
      count *= n[k];
    }
    for (std::size_t k = 0; k < d; ++k) {
      std::size_t stride = 1;
      for (std::size_t j = k + 1; j < d; ++j) stride *= n[j];
      for (std::size_t idx = 0; idx < count; ++idx) {
        const std::size_t i = (idx / stride) % n[k];
        if (i == 0 || i + 1 >= n[k]) continue;
        const auto& xi = greville[k];
        const double h_lo = xi[i] - xi[i - 1], h_hi = xi[i + 1] - xi[i];
        const double h = 0.5 * (h_lo + h_hi);
        std::vector<std::pair<int, double>> pw;
        const std::size_t full[3] = {idx - stride, idx, idx + stride};
        const double c[3] = {h / h_lo, -h / h_lo - h / h_hi, h / h_hi};
        for (int q = 0; q < 3; ++q) {
          const int f = maps[g].free[full[q]];
          if (f >= 0) pw.emplace_back(offsets[g] + f, c[q] * maps[g].sign[full[q]]);
        }
        std::sort(pw.begin(), pw.end());
        std::vector<std::pair<int, double>> merged;
        for (const auto& e : pw) {
          if (!merged.empty() && merged.back().first == e.first) {
            merged.back().second += e.second;
          } else {
            merged.push_back(e);
          }
        }
        merged.erase(std::remove_if(merged.begin(), merged.end(),
                                    [](const auto& e) { return std::fabs(e.second) < 1e-14; }),
                     merged.end());
        if (!merged.empty()) penalties.push_back(std::move(merged));
      }
    }
  }
  if (!penalties.empty()) {
    const double lambda = options.smoothing *
                          static_cast<double>(std::max<std::size_t>(rows.size(), 1)) /
                          static_cast<double>(penalties.size());
    const double s = std::sqrt(lambda);
    for (auto& pw : penalties) {
      for (auto& e : pw) e.second *= s;
      add(pw, 0.0, nullptr);
    }
  }

  ceres::Solver::Options so;
  so.linear_solver_type = pick_linear_solver(
      so, total, static_cast<std::size_t>(problem.NumResidualBlocks()), product_terms);
  so.max_num_iterations = options.max_iterations;
  // The problem is linear but for the robust loss: start as Gauss-Newton (a huge trust region),
  // which solves the plain least-squares problem in one step.
  so.initial_trust_region_radius = 1e12;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  int iterations = 0;
  auto solve = [&] {
    ceres::Solve(so, &problem, &summary);
    if (summary.termination_type == ceres::FAILURE) {
      throw std::runtime_error(
          fmt::format("surrogate fit of {}: Ceres failed: {}", name, summary.message));
    }
    iterations += static_cast<int>(summary.iterations.size());
  };
  solve();  // plain least squares
  if (loss) {
    data_loss.Reset(loss.get(), ceres::DO_NOT_TAKE_OWNERSHIP);
    solve();
  }

  // Expand the free parameters into the terms' coefficients.
  for (std::size_t g = 0; g < group.size(); ++g) {
    Term& term = model.mutable_terms()[group[g]];
    for (std::size_t idx = 0; idx < term.coefficients.size(); ++idx) {
      const int f = maps[g].free[idx];
      term.coefficients[idx] =
          f < 0 ? 0.0 : maps[g].sign[idx] * p[static_cast<std::size_t>(offsets[g] + f)];
    }
  }
  CoefficientFitSummary s;
  s.name = std::move(name);
  s.points = rows.size();
  s.parameters = static_cast<std::size_t>(total);
  s.range = range;
  s.lowest = rows.empty() ? 0.0 : ymin;
  s.highest = rows.empty() ? 0.0 : ymax;
  s.iterations = iterations;
  // A group whose terms have no axes is one constant per term: say so, and where it was measured
  // when that is one condition (a damping derivative from a single forced oscillation).
  const bool constant = std::all_of(group.begin(), group.end(),
                                    [&](std::size_t t) { return model.terms()[t].axes.empty(); });
  if (constant) {
    std::vector<AeroInput> inputs;
    for (const Row& r : rows) inputs.push_back(r.input);
    s.note = constant_term_note(inputs);
  }
  double sum2 = 0;
  for (const Row& r : rows) {
    double v = 0;
    for (std::size_t t : group) {
      const Term& term = model.terms()[t];
      const double m =
          (term.multiplier && !ignore_multiplier) ? get(r.input, *term.multiplier) : 1.0;
      v += m * model.term_value(t, r.input);
    }
    sum2 += (v - r.y) * (v - r.y);
  }
  s.rms = rows.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(rows.size()));
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace

SurrogateModel fit_model(const ModelSpec& spec, const Dataset& data, const FitOptions& options,
                         FitSummary* summary) {
  if (spec.family != ModelFamily::bspline) {
    throw std::invalid_argument(
        "fit_model fits B-splines; a gaussian_process spec is fitted by fit_gaussian_process");
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Axis> axes;
  std::map<AeroVariable, int> axis_of;
  for (const AxisSpec& a : spec.axes) {
    if (axis_of.count(a.variable) != 0) {
      throw std::invalid_argument(
          fmt::format("surrogate spec: two axes for {}", file_name(a.variable)));
    }
    axis_of[a.variable] = static_cast<int>(axes.size());
    axes.push_back({a.variable, CubicBsplineBasis(a.breakpoints)});
  }
  std::vector<Term> terms;
  for (const TermSpec& ts : spec.terms) {
    Term t;
    t.coefficient = ts.coefficient;
    t.multiplier = ts.multiplier;
    std::size_t count = 1;
    bool has_beta = false;
    for (AeroVariable v : ts.variables) {
      const auto it = axis_of.find(v);
      if (it == axis_of.end()) {
        throw std::invalid_argument(
            fmt::format("surrogate spec: term of {} uses {}, which has no axis",
                        coefficient_name(ts.coefficient), file_name(v)));
      }
      t.axes.push_back(it->second);
      count *= static_cast<std::size_t>(axes[static_cast<std::size_t>(it->second)].basis.size());
      has_beta = has_beta || v == AeroVariable::beta;
    }
    if (spec.symmetric_configuration && has_beta) {
      const bool odd =
          is_lateral(ts.coefficient) != (ts.multiplier && is_antisymmetric(*ts.multiplier));
      t.beta_symmetry = odd ? BetaSymmetry::odd : BetaSymmetry::even;
      if (!axes[static_cast<std::size_t>(axis_of[AeroVariable::beta])]
               .basis.symmetric_about_zero()) {
        throw std::invalid_argument(
            "surrogate spec: a symmetric configuration needs beta breakpoints symmetric about 0");
      }
    }
    t.coefficients.assign(count, 0.0);
    terms.push_back(std::move(t));
  }
  SurrogateModel model(std::move(axes), std::move(terms));
  FitSummary local;
  FitSummary& out = summary != nullptr ? *summary : local;
  out.parts.clear();

  for (int c = 0; c < kCoefficientCount; ++c) {
    // Static terms of this coefficient, fitted together.
    std::vector<std::size_t> group;
    std::map<AeroVariable, std::vector<std::size_t>> rate_groups;
    for (std::size_t t = 0; t < model.terms().size(); ++t) {
      const Term& term = model.terms()[t];
      if (term.coefficient != c) continue;
      if (term.multiplier && is_rate(*term.multiplier)) {
        rate_groups[*term.multiplier].push_back(t);
      } else {
        group.push_back(t);
      }
    }
    if (!group.empty()) {
      std::vector<Row> rows;
      for (const StaticPoint& p : data.points) {
        const double y = p.value[static_cast<std::size_t>(c)];
        if (std::isfinite(y)) rows.push_back({p.input, y});
      }
      if (rows.empty()) {
        throw std::invalid_argument(
            fmt::format("surrogate fit: no static points carry {}", coefficient_name(c)));
      }
      out.parts.push_back(
          fit_group(model, group, rows, false, options, std::string(coefficient_name(c))));
    }
    for (const auto& [rate, rgroup] : rate_groups) {
      std::vector<Row> rows;
      for (const DerivativePoint& d : data.derivatives) {
        if (d.coefficient == c && d.rate == rate && std::isfinite(d.value)) {
          rows.push_back({d.input, d.value});
        }
      }
      const std::string name = fmt::format("{}_{}", coefficient_name(c), vft::to_string(rate));
      if (rows.empty()) {
        throw std::invalid_argument(
            fmt::format("surrogate fit: the rate term {} has no derivative points", name));
      }
      out.parts.push_back(fit_group(model, rgroup, rows, true, options, name));
    }
  }
  out.mirror = mirror_asymmetry(data.points);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return model;
}

std::string constant_term_note(const std::vector<AeroInput>& inputs) {
  std::vector<double> alphas, machs;
  for (const AeroInput& in : inputs) {
    alphas.push_back(in.alpha_rad);
    machs.push_back(in.mach);
  }
  alphas = distinct_values(alphas);
  machs = distinct_values(machs);
  if (alphas.size() == 1 && machs.size() == 1) {
    return fmt::format("constant over alpha and Mach: measured at alpha {:g} deg, M {:g} only",
                       alphas.front() / units::deg, machs.front());
  }
  return "constant (no axes)";
}

std::string relative_error_text(const CoefficientFitSummary& s) {
  if (s.points == 0) return "no data";
  if (s.range > 0) return fmt::format("{:.3f} % of range", 100 * s.rms / s.range);
  const double value = s.lowest;  // = s.highest
  if (value == 0) return fmt::format("{} equal values 0", s.points);
  const std::string what =
      s.points == 1 ? std::string("single value") : fmt::format("{} equal values", s.points);
  return fmt::format("{} {:.6g}, RMS {:.3g} % of |value|", what, value,
                     100 * s.rms / std::fabs(value));
}

MirrorAsymmetry mirror_asymmetry(const std::vector<StaticPoint>& points) {
  MirrorAsymmetry a;
  // Inputs rounded to 1e-9 of their unit as the key; the mirror image's key negates the
  // antisymmetric ones.
  auto key = [](const AeroInput& in, bool mirror) {
    std::array<long long, kAeroVariableCount> k{};
    for (int i = 0; i < kAeroVariableCount; ++i) {
      const auto v = static_cast<AeroVariable>(i);
      double x = get(in, v);
      if (mirror && is_antisymmetric(v)) x = -x;
      k[static_cast<std::size_t>(i)] = std::llround(x * 1e9);
    }
    return k;
  };
  std::map<std::array<long long, kAeroVariableCount>, std::size_t> index;
  std::array<double, kCoefficientCount> lo, hi;
  lo.fill(INFINITY);
  hi.fill(-INFINITY);
  for (std::size_t i = 0; i < points.size(); ++i) {
    index.emplace(key(points[i].input, false), i);
    for (std::size_t c = 0; c < kCoefficientCount; ++c) {
      const double y = points[i].value[c];
      if (!std::isfinite(y)) continue;
      lo[c] = std::min(lo[c], y);
      hi[c] = std::max(hi[c], y);
    }
  }
  for (std::size_t c = 0; c < kCoefficientCount; ++c) {
    a.range[c] = hi[c] > lo[c] ? hi[c] - lo[c] : 0.0;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto mk = key(points[i].input, true);
    if (mk == key(points[i].input, false)) continue;  // its own image (beta = 0, no roll...)
    const auto it = index.find(mk);
    if (it == index.end() || it->second < i) continue;  // count each pair once
    ++a.pairs;
    for (int c = 0; c < kCoefficientCount; ++c) {
      const auto k = static_cast<std::size_t>(c);
      const double y = points[i].value[k], ym = points[it->second].value[k];
      if (!std::isfinite(y) || !std::isfinite(ym)) continue;
      const double s = is_lateral(c) ? -1.0 : 1.0;
      a.max_abs[k] = std::max(a.max_abs[k], std::fabs(y - s * ym));
    }
  }
  return a;
}

ErrorStats measure_errors(const AeroModel& model, const std::vector<StaticPoint>& points) {
  ErrorStats e;
  std::array<double, kCoefficientCount> lo, hi, sum2{};
  lo.fill(INFINITY);
  hi.fill(-INFINITY);
  for (const StaticPoint& p : points) {
    const AeroCoefficients c = model.evaluate(p.input);
    const double v[kCoefficientCount] = {c.CX, c.CY, c.CZ, c.Cl, c.Cm, c.Cn};
    for (std::size_t k = 0; k < kCoefficientCount; ++k) {
      if (!std::isfinite(p.value[k])) continue;
      const double err = v[k] - p.value[k];
      sum2[k] += err * err;
      e.max_abs[k] = std::max(e.max_abs[k], std::fabs(err));
      lo[k] = std::min(lo[k], p.value[k]);
      hi[k] = std::max(hi[k], p.value[k]);
      ++e.count[k];
    }
  }
  for (std::size_t k = 0; k < kCoefficientCount; ++k) {
    if (e.count[k] == 0) continue;
    e.rms[k] = std::sqrt(sum2[k] / static_cast<double>(e.count[k]));
    e.range[k] = hi[k] - lo[k];
  }
  return e;
}

ErrorStats cross_validate(const ModelSpec& spec, const Dataset& data, const FitOptions& options,
                          int folds, std::vector<double>* per_point_abs_error) {
  if (folds < 2) throw std::invalid_argument("cross-validation: need at least 2 folds");
  const std::size_t n = data.points.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(12345);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int> fold_of(n);
  for (std::size_t i = 0; i < n; ++i)
    fold_of[order[i]] = static_cast<int>(i % static_cast<std::size_t>(folds));

  ErrorStats all = measure_errors(SurrogateAeroModel({}, {}, "empty"), {});
  std::array<double, kCoefficientCount> sum2{}, lo, hi;
  lo.fill(INFINITY);
  hi.fill(-INFINITY);
  if (per_point_abs_error != nullptr) per_point_abs_error->assign(n, 0.0);
  std::vector<std::array<double, kCoefficientCount>> err(n);
  for (int f = 0; f < folds; ++f) {
    Dataset train;
    train.derivatives = data.derivatives;
    std::vector<std::size_t> test;
    for (std::size_t i = 0; i < n; ++i) {
      if (fold_of[i] == f) {
        test.push_back(i);
      } else {
        train.points.push_back(data.points[i]);
      }
    }
    std::optional<SurrogateModel> bs;
    std::optional<GaussianProcessModel> gp;
    if (spec.family == ModelFamily::gaussian_process) {
      gp = fit_gaussian_process(spec, train, options.gp);
    } else {
      bs = fit_model(spec, train, options);
    }
    for (std::size_t i : test) {
      const auto v = gp ? gp->evaluate(data.points[i].input) : bs->evaluate(data.points[i].input);
      for (std::size_t k = 0; k < kCoefficientCount; ++k)
        err[i][k] = v[k] - data.points[i].value[k];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < kCoefficientCount; ++k) {
      const double y = data.points[i].value[k];
      if (!std::isfinite(y)) continue;
      sum2[k] += err[i][k] * err[i][k];
      all.max_abs[k] = std::max(all.max_abs[k], std::fabs(err[i][k]));
      lo[k] = std::min(lo[k], y);
      hi[k] = std::max(hi[k], y);
      ++all.count[k];
    }
  }
  for (std::size_t k = 0; k < kCoefficientCount; ++k) {
    if (all.count[k] == 0) continue;
    all.rms[k] = std::sqrt(sum2[k] / static_cast<double>(all.count[k]));
    all.range[k] = hi[k] - lo[k];
  }
  if (per_point_abs_error != nullptr) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < kCoefficientCount; ++k) {
        if (std::isfinite(data.points[i].value[k]) && all.range[k] > 0) {
          (*per_point_abs_error)[i] += std::fabs(err[i][k]) / all.range[k];
        }
      }
    }
  }
  return all;
}

}  // namespace vft::surrogate
