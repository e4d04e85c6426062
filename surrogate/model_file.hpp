// The surrogate model file (JSON, format "vft-surrogate-model", version 1): the model's axes
// (breakpoints in file units: degrees for angles), terms with their B-spline coefficients,
// validity box, out-of-box policy, reference geometry, and where it came from (database file and
// its SHA-256, filters, point counts) with the fit's summary. Doubles are written in shortest
// round-trip form, so a model read back evaluates bit for bit as the one written.
//
// Version 2 adds the model family ("family": "bspline" or "gaussian_process"; a Gaussian-process
// file holds its processes under "gaussian_process": kernel, hyperparameters, training inputs in
// file units and weights). B-spline models are still written as version 1 (no "family" key), so
// that readers of version 1 read them; this reader reads both versions.
//
// Version 3 adds "store_increments" to a B-spline file (family "bspline"): per store
// configuration its stores, source and an increment model's axes, validity and terms
// (surrogate/store_increments.hpp). Only models with increments are written as version 3.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "surrogate/gaussian_process.hpp"
#include "surrogate/model.hpp"

namespace vft::surrogate {

inline constexpr int kModelFileVersion = 1;            // what B-spline models are written as
inline constexpr int kModelFileVersionGp = 2;          // Gaussian-process models
inline constexpr int kModelFileVersionIncrements = 3;  // B-splines with store increments; newest

nlohmann::json model_to_json(const SurrogateAeroModel& model, const nlohmann::json& extra = {});
// Written under a temporary name and renamed.
void write_model_file(const std::filesystem::path& path, const SurrogateAeroModel& model,
                      const nlohmann::json& extra = {});
// vft::InputError naming the file and the key for a malformed file, another format, a newer
// version, an unknown key.
SurrogateAeroModel read_model_file(const std::filesystem::path& path);
SurrogateAeroModel model_from_json(const nlohmann::json& j, const std::string& file);

nlohmann::json model_to_json(const GaussianProcessAeroModel& model,
                             const nlohmann::json& extra = {});
void write_model_file(const std::filesystem::path& path, const GaussianProcessAeroModel& model,
                      const nlohmann::json& extra = {});
GaussianProcessAeroModel gp_model_from_json(const nlohmann::json& j, const std::string& file);

// A model file of either family as a core AeroModel (a SurrogateAeroModel or a
// GaussianProcessAeroModel).
std::shared_ptr<const AeroModel> read_aero_model_file(const std::filesystem::path& path);
// The family a model file declares (InputError as read_model_file when it is not a model file).
ModelFamily model_file_family(const std::filesystem::path& path);

}  // namespace vft::surrogate
