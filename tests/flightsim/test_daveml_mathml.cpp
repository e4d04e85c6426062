// DAVE-ML variables and MathML calculations: every supported operator against the same formula
// in C++, piecewise (as NASA writes it, wrapped in apply, and nested), the minValue/maxValue
// limiters on inputs and results, initial values as input defaults and constants, implicit
// inputs, and evaluation in dependency order. Both sides evaluate the same libm functions on the
// same doubles, so agreement is to round-off (1e-14 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "tests/flightsim/test_daveml_support.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::flightsim::daveml {
namespace {

using testing::davefunc;
using testing::load_text;

constexpr ::vft::testing::Tolerance kMathmlRoundOff{1e-14, 1e-15};

// A variable `id` computed by the MathML `expr` (the content of <math>).
std::string calc(const std::string& id, const std::string& expr) {
  return "<variableDef name=\"" + id + "\" varID=\"" + id + "\" units=\"nd\"><calculation><math>" +
         expr + "</math></calculation><isOutput/></variableDef>\n";
}

std::string apply_op(const std::string& op, const std::string& args) {
  return "<apply><" + op + "/>" + args + "</apply>";
}

const std::string a = "<ci>a</ci>", b = "<ci>b</ci>", c = "<ci>c</ci>";

std::map<std::string, double> evaluate_all(const DavemlModel& m, std::vector<double> inputs) {
  std::vector<double> values(m.variable_count());
  m.evaluate(inputs, values);
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < values.size(); ++i) out[m.variables()[i].var_id] = values[i];
  return out;
}

TEST(DavemlMathMl, EveryOperatorMatchesItsFormula) {
  const std::string inputs = R"(
<variableDef name="a" varID="a" units="nd"><isInput/></variableDef>
<variableDef name="b" varID="b" units="nd"><isInput/></variableDef>
<variableDef name="c" varID="c" units="nd"><isInput/></variableDef>
)";
  const std::map<std::string, std::string> exprs = {
      {"plus", apply_op("plus", a + b + c)},
      {"minus2", apply_op("minus", a + b)},
      {"negate", apply_op("minus", a)},
      {"times", apply_op("times", a + b + c)},
      {"divide", apply_op("divide", a + b)},
      {"power", apply_op("power", a + "<cn>3</cn>")},
      {"square", apply_op("power", b + "<cn>2</cn>")},
      {"sqrt", apply_op("root", a)},
      {"cube_root", "<apply><root/><degree><cn>3</cn></degree>" + a + "</apply>"},
      {"abs", apply_op("abs", b)},
      {"exp", apply_op("exp", c)},
      {"ln", apply_op("ln", a)},
      {"log10", apply_op("log", a)},
      {"log2", "<apply><log/><logbase><cn>2</cn></logbase>" + a + "</apply>"},
      {"sin", apply_op("sin", c)},
      {"cos", apply_op("cos", c)},
      {"tan", apply_op("tan", c)},
      {"sec", apply_op("sec", c)},
      {"csc", apply_op("csc", c)},
      {"cot", apply_op("cot", c)},
      {"asin", apply_op("arcsin", c)},
      {"acos", apply_op("arccos", c)},
      {"atan", apply_op("arctan", b)},
      {"sinh", apply_op("sinh", c)},
      {"cosh", apply_op("cosh", c)},
      {"tanh", apply_op("tanh", c)},
      {"atan2", "<apply><csymbol definitionURL=\"http://daveml.org/function_spaces.html#atan2\"/>" +
                    b + a + "</apply>"},
      {"min", apply_op("min", a + b + c)},
      {"max", apply_op("max", a + b + c)},
      {"floor", apply_op("floor", b)},
      {"ceiling", apply_op("ceiling", b)},
      {"rem", apply_op("rem", a + "<cn>1.5</cn>")},
      {"quotient", apply_op("quotient", a + "<cn>1.5</cn>")},
      {"lt", apply_op("lt", b + a)},
      {"leq", apply_op("leq", a + a)},
      {"gt", apply_op("gt", b + a)},
      {"geq", apply_op("geq", c + a)},
      {"eq", apply_op("eq", a + "<cn>2.5</cn>")},
      {"neq", apply_op("neq", a + b)},
      {"chain", apply_op("lt", b + c + a)},
      {"and", apply_op("and", apply_op("gt", a + b) + apply_op("lt", c + a))},
      {"or", apply_op("or", apply_op("gt", b + a) + apply_op("lt", c + a))},
      {"xor", apply_op("xor", apply_op("gt", a + b) + apply_op("lt", c + a))},
      {"not", apply_op("not", apply_op("gt", a + b))},
      {"pi", apply_op("times", "<pi/>" + a)},
      {"e_notation", "<cn type=\"e-notation\">1.5<sep/>-3</cn>"},
      {"rational", "<cn type=\"rational\">3<sep/>4</cn>"},
      {"e", "<exponentiale/>"},
  };
  std::string body = inputs;
  for (const auto& [id, expr] : exprs) body += calc(id, expr);
  const DavemlModel m = load_text(davefunc(body));
  ASSERT_EQ(m.inputs(), (std::vector<std::string>{"a", "b", "c"}));

  const double A = 2.5, B = -1.25, C = 0.3;
  const auto v = evaluate_all(m, {A, B, C});
  const std::map<std::string, double> expected = {
      {"plus", A + B + C},
      {"minus2", A - B},
      {"negate", -A},
      {"times", A * B * C},
      {"divide", A / B},
      {"power", std::pow(A, 3)},
      {"square", B * B},
      {"sqrt", std::sqrt(A)},
      {"cube_root", std::pow(A, 1.0 / 3.0)},
      {"abs", std::fabs(B)},
      {"exp", std::exp(C)},
      {"ln", std::log(A)},
      {"log10", std::log10(A)},
      {"log2", std::log(A) / std::log(2.0)},
      {"sin", std::sin(C)},
      {"cos", std::cos(C)},
      {"tan", std::tan(C)},
      {"sec", 1 / std::cos(C)},
      {"csc", 1 / std::sin(C)},
      {"cot", 1 / std::tan(C)},
      {"asin", std::asin(C)},
      {"acos", std::acos(C)},
      {"atan", std::atan(B)},
      {"sinh", std::sinh(C)},
      {"cosh", std::cosh(C)},
      {"tanh", std::tanh(C)},
      {"atan2", std::atan2(B, A)},
      {"min", B},
      {"max", A},
      {"floor", -2.0},
      {"ceiling", -1.0},
      {"rem", 1.0},
      {"quotient", 1.0},
      {"lt", 1.0},
      {"leq", 1.0},
      {"gt", 0.0},
      {"geq", 0.0},
      {"eq", 1.0},
      {"neq", 1.0},
      {"chain", 1.0},
      {"and", 1.0},
      {"or", 1.0},
      {"xor", 0.0},
      {"not", 0.0},
      {"pi", std::numbers::pi * A},
      {"e_notation", 1.5e-3},
      {"rational", 0.75},
      {"e", std::numbers::e},
  };
  ASSERT_EQ(expected.size(), exprs.size());
  for (const auto& [id, x] : expected) EXPECT_CLOSE(v.at(id), x, kMathmlRoundOff) << id;
}

