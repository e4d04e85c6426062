// Adaptive sampling: the N next cases to compute, inside a requested envelope (an alpha, beta,
// Mach box), where the model is least sure, and the campaign file (docs/campaigns.md) that
// computes them.
//
// Candidates are the nodes of a regular grid over the envelope (`grid` values per axis, one for
// a degenerate axis), minus the conditions already in the data. Two measures:
// - gp_variance: the posterior standard deviation of a Gaussian process over the data (the
//   model's own, or one fitted with the spec's structure), summed over the coefficients as a
//   fraction of each one's data range. The cases are chosen one at a time, each time
//   conditioning the process on the cases already chosen (the variance does not depend on the
//   outcome), so that they spread out instead of clustering at the one most uncertain place.
// - cross_validation: the k-fold cross-validation error of the data points (each predicted by a
//   model fitted without it; summed over the coefficients as fractions of their ranges),
//   carried to a candidate by inverse-distance weighting of its 4 nearest data points, times
//   its distance to the nearest data point or chosen case (distances in units of the
//   envelope's extent per axis). Chosen one at a time, the distance updated after each.
// Deflections and rates of the candidates are 0.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "surrogate/fit.hpp"
#include "surrogate/gaussian_process.hpp"

namespace vft::surrogate {

enum class SuggestMethod { gp_variance, cross_validation };

struct Envelope {
  std::pair<double, double> alpha{0, 0};  // rad
  std::pair<double, double> beta{0, 0};   // rad
  std::pair<double, double> mach{0.5, 0.5};
};

struct SuggestOptions {
  SuggestMethod method = SuggestMethod::gp_variance;
  std::size_t count = 8;
  int grid = 9;
  int folds = 5;  // cross_validation
};

struct SuggestedCase {
  double alpha_rad = 0, beta_rad = 0, mach = 0;
  double score = 0;  // the measure when chosen
};

// `gp` is used for gp_variance when given (else one is fitted with `spec`'s structure);
// `spec` and `options` for the fits. std::invalid_argument for an empty or inverted envelope,
// or when fewer than `count` candidates remain.
std::vector<SuggestedCase> suggest_cases(const ModelSpec& spec, const Dataset& data,
                                         const FitOptions& options, const Envelope& envelope,
                                         const SuggestOptions& suggest,
                                         const GaussianProcessModel* gp = nullptr);

// What a suggestion campaign runs on: the campaign file's other tables.
struct CampaignTemplate {
  std::string name;
  std::filesystem::path aircraft, database, mesh_file, work_dir;  // absolute or as written
  std::string mesh_level = "coarse", mesh_axes = "x_aft_z_up";
  double mesh_scale = 1;
  std::optional<double> extrude_2d_thickness;
  std::vector<std::pair<std::string, std::string>> markers;  // marker -> boundary kind
  std::string configuration = "clean", loadout = "clean";
  double altitude_m = 0;
};

// The campaign file's text: one static [[sweeps]] per case (a single point each), with a
// comment per case giving its score. Paths are written relative to `campaign_dir` (where the
// campaign file is written) when they are absolute.
std::string suggestion_campaign_text(const CampaignTemplate& t,
                                     const std::vector<SuggestedCase>& cases,
                                     const std::string& header_comment,
                                     const std::filesystem::path& campaign_dir);

}  // namespace vft::surrogate
