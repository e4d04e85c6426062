// The surrogate aero model: each body-axis coefficient CX, CY, CZ, Cl, Cm, Cn is a sum of terms,
//   C = sum_k m_k(x) S_k(x_k1, ..., x_kd)
// where S_k is a tensor-product cubic B-spline over some of the inputs (alpha, beta, Mach,
// deflections) and m_k is 1 or one input (a rate p_hat, q_hat, r_hat for the rate part, or a
// deflection for a control-derivative term). The axes (an input and its breakpoints) are shared
// between terms, so evaluate() computes each axis's four basis functions once per call.
//
// Inputs outside the validity box (the axes' ranges) are clamped and a warning is printed once
// (OutOfBox::clamp_warn_once), or rejected with std::domain_error (OutOfBox::error). A clamped
// input's derivative is zero.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/aero_model.hpp"
#include "surrogate/bspline.hpp"

namespace vft::surrogate {

inline constexpr int kCoefficientCount = 6;  // CX, CY, CZ, Cl, Cm, Cn
std::string_view coefficient_name(int c);
int coefficient_index(std::string_view name);  // -1 when not one of the six
bool is_lateral(int c);                        // CY, Cl, Cn: odd in beta for a symmetric aircraft
// Inputs that change sign in the mirror image of a symmetric aircraft: beta, p_hat, r_hat,
// aileron, rudder.
bool is_antisymmetric(AeroVariable v);
// The nondimensional body rates p_hat, q_hat, r_hat: the multipliers of the rate terms.
bool is_rate(AeroVariable v);
// The six coefficients (CX, CY, CZ, Cl, Cm, Cn, as the models' evaluate() returns them) about
// `reference`: what both AeroModel adapters (B-spline and Gaussian process) hand out.
AeroCoefficients to_aero_coefficients(const std::array<double, kCoefficientCount>& c,
                                      const ReferenceGeometry& reference);

// How inputs are named in files (angles in degrees) and the factor from the SI value.
std::string file_name(AeroVariable v);  // "alpha_deg", "mach", "p_hat", "elevator_deg", ...
double file_scale(AeroVariable v);      // file value = scale * SI value
std::optional<AeroVariable> variable_from_file_name(std::string_view name);

enum class BetaSymmetry { none, even, odd };
std::string_view to_string(BetaSymmetry s);

enum class OutOfBox { clamp_warn_once, error };

struct Axis {
  AeroVariable variable = AeroVariable::alpha;
  CubicBsplineBasis basis;  // breakpoints in SI
};

struct Term {
  int coefficient = 0;  // 0..5: CX .. Cn
  // Indices into SurrogateModel::axes(), 0..kMaxTermAxes of them. None: the term is one constant
  // (times its multiplier), e.g. a damping derivative measured at a single condition.
  std::vector<int> axes;
  std::optional<AeroVariable> multiplier;
  BetaSymmetry beta_symmetry = BetaSymmetry::none;  // imposed by the fit
  std::vector<double> coefficients;                 // row-major over `axes` (the last axis fastest)
};

class SurrogateModel {
 public:
  static constexpr int kMaxAxes = 16;
  static constexpr int kMaxTermAxes = 4;

  SurrogateModel() = default;
  // Checks the terms against the axes (index range, coefficient counts, an axis used twice in
  // a term); std::invalid_argument otherwise.
  SurrogateModel(std::vector<Axis> axes, std::vector<Term> terms);

  SurrogateModel(const SurrogateModel& o);
  SurrogateModel& operator=(const SurrogateModel& o);

  const std::vector<Axis>& axes() const { return axes_; }
  const std::vector<Term>& terms() const { return terms_; }
  std::vector<Term>& mutable_terms() { return terms_; }

  // The six coefficients at `x` (SI inputs indexed by AeroVariable).
  std::array<double, kCoefficientCount> evaluate(const AeroInput& in) const;
  // The same with d/d(input) of each, column j for AeroVariable j.
  std::array<double, kCoefficientCount> evaluate(const AeroInput& in, AeroJacobian& jac) const;
  // One term's spline value at `in` (without its multiplier), for fitting and export.
  double term_value(std::size_t term, const AeroInput& in) const;

  // The validity box: each axis variable's [lower, upper] (SI). Variables on several axes take
  // the intersection.
  std::pair<double, double> validity(AeroVariable v) const;
  bool has_axis(AeroVariable v) const;

  OutOfBox out_of_box = OutOfBox::clamp_warn_once;
  // How often an input was clamped (every call counts; the warning is printed once).
  std::size_t clamp_count() const { return clamp_count_.load(std::memory_order_relaxed); }

 private:
  template <bool kWithGradient>
  void run(const AeroInput& in, std::array<double, kCoefficientCount>& c, AeroJacobian* jac) const;
  void locate(const AeroInput& in, std::array<BasisAt, kMaxAxes>& at,
              std::array<bool, kMaxAxes>& clamped) const;
  void prepare();

  std::vector<Axis> axes_;
  std::vector<Term> terms_;
  // Per term: strides of its coefficient array, one per axis.
  std::vector<std::array<int, kMaxTermAxes>> strides_;
  mutable std::atomic<std::size_t> clamp_count_{0};
  mutable std::atomic<bool> warned_{false};
};

// Where a model came from, carried in its file.
struct ModelSource {
  std::string kind;         // "database", "reference_model", "csv", ...
  std::string description;  // filters, model name
  std::string sha256;       // of the database file / source data, when known
  std::size_t static_points = 0;
  std::size_t derivative_points = 0;
};

// A store configuration's aerodynamic increment over the clean aircraft: B-splines of
// (configuration - clean model) at the configuration's data (surrogate/store_increments.hpp fits
// them and evaluates loadouts by superposition). Coefficients about the clean model's reference.
struct StoreIncrementModel {
  std::string configuration;        // the database configuration it was fitted from
  std::vector<std::string> stores;  // "station=store", sorted: what a loadout is matched on
  SurrogateModel model;             // increments of CX..Cn
  ModelSource source;               // its data (points of the configuration)
  bool symmetric_configuration = true;
};

// The model as a core AeroModel.
class SurrogateAeroModel final : public AeroModel {
 public:
  SurrogateAeroModel(SurrogateModel model, ReferenceGeometry reference, std::string name,
                     ModelSource source = {});

  std::string name() const override { return name_; }
  ReferenceGeometry reference() const override { return reference_; }
  AeroCoefficients evaluate(const AeroInput& in) const override;
  AeroJacobian jacobian(const AeroInput& in) const override;  // analytic

  const SurrogateModel& model() const { return model_; }
  SurrogateModel& mutable_model() { return model_; }
  const ModelSource& source() const { return source_; }

  // The store increments carried with this (clean) model; empty for a model of one
  // configuration only. evaluate() never adds them: a loadout's model is LoadoutAeroModel.
  const std::vector<StoreIncrementModel>& store_increments() const { return increments_; }
  std::vector<StoreIncrementModel>& mutable_store_increments() { return increments_; }

 private:
  SurrogateModel model_;
  ReferenceGeometry reference_;
  std::string name_;
  ModelSource source_;
  std::vector<StoreIncrementModel> increments_;
};

}  // namespace vft::surrogate
