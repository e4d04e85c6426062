// Rate derivatives measured at a single condition (one forced oscillation, as the demo's fighter
// campaign has): the fit reproduces a one-point rate term and rows all equal with every robust
// loss (their range is 0, which collapsed the loss's scale and left the term 0), the automatic
// structure makes such a term a constant (no axes), and a constant term works wherever a term
// goes: evaluation and Jacobian, the model file, the DAVE-ML and JSBSim exports, and a store
// increment over the clean model.
#include <gtest/gtest.h>

#include <pugixml.hpp>
#include <string>

#include "core/units.hpp"
#include "flightsim/daveml/check_case.hpp"
#include "flightsim/daveml/daveml_aero_model.hpp"
#include "flightsim/daveml/daveml_model.hpp"
#include "surrogate/database_source.hpp"
#include "surrogate/daveml_export.hpp"
#include "surrogate/fit.hpp"
#include "surrogate/gaussian_process.hpp"
#include "surrogate/jsbsim_export.hpp"
#include "surrogate/model_file.hpp"
#include "surrogate/store_increments.hpp"
#include "tests/db/db_test_support.hpp"

namespace vft::surrogate {
namespace {

// One derivative per (coefficient, rate), all at alpha 2 deg, M 0.6: the demo's forced pitch
// oscillation gives Cm_q + Cm_alphadot = -16.376 there; the others are of a fighter's size.
struct CrtDerivative {
  int coefficient;
  AeroVariable rate;
  double value;
};
const std::vector<CrtDerivative> kCrtDerivatives = {{4, AeroVariable::q_hat, -16.376},
                                                    {2, AeroVariable::q_hat, -3.1},
                                                    {3, AeroVariable::p_hat, -0.31},
                                                    {5, AeroVariable::r_hat, -0.42}};
constexpr double kCrtAlphaDeg = 2.0, kCrtMach = 0.6;

// Static points at M 0.6 on alpha 0..6 deg and beta 0, 4 deg (mirrored), smooth aerodynamics
// (each coefficient inside the cubic spline space), and the derivatives above.
Dataset crt_data() {
  Dataset d;
  for (double a_deg : {0.0, 2.0, 4.0, 6.0}) {
    for (double b_deg : {0.0, 4.0}) {
      StaticPoint p;
      p.input.mach = kCrtMach;
      p.input.alpha_rad = a_deg * units::deg;
      p.input.beta_rad = b_deg * units::deg;
      const double a = p.input.alpha_rad, b = p.input.beta_rad;
      p.value = {-0.02 + 0.3 * a * a, -0.6 * b, -4.0 * a, -0.1 * b, 0.01 - 0.5 * a, 0.08 * b};
      d.points.push_back(p);
    }
  }
  add_mirror_images(d);
  for (const CrtDerivative& c : kCrtDerivatives) {
    DerivativePoint q;
    q.input.mach = kCrtMach;
    q.input.alpha_rad = kCrtAlphaDeg * units::deg;
    q.coefficient = c.coefficient;
    q.rate = c.rate;
    q.value = c.value;
    d.derivatives.push_back(q);
  }
  return d;
}

FitOptions crt_options(RobustLoss loss) {
  FitOptions o;
  o.loss = loss;
  return o;
}

const Term* crt_rate_term(const SurrogateModel& m, int coefficient, AeroVariable rate) {
  for (const Term& t : m.terms()) {
    if (t.coefficient == coefficient && t.multiplier == rate) return &t;
  }
  return nullptr;
}

AeroInput crt_at(double a_deg, double b_deg) {
  AeroInput in;
  in.mach = kCrtMach;
  in.alpha_rad = a_deg * units::deg;
  in.beta_rad = b_deg * units::deg;
  return in;
}

// The fit's problem for a constant term from one row is linear with the exact solution "the
// value" (no smoothing rows: a term without axes has no second differences): Ceres converges
// it to round-off, so 1e-9 relative is a loose bound.
constexpr double kCrtExact = 1e-9;

TEST(ConstantRateTerms, OneDerivativePointGivesAConstantTermThatReproducesItWithEachLoss) {
  const Dataset d = crt_data();
  const ModelSpec spec = automatic_spec(d, {}, true);
  for (RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy}) {
    FitSummary summary;
    const SurrogateModel m = fit_model(spec, d, crt_options(loss), &summary);
    for (const CrtDerivative& c : kCrtDerivatives) {
      const Term* t = crt_rate_term(m, c.coefficient, c.rate);
      ASSERT_NE(t, nullptr);
      EXPECT_TRUE(t->axes.empty()) << "derivatives at one alpha: constant over alpha";
      ASSERT_EQ(t->coefficients.size(), 1u);
      EXPECT_NEAR(t->coefficients[0], c.value, kCrtExact * std::fabs(c.value));
      // The Jacobian carries the constant at any alpha and beta, and the term adds nothing to
      // d/dalpha (compared with central differences of the model with the rate on; inside the
      // box, where alpha is not clamped).
      for (const auto& [a_deg, b_deg] : {std::pair{0.5, 0.0}, {2.0, 4.0}, {5.3, -3.0}}) {
        AeroInput in = crt_at(a_deg, b_deg);
        set(in, c.rate, 0.02);
        AeroJacobian j;
        m.evaluate(in, j);
        EXPECT_NEAR(j(c.coefficient, static_cast<int>(c.rate)), c.value,
                    kCrtExact * std::fabs(c.value));
        const double h = 1e-6;
        AeroInput lo = in, hi = in;
        lo.alpha_rad -= h;
        hi.alpha_rad += h;
        const auto k = static_cast<std::size_t>(c.coefficient);
        // Central differences of a cubic: truncation O(h^2 f''') ~ 1e-12, round-off 1e-16/h.
        EXPECT_NEAR(j(c.coefficient, static_cast<int>(AeroVariable::alpha)),
                    (m.evaluate(hi)[k] - m.evaluate(lo)[k]) / (2 * h), 1e-7);
      }
    }
    bool found = false;
    for (const CoefficientFitSummary& p : summary.parts) {
      if (p.name != "Cm_q_hat") continue;
      found = true;
      EXPECT_EQ(p.points, 1u);
      EXPECT_EQ(p.parameters, 1u);
      EXPECT_EQ(p.note, "constant over alpha and Mach: measured at alpha 2 deg, M 0.6 only");
      EXPECT_EQ(relative_error_text(p).rfind("single value -16.376, RMS ", 0), 0u)
          << relative_error_text(p);
    }
    EXPECT_TRUE(found);
  }
}

// The Gaussian-process family over the same structure: a rate part whose one term has no
// inputs (a constant kernel). Its targets' mean is the value and the scaled targets are 0, so
// the prediction is the value exactly, at any alpha.
TEST(ConstantRateTerms, AGaussianProcessOfOneDerivativeIsThatConstant) {
  const Dataset d = crt_data();
  ModelSpec spec = automatic_spec(d, {}, true);
  spec.family = ModelFamily::gaussian_process;
  FitSummary summary;
  const GaussianProcessModel gp = fit_gaussian_process(spec, d, GpOptions{}, &summary);
  bool found = false;
  for (const CoefficientFitSummary& p : summary.parts) {
    if (p.name != "Cm_q_hat") continue;
    found = true;
    EXPECT_EQ(p.note, "constant over alpha and Mach: measured at alpha 2 deg, M 0.6 only");
    EXPECT_EQ(relative_error_text(p).rfind("single value -16.376, RMS ", 0), 0u)
        << relative_error_text(p);
  }
  EXPECT_TRUE(found);
  for (double a_deg : {0.5, 2.0, 5.0}) {
    AeroJacobian j;
    gp.evaluate(crt_at(a_deg, 1.0), j);
    for (const CrtDerivative& c : kCrtDerivatives) {
      EXPECT_NEAR(j(c.coefficient, static_cast<int>(c.rate)), c.value,
                  kCrtExact * std::fabs(c.value))
          << coefficient_name(c.coefficient) << " at alpha " << a_deg;
    }
  }
}

// The cause of the demo's "Cm_q_hat RMS 16.38": with one row the loss's scale was
// robust_scale x 1e-12 and the row was ignored. Here the rate term keeps an alpha axis (a spline
// fixed by one row and the smoothing penalty, whose null space holds the linear functions, so
// the row can be met exactly): it must reproduce the value at its alpha with either loss.
TEST(ConstantRateTerms, OneRowIsFittedWithEveryLossWhenTheTermHasAnAxis) {
  const Dataset d = crt_data();
  ModelSpec spec = automatic_spec(d, {}, true);
  for (TermSpec& t : spec.terms) {
    if (t.multiplier && is_rate(*t.multiplier)) t.variables = {AeroVariable::alpha};
  }
  for (RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy}) {
    const SurrogateModel m = fit_model(spec, d, crt_options(loss));
    for (const CrtDerivative& c : kCrtDerivatives) {
      AeroJacobian j;
      m.evaluate(crt_at(kCrtAlphaDeg, 0.0), j);
      EXPECT_NEAR(j(c.coefficient, static_cast<int>(c.rate)), c.value,
                  kCrtExact * std::fabs(c.value))
          << coefficient_name(c.coefficient) << " loss " << static_cast<int>(loss);
    }
  }
}

