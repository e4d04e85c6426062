// A small aero database with store configurations for the store-increment tests: the clean
// aircraft (surrogate_db.hpp's smooth manufactured aerodynamics) and configurations whose
// coefficients are the clean ones plus known increments, at Mach 0.4, 0.6, 0.8, alpha -4..16
// deg, beta 0, 4, 8 deg.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "db/ingest.hpp"
#include "tests/db/db_test_support.hpp"
#include "tests/surrogate/surrogate_db.hpp"

namespace vft::surrogate::testing {

using Coefficients6 = std::array<double, 6>;
using IncrementFunction = std::function<Coefficients6(double mach, double a, double b)>;

// A centreline pod: inside the spline space (quadratic in alpha, lateral parts odd in beta,
// longitudinal even), independent of Mach.
inline Coefficients6 pod_increment(double, double a, double b) {
  return {0.003 + 0.0001 * a * a, -0.002 * b,
          0.01 - 0.001 * a,       0.0001 * b,
          -0.002 + 0.0005 * a,    -0.0008 * b * (1 + 0.02 * a)};
}

// A pair of wing tanks, also symmetric.
inline Coefficients6 tanks_increment(double mach, double a, double) {
  return {0.006 + 0.002 * mach, 0.0, -0.02 + 0.0002 * a * a, 0.0, 0.004 - 0.0003 * a, 0.0};
}

struct StoreConfigurationData {
  std::string name;
  std::vector<db::StoreLoad> stores;  // empty: clean
  IncrementFunction increment;        // over the clean truth(); empty: none
};

inline void write_store_database(const std::filesystem::path& file,
                                 const std::vector<StoreConfigurationData>& configurations) {
  db::Database database(file);
  std::vector<db::LoadedShard> batch;
  for (const StoreConfigurationData& cfg : configurations) {
    for (double mach : {0.4, 0.6, 0.8}) {
      for (double a = -4; a <= 16; a += 4) {
        for (double b : {0.0, 4.0, 8.0}) {
          db::test::ShardSpec spec;
          spec.configuration = cfg.name;
          spec.mach = mach;
          spec.alpha_deg = a;
          spec.beta_deg = b;
          spec.components = 0;
          db::ResultShard s = db::test::make_shard(spec);
          s.case_info.configuration.loadout = cfg.stores.empty() ? "" : cfg.name;
          s.case_info.configuration.stores = cfg.stores;
          s.case_info.key = db::case_key(s.case_info);
          auto t = truth(mach, a, b);
          if (cfg.increment) {
            const auto d = cfg.increment(mach, a, b);
            for (std::size_t k = 0; k < 6; ++k) t[k] += d[k];
          }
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
  }
  db::ingest_batch(database, batch);
}

}  // namespace vft::surrogate::testing
