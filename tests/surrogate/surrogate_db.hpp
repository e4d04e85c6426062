// A small aero database for the surrogate tests: static results of the clean F-16 at three Mach
// numbers, alpha -4..16 deg, beta 0, 4, 8 deg, from smooth manufactured aerodynamics, and
// forced-oscillation derivatives at Mach 0.6.
#pragma once

#include <array>
#include <filesystem>

#include "db/ingest.hpp"
#include "tests/db/db_test_support.hpp"

namespace vft::surrogate::testing {

// Smooth manufactured aerodynamics with the symmetry of a symmetric aircraft (CY, Cl, Cn odd in
// beta), degrees in, quadratic in alpha: inside the cubic spline space.
inline std::array<double, 6> truth(double mach, double a, double b) {
  return {-0.02 + 0.0004 * a * a + 0.01 * mach,
          -0.015 * b,
          -0.08 * a - 0.2 * mach,
          -0.002 * b * (1 + 0.05 * a),
          0.01 - 0.012 * a + 0.03 * mach + 0.0001 * b * b,
          0.003 * b};
}

inline void write_test_database(const std::filesystem::path& file) {
  db::Database database(file);
  std::vector<db::LoadedShard> batch;
  for (double mach : {0.4, 0.6, 0.8}) {
    for (double a = -4; a <= 16; a += 4) {
      for (double b : {0.0, 4.0, 8.0}) {
        db::test::ShardSpec spec;
        spec.mach = mach;
        spec.alpha_deg = a;
        spec.beta_deg = b;
        spec.components = 0;
        db::ResultShard s = db::test::make_shard(spec);
        const auto t = truth(mach, a, b);
        AeroCoefficients body;
        body.CX = t[0];
        body.CY = t[1];
        body.CZ = t[2];
        body.Cl = t[3];
        body.Cm = t[4];
        body.Cn = t[5];
        body.reference = s.results->reference;
        s.results->total = db::with_wind_axes(body, a, b);
        batch.push_back({file.parent_path() / "x.shard.json", s});
      }
    }
  }
  for (double a = -4; a <= 16; a += 4) {
    db::test::ShardSpec spec;
    spec.kind = db::CaseKind::forced_oscillation;
    spec.alpha_deg = a;
    spec.components = 0;
    db::ResultShard s = db::test::make_shard(spec);
    s.derivatives = {{"Cm_q+Cm_alphadot", -5.0 - 0.1 * a, 0.1, 1.0},
                     {"Cl_p", -0.3, 0.1, 1.0},
                     {"Cn_beta_dyn", 0.1, 0.1, 1.0}};
    batch.push_back({file.parent_path() / "y.shard.json", s});
  }
  db::ingest_batch(database, batch);
}

}  // namespace vft::surrogate::testing