TEST(DavemlMathMl, PiecewiseAsNasaWritesItAndNested) {
  // s = -|x| if x < 0 else |x| wrapped in <apply> (F16_aero.dml's Cl0); w wraps an angle into
  // +/-180 with a nested piecewise (F16_control.dml's chiErr); n has no otherwise: NaN.
  const std::string piece_sign = R"(<apply><piecewise>
      <piece><apply><minus/><ci>ax</ci></apply><apply><lt/><ci>x</ci><cn>0</cn></apply></piece>
      <otherwise><ci>ax</ci></otherwise></piecewise></apply>)";
  const std::string wrap = R"(<piecewise>
      <piece><piecewise>
          <piece><apply><minus/><ci>x</ci><cn>360</cn></apply><apply><gt/><ci>x</ci><cn>0</cn></apply></piece>
          <otherwise><apply><plus/><ci>x</ci><cn>360</cn></apply></otherwise></piecewise>
        <apply><gt/><apply><abs/><ci>x</ci></apply><cn>180</cn></apply></piece>
      <otherwise><ci>x</ci></otherwise></piecewise>)";
  const std::string no_otherwise =
      R"(<piecewise><piece><cn>1</cn><apply><gt/><ci>x</ci><cn>1000</cn></apply></piece></piecewise>)";
  const DavemlModel m = load_text(
      davefunc("<variableDef name=\"x\" varID=\"x\" units=\"deg\"><isInput/></variableDef>\n" +
               calc("ax", apply_op("abs", "<ci>x</ci>")) + calc("s", piece_sign) + calc("w", wrap) +
               calc("n", no_otherwise)));
  for (const double x : {-270.0, -90.0, 0.0, 90.0, 270.0}) {
    const auto v = evaluate_all(m, {x});
    EXPECT_EQ(v.at("s"), x) << x;
    EXPECT_EQ(v.at("w"), x > 180 ? x - 360 : (x < -180 ? x + 360 : x)) << x;
    EXPECT_TRUE(std::isnan(v.at("n"))) << x;
  }
}

