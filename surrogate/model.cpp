#include "surrogate/model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "core/units.hpp"

namespace vft::surrogate {

namespace {

constexpr std::array<std::string_view, kCoefficientCount> kNames = {"CX", "CY", "CZ",
                                                                    "Cl", "Cm", "Cn"};

// Contraction of a term's coefficient block with the four basis values of each of its D axes.
// `c` points at the block's first coefficient; grad[k] receives d/dx_k.
template <int D, bool G>
double contract(const double* c, const int* strides, const BasisAt* const* at, double* grad) {
  const BasisAt& b = *at[0];
  const int s = strides[0];
  if constexpr (D == 1) {
    double v = 0, g = 0;
    for (int a = 0; a < 4; ++a) {
      const double ca = c[a * s];
      v += b.value[static_cast<std::size_t>(a)] * ca;
      if constexpr (G) g += b.derivative[static_cast<std::size_t>(a)] * ca;
    }
    if constexpr (G) grad[0] = g;
    return v;
  } else {
    double v = 0;
    double g[D] = {};
    double sub_grad[D - 1] = {};
    for (int a = 0; a < 4; ++a) {
      const double sub = contract<D - 1, G>(c + a * s, strides + 1, at + 1, sub_grad);
      const double ba = b.value[static_cast<std::size_t>(a)];
      v += ba * sub;
      if constexpr (G) {
        g[0] += b.derivative[static_cast<std::size_t>(a)] * sub;
        for (int k = 0; k < D - 1; ++k) g[k + 1] += ba * sub_grad[k];
      }
    }
    if constexpr (G) {
      for (int k = 0; k < D; ++k) grad[k] = g[k];
    }
    return v;
  }
}

template <bool G>
double contract_any(int d, const double* c, const int* strides, const BasisAt* const* at,
                    double* grad) {
  switch (d) {
    case 0:
      return c[0];  // a term without axes is a constant (no gradient along any axis)
    case 1:
      return contract<1, G>(c, strides, at, grad);
    case 2:
      return contract<2, G>(c, strides, at, grad);
    case 3:
      return contract<3, G>(c, strides, at, grad);
    default:
      return contract<4, G>(c, strides, at, grad);
  }
}

}  // namespace

std::string_view coefficient_name(int c) { return kNames.at(static_cast<std::size_t>(c)); }

int coefficient_index(std::string_view name) {
  for (int c = 0; c < kCoefficientCount; ++c) {
    if (kNames[static_cast<std::size_t>(c)] == name) return c;
  }
  return -1;
}

bool is_lateral(int c) { return c == 1 || c == 3 || c == 5; }

bool is_rate(AeroVariable v) {
  return v == AeroVariable::p_hat || v == AeroVariable::q_hat || v == AeroVariable::r_hat;
}

AeroCoefficients to_aero_coefficients(const std::array<double, kCoefficientCount>& c,
                                      const ReferenceGeometry& reference) {
  AeroCoefficients r;
  r.CX = c[0];
  r.CY = c[1];
  r.CZ = c[2];
  r.Cl = c[3];
  r.Cm = c[4];
  r.Cn = c[5];
  r.reference = reference;
  return r;
}

bool is_antisymmetric(AeroVariable v) {
  return v == AeroVariable::beta || v == AeroVariable::p_hat || v == AeroVariable::r_hat ||
         v == AeroVariable::aileron || v == AeroVariable::rudder;
}

namespace {
bool is_angle(AeroVariable v) {
  switch (v) {
    case AeroVariable::alpha:
    case AeroVariable::beta:
    case AeroVariable::elevator:
    case AeroVariable::aileron:
    case AeroVariable::rudder:
    case AeroVariable::leading_edge_flap:
    case AeroVariable::trailing_edge_flap:
    case AeroVariable::speedbrake:
      return true;
    default:
      return false;
  }
}
}  // namespace

std::string file_name(AeroVariable v) {
  const std::string base(vft::to_string(v));
  return is_angle(v) ? base + "_deg" : base;
}

double file_scale(AeroVariable v) { return is_angle(v) ? 1.0 / units::deg : 1.0; }

std::optional<AeroVariable> variable_from_file_name(std::string_view name) {
  for (int i = 0; i < kAeroVariableCount; ++i) {
    const auto v = static_cast<AeroVariable>(i);
    if (file_name(v) == name) return v;
  }
  return std::nullopt;
}

std::string_view to_string(BetaSymmetry s) {
  switch (s) {
    case BetaSymmetry::even:
      return "even";
    case BetaSymmetry::odd:
      return "odd";
    default:
      return "none";
  }
}

SurrogateModel::SurrogateModel(std::vector<Axis> axes, std::vector<Term> terms)
    : axes_(std::move(axes)), terms_(std::move(terms)) {
  prepare();
}

SurrogateModel::SurrogateModel(const SurrogateModel& o)
    : out_of_box(o.out_of_box), axes_(o.axes_), terms_(o.terms_), strides_(o.strides_) {}

SurrogateModel& SurrogateModel::operator=(const SurrogateModel& o) {
  if (this != &o) {
    axes_ = o.axes_;
    terms_ = o.terms_;
    strides_ = o.strides_;
    out_of_box = o.out_of_box;
    clamp_count_ = 0;
    warned_ = false;
  }
  return *this;
}

void SurrogateModel::prepare() {
  if (axes_.size() > static_cast<std::size_t>(kMaxAxes)) {
    throw std::invalid_argument(fmt::format("surrogate model: {} axes, at most {}", axes_.size(),
                                            static_cast<int>(kMaxAxes)));
  }
  strides_.clear();
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    const Term& term = terms_[t];
    if (term.coefficient < 0 || term.coefficient >= kCoefficientCount) {
      throw std::invalid_argument(fmt::format("surrogate term {}: no coefficient", t));
    }
    if (term.axes.size() > static_cast<std::size_t>(kMaxTermAxes)) {
      throw std::invalid_argument(fmt::format("surrogate term {}: needs 0 to {} axes, has {}", t,
                                              static_cast<int>(kMaxTermAxes), term.axes.size()));
    }
    std::array<int, kMaxTermAxes> stride{};
    std::size_t count = 1;
    for (std::size_t k = term.axes.size(); k-- > 0;) {
      const int a = term.axes[k];
      if (a < 0 || a >= static_cast<int>(axes_.size())) {
        throw std::invalid_argument(fmt::format("surrogate term {}: axis {} does not exist", t, a));
      }
      for (std::size_t j = 0; j < k; ++j) {
        if (axes_[static_cast<std::size_t>(term.axes[j])].variable ==
            axes_[static_cast<std::size_t>(a)].variable) {
          throw std::invalid_argument(
              fmt::format("surrogate term {}: variable {} on two axes", t,
                          vft::to_string(axes_[static_cast<std::size_t>(a)].variable)));
        }
      }
      stride[k] = static_cast<int>(count);
      count *= static_cast<std::size_t>(axes_[static_cast<std::size_t>(a)].basis.size());
    }
    if (term.coefficients.size() != count) {
      throw std::invalid_argument(
          fmt::format("surrogate term {} ({}): {} coefficients, its axes need {}", t,
                      coefficient_name(term.coefficient), term.coefficients.size(), count));
    }
    strides_.push_back(stride);
  }
}

