// DAVE-ML gridded tables: 1-D and 2-D lookups with each extrapolate rule, the input limits of
// independentVarRef, the discrete/floor/ceiling interpolations, shared tables through
// griddedTableRef and the simple independentVarPts form. Tables hold linear or bilinear data, which
// multilinear interpolation reproduces exactly: the comparisons allow only round-off (1e-12).
#include <gtest/gtest.h>

#include <string>

#include "tests/flightsim/test_daveml_support.hpp"

namespace vft::flightsim::daveml {
namespace {

using testing::davefunc;
using testing::load_text;

constexpr double kDavemlTableRoundOff = 1e-12;

// y(x) on breakpoints 0, 1, 2 with values 0, 10, 40, the independentVarRef's attributes given.
std::string table_1d(const std::string& ref_attributes) {
  return davefunc(R"(
<variableDef name="x" varID="x" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="X"><bpVals>0, 1, 2</bpVals></breakpointDef>
<function name="y_of_x">
  <independentVarRef varID="x" )" +
                  ref_attributes + R"(/>
  <dependentVarRef varID="y"/>
  <functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="X"/></breakpointRefs>
    <dataTable> 0, 10, <!-- a comment splits the text --> 40 </dataTable>
  </griddedTableDef></functionDefn>
</function>)");
}

double eval1(const DavemlModel& m, double x) {
  std::vector<double> values(m.variable_count());
  const std::vector<double> in = {x};
  m.evaluate(in, values);
  return values[m.index_of("y")];
}

TEST(DavemlTable1D, InterpolatesLinearlyInside) {
  const DavemlModel m = load_text(table_1d(""));
  EXPECT_NEAR(eval1(m, 0.5), 5.0, kDavemlTableRoundOff);
  EXPECT_NEAR(eval1(m, 1.5), 25.0, kDavemlTableRoundOff);
  EXPECT_EQ(eval1(m, 1.0), 10.0);
  EXPECT_EQ(eval1(m, 2.0), 40.0);
}

TEST(DavemlTable1D, EachExtrapolateRule) {
  struct Rule {
    const char* attribute;
    double below;  // y(-1)
    double above;  // y(3)
  };
  // Slopes 10 below, 30 above: linear extrapolation gives -10 and 70; holding gives 0 and 40.
  for (const Rule& r : {Rule{"", 0, 40}, Rule{R"(extrapolate="neither")", 0, 40},
                        Rule{R"(extrapolate="min")", -10, 40}, Rule{R"(extrapolate="max")", 0, 70},
                        Rule{R"(extrapolate="both")", -10, 70}}) {
    const DavemlModel m = load_text(table_1d(r.attribute));
    EXPECT_NEAR(eval1(m, -1.0), r.below, kDavemlTableRoundOff) << r.attribute;
    EXPECT_NEAR(eval1(m, 3.0), r.above, kDavemlTableRoundOff) << r.attribute;
    EXPECT_NEAR(eval1(m, 0.5), 5.0, kDavemlTableRoundOff) << r.attribute;
  }
}

TEST(DavemlTable1D, MinAndMaxLimitTheInputBeforeLookupEvenWhenExtrapolating) {
  const DavemlModel m = load_text(table_1d(R"(min="0.25" max="1.5" extrapolate="both")"));
  EXPECT_NEAR(eval1(m, -1.0), 2.5, kDavemlTableRoundOff);
  EXPECT_NEAR(eval1(m, 3.0), 25.0, kDavemlTableRoundOff);
  EXPECT_NEAR(eval1(m, 1.0), 10.0, kDavemlTableRoundOff);
}

TEST(DavemlTable1D, DiscreteFloorAndCeiling) {
  const DavemlModel nearest = load_text(table_1d(R"(interpolate="discrete")"));
  EXPECT_EQ(eval1(nearest, 0.49), 0.0);
  EXPECT_EQ(eval1(nearest, 0.5), 10.0);  // an exact mid-point goes up
  EXPECT_EQ(eval1(nearest, 1.6), 40.0);
  EXPECT_EQ(eval1(nearest, -5.0), 0.0);
  EXPECT_EQ(eval1(nearest, 5.0), 40.0);

  const DavemlModel floor = load_text(table_1d(R"(interpolate="floor")"));
  EXPECT_EQ(eval1(floor, 0.99), 0.0);
  EXPECT_EQ(eval1(floor, 1.0), 10.0);
  EXPECT_EQ(eval1(floor, 1.99), 10.0);
  EXPECT_EQ(eval1(floor, -5.0), 0.0);
  EXPECT_EQ(eval1(floor, 5.0), 40.0);

  const DavemlModel ceiling = load_text(table_1d(R"(interpolate="ceiling")"));
  EXPECT_EQ(eval1(ceiling, 0.01), 10.0);
  EXPECT_EQ(eval1(ceiling, 1.0), 10.0);
  EXPECT_EQ(eval1(ceiling, 1.01), 40.0);
  EXPECT_EQ(eval1(ceiling, -5.0), 0.0);
  EXPECT_EQ(eval1(ceiling, 5.0), 40.0);
}

// z(x, y) = x y on x = 0, 1, 2 and y = 10, 20 (the last breakpoint varies fastest in the data),
// shared through a griddedTableRef, with each axis's attributes given.
std::string table_2d(const std::string& x_attributes, const std::string& y_attributes) {
  return davefunc(R"(
<variableDef name="x" varID="x" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isInput/></variableDef>
<variableDef name="z" varID="z" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="X"><bpVals>0 1 2</bpVals></breakpointDef>
<breakpointDef bpID="Y"><bpVals>10 20</bpVals></breakpointDef>
<griddedTableDef gtID="XY">
  <breakpointRefs><bpRef bpID="X"/><bpRef bpID="Y"/></breakpointRefs>
  <dataTable> 0, 0,
              10, 20,
              20, 40 </dataTable>
</griddedTableDef>
<function name="z_of_xy">
  <independentVarRef varID="x" )" +
                  x_attributes + R"(/>
  <independentVarRef varID="y" )" +
                  y_attributes + R"(/>
  <dependentVarRef varID="z"/>
  <functionDefn><griddedTableRef gtID="XY"/></functionDefn>
</function>)");
}

