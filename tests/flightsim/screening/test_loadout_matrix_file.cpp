// The loadout matrix file: the example reads, and each kind of bad input is one InputError that
// names the file, the line and the key.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "flightsim/screening/loadout_matrix_file.hpp"
#include "screening_test_support.hpp"

namespace vft::flightsim::screening {
namespace {

using testing::matrix_text;
using testing::parse;

TEST(LoadoutMatrixFile, ExampleReads) {
  const ScreeningSpec s =
      read_loadout_matrix_file(testing::source_dir() / "examples/screening/f16_stores.toml");
  EXPECT_EQ(s.name, "f16_stores");
  // Symmetric combinations of tips (1+9), wing tanks (4+6) and the centreline tank: 2^3.
  EXPECT_EQ(s.loadouts.size(), 8u);
  EXPECT_EQ(s.loadouts.front().loadout.name, "clean");
  EXPECT_EQ(s.conditions.size(), 3u);
  EXPECT_EQ(s.maneuvers.size(), 6u);
  EXPECT_EQ(s.increments.size(), 6u);
  EXPECT_TRUE(s.rerun.mesh_file.empty());  // each loadout meshed with its own stores
  EXPECT_EQ(s.rerun.mesh_level, "coarse");
  EXPECT_EQ(s.flags.top_n, 3);
}

// Where an InputError points.
struct Where {
  int line;
  std::string key;
};

Where error_of(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const InputError& e) {
    return {e.where().line.value_or(0), e.where().key};
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {0, ""};
}

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

TEST(LoadoutMatrixFile, UnknownKeyNamesLineAndKey) {
  const std::string text = matrix_text("list = [ { stores = [] } ]\nsymetric_only = true\n");
  const Where w = error_of(text);
  EXPECT_EQ(w.key, "loadouts.symetric_only");
  EXPECT_EQ(w.line, line_of(text, "symetric_only"));
}

TEST(LoadoutMatrixFile, StoreNotAllowedAtStation) {
  const std::string text = matrix_text("list = [ { stores = [\"5=aim9\"] } ]\n");
  const Where w = error_of(text);
  EXPECT_EQ(w.key, "loadouts.list[0].stores");
  EXPECT_EQ(w.line, line_of(text, "stores = [\"5=aim9\"]"));
}

TEST(LoadoutMatrixFile, BadManeuverParameterNamesParameters) {
  std::string text = matrix_text("list = [ { stores = [] } ]\n");
  text += "\n[[maneuvers]]\nname = \"loaded_roll\"\nparameters = { load_factor_g = 12.0 }\n";
  const Where w = error_of(text);
  EXPECT_EQ(w.key, "maneuvers[3].parameters");
}

TEST(LoadoutMatrixFile, IncrementColumnOfTheWrongLength) {
  const std::string extra =
      "\n[[increments]]\nstores = [\"5=tank_300gal\"]\nalpha_deg = [0.0, 10.0]\ndCm = [0.1]\n";
  const std::string text = matrix_text("list = [ { stores = [] } ]\n", extra);
  const Where w = error_of(text);
  EXPECT_EQ(w.key, "increments[0].dCm");
  EXPECT_EQ(w.line, line_of(text, "dCm = [0.1]"));
}

TEST(LoadoutMatrixFile, IncrementsFromASurrogateFileOrTablesNotBoth) {
  // Any existing file passes the reader (the command reads the model): the aircraft file here.
  const std::string aero = "\n[aero]\nincrements = \"" + testing::aircraft_path() + "\"\n";
  const ScreeningSpec s = parse(matrix_text("list = [ { stores = [] } ]\n", aero));
  ASSERT_TRUE(s.increments_file.has_value());
  EXPECT_EQ(s.increments_file->string(), testing::aircraft_path());
  EXPECT_TRUE(s.increments.empty());
  const std::string both =
      matrix_text("list = [ { stores = [] } ]\n", aero + testing::kUnstableIncrement);
  const Where w = error_of(both);
  EXPECT_EQ(w.key, "increments[0].stores");
  EXPECT_EQ(error_of(matrix_text("list = [ { stores = [] } ]\n",
                                 "\n[aero]\nincrements = \"no-such-model.json\"\n"))
                .key,
            "aero.increments");
}

TEST(LoadoutMatrixFile, BothOrNeitherLoadoutForm) {
  EXPECT_EQ(error_of(matrix_text("symmetric_only = true\n")).key, "loadouts");
}

TEST(LoadoutMatrixFile, TooManyLoadouts) {
  const Where w = error_of(
      matrix_text("stations = { \"4\" = [], \"5\" = [], \"6\" = [] }\nmax_loadouts = 4\n"));
  EXPECT_EQ(w.key, "loadouts.stations");
}

TEST(LoadoutMatrixFile, DuplicateManeuverNeedsALabel) {
  std::string text = matrix_text("list = [ { stores = [] } ]\n");
  text += "\n[[maneuvers]]\nname = \"roll_360\"\n";
  EXPECT_EQ(error_of(text).key, "maneuvers[3].name");
  text += "label = \"roll_360_again\"\n";
  EXPECT_EQ(parse(text).maneuvers.back().label, "roll_360_again");
}

TEST(LoadoutMatrixFile, RerunMeshLevelCasesDurationSolverAndRanksRead) {
  const ScreeningSpec s =
      parse(matrix_text("list = [ { stores = [] } ]\n",
                        "\n[rerun]\nmesh_level = \"medium\"\nmax_cases = 2\nmax_duration_s = 0.5\n"
                        "ranks_per_case = 4\n[rerun.solver]\nlinear_operator = \"newton_krylov\"\n"
                        "freeze_limiter_after = 60\ncfl_max = 1000\n"));
  EXPECT_EQ(s.rerun.mesh_level, "medium");
  EXPECT_TRUE(s.rerun.mesh_file.empty());
  EXPECT_EQ(s.rerun.max_cases, 2);
  EXPECT_DOUBLE_EQ(s.rerun.max_duration_s, 0.5);
  EXPECT_EQ(s.rerun.ranks_per_case, 4);
  // As TOML text, in the file's order (an integer-valued CFL stays a float for the campaign).
  const std::vector<std::pair<std::string, std::string>> solver = {
      {"linear_operator", "\"newton_krylov\""},
      {"freeze_limiter_after", "60"},
      {"cfl_max", "1000.0"}};
  EXPECT_EQ(s.rerun.solver, solver);
}

TEST(LoadoutMatrixFile, RerunMeshFileAndMeshLevelTogetherAreRefused) {
  const std::string text = matrix_text(
      "list = [ { stores = [] } ]\n",
      "\n[rerun]\nmesh_file = \"" + testing::aircraft_path() + "\"\nmesh_level = \"coarse\"\n");
  const Where w = error_of(text);
  EXPECT_EQ(w.key, "rerun.mesh_level");
  EXPECT_EQ(w.line, line_of(text, "mesh_level"));
}

TEST(LoadoutMatrixFile, RerunSolverKeyTheCampaignDoesNotKnowNamesIt) {
  const std::string text = matrix_text("list = [ { stores = [] } ]\n",
                                       "\n[rerun]\nmesh_level = \"coarse\"\n[rerun.solver]\n"
                                       "lmiter = \"none\"\n");
  const Where w = error_of(text);
  EXPECT_EQ(w.key, "rerun.solver.lmiter");
  EXPECT_EQ(w.line, line_of(text, "lmiter"));
  EXPECT_EQ(error_of(matrix_text("list = [ { stores = [] } ]\n",
                                 "\n[rerun]\nmesh_level = \"coarse\"\nmax_cases = -1\n"))
                .key,
            "rerun.max_cases");
}

}  // namespace
}  // namespace vft::flightsim::screening
