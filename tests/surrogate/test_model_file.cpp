// The model file: round trip (bit for bit), version and provenance, clear errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.hpp"
#include "surrogate/fit.hpp"
#include "surrogate/model_file.hpp"

namespace vft::surrogate {
namespace {

SurrogateAeroModel small_model() {
  ModelSpec s;
  s.axes = {{AeroVariable::alpha, {-0.2, 0.1, 0.4, 0.8}},
            {AeroVariable::beta, {-0.4, 0.0, 0.4}},
            {AeroVariable::mach, {0.3, 0.9}}};
  s.terms = {{1, {AeroVariable::alpha, AeroVariable::beta, AeroVariable::mach}, std::nullopt},
             {1, {AeroVariable::alpha}, AeroVariable::rudder},
             {4, {AeroVariable::alpha, AeroVariable::mach}, std::nullopt},
             {4, {AeroVariable::alpha, AeroVariable::mach}, AeroVariable::q_hat}};
  Dataset d;
  for (double a = -0.2; a <= 0.8; a += 0.1) {
    for (double b = -0.4; b <= 0.4001; b += 0.2) {
      for (double m : {0.3, 0.6, 0.9}) {
        for (double r : {0.0, 0.3}) {
          StaticPoint p;
          p.input.alpha_rad = a;
          p.input.beta_rad = b;
          p.input.mach = m;
          p.input.controls.rudder_rad = r;
          p.value[1] = -0.5 * b * (1 + m * a) + r * (0.1 - 0.2 * a);
          p.value[4] = 0.05 - 0.7 * a * m + 0.1 * b * b;
          d.points.push_back(p);
        }
      }
      DerivativePoint q;
      q.input.alpha_rad = a;
      q.input.mach = 0.6 + 0.5 * b;
      q.coefficient = 4;
      q.value = -5 + 2 * a;
      d.derivatives.push_back(q);
    }
  }
  ReferenceGeometry ref;
  ref.area_m2 = 27.87;
  ref.span_m = 9.144;
  ref.chord_m = 3.45;
  ref.moment_reference_m = {0.1, 0.0, -0.02};
  return SurrogateAeroModel(
      fit_model(s, d, FitOptions{}), ref, "test model",
      {"reference_model", "unit test", "abc123", d.points.size(), d.derivatives.size()});
}

class ModelFile : public ::testing::Test {
 protected:
  std::filesystem::path path_ = std::filesystem::temp_directory_path() /
                                ("vft_surrogate_model_" + std::to_string(::getpid()) + ".json");
  void TearDown() override { std::filesystem::remove(path_); }
  std::string error_of(const std::string& text) {
    std::ofstream(path_) << text;
    try {
      read_model_file(path_);
    } catch (const InputError& e) {
      return e.what();
    }
    return "<no error>";
  }
};

TEST_F(ModelFile, RoundTripEvaluatesBitForBit) {
  const SurrogateAeroModel m = small_model();
  write_model_file(path_, m, {{"smoothing", 1e-4}});
  const SurrogateAeroModel back = read_model_file(path_);
  EXPECT_EQ(back.name(), "test model");
  EXPECT_EQ(back.source().sha256, "abc123");
  EXPECT_EQ(back.source().static_points, m.source().static_points);
  EXPECT_EQ(back.reference().span_m, 9.144);
  EXPECT_EQ(back.reference().moment_reference_m.z(), -0.02);
  ASSERT_EQ(back.model().terms().size(), 4u);
  EXPECT_EQ(back.model().terms()[0].beta_symmetry, BetaSymmetry::odd);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 100; ++k) {
    AeroInput in;
    in.alpha_rad = 0.3 + 0.5 * u(rng);
    in.beta_rad = 0.4 * u(rng);
    in.mach = 0.6 + 0.3 * u(rng);
    in.q_hat = 0.05 * u(rng);
    in.controls.rudder_rad = 0.3 * u(rng);
    EXPECT_EQ(m.model().evaluate(in), back.model().evaluate(in));
    EXPECT_EQ(m.jacobian(in), back.jacobian(in));
  }
  // The file states its format, version and validity box in file units.
  std::ifstream in(path_);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "vft-surrogate-model");
  EXPECT_EQ(j["version"], 1);
  EXPECT_NEAR(j["validity"]["alpha_deg"][1].get<double>(), 45.836623610465857, 1e-12);
  EXPECT_EQ(j["fit"]["smoothing"], 1e-4);
}

TEST_F(ModelFile, BadFilesNameTheKey) {
  const auto good = model_to_json(small_model());
  auto j = good;
  j["version"] = 4;
  EXPECT_NE(error_of(j.dump()).find("key 'version': version 4 is not supported"),
            std::string::npos);
  j["version"] = 2;  // version 2 names the family
  EXPECT_NE(error_of(j.dump()).find("key 'family': missing"), std::string::npos);
  j["family"] = "gaussian_process";
  EXPECT_NE(error_of(j.dump()).find("key 'family': a gaussian_process model where a B-spline"),
            std::string::npos);
  j = good;
  j["colour"] = "red";
  EXPECT_NE(error_of(j.dump()).find("key 'colour': unknown key"), std::string::npos);
  j = good;
  j["axes"][1]["variable"] = "beta_rad";
  EXPECT_NE(error_of(j.dump()).find("key 'axes[1].variable': unknown variable 'beta_rad'"),
            std::string::npos);
  j = good;
  j["terms"][2]["coefficients"].erase(0);
  EXPECT_NE(error_of(j.dump()).find("key 'terms': surrogate term 2 (Cm): 23 coefficients, its "
                                    "axes need 24"),
            std::string::npos)
      << error_of(j.dump());
  j = good;
  j["axes"][0]["breakpoints"] = {1.0, 0.5};
  EXPECT_NE(error_of(j.dump()).find("key 'axes[0].breakpoints': B-spline basis"),
            std::string::npos);
  EXPECT_NE(error_of("{\"format\": ").find("not JSON"), std::string::npos);
  j = good;
  j.erase("source");
  EXPECT_NE(error_of(j.dump()).find("key 'source': missing"), std::string::npos);
}

}  // namespace
}  // namespace vft::surrogate