// Rows all equal (range 0) over an alpha x beta grid: the fit is that constant with each loss
// (the constant is in the spline space and has no second differences: an exact solution).
TEST(ConstantRateTerms, RowsAllEqualAreReproducedWithEachLoss) {
  Dataset d;
  const std::array<double, kCoefficientCount> value = {0.0421, 0.0, -0.3, 0.0, 0.015, 0.0};
  for (double a_deg : {-2.0, 0.0, 3.0, 6.0, 10.0}) {
    for (double b_deg : {0.0, 2.0, 5.0}) {
      StaticPoint p;
      p.input = crt_at(a_deg, b_deg);
      p.value = value;
      d.points.push_back(p);
    }
  }
  add_mirror_images(d);
  const ModelSpec spec = automatic_spec(d, {}, true);
  for (RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy}) {
    FitSummary summary;
    const SurrogateModel m = fit_model(spec, d, crt_options(loss), &summary);
    for (const auto& [a_deg, b_deg] : {std::pair{-2.0, 0.0}, {1.7, 3.3}, {8.2, -4.1}}) {
      const auto c = m.evaluate(crt_at(a_deg, b_deg));
      for (std::size_t k = 0; k < c.size(); ++k) {
        // Relative to the value; the zero (lateral) ones to 1e-9 absolute.
        EXPECT_NEAR(c[k], value[k], kCrtExact * std::max(std::fabs(value[k]), 1.0))
            << coefficient_name(static_cast<int>(k)) << " loss " << static_cast<int>(loss);
      }
    }
    ASSERT_EQ(summary.parts.size(), 6u);
    EXPECT_EQ(relative_error_text(summary.parts[0]).rfind("25 equal values 0.0421, RMS ", 0), 0u)
        << relative_error_text(summary.parts[0]);
    EXPECT_EQ(relative_error_text(summary.parts[1]), "25 equal values 0");
  }
}