double eval2(const DavemlModel& m, double x, double y) {
  std::vector<double> values(m.variable_count());
  const std::vector<double> in = {x, y};
  m.evaluate(in, values);
  return values[m.index_of("z")];
}

TEST(DavemlTable2D, BilinearInsideAndDataInRowMajorOrder) {
  const DavemlModel m = load_text(table_2d("", ""));
  EXPECT_EQ(eval2(m, 2.0, 10.0), 20.0);
  EXPECT_EQ(eval2(m, 2.0, 20.0), 40.0);
  EXPECT_EQ(eval2(m, 1.0, 20.0), 20.0);
  EXPECT_NEAR(eval2(m, 1.5, 15.0), 22.5, kDavemlTableRoundOff);
  EXPECT_NEAR(eval2(m, 0.25, 12.0), 3.0, kDavemlTableRoundOff);
}

TEST(DavemlTable2D, EachExtrapolateRulePerAxis) {
  struct Case {
    const char* x_rule;
    const char* y_rule;
    double x, y, expected;
  };
  // z = x y where an axis extrapolates; the end value of that axis where it holds.
  for (const Case& tc : {
           Case{"neither", "neither", 3.0, 25.0, 40.0},
           Case{"neither", "neither", -1.0, 5.0, 0.0},
           Case{"max", "neither", 3.0, 25.0, 60.0},
           Case{"min", "neither", -1.0, 15.0, -15.0},
           Case{"min", "neither", 3.0, 15.0, 30.0},
           Case{"neither", "max", 1.0, 25.0, 25.0},
           Case{"neither", "min", 1.0, 5.0, 5.0},
           Case{"neither", "min", 1.0, 25.0, 20.0},
           Case{"both", "both", 3.0, 30.0, 90.0},
           Case{"both", "both", -1.0, 0.0, 0.0},
           Case{"both", "both", -1.0, 30.0, -30.0},
       }) {
    const DavemlModel m = load_text(table_2d(std::string("extrapolate=\"") + tc.x_rule + "\"",
                                             std::string("extrapolate=\"") + tc.y_rule + "\""));
    EXPECT_NEAR(eval2(m, tc.x, tc.y), tc.expected, kDavemlTableRoundOff)
        << tc.x_rule << "/" << tc.y_rule << " at (" << tc.x << ", " << tc.y << ")";
  }
}

TEST(DavemlTable2D, InterpolationChosenPerAxis) {
  // x by floor, y linear: z(1.7, 15) = z(1, 15) = 15.
  const DavemlModel m = load_text(table_2d(R"(interpolate="floor")", ""));
  EXPECT_NEAR(eval2(m, 1.7, 15.0), 15.0, kDavemlTableRoundOff);
  EXPECT_NEAR(eval2(m, 2.0, 12.5), 25.0, kDavemlTableRoundOff);
}

TEST(DavemlTable, SimpleFunctionFormWithIndependentVarPts) {
  const DavemlModel m = load_text(davefunc(R"(
<variableDef name="x" varID="x" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"/>
<function name="y_of_x">
  <independentVarPts varID="x" extrapolate="both">-1, 1</independentVarPts>
  <dependentVarPts varID="y">3, 7</dependentVarPts>
</function>)"));
  EXPECT_NEAR(eval1(m, 0.0), 5.0, kDavemlTableRoundOff);
  EXPECT_NEAR(eval1(m, 2.0), 9.0, kDavemlTableRoundOff);
}

TEST(DavemlTable, AMathMlCalculationFeedsATableAndReadsItsOutput) {
  // u = 2 x feeds the table; w = y + 1 reads it: the evaluation order follows the data flow,
  // not the order of the file.
  const DavemlModel m = load_text(davefunc(R"(
<variableDef name="w" varID="w" units="nd"><calculation><math><apply><plus/><ci>y</ci><cn>1</cn>
</apply></math></calculation><isOutput/></variableDef>
<variableDef name="y" varID="y" units="nd"/>
<variableDef name="u" varID="u" units="nd"><calculation><math><apply><times/><cn>2</cn><ci>x</ci>
</apply></math></calculation></variableDef>
<variableDef name="x" varID="x" units="nd"><isInput/></variableDef>
<breakpointDef bpID="U"><bpVals>0, 10</bpVals></breakpointDef>
<function name="y_of_u">
  <independentVarRef varID="u"/>
  <dependentVarRef varID="y"/>
  <functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="U"/></breakpointRefs>
    <dataTable>0, 100</dataTable></griddedTableDef></functionDefn>
</function>)"));
  std::vector<double> values(m.variable_count());
  const std::vector<double> in = {2.0};
  m.evaluate(in, values);
  EXPECT_NEAR(values[m.index_of("w")], 41.0, kDavemlTableRoundOff);
  EXPECT_EQ(m.outputs(), std::vector<std::string>{"w"});
}

}  // namespace
}  // namespace vft::flightsim::daveml
