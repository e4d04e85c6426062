// Store configurations as increments over the clean aircraft (issue 9): increments of synthetic
// data built by superposition are recovered; a loadout never computed as a whole is estimated
// by superposition and marked so, a combination fitted directly is used as measured; the model
// file carries the increments (version 3) and older files still read.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/units.hpp"
#include "surrogate/database_source.hpp"
#include "surrogate/model_file.hpp"
#include "surrogate/store_increments.hpp"
#include "tests/surrogate/store_increment_db.hpp"

namespace vft::surrogate {
namespace {

using testing::pod_increment;
using testing::tanks_increment;

// The clean model and every store configuration's increment, fitted as `vft surrogate fit
// --store-increments` does.
std::shared_ptr<SurrogateAeroModel> fit_with_increments(const std::filesystem::path& file) {
  db::Database database(file, false);
  db::QueryFilter f;
  f.configuration = "clean";
  DatabaseData d = dataset_from_database(database, f);
  add_mirror_images(d.data);
  const ModelSpec spec = automatic_spec(d.data, {}, true);
  auto clean = std::make_shared<SurrogateAeroModel>(fit_model(spec, d.data, FitOptions{}),
                                                    d.reference, "clean");
  for (const StoreConfiguration& c : store_configurations(database, std::nullopt)) {
    if (c.stores.empty()) continue;
    db::QueryFilter fc;
    fc.configuration = c.name;
    const DatabaseData cd = dataset_from_database(database, fc);
    clean->mutable_store_increments().push_back(
        fit_store_increment(clean->model(), c.name, c.stores, cd.data, false, FitOptions{}));
  }
  return clean;
}

AeroInput at(double mach, double a_deg, double b_deg) {
  AeroInput in;
  in.mach = mach;
  in.alpha_rad = a_deg * units::deg;
  in.beta_rad = b_deg * units::deg;
  return in;
}

std::array<double, 6> values(const AeroCoefficients& c) {
  return {c.CX, c.CY, c.CZ, c.Cl, c.Cm, c.Cn};
}

// Off the data grid (alpha 6, beta -2 and 5, Mach 0.7): interpolation, and the mirrored side.
const std::vector<std::array<double, 3>> kIncrementTestPoints = {
    {0.7, 6, -2}, {0.5, 10, 5}, {0.45, -1, 3}, {0.75, 14, -6}};

// The data are inside the spline space, so the fits (light smoothing, Huber loss) leave
// round-off-level error; 2e-4 is 1e-4 of the coefficients' ranges (CZ spans about 1.7) and far
// below the increments themselves (0.002 to 0.02).
constexpr double kIncrementTolerance = 2e-4;

TEST(StoreIncrements, SuperposedSyntheticIncrementsAreRecoveredAndAnUncomputedLoadoutIsEstimated) {
  db::test::ScratchFolder dir("increments");
  testing::write_store_database(
      dir / "aero.db", {{"clean", {}, {}},
                        {"pod", {{"5", "pod", 1.0}}, pod_increment},
                        {"tanks", {{"4", "tank", 1.0}, {"6", "tank", 0.5}}, tanks_increment}});
  const auto model = fit_with_increments(dir / "aero.db");
  ASSERT_EQ(model->store_increments().size(), 2u);
  const StoreIncrementModel& pod = model->store_increments()[0];
  EXPECT_EQ(pod.configuration, "pod");
  EXPECT_EQ(pod.stores, std::vector<std::string>{"5=pod"});
  EXPECT_TRUE(pod.symmetric_configuration);
  EXPECT_EQ(pod.source.static_points, 54u);

  // Each increment alone: what was added to the clean data.
  for (const auto& [mach, a, b] : kIncrementTestPoints) {
    const auto inc = LoadoutIncrementModel(model, {"5=pod"}).evaluate(at(mach, a, b));
    const auto want = pod_increment(mach, a, b);
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_NEAR(values(inc)[k], want[k], kIncrementTolerance)
          << coefficient_name(static_cast<int>(k)) << " at M " << mach << " a " << a << " b " << b;
    }
  }
  // A loadout never computed as a whole: pod + tanks. The tanks were computed together, not as
  // single stores, so superposition finds only the pod's single-store increment: estimated,
  // with 4=tank and 6=tank missing.
  const std::vector<std::string> all = {"4=tank", "5=pod", "6=tank"};
  const LoadoutAeroModel loaded(model, all);
  EXPECT_EQ(loaded.selection().basis, IncrementBasis::estimated);
  EXPECT_EQ(loaded.selection().missing, (std::vector<std::string>{"4=tank", "6=tank"}));
  // The tanks measured as a pair, and a pod alone: both are measured, not estimated.
  EXPECT_EQ(LoadoutAeroModel(model, {"6=tank", "4=tank"}).selection().basis,
            IncrementBasis::measured);
  EXPECT_EQ(LoadoutAeroModel(model, {"5=pod"}).selection().basis, IncrementBasis::measured);
  EXPECT_EQ(LoadoutAeroModel(model, {}).selection().basis, IncrementBasis::clean);
  EXPECT_EQ(LoadoutAeroModel(model, {"9=aim9"}).selection().basis, IncrementBasis::none);
  EXPECT_THROW(LoadoutAeroModel(model, {"5=pod", "5=pod"}), std::invalid_argument);
  EXPECT_NE(loaded.name().find("estimated"), std::string::npos) << loaded.name();
}

TEST(StoreIncrements, SingleStoreIncrementsAddUpAndAMeasuredCombinationWinsOverTheSum) {
  db::test::ScratchFolder dir("increments");
  // The interference of pod and tanks together, only in the measured combination.
  const auto interference = [](double, double a, double) -> testing::Coefficients6 {
    return {0.004, 0.0, -0.001 * a, 0.0, 0.002, 0.0};
  };
  testing::write_store_database(
      dir / "aero.db",
      {{"clean", {}, {}},
       {"pod", {{"5", "pod", 1.0}}, pod_increment},
       {"left tank", {{"4", "tank", 1.0}}, tanks_increment},
       {"pod and tank", {{"4", "tank", 1.0}, {"5", "pod", 1.0}}, [&](double m, double a, double b) {
          auto s = pod_increment(m, a, b);
          const auto t = tanks_increment(m, a, b);
          const auto i = interference(m, a, b);
          for (std::size_t k = 0; k < 6; ++k) s[k] += t[k] + i[k];
          return s;
        }}});
  const auto model = fit_with_increments(dir / "aero.db");
  ASSERT_EQ(model->store_increments().size(), 3u);

  // pod + tank was computed as a whole: used as measured, interference included.
  const LoadoutAeroModel measured(model, {"5=pod", "4=tank"});
  EXPECT_EQ(measured.selection().basis, IncrementBasis::measured);
  EXPECT_FALSE(measured.selection().estimated());
  // Superposition of the single-store increments where no combination exists: tank at 4 and
  // pod at 5 with a store at 7 that has no data (its increment is missing, noted).
  const LoadoutAeroModel estimated(model, {"5=pod", "4=tank", "7=aim9"});
  EXPECT_TRUE(estimated.selection().estimated());
  EXPECT_EQ(estimated.selection().missing, std::vector<std::string>{"7=aim9"});
  EXPECT_EQ(estimated.selection().parts.size(), 2u);
  for (const auto& [mach, a, b] : kIncrementTestPoints) {
    const AeroInput in = at(mach, a, b);
    const auto p = pod_increment(mach, a, b), t = tanks_increment(mach, a, b),
               i = interference(mach, a, b);
    // The increments alone (the loaded models minus the clean one): the clean fit's own error
    // (up to 4e-4 in CX here, 0.4 % of its range, at 3 Mach values) is the same in both.
    const auto cm = values(model->evaluate(in));
    const auto vm = values(measured.evaluate(in)), ve = values(estimated.evaluate(in));
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_NEAR(vm[k] - cm[k], p[k] + t[k] + i[k], kIncrementTolerance) << k;
      EXPECT_NEAR(ve[k] - cm[k], p[k] + t[k], 2 * kIncrementTolerance) << k;  // two fits
    }
  }
  // The loadout model's Jacobian is the clean one plus the increments' (analytic).
  const AeroInput in = at(0.6, 7, 3);
  const AeroJacobian j = estimated.jacobian(in);
  const AeroJacobian fd = finite_difference_jacobian(estimated, in);
  const int alpha = static_cast<int>(AeroVariable::alpha),
            beta = static_cast<int>(AeroVariable::beta);
  for (int c = 0; c < 6; ++c) {
    // Central differences of cubic splines: truncation ~1e-8 at 1e-4 rad steps.
    EXPECT_NEAR(j(c, alpha), fd(c, alpha), 1e-6 * std::max(1.0, std::abs(fd(c, alpha)))) << c;
    EXPECT_NEAR(j(c, beta), fd(c, beta), 1e-6 * std::max(1.0, std::abs(fd(c, beta)))) << c;
  }
}