const SurrogateAeroModel& crt_model() {
  static const SurrogateAeroModel m = [] {
    ReferenceGeometry ref;
    ref.area_m2 = 27.87;
    ref.span_m = 9.144;
    ref.chord_m = 3.45;
    const Dataset d = crt_data();
    return SurrogateAeroModel(fit_model(automatic_spec(d, {}, true), d, FitOptions{}), ref,
                              "constant rate terms");
  }();
  return m;
}

// Inputs at grid nodes of the exports (alpha, beta breakpoints), rates on.
std::vector<AeroInput> crt_nodes() {
  std::vector<AeroInput> out;
  for (const auto& [a_deg, b_deg, q] :
       {std::tuple{0.0, 0.0, 0.01}, {2.0, 4.0, -0.02}, {6.0, -4.0, 0.03}, {4.0, 0.0, 0.0}}) {
    AeroInput in = crt_at(a_deg, b_deg);
    in.q_hat = q;
    in.p_hat = -2 * q;
    in.r_hat = 0.5 * q;
    out.push_back(in);
  }
  return out;
}

TEST(ConstantRateTerms, AConstantTermRoundTripsThroughTheModelFile) {
  const SurrogateAeroModel& m = crt_model();
  db::test::ScratchFolder dir("constant-terms");
  write_model_file(dir / "m.json", m, {});
  const SurrogateAeroModel back = read_model_file(dir / "m.json");
  const Term* t = crt_rate_term(back.model(), 4, AeroVariable::q_hat);
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(t->axes.empty());
  for (const AeroInput& in : crt_nodes()) {
    AeroJacobian ja, jb;
    const auto a = m.model().evaluate(in, ja), b = back.model().evaluate(in, jb);
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]);  // 17 digits in the file
    EXPECT_TRUE(ja == jb);
  }
}

