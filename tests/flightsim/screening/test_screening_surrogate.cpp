// The screening on a surrogate aero model file (`[aero] surrogate`): a coarse B-spline model
// fitted to the Stevens-Lewis tables (tests/surrogate/f16_data.hpp), written as a model file,
// named in the loadout matrix file and loaded as `vft screen` loads it. The screening trims and
// flies on it, and the trim is close to the tables' own.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "flightsim/f16_models.hpp"
#include "flightsim/screening/screening_runner.hpp"
#include "screening_test_support.hpp"
#include "surrogate/model_file.hpp"
#include "tests/surrogate/f16_data.hpp"

namespace vft::flightsim::screening {
namespace {

namespace fs = std::filesystem;

TEST(ScreeningSurrogate, ScreensOnASurrogateModelFile) {
  namespace st = surrogate::testing;
  const auto tables = make_f16_aero("stevens_lewis");
  // Coarse knots (a few hundred coefficients per term: a fit of about a second); data at the
  // tables' own breakpoints, both signs of beta (the tables are not mirror-symmetric).
  st::Grid data;
  data.alpha = st::deg({-10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45});
  data.beta = st::deg({-20, -15, -10, -5, 0, 5, 10, 15, 20});
  data.elevator = st::deg({-25, 0, 25});
  st::Grid knots;
  knots.alpha = st::deg({-10, 0, 10, 20, 30, 45});
  knots.beta = st::deg({-20, -10, 0, 10, 20});
  knots.elevator = data.elevator;
  surrogate::Dataset ds;
  ds.points = st::static_points(*tables, data, [](double, double) { return true; });
  ds.derivatives = st::derivative_points(*tables, data.alpha);
  surrogate::ModelSpec spec = st::f16_spec(knots);
  spec.symmetric_configuration = false;
  const surrogate::SurrogateModel model = surrogate::fit_model(spec, ds, {});
  const fs::path dir = fs::path(VFT_BINARY_DIR) / "test-scratch" / "screening" /
                       ("surrogate." + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "model.json";
  surrogate::write_model_file(
      file, surrogate::SurrogateAeroModel(model, tables->reference(), "coarse S-L fit"));

  const std::string text = testing::matrix_text("list = [ { stores = [] } ]\n", "",
                                                "mach = [0.5]\naltitude_m = [3000.0]\n");
  std::string with_aero = text;
  with_aero.insert(with_aero.find("[loadouts]"),
                   "[aero]\nsurrogate = \"" + file.string() + "\"\n\n");
  const ScreeningSpec s = testing::parse(with_aero);
  ASSERT_TRUE(s.surrogate_file.has_value());
  EXPECT_THROW((void)table_models(s), std::invalid_argument);  // the caller must load it
  ScreeningModels models;
  models.clean_aero = surrogate::read_aero_model_file(*s.surrogate_file);  // as vft screen
  models.engine = make_f16_engine(s.engine);
  const ScreeningResults r = run_screening(s, models);

  const ScreeningSpec on_tables = testing::parse(text);
  const ScreeningResults ref = run_screening(on_tables, table_models(on_tables));
  ASSERT_EQ(r.conditions.size(), 1u);
  ASSERT_TRUE(r.conditions[0].trimmed) << r.conditions[0].trim_message;
  ASSERT_TRUE(ref.conditions[0].trimmed);
  EXPECT_EQ(r.conditions[0].maneuvers.size(), 3u);
  // The coarse fit's Cm and CZ near the trim alpha (3-4 deg) are within about 1 % of range of
  // the tables': the trim alpha is within 0.5 deg of the tables' (measured difference printed).
  const double da =
      (r.conditions[0].trim_alpha_rad - ref.conditions[0].trim_alpha_rad) * 180 / std::acos(-1.0);
  std::cout << "trim alpha on the surrogate - on the tables: " << da << " deg\n";
  EXPECT_LT(std::fabs(da), 0.5);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace vft::flightsim::screening