void SurrogateModel::locate(const AeroInput& in, std::array<BasisAt, kMaxAxes>& at,
                            std::array<bool, kMaxAxes>& clamped) const {
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    const Axis& axis = axes_[a];
    const double x = get(in, axis.variable);
    const double lo = axis.basis.lower(), hi = axis.basis.upper();
    double xc = x;
    clamped[a] = false;
    if (!(x >= lo && x <= hi)) {
      const double s = file_scale(axis.variable);
      if (out_of_box == OutOfBox::error || std::isnan(x)) {
        throw std::domain_error(
            fmt::format("surrogate model: {} = {:g} is outside the validity box [{:g}, {:g}]",
                        file_name(axis.variable), x * s, lo * s, hi * s));
      }
      xc = std::clamp(x, lo, hi);
      clamped[a] = true;
      clamp_count_.fetch_add(1, std::memory_order_relaxed);
      if (!warned_.exchange(true)) {
        std::cerr << fmt::format(
            "vft surrogate: warning: {} = {:g} is outside the validity box [{:g}, {:g}]; "
            "clamped (warned once per model)\n",
            file_name(axis.variable), x * s, lo * s, hi * s);
      }
    }
    at[a] = axis.basis.evaluate(xc);
  }
}

template <bool G>
void SurrogateModel::run(const AeroInput& in, std::array<double, kCoefficientCount>& c,
                         AeroJacobian* jac) const {
  std::array<BasisAt, kMaxAxes> at;
  std::array<bool, kMaxAxes> clamped{};
  locate(in, at, clamped);
  c.fill(0.0);
  if constexpr (G) jac->setZero();
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    const Term& term = terms_[t];
    const auto& stride = strides_[t];
    const int d = static_cast<int>(term.axes.size());
    const BasisAt* axis_at[kMaxTermAxes];
    std::ptrdiff_t offset = 0;
    for (int k = 0; k < d; ++k) {
      const auto a = static_cast<std::size_t>(term.axes[static_cast<std::size_t>(k)]);
      axis_at[k] = &at[a];
      offset += static_cast<std::ptrdiff_t>(at[a].first) * stride[static_cast<std::size_t>(k)];
    }
    double grad[kMaxTermAxes] = {};
    const double s =
        contract_any<G>(d, term.coefficients.data() + offset, stride.data(), axis_at, grad);
    const double m = term.multiplier ? get(in, *term.multiplier) : 1.0;
    c[static_cast<std::size_t>(term.coefficient)] += m * s;
    if constexpr (G) {
      for (int k = 0; k < d; ++k) {
        const auto a = static_cast<std::size_t>(term.axes[static_cast<std::size_t>(k)]);
        if (clamped[a]) continue;
        (*jac)(term.coefficient, static_cast<int>(axes_[a].variable)) += m * grad[k];
      }
      if (term.multiplier) (*jac)(term.coefficient, static_cast<int>(*term.multiplier)) += s;
    }
  }
}