TEST(ConstantRateTerms, AConstantTermIsAConstantInTheDavemlExport) {
  const SurrogateAeroModel& m = crt_model();
  db::test::ScratchFolder dir("constant-terms");
  write_daveml(dir / "m.dml", m, {2, 12, 1e-9});
  const auto dml = flightsim::daveml::DavemlModel::load(dir / "m.dml");
  ASSERT_EQ(dml.check_cases().size(), 12u);
  for (const auto& c : dml.check_cases()) {
    for (const auto& cmp : flightsim::daveml::compare_outputs(dml, c)) {
      EXPECT_TRUE(cmp.passed()) << c.name << " " << cmp.signal << " expected " << cmp.expected
                                << " got " << cmp.actual;
    }
  }
  flightsim::DavemlAeroMapping map;
  using Q = flightsim::DavemlAeroQuantity;
  const double to_deg = 1.0 / units::deg;
  map.inputs = {{"alpha_deg", Q::alpha_rad, to_deg},
                {"beta_deg", Q::beta_rad, to_deg},
                {"p_hat", Q::p_hat, 1.0},
                {"q_hat", Q::q_hat, 1.0},
                {"r_hat", Q::r_hat, 1.0}};
  map.coefficients = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};
  map.area_m2.value_si = 1.0;
  map.span_m.value_si = 1.0;
  map.chord_m.value_si = 1.0;
  const flightsim::DavemlAeroModel adapter(flightsim::daveml::DavemlModel::load(dir / "m.dml"),
                                           map);
  for (const AeroInput& in : crt_nodes()) {
    const auto a = adapter.evaluate(in);
    const auto b = m.model().evaluate(in);
    // At grid nodes the linear tables equal the splines; the constants are exact: round-off.
    EXPECT_NEAR(a.CZ, b[2], 1e-12);
    EXPECT_NEAR(a.Cl, b[3], 1e-12);
    EXPECT_NEAR(a.Cm, b[4], 1e-12);
    EXPECT_NEAR(a.Cn, b[5], 1e-12);
  }
}

TEST(ConstantRateTerms, AConstantTermIsAValueInTheJsbsimExport) {
  const SurrogateAeroModel& m = crt_model();
  const std::string xml = jsbsim_aerodynamics(m, {2});
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(xml.c_str()));
  std::size_t constants = 0;
  for (const auto& axis : doc.child("aerodynamics").children("axis")) {
    for (const auto& f : axis.children("function")) {
      const std::string name = f.attribute("name").as_string();
      const std::size_t t = std::stoul(name.substr(name.find("_term") + 5));
      ASSERT_LT(t, m.model().terms().size());
      const Term& term = m.model().terms()[t];
      const pugi::xml_node product = f.child("product");
      if (!term.axes.empty()) {
        EXPECT_TRUE(product.child("table")) << name;
        continue;
      }
      ++constants;
      EXPECT_FALSE(product.child("table")) << name;
      // The constant, to the 17 digits it is written with.
      EXPECT_EQ(product.child("value").text().as_double(), term.coefficients.at(0)) << name;
      // qbar S [b|c] x (b or c)/2V x rate x the value: the rate's properties are there.
      std::vector<std::string> props;
      for (const auto& p : product.children("property")) props.push_back(p.text().get());
      const std::string rate = term.multiplier == AeroVariable::q_hat ? "velocities/q-aero-rad_sec"
                               : term.multiplier == AeroVariable::p_hat
                                   ? "velocities/p-aero-rad_sec"
                                   : "velocities/r-aero-rad_sec";
      EXPECT_NE(std::find(props.begin(), props.end(), rate), props.end()) << name;
    }
  }
  EXPECT_EQ(constants, kCrtDerivatives.size());
}

