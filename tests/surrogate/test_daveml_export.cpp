// The DAVE-ML export reads back through flightsim's reader, its checkData pass, and the file
// evaluates as the surrogate at grid nodes (and close to it between them).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/units.hpp"
#include "flightsim/daveml/check_case.hpp"
#include "flightsim/daveml/daveml_aero_model.hpp"
#include "flightsim/daveml/daveml_model.hpp"
#include "surrogate/daveml_export.hpp"
#include "surrogate/fit.hpp"

namespace vft::surrogate {
namespace {

SurrogateAeroModel model_with_every_kind_of_term() {
  ModelSpec s;
  s.axes = {{AeroVariable::alpha, {-0.2, 0.1, 0.4, 0.8}},
            {AeroVariable::beta, {-0.4, 0.0, 0.4}},
            {AeroVariable::elevator, {-0.4, 0.0, 0.4}}};
  s.terms = {{0, {AeroVariable::alpha, AeroVariable::elevator}, std::nullopt},
             {1, {AeroVariable::alpha, AeroVariable::beta}, std::nullopt},
             {1, {AeroVariable::alpha, AeroVariable::beta}, AeroVariable::rudder},
             {3, {AeroVariable::alpha, AeroVariable::beta}, AeroVariable::aileron},
             {4, {AeroVariable::alpha, AeroVariable::beta, AeroVariable::elevator}, std::nullopt},
             {4, {AeroVariable::alpha}, AeroVariable::q_hat}};
  Dataset d;
  for (double a = -0.2; a <= 0.8; a += 0.1) {
    for (double b = -0.4; b <= 0.4001; b += 0.1) {
      for (double e : {-0.4, 0.0, 0.2, 0.4}) {
        for (double r : {0.0, 0.3}) {
          StaticPoint p;
          p.input.alpha_rad = a;
          p.input.beta_rad = b;
          p.input.controls.elevator_rad = e;
          p.input.controls.rudder_rad = r;
          p.input.controls.aileron_rad = r;
          p.value = {-0.02 + 0.3 * a * a - 0.05 * e,
                     -0.6 * b + r * 0.1,
                     NAN,
                     r * (0.05 - a * 0.02),
                     -0.1 * a - 0.5 * e + 0.2 * b * b,
                     NAN};
          d.points.push_back(p);
        }
      }
    }
    DerivativePoint q;
    q.input.alpha_rad = a;
    q.coefficient = 4;
    q.value = -5 + 3 * a;
    d.derivatives.push_back(q);
  }
  ReferenceGeometry ref;
  return SurrogateAeroModel(fit_model(s, d, FitOptions{}), ref, "export test");
}

TEST(SurrogateDavemlExport, ReadsBackWithPassingCheckData) {
  const auto m = model_with_every_kind_of_term();
  const auto path = std::filesystem::temp_directory_path() /
                    ("vft_surrogate_export_" + std::to_string(::getpid()) + ".dml");
  write_daveml(path, m, {4, 25, 1e-9});
  const auto dml = flightsim::daveml::DavemlModel::load(path);
  ASSERT_EQ(dml.check_cases().size(), 25u);
  for (const auto& c : dml.check_cases()) {
    for (const auto& cmp : flightsim::daveml::compare_outputs(dml, c)) {
      EXPECT_TRUE(cmp.passed()) << c.name << " " << cmp.signal << " expected " << cmp.expected
                                << " got " << cmp.actual;
    }
  }
  // Through the AeroModel adapter: at a grid node (alpha 0.175 rad is a refined node of
  // -0.2, 0.1, 0.4, 0.8 refined 4 times) the tables equal the spline; between nodes linear
  // interpolation of a cubic on a quarter of a knot interval stays within 1e-3.
  flightsim::DavemlAeroMapping map;
  using Q = flightsim::DavemlAeroQuantity;
  const double to_deg = 1.0 / units::deg;
  map.inputs = {{"alpha_deg", Q::alpha_rad, to_deg},       {"beta_deg", Q::beta_rad, to_deg},
                {"elevator_deg", Q::elevator_rad, to_deg}, {"aileron_deg", Q::aileron_rad, to_deg},
                {"rudder_deg", Q::rudder_rad, to_deg},     {"q_hat", Q::q_hat, 1.0}};
  map.coefficients = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};
  map.area_m2.value_si = 1.0;
  map.span_m.value_si = 1.0;
  map.chord_m.value_si = 1.0;
  const flightsim::DavemlAeroModel adapter(flightsim::daveml::DavemlModel::load(path), map);
  AeroInput node;
  node.alpha_rad = 0.175;
  node.beta_rad = 0.1;
  node.controls.elevator_rad = 0.2;
  node.controls.rudder_rad = 0.1;
  node.q_hat = 0.03;
  const auto a = adapter.evaluate(node), b = m.evaluate(node);
  EXPECT_NEAR(a.CX, b.CX, 1e-12);
  EXPECT_NEAR(a.CY, b.CY, 1e-12);
  EXPECT_NEAR(a.Cm, b.Cm, 1e-12);
  AeroInput between = node;
  between.alpha_rad = 0.21;
  between.beta_rad = 0.037;
  const auto c = adapter.evaluate(between), e = m.evaluate(between);
  EXPECT_NEAR(c.Cm, e.Cm, 1e-3);
  EXPECT_NEAR(c.CY, e.CY, 1e-3);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace vft::surrogate