std::array<double, kCoefficientCount> SurrogateModel::evaluate(const AeroInput& in) const {
  std::array<double, kCoefficientCount> c;
  run<false>(in, c, nullptr);
  return c;
}

std::array<double, kCoefficientCount> SurrogateModel::evaluate(const AeroInput& in,
                                                               AeroJacobian& jac) const {
  std::array<double, kCoefficientCount> c;
  run<true>(in, c, &jac);
  return c;
}

double SurrogateModel::term_value(std::size_t t, const AeroInput& in) const {
  std::array<BasisAt, kMaxAxes> at;
  std::array<bool, kMaxAxes> clamped{};
  locate(in, at, clamped);
  const Term& term = terms_.at(t);
  const int d = static_cast<int>(term.axes.size());
  const BasisAt* axis_at[kMaxTermAxes];
  std::ptrdiff_t offset = 0;
  for (int k = 0; k < d; ++k) {
    const auto a = static_cast<std::size_t>(term.axes[static_cast<std::size_t>(k)]);
    axis_at[k] = &at[a];
    offset += static_cast<std::ptrdiff_t>(at[a].first) * strides_[t][static_cast<std::size_t>(k)];
  }
  double grad[kMaxTermAxes] = {};
  return contract_any<false>(d, term.coefficients.data() + offset, strides_[t].data(), axis_at,
                             grad);
}

std::pair<double, double> SurrogateModel::validity(AeroVariable v) const {
  double lo = -INFINITY, hi = INFINITY;
  for (const Axis& a : axes_) {
    if (a.variable != v) continue;
    lo = std::max(lo, a.basis.lower());
    hi = std::min(hi, a.basis.upper());
  }
  return {lo, hi};
}

bool SurrogateModel::has_axis(AeroVariable v) const {
  return std::any_of(axes_.begin(), axes_.end(), [v](const Axis& a) { return a.variable == v; });
}

SurrogateAeroModel::SurrogateAeroModel(SurrogateModel model, ReferenceGeometry reference,
                                       std::string name, ModelSource source)
    : model_(std::move(model)),
      reference_(std::move(reference)),
      name_(std::move(name)),
      source_(std::move(source)) {}

AeroCoefficients SurrogateAeroModel::evaluate(const AeroInput& in) const {
  return to_aero_coefficients(model_.evaluate(in), reference_);
}

AeroJacobian SurrogateAeroModel::jacobian(const AeroInput& in) const {
  AeroJacobian j;
  model_.evaluate(in, j);
  return j;
}

}  // namespace vft::surrogate
