// The screening end to end in-process: a loadout built to be laterally unstable is flagged with
// the criterion and its margin while the clean aircraft at the same condition is not; a failed
// trim is a finding; results do not depend on the number of threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "flightsim/screening/screening_runner.hpp"
#include "screening_test_support.hpp"

namespace vft::flightsim::screening {
namespace {

using testing::kUnstableIncrement;
using testing::matrix_text;
using testing::parse;

const ConditionResult& result_of(const ScreeningSpec& spec, const ScreeningResults& r,
                                 const std::string& loadout) {
  for (const auto& c : r.conditions) {
    if (spec.loadouts[c.loadout].loadout.name == loadout) return c;
  }
  throw std::runtime_error("no result for " + loadout);
}

const CriterionResult* find(const ConditionResult& r, const std::string& name) {
  for (const auto& c : r.criteria) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

TEST(ScreeningFlags, LaterallyUnstableCentrelineStoreIsFlaggedCleanIsNot) {
  const ScreeningSpec spec = parse(
      matrix_text("list = [ { name = \"clean\", stores = [] }, { name = \"centre pod\", stores = "
                  "[\"5=tank_300gal\"] } ]\n",
                  kUnstableIncrement));
  ScreeningResults r = run_screening(spec, table_models(spec));
  apply_flags(spec.flags, r);
  ASSERT_EQ(r.conditions.size(), 2u);

  const ConditionResult& clean = result_of(spec, r, "clean");
  ASSERT_TRUE(clean.trimmed) << clean.trim_message;
  EXPECT_FALSE(clean.flagged) << "clean risk " << clean.risk << " from "
                              << clean.criteria[clean.worst].name << " "
                              << clean.criteria[clean.worst].maneuver << " margin "
                              << clean.criteria[clean.worst].margin;
  const CriterionResult* clean_cn = find(clean, "cn_beta_dyn");
  ASSERT_NE(clean_cn, nullptr);
  EXPECT_GT(clean_cn->margin, 0);

  const ConditionResult& pod = result_of(spec, r, "centre pod");
  ASSERT_TRUE(pod.trimmed) << pod.trim_message;
  EXPECT_TRUE(pod.flagged);
  const CriterionResult* cn = find(pod, "cn_beta_dyn");
  ASSERT_NE(cn, nullptr);
  // The increment leaves Cn_beta_dyn = 0.0100 - 0.012 cos(15 deg) = -0.0016 per degree at
  // alpha 15 deg (0.0100 from the reference CSV) and lower where the clean value is smaller
  // (alpha 10: 0.0074 - 0.0118 = -0.0044): the margin must be negative by at least 1e-3 /deg,
  // far beyond the secant and interpolation differences (1e-6 /deg in the validation test).
  EXPECT_LT(cn->margin, -1e-3) << cn->note;
  EXPECT_EQ(cn->unit, "1/deg");
  EXPECT_GE(cn->risk, 1.0);
  EXPECT_GE(pod.risk, spec.flags.risk_threshold);
  // The maneuvers reached the alpha range of the increment (that is what makes it a finding).
  EXPECT_GT(pod.maneuver_alpha_max_rad, 10 * std::acos(-1.0) / 180);
  std::cout << "clean risk " << clean.risk << " (" << clean.criteria[clean.worst].name
            << "), pod risk " << pod.risk << ", pod Cn_beta_dyn margin " << cn->margin << " "
            << cn->unit << " (" << cn->note << ")\n";
}

TEST(ScreeningFlags, FailedTrimIsAFindingNotACrash) {
  // Mach 0.1 at sea level (34 m/s) is far below the F-16's stall speed: no trim.
  const ScreeningSpec spec =
      parse(matrix_text("list = [ { stores = [] } ]\n", "", "mach = [0.1]\naltitude_m = [0.0]\n"));
  ScreeningResults r = run_screening(spec, table_models(spec));
  apply_flags(spec.flags, r);
  ASSERT_EQ(r.conditions.size(), 1u);
  const ConditionResult& c = r.conditions[0];
  EXPECT_FALSE(c.trimmed);
  EXPECT_FALSE(c.trim_message.empty());
  ASSERT_EQ(c.criteria.size(), 1u);
  EXPECT_EQ(c.criteria[0].name, "trim");
  EXPECT_DOUBLE_EQ(c.risk, 2.0);
  EXPECT_TRUE(c.flagged);
  EXPECT_TRUE(c.maneuvers.empty());
}

TEST(ScreeningFlags, ResultsDoNotDependOnTheThreadCount) {
  const ScreeningSpec spec = parse(
      matrix_text("stations = { \"4\" = [\"tank_370gal\"], \"5\" = [\"tank_300gal\"], \"6\" = "
                  "[\"tank_370gal\"] }\n",
                  kUnstableIncrement, "mach = [0.45, 0.6]\naltitude_m = [3000.0]\n"));
  ASSERT_EQ(spec.loadouts.size(), 8u);
  RunnerOptions one, three;
  one.threads = 1;
  three.threads = 3;  // more threads than the machine's 2 cores: interleaving changes
  const ScreeningResults a = run_screening(spec, table_models(spec), one);
  const ScreeningResults b = run_screening(spec, table_models(spec), three);
  ASSERT_EQ(a.conditions.size(), b.conditions.size());
  for (std::size_t i = 0; i < a.conditions.size(); ++i) {
    const auto &x = a.conditions[i], &y = b.conditions[i];
    EXPECT_EQ(x.loadout, y.loadout);
    EXPECT_EQ(x.condition, y.condition);
    // Bit for bit: every task is computed alone by the same operations.
    EXPECT_EQ(x.risk, y.risk);
    ASSERT_EQ(x.criteria.size(), y.criteria.size());
    for (std::size_t k = 0; k < x.criteria.size(); ++k) {
      EXPECT_EQ(x.criteria[k].name, y.criteria[k].name);
      EXPECT_EQ(x.criteria[k].margin, y.criteria[k].margin) << x.criteria[k].name;
    }
    EXPECT_EQ(x.trim_alpha_rad, y.trim_alpha_rad);
  }
}

TEST(ScreeningFlags, TopNFlagsTheHighestRisks) {
  ScreeningResults r;
  for (double risk : {0.2, 0.9, 0.5, 1.3}) {
    ConditionResult c;
    c.risk = risk;
    r.conditions.push_back(c);
  }
  apply_flags({1.0, 2}, r);
  EXPECT_FALSE(r.conditions[0].flagged);
  EXPECT_TRUE(r.conditions[1].flagged);
  EXPECT_EQ(r.conditions[1].flag_reason, "top_n");
  EXPECT_FALSE(r.conditions[2].flagged);
  EXPECT_TRUE(r.conditions[3].flagged);
  EXPECT_EQ(r.conditions[3].flag_reason, "threshold");
}

}  // namespace
}  // namespace vft::flightsim::screening