TEST(DavemlVariables, LimitsInitialValuesAndImplicitInputs) {
  const DavemlModel m = load_text(davefunc(R"(
<variableDef name="limited input" varID="u" units="nd" minValue="-1" maxValue="1"><isInput/></variableDef>
<variableDef name="with default" varID="d" units="nd" initialValue="35"><isInput/></variableDef>
<variableDef name="implicit" varID="i" units="nd"/>
<variableDef name="constant" varID="k" units="nd" initialValue="4" maxValue="3"/>
<variableDef name="limited result" varID="r" units="nd" minValue="0">
  <calculation><math><apply><plus/><ci>u</ci><ci>d</ci><ci>i</ci><ci>k</ci></apply></math></calculation>
</variableDef>
<variableDef name="folded" varID="f" units="nd">
  <calculation><math><apply><times/><ci>k</ci><cn>2</cn></apply></math></calculation>
</variableDef>)"));
  EXPECT_EQ(m.inputs(), (std::vector<std::string>{"u", "d", "i"}));
  EXPECT_EQ(m.default_inputs(), (std::vector<double>{0.0, 35.0, 0.0}));
  EXPECT_EQ(m.input_index_of("i"), 2);
  EXPECT_EQ(m.input_index_of("k"), -1);
  EXPECT_EQ(m.index_of("nope"), -1);
  EXPECT_TRUE(m.variables()[m.index_of("i")].is_input);

  auto v = evaluate_all(m, {5.0, 1.0, 2.0});
  EXPECT_EQ(v.at("u"), 1.0);  // limited to maxValue
  EXPECT_EQ(v.at("k"), 3.0);  // the initial value is limited too
  EXPECT_EQ(v.at("r"), 1.0 + 1.0 + 2.0 + 3.0);
  EXPECT_EQ(v.at("f"), 6.0);
  v = evaluate_all(m, {-5.0, -40.0, 0.0});
  EXPECT_EQ(v.at("u"), -1.0);
  EXPECT_EQ(v.at("r"), 0.0);  // -1 - 40 + 0 + 3 limited to minValue
}

TEST(DavemlVariables, EvaluateChecksTheSpanSizes) {
  const DavemlModel m =
      load_text(davefunc(R"(<variableDef name="x" varID="x" units="nd"><isInput/></variableDef>)"));
  std::vector<double> values(1), too_many_inputs(2), in(1), too_few_values(0);
  EXPECT_THROW(m.evaluate(too_many_inputs, values), std::invalid_argument);
  EXPECT_THROW(m.evaluate(in, too_few_values), std::invalid_argument);
  EXPECT_NO_THROW(m.evaluate(in, values));
}

TEST(DavemlCheckData, StaticShotsAreReadAndCompared) {
  const DavemlModel m = load_text(davefunc(R"(
<variableDef name="input x" varID="x" units="ft" initialValue="7"><isInput/></variableDef>
<variableDef name="other" varID="o" units="nd"><isInput/></variableDef>
<variableDef name="output y" varID="y" units="ft">
  <calculation><math><apply><times/><cn>3</cn><ci>x</ci></apply></math></calculation><isOutput/>
</variableDef>
<checkData>
  <staticShot name="one">
    <checkInputs><signal><signalName>input x</signalName><signalUnits>ft</signalUnits>
      <signalValue>2</signalValue></signal></checkInputs>
    <internalValues><signal><varID>x</varID><signalValue>2</signalValue></signal></internalValues>
    <checkOutputs><signal><signalName>output y</signalName><signalUnits>ft</signalUnits>
      <signalValue>6.001</signalValue><tol>0.01</tol></signal></checkOutputs>
  </staticShot>
  <staticShot name="two">
    <checkInputs/>
    <checkOutputs><signal><signalName>y</signalName><signalValue>21.5</signalValue>
      <tol>0.1</tol></signal></checkOutputs>
  </staticShot>
</checkData>)"));
  ASSERT_EQ(m.check_cases().size(), 2u);
  const CheckCase& one = m.check_cases()[0];
  EXPECT_EQ(one.name, "one");
  ASSERT_EQ(one.inputs.size(), 1u);
  EXPECT_EQ(one.inputs[0].variable, m.index_of("x"));
  EXPECT_EQ(one.inputs[0].units, "ft");
  const auto r1 = compare_outputs(m, one);
  ASSERT_EQ(r1.size(), 1u);
  EXPECT_TRUE(r1[0].passed());
  EXPECT_NEAR(r1[0].error(), 0.001, 1e-12);
  EXPECT_TRUE(compare_internal_values(m, one, 0.0)[0].passed());
  // Shot "two" sets no input: x keeps its initialValue, y = 21, 0.5 off with a 0.1 tolerance.
  const auto r2 = compare_outputs(m, m.check_cases()[1]);
  EXPECT_FALSE(r2[0].passed());
  EXPECT_EQ(r2[0].actual, 21.0);
}

}  // namespace
}  // namespace vft::flightsim::daveml
