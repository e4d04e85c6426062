// The JSBSim <aerodynamics> export parsed back with pugixml: its structure (six axes, one
// function per term, JSBSim's property names), and its tables and functions evaluated at grid
// nodes reproduce the model (each term to round-off; each axis's force or moment as qbar S [b|c]
// times the coefficient).
#include <gtest/gtest.h>

#include <map>
#include <pugixml.hpp>
#include <sstream>

#include "core/units.hpp"
#include "surrogate/fit.hpp"
#include "surrogate/jsbsim_export.hpp"

namespace vft::surrogate {
namespace {

SurrogateAeroModel jsb_test_model() {
  ModelSpec s;
  s.axes = {{AeroVariable::alpha, {-0.2, 0.1, 0.4, 0.8}},
            {AeroVariable::beta, {-0.4, 0.0, 0.4}},
            {AeroVariable::elevator, {-0.4, 0.0, 0.4}}};
  s.terms = {{0, {AeroVariable::alpha, AeroVariable::elevator}, std::nullopt},
             {1, {AeroVariable::alpha, AeroVariable::beta}, std::nullopt},
             {1, {AeroVariable::alpha, AeroVariable::beta}, AeroVariable::rudder},
             {3, {AeroVariable::alpha, AeroVariable::beta}, AeroVariable::aileron},
             {3, {AeroVariable::alpha}, AeroVariable::p_hat},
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
                     r * (0.05 - a * 0.02) - 0.1 * b,
                     -0.1 * a - 0.5 * e + 0.2 * b * b,
                     NAN};
          d.points.push_back(p);
        }
      }
    }
    for (auto [c, rate, v] : {std::tuple{4, AeroVariable::q_hat, -5 + 3 * a},
                              std::tuple{3, AeroVariable::p_hat, -0.3 - 0.1 * a}}) {
      DerivativePoint q;
      q.input.alpha_rad = a;
      q.coefficient = c;
      q.rate = rate;
      q.value = v;
      d.derivatives.push_back(q);
    }
  }
  ReferenceGeometry ref;
  ref.area_m2 = 27.87;
  ref.span_m = 9.144;
  ref.chord_m = 3.45;
  return SurrogateAeroModel(fit_model(s, d, FitOptions{}), ref, "jsbsim test");
}

// One JSBSim table read back: its independent properties and its data on the grid.
struct JsbTable {
  std::vector<std::string> inputs;
  std::vector<double> rows, columns, pages;  // breakpoints (columns, pages: one 0 if absent)
  std::map<std::tuple<std::size_t, std::size_t, std::size_t>, double> values;

  static std::size_t index_of(const std::vector<double>& bp, double x) {
    for (std::size_t i = 0; i < bp.size(); ++i) {
      if (std::fabs(bp[i] - x) < 1e-12) return i;
    }
    ADD_FAILURE() << x << " is not a breakpoint";
    return 0;
  }
  double at(const std::map<std::string, double>& props) const {
    const std::size_t i = index_of(rows, props.at(inputs[0]));
    const std::size_t j = inputs.size() >= 2 ? index_of(columns, props.at(inputs[1])) : 0;
    const std::size_t k = inputs.size() >= 3 ? index_of(pages, props.at(inputs[2])) : 0;
    return values.at({i, j, k});
  }
};

JsbTable read_table(const pugi::xml_node& t) {
  JsbTable out;
  for (const auto& v : t.children("independentVar")) out.inputs.push_back(v.text().get());
  const std::size_t d = out.inputs.size();
  std::size_t k = 0;
  for (const auto& data : t.children("tableData")) {
    if (d == 3) out.pages.push_back(data.attribute("breakPoint").as_double());
    std::istringstream in(data.text().get());
    std::string line;
    bool header = d >= 2;
    std::vector<double> rows;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::vector<double> v;
      double x;
      while (ls >> x) v.push_back(x);
      if (v.empty()) continue;
      if (header) {
        out.columns = v;
        header = false;
        continue;
      }
      EXPECT_EQ(v.size(), (d >= 2 ? out.columns.size() : 1u) + 1);
      rows.push_back(v[0]);
      for (std::size_t j = 1; j < v.size(); ++j) out.values[{rows.size() - 1, j - 1, k}] = v[j];
    }
    out.rows = rows;
    ++k;
  }
  if (d < 2) out.columns = {0.0};
  if (d < 3) out.pages = {0.0};
  return out;
}