TEST(StoreIncrements, ModelFileCarriesTheIncrementsAndOlderVersionsStillRead) {
  db::test::ScratchFolder dir("increments");
  testing::write_store_database(dir / "aero.db",
                                {{"clean", {}, {}}, {"pod", {{"5", "pod", 1.0}}, pod_increment}});
  const auto model = fit_with_increments(dir / "aero.db");
  write_model_file(dir / "with.json", *model);
  nlohmann::json j;
  std::ifstream(dir / "with.json") >> j;
  EXPECT_EQ(j["version"], kModelFileVersionIncrements);
  EXPECT_EQ(j["family"], "bspline");
  ASSERT_EQ(j["store_increments"].size(), 1u);
  const auto back = std::make_shared<const SurrogateAeroModel>(read_model_file(dir / "with.json"));
  ASSERT_EQ(back->store_increments().size(), 1u);
  const AeroInput in = at(0.7, 6, -2);
  EXPECT_EQ(values(LoadoutAeroModel(back, {"5=pod"}).evaluate(in)),
            values(LoadoutAeroModel(model, {"5=pod"}).evaluate(in)));  // bit for bit
  // read_aero_model_file (the screening's, eval's) reads it too.
  EXPECT_NE(
      std::dynamic_pointer_cast<const SurrogateAeroModel>(read_aero_model_file(dir / "with.json")),
      nullptr);

  // Without increments the file stays version 1, as earlier builds wrote and read it.
  const SurrogateAeroModel plain(model->model(), model->reference(), "clean only");
  write_model_file(dir / "plain.json", plain);
  nlohmann::json p;
  std::ifstream(dir / "plain.json") >> p;
  EXPECT_EQ(p["version"], kModelFileVersion);
  EXPECT_FALSE(p.contains("family"));
  EXPECT_FALSE(p.contains("store_increments"));
  EXPECT_TRUE(read_model_file(dir / "plain.json").store_increments().empty());
  // A version-1 file as written before store increments existed (hand-written, one term).
  std::ofstream(dir / "v1.json") << R"({"format": "vft-surrogate-model", "version": 1,
    "name": "old", "source": {"kind": "csv", "description": "", "sha256": "",
    "static_points": 4, "derivative_points": 0},
    "reference": {"area_m2": 27.87, "span_m": 9.144, "chord_m": 3.45,
                  "moment_reference_m": [0, 0, 0]},
    "out_of_box": "clamp_warn_once",
    "axes": [{"variable": "alpha_deg", "breakpoints": [0, 10]}],
    "validity": {"alpha_deg": [0, 10]},
    "terms": [{"coefficient": "CZ", "axes": [0], "multiplier": null, "beta_symmetry": "none",
               "coefficients": [0, -0.1, -0.2, -0.3]}],
    "fit": {}})";
  const SurrogateAeroModel old = read_model_file(dir / "v1.json");
  EXPECT_NEAR(old.evaluate(at(0.5, 10, 0)).CZ, -0.3, 1e-15);
  // Increments in a version-1 file are refused, naming the key.
  p["store_increments"] = j["store_increments"];
  std::ofstream(dir / "bad.json") << p.dump();
  try {
    (void)read_model_file(dir / "bad.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("store_increments"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vft::surrogate