// A store configuration whose derivatives are at one alpha, over a clean model whose Cm_q
// varies with alpha: the increment is one constant, the configuration's derivative minus the
// clean model's at that condition, and the loaded model's derivative there is the measured one.
TEST(ConstantRateTerms, AnIncrementFromOneAlphaIsTheDifferenceOfTheDerivatives) {
  Dataset clean = crt_data();
  clean.derivatives.clear();
  for (double a_deg : {0.0, 2.0, 4.0, 6.0}) {
    DerivativePoint q;
    q.input = crt_at(a_deg, 0.0);
    q.coefficient = 4;
    q.rate = AeroVariable::q_hat;
    q.value = -14.0 - 0.4 * a_deg;
    clean.derivatives.push_back(q);
  }
  auto model = std::make_shared<SurrogateAeroModel>(
      fit_model(automatic_spec(clean, {}, true), clean, FitOptions{}), ReferenceGeometry{},
      "clean");
  ASSERT_FALSE(crt_rate_term(model->model(), 4, AeroVariable::q_hat)->axes.empty());

  Dataset tanks;
  for (const StaticPoint& p : crt_data().points) {
    if (p.input.beta_rad < 0) continue;  // stored data: one side (fit_store_increment mirrors)
    StaticPoint s = p;
    s.value[0] += 0.006;
    s.value[4] += 0.004 - 0.03 * p.input.alpha_rad;
    tanks.points.push_back(s);
  }
  DerivativePoint q;
  q.input = crt_at(kCrtAlphaDeg, 0.0);
  q.coefficient = 4;
  q.rate = AeroVariable::q_hat;
  q.value = -18.5;
  tanks.derivatives.push_back(q);
  FitSummary summary;
  model->mutable_store_increments().push_back(fit_store_increment(
      model->model(), "two_tanks", {"4=tank", "6=tank"}, tanks, false, FitOptions{}, &summary));

  AeroJacobian jc;
  model->model().evaluate(crt_at(kCrtAlphaDeg, 0.0), jc);
  const double expected = -18.5 - jc(4, static_cast<int>(AeroVariable::q_hat));
  const Term* t = crt_rate_term(model->store_increments()[0].model, 4, AeroVariable::q_hat);
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(t->axes.empty());
  ASSERT_EQ(t->coefficients.size(), 1u);
  EXPECT_NEAR(t->coefficients[0], expected, kCrtExact * std::fabs(expected));
  const LoadoutAeroModel loaded(model, {"6=tank", "4=tank"});
  EXPECT_EQ(loaded.selection().basis, IncrementBasis::measured);
  const int qc = static_cast<int>(AeroVariable::q_hat);
  EXPECT_NEAR(loaded.jacobian(crt_at(kCrtAlphaDeg, 0.0))(4, qc), -18.5, kCrtExact * 18.5);
  // Elsewhere: the clean model's derivative plus the same constant.
  AeroJacobian j5;
  model->model().evaluate(crt_at(5.0, 0.0), j5);
  EXPECT_NEAR(loaded.jacobian(crt_at(5.0, 0.0))(4, qc), j5(4, qc) + expected, kCrtExact * 18.5);
}

}  // namespace
}  // namespace vft::surrogate