TEST(SurrogateJsbsimExport, ParsesBackAndReproducesTheModelAtGridNodes) {
  const SurrogateAeroModel m = jsb_test_model();
  const std::string xml = jsbsim_aerodynamics(m, {2});
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(xml.c_str())) << xml.substr(0, 400);
  const pugi::xml_node aero = doc.child("aerodynamics");
  ASSERT_TRUE(aero);
  const std::vector<std::string> names = {"X", "Y", "Z", "ROLL", "PITCH", "YAW"};
  std::vector<pugi::xml_node> axes;
  for (const auto& a : aero.children("axis")) axes.push_back(a);
  ASSERT_EQ(axes.size(), 6u);

  // Property values at a grid node (alpha 0.25 = 0.1 + half an interval at refine 2, beta 0.2,
  // elevator -0.2), rates and deflections arbitrary, US units for qbar and the geometry.
  const double qbar = 250.0, S = m.reference().area_m2 / units::ft2;
  const double b = m.reference().span_m / units::ft, c = m.reference().chord_m / units::ft;
  const double V_fps = 600.0;
  std::map<std::string, double> props = {{"aero/qbar-psf", qbar},
                                         {"metrics/Sw-sqft", S},
                                         {"metrics/bw-ft", b},
                                         {"metrics/cbarw-ft", c},
                                         {"aero/alpha-rad", 0.25},
                                         {"aero/beta-rad", 0.2},
                                         {"fcs/elevator-pos-rad", -0.2},
                                         {"fcs/left-aileron-pos-rad", 0.13},
                                         {"fcs/rudder-pos-rad", -0.07},
                                         {"aero/bi2vel", b / (2 * V_fps)},
                                         {"aero/ci2vel", c / (2 * V_fps)},
                                         {"velocities/p-aero-rad_sec", 0.9},
                                         {"velocities/q-aero-rad_sec", 0.15}};
  AeroInput in;
  in.alpha_rad = 0.25;
  in.beta_rad = 0.2;
  in.controls.elevator_rad = -0.2;
  in.controls.aileron_rad = 0.13;
  in.controls.rudder_rad = -0.07;
  in.p_hat = 0.9 * b / (2 * V_fps);
  in.q_hat = 0.15 * c / (2 * V_fps);
  const auto coeff = m.model().evaluate(in);

  std::size_t functions = 0;
  for (std::size_t a = 0; a < 6; ++a) {
    EXPECT_EQ(axes[a].attribute("name").as_string(), names[a]);
    double sum = 0;
    for (const auto& f : axes[a].children("function")) {
      ++functions;
      const std::string fname = f.attribute("name").as_string();
      const std::size_t t = std::stoul(fname.substr(fname.find("_term") + 5));
      ASSERT_LT(t, m.model().terms().size());
      const Term& term = m.model().terms()[t];
      EXPECT_EQ(term.coefficient, static_cast<int>(a)) << fname;
      const pugi::xml_node product = f.child("product");
      ASSERT_TRUE(product) << fname;
      double value = 1;
      std::vector<std::string> used;
      for (const auto& p : product.children("property")) {
        used.push_back(p.text().get());
        ASSERT_EQ(props.count(used.back()), 1u) << "unknown property " << used.back();
        value *= props.at(used.back());
      }
      EXPECT_EQ(used[0], "aero/qbar-psf");
      EXPECT_EQ(used[1], "metrics/Sw-sqft");
      const JsbTable table = read_table(product.child("table"));
      EXPECT_EQ(table.inputs.size(), term.axes.size()) << fname;
      // Every table node equals the term's spline value there (17 significant digits).
      for (std::size_t i = 0; i < table.rows.size(); ++i) {
        for (std::size_t j = 0; j < table.columns.size(); ++j) {
          for (std::size_t k = 0; k < table.pages.size(); ++k) {
            AeroInput node;
            for (const Axis& ax : m.model().axes()) set(node, ax.variable, ax.basis.lower());
            const double x[3] = {table.rows[i], table.columns[j], table.pages[k]};
            for (std::size_t q = 0; q < term.axes.size(); ++q) {
              const AeroVariable v =
                  m.model().axes()[static_cast<std::size_t>(term.axes[q])].variable;
              EXPECT_EQ(table.inputs[q], jsbsim_property(v));
              set(node, v, x[q]);
            }
            EXPECT_EQ(table.values.at({i, j, k}), m.model().term_value(t, node)) << fname;
          }
        }
      }
      sum += value * table.at(props);
    }
    // The axis's force (lbf) or moment (ft lbf) = qbar S [b | c] C, to round-off.
    const double length = a == 3 || a == 5 ? b : (a == 4 ? c : 1.0);
    const double expected = qbar * S * length * coeff[a];
    EXPECT_NEAR(sum, expected, 1e-12 * qbar * S * length) << names[a];
  }
  EXPECT_EQ(functions, m.model().terms().size());
  EXPECT_NE(xml.find("wingarea 299.99"), std::string::npos);  // 27.87 m^2 in ft^2, for <metrics>
}

TEST(SurrogateJsbsimExport, RefusesTermsOfFourInputs) {
  ModelSpec s;
  s.axes = {{AeroVariable::alpha, {0.0, 0.5}},
            {AeroVariable::beta, {-0.2, 0.2}},
            {AeroVariable::mach, {0.3, 0.9}},
            {AeroVariable::elevator, {-0.3, 0.3}}};
  s.terms = {{0,
              {AeroVariable::alpha, AeroVariable::beta, AeroVariable::mach, AeroVariable::elevator},
              std::nullopt}};
  Dataset d;
  StaticPoint p;
  p.input.mach = 0.5;
  p.value[0] = 0.1;
  d.points.push_back(p);
  const SurrogateAeroModel m(fit_model(s, d, FitOptions{}), {}, "four");
  EXPECT_THROW(jsbsim_aerodynamics(m), std::invalid_argument);
}

}  // namespace
}  // namespace vft::surrogate
