// The surrogate model file (JSON, format "vft-surrogate-model", version 1): the model's axes
// (breakpoints in file units: degrees for angles), terms with their B-spline coefficients,
// validity box, out-of-box policy, reference geometry, and where it came from (database file and
// its SHA-256, filters, point counts) with the fit's summary. Doubles are written in shortest
// round-trip form, so a model read back evaluates bit for bit as the one written.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "surrogate/model.hpp"

namespace vft::surrogate {

inline constexpr int kModelFileVersion = 1;

nlohmann::json model_to_json(const SurrogateAeroModel& model, const nlohmann::json& extra = {});
// Written under a temporary name and renamed.
void write_model_file(const std::filesystem::path& path, const SurrogateAeroModel& model,
                      const nlohmann::json& extra = {});
// vft::InputError naming the file and the key for a malformed file, another format, a newer
// version, an unknown key.
SurrogateAeroModel read_model_file(const std::filesystem::path& path);
SurrogateAeroModel model_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace vft::surrogate
